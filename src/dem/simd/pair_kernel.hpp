#pragma once
// The bead-bead pair pass over the thin contact list, written once (pair_kernel_lanes.hpp) over
// a lane set of the instruction set the CPU has:
//
//  * pair_range_scalar: one candidate at a time (lanes_scalar.hpp), where AVX2 is not available
//    or GRAINSWEEP_SIMD=scalar asks for it;
//  * pair_range_avx2: four candidates per step in AVX2 registers (CandidateLanes is the
//    structure-of-arrays layout it streams), bead records (PairBead) loaded and transposed;
//  * pair_range_avx512 (pair_kernel_avx512.hpp): eight candidates wide, where the CPU has
//    AVX-512 (see simd_level.hpp).
//
// All three give the same bits (tests/unit/dem/test_pair_kernel.cpp). The law is
// dem/contact/contact_law.hpp, which the one-contact form (evaluate_contact,
// dem/contact/contact_model.hpp) evaluates on the one-lane set; the same test checks this pass
// against it, and the wall pass (wall_kernel.hpp) is the same law on bead-wall contacts.
//
// Per candidate t of pair (i, j) both evaluate, with d = x_i - x_j + image offset,
//   touching iff not (|d|^2 >= (r_i + r_j)^2);  otherwise every result is +0, xi = 0, open.
//   delta = r_i + r_j - |d|,  n = d / |d|,  lever_i,j = r_i,j - delta/2,  v = v_i - v_j
//   Hertz (hertz_normal.hpp):      k_n = c_n sqrt(delta),  F_el = k_n delta
//   damping (viscoelastic_damping.hpp, Damping only):
//                                  gamma_n = c_d delta^(1/4),  F_n = F_el - gamma_n (v . n)
//   tangential history (tangential_history.hpp, Friction only):
//     v_t,rel = v - (v . n) n - (lever_i w_i + lever_j w_j) x n
//     xi <- xi + v_t,rel dt,  xi <- xi - (xi . n) n,  F_t = -k_t xi,  k_t = (6 G*/Y*) k_n
//     slipping iff |F_t|^2 > (mu_s |F_n|)^2: F_t <- mu_s |F_n| F_t/|F_t| (if |F_t| > 0),
//       xi <- -F_t / k_t;  sticking (Damping only): F_t <- F_t - gamma_t v_t,rel,
//       gamma_t = sqrt(4 G*/Y*) gamma_n
//     T_i = -lever_i n x F_t,  T_j = -lever_j n x F_t
//   rolling CDT (rolling_cdt.hpp, Rolling only), w = w_i - w_j, applied only where |w| > 0:
//     T_r = (mu_r F_el R* / |w|) w,  T_r <- T_r - (T_r . n) n,  T_i -= T_r,  T_j += T_r
//   force on i: F_n n + F_t (j receives the negative).
// The results go to per-candidate arrays; the stepper sums them per bead in a fixed order, so
// neither the lane nor the thread that computed a candidate can change a bit of the state.

#include <algorithm>
#include <cmath>
#include <cstddef>

#include "core/types.hpp"
#include "dem/contact/contact_model.hpp"
#include "dem/material.hpp"
#include "dem/simd/lanes_avx2.hpp"
#include "dem/simd/lanes_scalar.hpp"
#include "dem/simd/pair_kernel_args.hpp"
#include "dem/simd/pair_kernel_avx512.hpp"
#include "dem/simd/pair_kernel_lanes.hpp"
#include "dem/simd/simd_level.hpp"
#include "dem/state/contacts.hpp"

namespace gs::dem {

inline void pack_pair_bead(PairBead& b, const Vec3& x, const Vec3& v, const Vec3& w, Real r,
                           Real inv_mass = 0, Real inv_inertia = 0) {
  for (int a = 0; a < 3; ++a) {
    b.position[a] = x[a];
    b.velocity[a] = v[a];
    b.angular_velocity[a] = w[a];
  }
  b.radius = r;
  b.inv_mass = inv_mass;
  b.inv_inertia = inv_inertia;
}

/// The arguments of a pair pass over `lanes` with bead records `beads`.
inline PairKernelArgs pair_kernel_args(const ContactConstants& c, Real dt, Real overlap_limit,
                                       const PairBead* beads, CandidateLanes& lanes) {
  PairKernelArgs a;
  a.dt = dt;
  a.overlap_limit = overlap_limit;
  a.shear_to_normal = c.shear_to_normal;
  a.tangential_damping_ratio = c.tangential_damping_ratio;
  a.friction = c.friction;
  a.rolling_friction = c.rolling_friction;
  a.beads = beads;
  a.i = lanes.i.data();
  a.j = lanes.j.data();
  a.j_slot = lanes.j_slot.data();
  a.image_x = lanes.image_x.data();
  a.image_z = lanes.image_z.data();
  a.box_x = lanes.box_x;
  a.box_z = lanes.box_z;
  a.radius_sum = lanes.radius_sum.data();
  a.normal = lanes.normal.data();
  a.damping = lanes.damping.data();
  a.rolling_lever = lanes.rolling_lever.data();
  a.pair_code = lanes.coded ? lanes.pair_code.data() : nullptr;
  a.pair_table = &lanes.pair_table;
  a.xi_x = lanes.xi_x.data();
  a.xi_y = lanes.xi_y.data();
  a.xi_z = lanes.xi_z.data();
  a.status = reinterpret_cast<std::uint8_t*>(lanes.status.data());
  a.i_side = lanes.i_side.data();
  a.j_side = lanes.j_side.data();
  return a;
}

/// A pair pass over candidates [begin, end) (multiples of CandidateLanes::kLanes, end at most
/// the padded size); returns true on an overlap fault.
using PairPass = bool (*)(const PairKernelArgs&, std::size_t, std::size_t);

/// Candidates [begin, end) one at a time (pair_kernel_lanes.hpp over lanes_scalar.hpp).
template <class Model, bool Coded = false>
bool pair_range_scalar(const PairKernelArgs& a, std::size_t begin, std::size_t end) {
  return pair_lanes<ScalarLanes, Model, Coded>(a, begin, end);
}

#ifdef __AVX2__
/// Four candidates per step (pair_kernel_lanes.hpp over lanes_avx2.hpp).
template <class Model, bool Coded = false>
bool pair_range_avx2(const PairKernelArgs& a, std::size_t begin, std::size_t end) {
  return pair_lanes<Avx2Lanes, Model, Coded>(a, begin, end);
}
#endif

template <class Model, bool Coded>
PairPass pair_pass_of(PairKernelIsa isa) {
  switch (isa) {
    case PairKernelIsa::avx512:
      return &pair_range_avx512<Model, Coded>;
    case PairKernelIsa::avx2:
#ifdef __AVX2__
      return &pair_range_avx2<Model, Coded>;
#else
      [[fallthrough]];
#endif
    case PairKernelIsa::scalar:
      break;
  }
  return &pair_range_scalar<Model, Coded>;
}

/// The pair pass of `isa` for Model (the stepper chooses it once per force evaluation); coded:
/// the one that reads the constants through PairKernelArgs::pair_code.
template <class Model>
PairPass pair_pass_for(PairKernelIsa isa, bool coded = false) {
  return coded ? pair_pass_of<Model, true>(isa) : pair_pass_of<Model, false>(isa);
}

}  // namespace gs::dem
