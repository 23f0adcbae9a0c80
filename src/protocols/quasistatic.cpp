#include "protocols/quasistatic.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>

#include "core/error.hpp"
#include "dem/observe/observables.hpp"
#include "dem/stepper.hpp"
#include "dem/walls/wall_motion.hpp"

namespace gs::protocols {

using nlohmann::json;

json CycleSeries::to_json() const {
  return {{"kind", kind},
          {"lid_speed_m_s", lid_speed},
          {"leg_time_s", leg_time},
          {"reference_height_m", reference_height},
          {"inertial_number", inertial_number},
          {"wave_speed_estimate_m_s", wave_speed_estimate},
          {"time_s", time},
          {"strain", strain},
          {"stress_Pa", stress},
          {"report", report.to_json()}};
}

namespace {

enum class CycleKind { compression, shear };

CycleSeries run_cycle(dem::DemState& s, const CycleParams& p, StageContext& ctx, CycleKind kind) {
  CycleSeries out;
  out.kind = kind == CycleKind::compression ? "compression" : "shear";
  dem::Stepper stepper(s, ctx.threads);
  if (!s.forces_valid) stepper.evaluate_forces();  // contacts and wall stress of the start
  const Real l0 = s.walls[1].y - s.walls[0].y;
  out.reference_height = l0;
  const Real rho_pack = dem::packing_fraction(s) * s.material.density;
  const Real modulus = dem::affine_uniaxial_modulus(s);
  out.wave_speed_estimate = modulus > 0 ? std::sqrt(modulus / rho_pack) : 0;
  if (p.paper_rate) {
    out.lid_speed = p.lid_speed;
    out.leg_time = p.leg_time;
  } else {
    if (!(out.wave_speed_estimate > 0))
      throw InputError("quasi-static cycle: the sample has no contacts, so no wave speed");
    out.leg_time = p.transit_times * l0 / out.wave_speed_estimate;
    out.lid_speed = p.strain_amplitude * l0 / out.leg_time;
  }
  const Real sigma = std::max(1.0, dem::wall_stresses(s).normal[1]);
  const Real r_min = *std::min_element(s.particles.radius.begin(), s.particles.radius.end());
  out.inertial_number = 2 * (out.lid_speed / l0) * r_min / std::sqrt(sigma / rho_pack);

  dem::Wall& lid = s.walls[1];
  const Real x0 = lid.x;
  s.walls[0].normal_law = dem::FixedLaw{};
  if (kind == CycleKind::compression) {
    lid.normal_law = dem::TriangleLaw{lid.y, -out.lid_speed, out.leg_time, s.time};
  } else {
    lid.normal_law = dem::FixedLaw{};
    lid.tangential_law = dem::TriangleLaw{x0, out.lid_speed, out.leg_time, s.time};
  }
  auto record = [&] {
    out.time.push_back(s.time);
    if (kind == CycleKind::compression) {
      out.strain.push_back((s.walls[1].y - s.walls[0].y - l0) / l0);
      out.stress.push_back(dem::wall_normal_stress(lid, 1, s.box));
    } else {
      out.strain.push_back((lid.x - x0) / l0);
      out.stress.push_back(-dem::wall_shear_stress(lid, s.box));
    }
  };
  const Real dt = s.settings.dt;
  const std::int64_t total = std::llround(4 * out.leg_time / dt);
  const std::int64_t every =
      std::max<std::int64_t>(1, std::llround(out.leg_time / dt / std::max(1, p.samples_per_leg)));
  const auto t0 = std::chrono::steady_clock::now();
  record();
  std::int64_t done = 0;
  out.report.stage = out.kind;
  while (done < total) {
    if (ctx.stop_requested()) {
      out.report.end = StageEnd::stopped;
      break;
    }
    const std::int64_t n = std::min(every, total - done);
    done += stepper.run(n, ctx.stop);
    record();
    if (ctx.progress) ctx.progress({out.kind, double(done) / double(total), Real(done) * dt, 0});
  }
  lid.tangential_law = dem::FixedLaw{};
  lid.normal_law = dem::FixedLaw{};
  out.report.steps = done;
  out.report.simulated_time = Real(done) * dt;
  out.report.reason = msg("triangle cycle of 4 x ", out.leg_time, " s at ", out.lid_speed, " m/s");
  out.report.wall_seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return out;
}

}  // namespace

CycleSeries run_compression_cycle(dem::DemState& s, const CycleParams& p, StageContext& ctx) {
  return run_cycle(s, p, ctx, CycleKind::compression);
}

CycleSeries run_shear_cycle(dem::DemState& s, const CycleParams& p, StageContext& ctx) {
  return run_cycle(s, p, ctx, CycleKind::shear);
}

}  // namespace gs::protocols
