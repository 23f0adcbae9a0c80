#include "cli/bench_command.hpp"

#include "cli/accuracy_command.hpp"
#include "cli/bench_cores.hpp"
#include "cli/bench_kernel.hpp"
#include "cli/bench_memory.hpp"
#include "cli/pipeline_unavailable.hpp"
#include "cli/subcommand.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <limits>
#include <memory>
#include <numbers>
#include <string>
#include <vector>

#include "cli/option_checks.hpp"
#include "core/error.hpp"
#include "dem/build/random_packing.hpp"
#include "dem/build/tile.hpp"
#include "dem/neighbor/spatial_order.hpp"
#include "dem/observe/observables.hpp"
#include "dem/observe/pass_footprint.hpp"
#include "dem/simd/simd_level.hpp"
#include "dem/stepper.hpp"
#include "io/csv_writer.hpp"
#include "io/lammps_data.hpp"
#include "io/scene_json.hpp"
#include "io/scene_writer.hpp"

namespace gs::cli {

namespace {

struct PrepareOptions {
  std::int64_t beads = 4100;
  double stress = 7e5;
  double lx = 1e-2;
  std::uint64_t seed = 1;
  int threads = 2;
  std::string out = "data/bench/packed_4100.json";
};

/// Builds the benchmark's dense packing: random insertion at a packing fraction of 0.3, then a
/// servo compaction of the top wall to the target stress with a strong air damping (gamma = 5e-5
/// kg/s, a relaxation time of a few ms) that removes the kinetic energy the compaction injects,
/// and a final stretch at the paper's air damping. The result is written with walls fixed.
int prepare(const PrepareOptions& o) {
  dem::DemState s;
  s.box = dem::PeriodicBox(o.lx, o.lx);
  dem::RandomPackingSpec spec;
  spec.count = o.beads;
  spec.seed = o.seed;
  spec.y_low = 0;
  spec.y_high = dem::solid_volume(spec) / (s.box.area() * 0.3);
  s.walls[0].y = 0;
  s.walls[1].y = spec.y_high;
  const dem::RandomPackingReport report = dem::insert_random_packing(s, spec);
  std::printf("inserted %lld small + %lld large beads, packing fraction %.4f, height %.4e m\n",
              static_cast<long long>(report.small), static_cast<long long>(report.large),
              report.packing_fraction, spec.y_high);
  dem::ServoLaw servo;
  servo.target_stress = o.stress;
  servo.max_speed = 2.0;
  servo.gain_p = 0.1;
  s.walls[1].normal_law = servo;
  const double paper_air_damping = s.material.air_damping;
  s.material.air_damping = 5e-5;
  dem::Stepper stepper(s, o.threads);
  const auto t0 = std::chrono::steady_clock::now();
  int settled = 0;
  for (int chunk = 0; chunk < 400 && settled < 5; ++chunk) {
    stepper.run(5000);
    const dem::WallStresses w = dem::wall_stresses(s);
    const double ke = dem::energy(s).translational / double(s.particles.size());
    const double err = std::abs(w.normal[1] - o.stress) / o.stress;
    const bool ok = err < 0.01 && std::abs(w.normal[0] - o.stress) / o.stress < 0.02;
    settled = ok ? settled + 1 : 0;
    if (chunk % 10 == 0 || settled)
      std::printf("step %8lld  top %.4e Pa  bottom %.4e Pa  Z %.3f  phi %.4f  KE/bead %.3e J\n",
                  static_cast<long long>(s.step), w.normal[1], w.normal[0],
                  dem::count_contacts(s).coordination(), dem::packing_fraction(s), ke);
  }
  if (settled < 5) throw NumericalError("bench prepare: the packing did not settle at the target");
  s.material.air_damping = paper_air_damping;
  stepper.run(20000);
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  const dem::ContactCounts c = dem::count_contacts(s);
  const dem::WallStresses w = dem::wall_stresses(s);
  std::printf(
      "prepared in %.1f s wall time, %lld steps: l_y %.5e m, top %.4e Pa, Z %.3f, phi %.4f\n",
      seconds, static_cast<long long>(s.step), s.walls[1].y - s.walls[0].y, w.normal[1],
      c.coordination(), dem::packing_fraction(s));
  char description[256];
  std::snprintf(description, sizeof description,
                "benchmark packing: %lld paper beads compacted to %.0f Pa (seed %llu); Z = %.3f, "
                "phi = %.4f; walls fixed",
                static_cast<long long>(o.beads), o.stress, static_cast<unsigned long long>(o.seed),
                c.coordination(), dem::packing_fraction(s));
  io::write_json_file(o.out, io::scene_json(s, 2000, 1, description));
  std::printf("wrote %s\n", o.out.c_str());
  return 0;
}

struct RunOptions {
  std::string scene = "data/bench/packed_4100.json";
  std::int64_t steps = 2000;
  std::int64_t warmup = 200;
  int threads = 1;
  std::string variant = "full";
  std::string simd;  // empty: GRAINSWEEP_SIMD or the widest available
  bool cell_order = true;
  bool result_rings = true;
  bool pair_tables = true;
  std::string halo = "measured";
  std::string pass_times;  // CSV of every timed force pass; empty: none
};

/// The q-quantile of v (nearest rank; v not empty).
double quantile(std::vector<double> v, double q) {
  const std::size_t k = std::min(v.size() - 1, std::size_t(q * double(v.size())));
  std::nth_element(v.begin(), v.begin() + std::ptrdiff_t(k), v.end());
  return v[k];
}

/// Writes the trace of the timed force passes to `path` and says where the passes' time goes:
/// a host that changes a core's speed shows as a wide spread of the pass times, a balance
/// between the runs that lags as runs ending far apart.
void write_pass_times(const std::string& path, const std::vector<dem::ForcePassTime>& trace,
                      int threads) {
  std::vector<std::string> columns = {"pass", "pass_s", "laid_out", "halo"};
  for (int r = 0; r < threads; ++r) {
    columns.push_back("run" + std::to_string(r) + "_start_s");
    columns.push_back("run" + std::to_string(r) + "_end_s");
  }
  io::CsvWriter csv(path, columns);
  const auto cell = [](double seconds) {
    char text[32];
    std::snprintf(text, sizeof text, "%.9g", seconds);  // ns resolution
    return std::string(text);
  };
  std::vector<double> pass, gap, last_start;
  for (std::size_t k = 0; k < trace.size(); ++k) {
    const dem::ForcePassTime& t = trace[k];
    std::vector<std::string> row = {std::to_string(k), cell(t.seconds), t.laid_out ? "1" : "0",
                                    t.halo ? "1" : "0"};
    for (int r = 0; r < threads; ++r) {
      const bool ran = std::size_t(r) < t.run_start.size();
      row.push_back(ran ? cell(t.run_start[std::size_t(r)]) : "");
      row.push_back(ran ? cell(t.run_end[std::size_t(r)]) : "");
    }
    csv.cells(row);
    pass.push_back(t.seconds);
    if (t.run_end.size() > 1 && !t.laid_out) {
      const auto [first, last] = std::minmax_element(t.run_end.begin(), t.run_end.end());
      gap.push_back(*last - *first);
      last_start.push_back(*std::max_element(t.run_start.begin(), t.run_start.end()));
    }
  }
  csv.close();
  if (pass.empty()) return;
  std::printf("  force passes: median %.2f us, 10 %% %.2f, 90 %% %.2f, 99 %% %.2f, longest %.1f",
              1e6 * quantile(pass, 0.5), 1e6 * quantile(pass, 0.1), 1e6 * quantile(pass, 0.9),
              1e6 * quantile(pass, 0.99), 1e6 * quantile(pass, 1.0));
  if (!gap.empty()) {
    double mean_gap = 0;
    for (double g : gap) mean_gap += g;
    mean_gap /= double(gap.size());
    std::printf(
        "; without a lay-out, the runs end %.2f us apart (median; mean %.2f, 90 %% %.2f) and "
        "the last begins %.2f us into the pass (median)",
        1e6 * quantile(gap, 0.5), 1e6 * mean_gap, 1e6 * quantile(gap, 0.9),
        1e6 * quantile(last_start, 0.5));
  }
  std::printf("; every pass in %s\n", path.c_str());
}

void apply_variant(dem::Material& m, const std::string& variant) {
  if (variant == "no-rolling") m.rolling_friction = 0;
  if (variant == "frictionless") m.friction = 0, m.rolling_friction = 0;
  if (variant == "no-damping") m.restitution = 1, m.air_damping = 0;
}

int run_bench(const RunOptions& o) {
  io::Scene scene = io::load_scene(o.scene);
  dem::DemState& s = scene.state;
  apply_variant(s.material, o.variant);
  if (o.cell_order) dem::sort_beads_by_cell(s);
  dem::Stepper stepper(s, o.threads);
  if (!o.simd.empty()) stepper.set_pair_kernel_isa(dem::parse_pair_kernel_isa(o.simd, "--simd"));
  stepper.set_result_rings(o.result_rings);
  stepper.set_pair_tables(o.pair_tables);
  stepper.set_halo_mode(o.halo == "always"     ? dem::HaloMode::always
                        : o.halo == "never"    ? dem::HaloMode::never
                        : o.halo == "compared" ? dem::HaloMode::compared
                                               : dem::HaloMode::measured);
  stepper.run(o.warmup);
  const std::int64_t rebuilds0 = s.rebuild_count;
  const std::int64_t thin_rebuilds0 = stepper.timers().candidate_rebuilds;
  const std::int64_t measures0 = stepper.timers().displacement_measures;
  const std::int64_t halo_passes0 = stepper.timers().halo_passes,
                     multi_run_passes0 = stepper.timers().multi_run_passes;
  const std::uint64_t team_runs0 = stepper.run_team().runs(),
                      taken_over0 = stepper.run_team().runs_taken_over();
  stepper.set_timing(true);
  std::vector<dem::ForcePassTime> trace;
  if (!o.pass_times.empty()) {
    trace.reserve(std::size_t(o.steps) + 1);
    stepper.set_pass_trace(&trace);
  }
  const auto t0 = std::chrono::steady_clock::now();
  stepper.run(o.steps);
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  stepper.set_pass_trace(nullptr);
  const dem::ContactCounts c = dem::count_contacts(s);
  const double n = double(s.particles.size());
  const double contacts = double(c.pair_contacts + c.wall_contacts);
  const double pss = double(o.steps) * n / seconds;
  const dem::StepperTimers& t = stepper.timers();
  const double total = t.integrate + t.neighbor + t.forces;
  std::printf("variant=%s threads=%d pair_kernel=%s beads=%.0f steps=%lld wall_s=%.4f\n",
              o.variant.c_str(), o.threads, dem::isa_name(stepper.pair_kernel_isa()), n,
              static_cast<long long>(o.steps), seconds);
  std::printf(
      "  contacts per bead %.3f (bead-bead %.3f, coordination %.3f), neighbour pairs per "
      "bead %.3f, rebuilds per 1000 steps %.2f (thin list %.2f; displacements measured "
      "%.2f)\n",
      contacts / n, double(c.pair_contacts) / n, c.coordination(), double(s.pairs.size()) / n,
      1000.0 * double(s.rebuild_count - rebuilds0) / o.steps,
      1000.0 * double(stepper.timers().candidate_rebuilds - thin_rebuilds0) / o.steps,
      1000.0 * double(stepper.timers().displacement_measures - measures0) / o.steps);
  // The pair kernel and the bead updates run block by block in one pass; their split is the
  // threads' summed time in the kernel over that in the pass's runs.
  const double pair_share =
      t.force_runs_thread > 0 ? t.pair_kernel_thread / t.force_runs_thread : 0;
  std::printf(
      "  time share: pair kernel %.1f %%, bead updates (force gather, walls, kick, next step's "
      "drift) %.1f %%, separate drift (a run's first step) %.1f %%, neighbour search %.1f %%\n",
      100 * pair_share * t.forces / total, 100 * (1 - pair_share) * t.forces / total,
      100 * t.integrate / total, 100 * t.neighbor / total);
  // Where more threads lose: the share of the force passes' wall time x threads that the thread
  // runs spent working (the rest is waiting for the slower run and the pass's start and end).
  if (o.threads > 1 && t.forces > 0)
    std::printf(
        "  thread runs busy %.1f %% of the force passes (x %d threads), passes %.1f %% of "
        "the wall time; %llu of %llu thread runs taken over by another thread\n",
        100 * t.force_runs_thread / (o.threads * t.forces), o.threads, 100 * t.forces / seconds,
        static_cast<unsigned long long>(stepper.run_team().runs_taken_over() - taken_over0),
        static_cast<unsigned long long>(stepper.run_team().runs() - team_runs0));
  // Result records per thread run's ring (0: the records keep their slots of the thin list).
  const dem::JSideLayout& j_layout = stepper.j_side_layout();
  std::string i_rings;
  for (std::size_t ring : stepper.i_side_layout().ring_size)
    i_rings += (i_rings.empty() ? "" : " / ") + std::to_string(ring);
  std::printf(
      "  result rings per run: j sides %zu (%zu far records copied in), i sides %s records (of "
      "%zu candidates)\n",
      j_layout.ring_size, j_layout.far_records(), i_rings.c_str(), stepper.candidates().size());
  // Compared with the caches (`bench memory`): past the last level's share, every step fetches
  // it again from memory.
  const dem::PassFootprint footprint = dem::pass_footprint(stepper);
  std::printf(
      "  force pass data: %.2f MB, %.0f B per bead (bead records %.2f MB, thin-list arrays %.2f "
      "MB, result records %.2f MB)\n",
      1e-6 * double(footprint.total()), double(footprint.total()) / n,
      1e-6 * double(footprint.beads), 1e-6 * double(footprint.candidates),
      1e-6 * double(footprint.results));
  std::printf(
      "  result lay-outs %lld, halo plans %lld, %.1f %% of the wall time; taken again from the "
      "recent runs' %lld lay-outs, %lld halo histories\n",
      static_cast<long long>(t.layouts), static_cast<long long>(t.halo_plans),
      100 * t.layout / seconds, static_cast<long long>(t.layout_reuses),
      static_cast<long long>(t.halo_refreshes));
  if (o.threads > 1) {
    std::printf(
        "  halo (%s): in %lld of %lld multi-run passes; %zu candidates evaluated twice, %zu "
        "ghost beads (of the last pass with the halo); of the thread runs' time, %.1f %% in the "
        "halo, %.1f %% exporting or waiting for ghosts\n",
        o.halo.c_str(), static_cast<long long>(t.halo_passes - halo_passes0),
        static_cast<long long>(t.multi_run_passes - multi_run_passes0), t.halo_entries,
        t.halo_ghosts, t.force_runs_thread > 0 ? 100 * t.halo_thread / t.force_runs_thread : 0.0,
        t.force_runs_thread > 0 ? 100 * t.ghost_thread / t.force_runs_thread : 0.0);
    const dem::HaloChoice& choice = stepper.halo_choice();
    if (o.halo == "compared" && choice.median_without() > 0)
      std::printf(
          "  halo compared in alternated stretches of %d passes: median pass %.2f us with, "
          "%.2f us without; halo_speedup=%.4f\n",
          dem::HaloChoice::kStretch, 1e6 * choice.median_with(), 1e6 * choice.median_without(),
          choice.median_without() / choice.median_with());
  }
  if (!o.pass_times.empty()) write_pass_times(o.pass_times, trace, o.threads);
  std::printf("  contact constants: %s\n", !o.pair_tables ? "per candidate (as asked)"
                                           : stepper.candidates().lanes.coded
                                               ? "from the table of pair kinds"
                                               : "per candidate (too many kinds of pair)");
  std::printf("  ns per contact-update %.2f, ns per neighbour pair %.2f\n",
              1e9 * seconds / (double(o.steps) * contacts),
              1e9 * seconds / (double(o.steps) * double(s.pairs.size())));
  std::printf("particle_steps_per_s=%.4e\n", pss);
  return 0;
}

}  // namespace

void add_bench_command(CLI::App& app) {
  CLI::App* bench = app.add_subcommand("bench", "Stepper benchmark on a dense packed scene");
  bench->require_subcommand(1);
#ifdef GS_WITH_PIPELINE
  add_accuracy_command(*bench);
#else
  add_unavailable_command(*bench, "accuracy", "Error against cost of sweep variants");
#endif

  auto [prep, p] = add_subcommand<PrepareOptions>(*bench, "prepare",
                                                  "Build and save the dense benchmark packing");
  prep->add_option("--beads", p->beads, "Bead count")
      ->capture_default_str()
      ->check(integer_in(1, 10'000'000, "a bead count"));
  prep->add_option("--stress", p->stress, "Confining stress [Pa]")
      ->capture_default_str()
      ->check(positive_real("a confining stress", "Pa", 1e10));
  prep->add_option("--box", p->lx, "Box side lx = lz [m]")
      ->capture_default_str()
      ->check(positive_real("a box side", "m", 10));
  prep->add_option("--seed", p->seed, "Insertion seed")
      ->capture_default_str()
      ->check(integer_in(0, std::numeric_limits<std::int64_t>::max(), "a seed"));
  prep->add_option("--threads,-j", p->threads, "Threads")
      ->capture_default_str()
      ->check(thread_count());
  prep->add_option("--out,-o", p->out, "Output scene JSON")
      ->capture_default_str()
      ->check(output_file());
  prep->callback([p] { prepare(*p); });

  auto [run, r] =
      add_subcommand<RunOptions>(*bench, "run", "Time steady stepping of the packed scene");
  run->add_option("--scene", r->scene, "Scene JSON")->capture_default_str()->check(input_file());
  run->add_option("--steps", r->steps, "Timed steps")
      ->capture_default_str()
      ->check(integer_in(1, std::numeric_limits<std::int64_t>::max(), "a step count"));
  run->add_option("--warmup", r->warmup, "Untimed steps first")
      ->capture_default_str()
      ->check(integer_in(0, std::numeric_limits<std::int64_t>::max(), "a step count"));
  run->add_option("--threads,-j", r->threads, "Threads")
      ->capture_default_str()
      ->check(thread_count());
  run->add_option("--variant", r->variant, "Contact model variant")
      ->check(CLI::IsMember({"full", "no-rolling", "frictionless", "no-damping"}))
      ->capture_default_str();
  run->add_option("--simd", r->simd,
                  "Pair kernel: auto, avx512, avx2 or scalar (default: GRAINSWEEP_SIMD, else the "
                  "widest this CPU has; results are the same bits)")
      ->check(CLI::IsMember({"auto", "avx512", "avx2", "scalar"}));
  run->add_flag(
      "!--file-order", r->cell_order,
      "Keep the scene's bead order (default: beads sorted by cell, as LIGGGHTS sorts atoms)");
  run->add_flag("!--result-slots", r->result_rings,
                "Keep every pair result record at its slot of the thin list instead of in "
                "per-thread rings (same bits; for comparing the two)");
  run->add_flag("!--constants-per-candidate", r->pair_tables,
                "Read the contact constants per candidate instead of from the table of the "
                "pair kinds (same bits; for comparing the two)");
  run->add_option("--halo", r->halo,
                  "With several threads: measured (the default: whichever the stepper measures "
                  "faster), always (ghost records and the candidates across runs evaluated "
                  "twice), never (the runs read each other's records during the pass) or "
                  "compared (both, in alternated stretches throughout, with their median pass "
                  "times); the same bits")
      ->capture_default_str()
      ->check(CLI::IsMember({"measured", "always", "never", "compared"}));
  run->add_option("--pass-times", r->pass_times,
                  "Write every timed force pass to this CSV: its wall time, whether its records "
                  "were laid out anew, whether it used the halo, and each thread run's start and "
                  "end from the pass's start [s]; a summary line says how they spread")
      ->check(output_file());
  run->callback([r] { run_bench(*r); });

  add_bench_kernel_command(*bench);
  add_bench_cores_command(*bench);
  add_bench_memory_command(*bench);

  struct TileOptions {
    std::string scene = "data/bench/packed_4100.json", out;
    int copies = 4;
    int copies_z = 0;  // 0: as many as in x
  };
  auto [tile, t] = add_subcommand<TileOptions>(
      *bench, "tile",
      "Write copies x copies (or copies x --copies-z) images of a packed scene side by side in x "
      "and z (same height, that many times the beads), for the cost's growth with the bead count");
  tile->add_option("--scene", t->scene, "Scene JSON")->capture_default_str()->check(input_file());
  tile->add_option("copies", t->copies, "Copies per side (in x, and in z unless --copies-z)")
      ->required()
      ->check(integer_in(1, 1000, "a copy count"));
  tile->add_option("--copies-z", t->copies_z,
                   "Copies in z, for bead counts between the squares (default: as in x)")
      ->check(integer_in(1, 1000, "a copy count"));
  tile->add_option("--out,-o", t->out, "Output scene JSON")->required()->check(output_file());
  tile->callback([t] {
    const io::Scene in = io::load_scene(t->scene);
    const int copies_z = t->copies_z > 0 ? t->copies_z : t->copies;
    const dem::DemState s = dem::tiled(in.state, t->copies, copies_z);
    io::write_json_file(t->out, io::scene_json(s, in.steps, in.threads,
                                               msg(in.description, "; tiled ", t->copies, " x ",
                                                   copies_z, " (", s.particles.size(), " beads)")));
    std::printf("wrote %s: %zu beads in a %.4g x %.4g m cell\n", t->out.c_str(), s.particles.size(),
                s.box.lx(), s.box.lz());
  });

  auto scene = std::make_shared<std::string>("data/bench/packed_4100.json");
  auto out = std::make_shared<std::string>("packed_4100.data");
  CLI::App* exp = bench->add_subcommand("export-lammps", "Write the scene as a LIGGGHTS data file");
  exp->add_option("--scene", *scene, "Scene JSON")->capture_default_str()->check(input_file());
  exp->add_option("--out,-o", *out, "Data file")->capture_default_str()->check(output_file());
  exp->callback([scene, out] {
    io::write_lammps_data(*out, io::load_scene(*scene).state);
    std::printf("wrote %s\n", out->c_str());
  });
}

}  // namespace gs::cli
