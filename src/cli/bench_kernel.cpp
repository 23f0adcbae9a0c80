// What each contact term costs, measured where nothing else can differ: the stepped benchmark
// (`bench run --variant`) changes the dynamics too when a term is removed (without friction the
// packing unjams and flows, so it rebuilds its lists 50 times as often), which hides the kernel's
// own saving. Here the pair pass runs repeatedly over one frozen thin list, from the same history
// each repetition, for every ContactModel specialisation.

#include "cli/bench_kernel.hpp"
#include "cli/subcommand.hpp"

#include "cli/option_checks.hpp"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <memory>
#include <string>
#include <vector>

#include "dem/contact/contact_model.hpp"
#include "dem/neighbor/spatial_order.hpp"
#include "dem/simd/pair_kernel.hpp"
#include "dem/simd/simd_level.hpp"
#include "dem/stepper.hpp"
#include "io/scene_json.hpp"

namespace gs::cli {

namespace {

struct KernelOptions {
  std::string scene = "data/bench/packed_4100.json";
  int repetitions = 2000;
};

/// One kernel under test: the pass, its label, and the best time per pass so far [s].
struct KernelCase {
  const char* name;
  dem::PairKernelIsa isa;
  dem::PairPass pass;
  double best = 1e300;
};

template <class Model>
KernelCase kernel_case(const char* name, dem::PairKernelIsa isa) {
  return KernelCase{name, isa, dem::pair_pass_for<Model>(isa)};
}

/// One block of `repetitions` passes of `k` over a copy of the frozen list [s per pass].
double time_block(const KernelCase& k, const dem::ContactConstants& c, Real dt,
                  const std::vector<dem::PairBead>& beads, const dem::CandidateLanes& frozen,
                  int repetitions) {
  dem::CandidateLanes lanes = frozen;
  const dem::PairKernelArgs args = dem::pair_kernel_args(c, dt, 1.0, beads.data(), lanes);
  const auto t0 = std::chrono::steady_clock::now();
  for (int r = 0; r < repetitions; ++r) {
    // The same history every time, so the slip pattern is fixed (assign keeps the storage, so
    // args stays valid).
    lanes.xi_x.assign(frozen.xi_x.begin(), frozen.xi_x.end());
    lanes.xi_y.assign(frozen.xi_y.begin(), frozen.xi_y.end());
    lanes.xi_z.assign(frozen.xi_z.begin(), frozen.xi_z.end());
    k.pass(args, 0, lanes.padded_size());
  }
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count() / repetitions;
}

void run_kernel(const KernelOptions& o) {
  io::Scene scene = io::load_scene(o.scene);
  dem::DemState& s = scene.state;
  dem::sort_beads_by_cell(s);
  dem::Stepper stepper(s, 1);
  stepper.run(1);  // builds the lists and the thin list
  const dem::CandidateLanes& lanes = stepper.candidates().lanes;
  std::vector<dem::PairBead> beads(s.particles.size());
  for (std::size_t k = 0; k < beads.size(); ++k)
    dem::pack_pair_bead(beads[k], s.particles.position[k], s.particles.velocity[k],
                        s.particles.angular_velocity[k], s.particles.radius[k]);
  std::size_t touching = 0;
  for (dem::ContactStatus st : lanes.status) touching += st != dem::ContactStatus::open;
  const dem::ContactConstants c = dem::make_contact_constants(s.material);
  using namespace dem;
  std::vector<KernelCase> cases;
  for (PairKernelIsa isa : {PairKernelIsa::avx512, PairKernelIsa::avx2}) {
    if (!isa_available(isa)) {
      std::printf("  %-7s not available in this build or on this CPU\n", isa_name(isa));
      continue;
    }
    cases.push_back(
        kernel_case<ContactModel<true, true, true>>("full (friction, rolling, damping)", isa));
    cases.push_back(kernel_case<ContactModel<true, false, true>>("no rolling", isa));
    cases.push_back(kernel_case<ContactModel<true, true, false>>("no damping", isa));
    cases.push_back(
        kernel_case<ContactModel<false, true, true>>("frictionless (rolling, damping)", isa));
    cases.push_back(kernel_case<ContactModel<false, false, true>>("frictionless, no rolling", isa));
    cases.push_back(kernel_case<ContactModel<false, false, false>>("Hertz only", isa));
  }
  // Round robin over the cases, best block per case: on a shared machine whose speed drifts,
  // every case then sees the same fast and slow phases (best of five blocks in a row did not:
  // one case's five blocks could all fall in a slow phase).
  constexpr int kRounds = 10;
  const int per_block = std::max(1, o.repetitions / kRounds);
  std::printf(
      "pair kernel on %s: %zu candidates (%zu touching), %d rounds of %d repetitions per case, "
      "best block\n",
      o.scene.c_str(), lanes.padded_size(), touching, kRounds, per_block);
  for (int round = 0; round < kRounds; ++round)
    for (KernelCase& k : cases)
      k.best = std::min(k.best, time_block(k, c, s.settings.dt, beads, lanes, per_block));
  // The history copy is timed too; measured alone it is below 2 % of the full model's time.
  for (const KernelCase& k : cases)
    std::printf("  %-7s %-34s %8.2f ns per candidate  %8.2f ns per touching contact\n",
                isa_name(k.isa), k.name, 1e9 * k.best / double(lanes.padded_size()),
                1e9 * k.best / double(touching));
}

}  // namespace

void add_bench_kernel_command(CLI::App& bench) {
  auto [k, o] = add_subcommand<KernelOptions>(
      bench, "kernel",
      "Time the pair-force kernel alone for each set of contact terms (frozen list)");
  k->add_option("--scene", o->scene, "Scene JSON")->capture_default_str()->check(input_file());
  k->add_option("--repetitions", o->repetitions, "Kernel passes per timed block")
      ->capture_default_str()
      ->check(integer_in(1, 1'000'000, "a repetition count"));
  k->callback([o] { run_kernel(*o); });
}

}  // namespace gs::cli
