#include "cli/protocol_command.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <limits>
#include <memory>
#include <numbers>

#include "analysis/local_strain.hpp"
#include "analysis/moduli.hpp"
#include "analysis/peaks.hpp"
#include "cli/option_checks.hpp"
#include "core/error.hpp"
#include "dem/observe/observables.hpp"
#include "io/hdf5/checkpoint.hpp"
#include "io/scene_writer.hpp"
#include "protocols/ac_drive.hpp"
#include "protocols/packing.hpp"
#include "protocols/preparation.hpp"
#include "protocols/quasistatic.hpp"
#include "protocols/results_files.hpp"

namespace gs::cli {

namespace {

using nlohmann::json;

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

protocols::StageContext context(int threads) {
  protocols::StageContext ctx;
  ctx.threads = threads;
  ctx.chunk_steps = 5000;
  return ctx;
}

struct PrepareOptions {
  std::int64_t beads = 1000;
  double stress = 1e5, box = 5e-3, perturbation_time = 2.0, extra_relaxation = 0;
  double compaction_time = protocols::CompactionParams{}.duration;
  bool full_compaction = false;
  double prep_air_damping = 2e-5, gain = 0.05;
  std::uint64_t seed = 1;
  int threads = 2, extra_pieces = 5;
  std::string out = "sample.h5", records;
};

/// Where a command's HDF5 records go unless --records names a file: beside `path`, with its
/// ".h5" replaced by `suffix` (sample.h5 -> sample.records.h5).
std::string records_path(const std::string& given, const std::string& path,
                         const std::string& suffix) {
  if (!given.empty()) return given;
  const bool h5 = path.size() > 3 && path.compare(path.size() - 3, 3, ".h5") == 0;
  return (h5 ? path.substr(0, path.size() - 3) : path) + suffix;
}

/// Prints one stage's end and the sample it left: the record after every stage shows which stage
/// moved l_y, phi and Z (measuring what ending a stage early costs).
protocols::StageOutcome report_stage(const protocols::StageReport& r, const dem::DemState& s) {
  const protocols::StageOutcome o{r, protocols::record_sample(s)};
  std::printf("%s: %s (%.4f s simulated, %lld steps, %.1f s wall)\n", r.stage.c_str(),
              r.reason.c_str(), r.simulated_time, static_cast<long long>(r.steps), r.wall_seconds);
  std::printf("  after %s: l_y %.9e m, phi %.6f, Z %.5f, Z without rattlers %.5f (%lld rattlers)\n",
              r.stage.c_str(), o.after.height, o.after.packing_fraction, o.after.coordination,
              o.after.coordination_without_rattlers, static_cast<long long>(o.after.rattlers));
  std::fflush(stdout);
  return o;
}

json prepare_parameters(const PrepareOptions& o) {
  return {{"beads", o.beads},
          {"stress_Pa", o.stress},
          {"box_m", o.box},
          {"seed", o.seed},
          {"compaction_time_s", o.compaction_time},
          {"full_compaction", o.full_compaction},
          {"perturbation_time_s", o.perturbation_time},
          {"extra_relaxation_s", o.extra_relaxation},
          {"extra_relaxation_pieces", o.extra_pieces},
          {"prep_air_damping_kg_s", o.prep_air_damping},
          {"servo_gain", o.gain},
          {"threads", o.threads}};
}

/// Packing, compaction, perturbation, relaxation. Compaction and relaxation end on the
/// equilibrium criterion (--full-compaction runs the whole --compaction-time instead, as the
/// paper does); the perturbation runs `perturbation_time` (the paper: 2 s). With
/// --extra-relaxation T the relaxation continues T more seconds past its criterion, recorded in
/// --extra-pieces equal pieces, to measure what ending early changed; the checkpoint keeps the
/// sample as the criterion left it.
void prepare(const PrepareOptions& o) {
  // Every file this command writes, checked before the preparation's minutes of stepping.
  require_output_file(o.out + ".json", "--out (its JSON record)");
  require_output_file(records_path(o.records, o.out, ".records.h5"), "--records");
  protocols::PackingParams pp;
  pp.count = o.beads;
  pp.seed = o.seed;
  pp.lx = pp.lz = o.box;
  dem::RandomPackingSpec spec;
  spec.count = o.beads;
  spec.radius_small = pp.radius_small;
  spec.radius_large = pp.radius_large;
  spec.mass_fraction_small = pp.mass_fraction_small;
  pp.height = dem::solid_volume(spec) / (o.box * o.box * 0.3);  // insert at phi = 0.3
  protocols::PreparationResults results;
  results.parameters_json = prepare_parameters(o).dump();
  auto t0 = std::chrono::steady_clock::now();
  protocols::PackingResult packed = protocols::generate_packing(pp);
  dem::DemState& s = packed.state;
  results.packing = packed.report;
  results.packing_wall_seconds = seconds_since(t0);
  std::printf("packing: %lld small, %lld large, phi %.4f (%.1f s wall)\n",
              static_cast<long long>(packed.report.small),
              static_cast<long long>(packed.report.large), packed.report.packing_fraction,
              results.packing_wall_seconds);
  protocols::StageContext ctx = context(o.threads);
  const double air = s.material.air_damping;
  s.material.air_damping = o.prep_air_damping;
  protocols::CompactionParams c;
  c.stress = o.stress;
  c.servo.gain_p = o.gain;
  c.duration = o.compaction_time;
  c.criterion.enabled = !o.full_compaction;
  results.stages.push_back(report_stage(protocols::run_compaction(s, c, ctx), s));
  s.material.air_damping = air;
  protocols::PerturbationParams pert;
  pert.stress = o.stress;
  pert.duration = o.perturbation_time;
  pert.servo.gain_p = o.gain;
  results.stages.push_back(report_stage(protocols::run_perturbation(s, pert, ctx), s));
  protocols::RelaxationParams rel;
  rel.stress = o.stress;
  rel.servo.gain_p = o.gain;
  results.stages.push_back(report_stage(protocols::run_relaxation(s, rel, ctx), s));
  results.sample = protocols::record_sample(s);
  json report;
  report["parameters"] = prepare_parameters(o);
  report["packing"] = {{"small", packed.report.small},
                       {"large", packed.report.large},
                       {"packing_fraction", packed.report.packing_fraction},
                       {"wall_seconds", results.packing_wall_seconds}};
  for (const protocols::StageOutcome& st : results.stages) report[st.report.stage] = st.to_json();
  report["sample"] = results.sample.to_json();
  std::printf("sample: %s\n", report["sample"].dump().c_str());
  io::write_checkpoint(o.out, s, report);
  if (o.extra_relaxation > 0) {
    dem::DemState longer = s;
    protocols::RelaxationParams more = rel;
    more.duration = o.extra_relaxation / std::max(1, o.extra_pieces);
    more.criterion.enabled = false;
    const protocols::SampleRecord& rec = results.sample;
    double simulated = 0;
    for (int piece = 0; piece < std::max(1, o.extra_pieces); ++piece) {
      protocols::StageOutcome x{protocols::run_relaxation(longer, more, ctx), {}};
      x.report.stage = "extra_relaxation";
      x.after = protocols::record_sample(longer);
      simulated += x.report.simulated_time;
      const protocols::SampleRecord& later = x.after;
      std::printf(
          "after %.4f s more relaxation (piece %.4f s, %lld steps, %.1f s wall): l_y %.9e m "
          "(%+.3e rel), phi %.6f (%+.3e), Z %.5f (%+.3e), Z without rattlers %.5f (%+.3e), "
          "rattlers %lld\n",
          simulated, x.report.simulated_time, static_cast<long long>(x.report.steps),
          x.report.wall_seconds, later.height, later.height / rec.height - 1,
          later.packing_fraction, later.packing_fraction - rec.packing_fraction, later.coordination,
          later.coordination - rec.coordination, later.coordination_without_rattlers,
          later.coordination_without_rattlers - rec.coordination_without_rattlers,
          static_cast<long long>(later.rattlers));
      std::fflush(stdout);
      report["extra_relaxation"].push_back(x.to_json());
      results.extra_relaxation.push_back(x);
    }
  }
  io::write_json_file(o.out + ".json", report);
  const std::string records = records_path(o.records, o.out, ".records.h5");
  protocols::write_results(records, results);
  std::printf("wrote %s, %s.json and %s (total %.1f s wall)\n", o.out.c_str(), o.out.c_str(),
              records.c_str(), seconds_since(t0));
}

struct CyclesOptions {
  std::string sample = "sample.h5";
  bool paper_rate = false;
  double transit_times = 20;
  int threads = 2;
  std::string records;
};

void cycles(const CyclesOptions& o) {
  require_output_file(records_path(o.records, o.sample, ".cycles.h5"), "--records");
  const dem::DemState prepared = io::read_checkpoint(o.sample);
  protocols::CycleParams p;
  p.paper_rate = o.paper_rate;
  p.transit_times = o.transit_times;
  protocols::StageContext ctx = context(o.threads);
  dem::DemState a = prepared, b = prepared;
  const protocols::CycleSeries comp = protocols::run_compression_cycle(a, p, ctx);
  const protocols::CycleSeries shear = protocols::run_shear_cycle(b, p, ctx);
  // The analysis wants both signs positive in compression: eps_yy is negative there.
  std::vector<double> compressive_strain(comp.strain.size());
  for (std::size_t k = 0; k < comp.strain.size(); ++k) compressive_strain[k] = -comp.strain[k];
  // Periodic x and z hold the lateral strain at zero, so the compression slope is the uniaxial
  // (P-wave) modulus K + 4G/3; the paper's Eq. (6) prints 3Y(1-nu)/(1+nu) for it, which equals
  // 3K(1-nu)/(1+nu) = K + 4G/3 with K in place of Y. Both readings are printed.
  const analysis::ElasticModuli m =
      analysis::elastic_moduli({compressive_strain, comp.stress}, {shear.strain, shear.stress},
                               analysis::CompressionRelation::UniaxialStrain);
  std::printf("compression: leg %.4e s, v_lid %.4e m/s, I %.2e, %lld steps, %.1f s wall\n",
              comp.leg_time, comp.lid_speed, comp.inertial_number,
              static_cast<long long>(comp.report.steps), comp.report.wall_seconds);
  std::printf("shear:       leg %.4e s, v_lid %.4e m/s, %lld steps, %.1f s wall\n", shear.leg_time,
              shear.lid_speed, static_cast<long long>(shear.report.steps),
              shear.report.wall_seconds);
  std::printf("slopes: compression %.5e Pa (hysteresis %.3f), shear %.5e Pa (hysteresis %.3f)\n",
              m.compression.slope, m.compression.hysteresis_ratio, m.shear.slope,
              m.shear.hysteresis_ratio);
  std::printf("uniaxial-strain reading: Y = %.5e Pa, nu = %.4f, K = %.5e Pa, G = %.5e Pa\n",
              m.young, m.poisson, m.bulk, m.shear_modulus);
  try {
    const analysis::ElasticModuli printed =
        analysis::elastic_moduli({compressive_strain, comp.stress}, {shear.strain, shear.stress},
                                 analysis::CompressionRelation::PaperAsWritten);
    std::printf("paper's Eq. (6) as printed: Y = %.5e Pa, nu = %.4f, K = %.5e Pa, G = %.5e Pa\n",
                printed.young, printed.poisson, printed.bulk, printed.shear_modulus);
  } catch (const InputError& e) {
    std::printf("paper's Eq. (6) as printed: no physical solution (%s)\n", e.what());
  }
  protocols::CycleResults results;
  results.parameters_json = json{
      {"sample", o.sample},
      {"paper_rate", o.paper_rate},
      {"transit_times", o.transit_times},
      {"threads", o.threads}}.dump();
  results.compression = comp;
  results.shear = shear;
  // The uniaxial-strain reading (the one printed first): P-wave modulus K + 4G/3 from the
  // compression slope.
  results.derived = {{"compression_slope_Pa", m.compression.slope},
                     {"compression_hysteresis_ratio", m.compression.hysteresis_ratio},
                     {"shear_slope_Pa", m.shear.slope},
                     {"shear_hysteresis_ratio", m.shear.hysteresis_ratio},
                     {"young_Pa", m.young},
                     {"poisson_ratio", m.poisson},
                     {"bulk_modulus_Pa", m.bulk},
                     {"shear_modulus_Pa", m.shear_modulus}};
  const std::string records = records_path(o.records, o.sample, ".cycles.h5");
  protocols::write_results(records, results);
  std::printf("wrote %s\n", records.c_str());
}

struct SweepOptions {
  std::string sample = "sample.h5";
  double amplitude = 1e-7, from = 2e4, to = 2.5e5;
  int count = 40, periods = 30, averaging = 20, samples = 50, threads = 2;
  double friction = -1, stress = 0,
         servo_gain = protocols::AcStepParams{}.boundary.reference.gain_p;
  std::string boundary = protocols::to_string(protocols::AcStepParams{}.boundary.kind);
  int records_every = 10;
  std::string records;
};

/// The per-step analysis the sweep prints, as the records file's summary table.
struct SweepSummary {
  std::vector<double> omega, eps_local, eps_drive, coordination, slipping_ratio;
  io::ColumnTable table() const {
    return {{"omega_rad_s", "eps_local", "eps_drive", "mean_coordination", "mean_slipping_ratio"},
            {"rad s-1", "1", "1", "1", "1"},
            {omega, eps_local, eps_drive, coordination, slipping_ratio}};
  }
};

/// The checks that involve several options (each option's own range is checked by CLI11).
void check_sweep_options(const SweepOptions& o, const dem::DemState& s) {
  if (o.count > 1 && !(o.to > o.from))
    throw InputError(msg("--to: found ", o.to, ", expected a frequency above --from = ", o.from,
                         " rad/s (or --count 1)"));
  if (o.averaging > o.periods)
    throw InputError(msg("--averaging: found ", o.averaging, ", expected at most --periods = ",
                         o.periods, " (the averaging window is the last N' of the N periods)"));
  const double highest = std::max(o.from, o.to);
  const double interval = 2 * std::numbers::pi / highest / o.samples;
  if (interval < s.settings.dt)
    throw InputError(
        msg("--samples: found ", o.samples, ", expected at most ",
            std::floor(2 * std::numbers::pi / highest / s.settings.dt),
            " at the highest frequency ", highest,
            " rad/s: a sample interval must be at least one time step dt = ", s.settings.dt, " s"));
}

void sweep(const SweepOptions& o) {
  require_output_file(records_path(o.records, o.sample, ".sweep.h5"), "--records");
  dem::DemState s = io::read_checkpoint(o.sample);
  check_sweep_options(o, s);
  if (o.friction >= 0) protocols::override_friction(s, o.friction);
  protocols::AcStepParams p;
  p.stress = o.stress > 0 ? o.stress : dem::wall_stresses(s).normal[1];
  p.amplitude = o.amplitude;
  p.periods = o.periods;
  p.averaging_periods = o.averaging;
  p.samples_per_period = o.samples;
  p.boundary.kind = protocols::bottom_boundary_from_string(o.boundary);
  p.boundary.reference.gain_p = o.servo_gain;
  std::vector<double> omegas;
  for (int k = 0; k < o.count; ++k)
    omegas.push_back(o.from + (o.to - o.from) * k / std::max(1, o.count - 1));
  protocols::StageContext ctx = context(o.threads);
  const auto t0 = std::chrono::steady_clock::now();
  std::vector<double> strain(omegas.size());
  analysis::OscillationOptions fit;
  fit.samples_per_period = std::size_t(o.samples);
  fit.periods_averaged = std::size_t(o.averaging);
  protocols::SweepResults results;
  results.parameters_json = json{
      {"sample", o.sample},
      {"amplitude_m", o.amplitude},
      {"omegas_rad_s", omegas},
      {"periods", o.periods},
      {"averaging_periods", o.averaging},
      {"samples_per_period", o.samples},
      {"friction", o.friction},
      {"stress_Pa", p.stress},
      {"boundary", o.boundary},
      {"servo_gain", o.servo_gain},
      {"threads", o.threads}}.dump();
  SweepSummary summary;
  const std::string records = records_path(o.records, o.sample, ".sweep.h5");
  // Rewritten every --records-every steps (each write is the whole file, atomically), so an
  // interrupted sweep keeps what it measured without the cost of a rewrite per step.
  auto save = [&] {
    results.summary = summary.table();
    protocols::write_results(records, results);
  };
  std::printf("%12s %14s %14s %10s %10s\n", "omega_rad_s", "eps_local", "eps_drive", "<Z_c>",
              "<SCR>");
  protocols::run_sweep(s, p, omegas, ctx, [&](std::size_t k, const protocols::AcStepRecord& r) {
    const analysis::OscillationFit f = analysis::local_strain(r.layer_height, r.omega, fit);
    strain[k] = f.amplitude;
    double z = 0, scr = 0;
    const std::size_t first = r.time.size() - std::size_t(o.averaging) * std::size_t(o.samples);
    for (std::size_t i = first; i < r.time.size(); ++i)
      z += r.coordination[i], scr += r.slipping_ratio[i];
    const double n = double(r.time.size() - first);
    std::printf("%12.5e %14.6e %14.6e %10.4f %10.5f\n", r.omega, f.amplitude, r.drive_strain, z / n,
                scr / n);
    std::fflush(stdout);
    results.steps.push_back(r);
    summary.omega.push_back(r.omega);
    summary.eps_local.push_back(f.amplitude);
    summary.eps_drive.push_back(r.drive_strain);
    summary.coordination.push_back(z / n);
    summary.slipping_ratio.push_back(scr / n);
    if (o.records_every > 0 && (k + 1) % std::size_t(o.records_every) == 0) save();
  });
  save();
  std::printf("sweep of %zu frequencies at A = %.3e m: %.1f s wall; wrote %s\n", omegas.size(),
              o.amplitude, seconds_since(t0), records.c_str());
  // The peak search refuses too short a sweep; the measured steps are already saved, so say why
  // and stop instead of failing the command.
  analysis::PeakSearch peaks;
  try {
    peaks = analysis::find_peaks(omegas, strain);
  } catch (const InputError& e) {
    std::printf("no peak search: %s\n", e.what());
    return;
  }
  if (peaks.peaks.empty()) std::printf("no peak: %s\n", peaks.no_peak_reason.c_str());
  for (const analysis::Peak& pk : peaks.peaks)
    std::printf("peak at omega = %.5e +- %.2e rad/s, eps_local = %.4e, Q = %s\n", pk.omega,
                pk.omega_uncertainty, pk.height,
                pk.q_factor ? std::to_string(*pk.q_factor).c_str() : "n/a");
}

/// Prints a results file as JSON (the records' to_json() forms; 17 significant digits, so every
/// double is exact; NaN prints as null).
void show_records(const std::string& path) {
  std::printf("%s\n", protocols::results_file_to_json(path).dump(2).c_str());
}

}  // namespace

void add_protocol_command(CLI::App& app) {
  CLI::App* cmd = app.add_subcommand("protocol", "Run one stage of the paper's protocol");
  cmd->require_subcommand(1);

  auto p = std::make_shared<PrepareOptions>();
  CLI::App* prep = cmd->add_subcommand("prepare", "Packing, compaction, perturbation, relaxation");
  prep->add_option("--beads", p->beads)
      ->capture_default_str()
      ->check(integer_in(1, 10'000'000, "a bead count"));
  prep->add_option("--stress", p->stress, "Confining stress [Pa]")
      ->capture_default_str()
      ->check(positive_real("a confining stress", "Pa", 1e10));
  prep->add_option("--box", p->box, "Box side lx = lz [m]")
      ->capture_default_str()
      ->check(positive_real("a box side", "m", 10));
  prep->add_option("--seed", p->seed)
      ->capture_default_str()
      ->check(integer_in(0, std::numeric_limits<std::int64_t>::max(), "a seed"));
  prep->add_option("--compaction-time", p->compaction_time,
                   "Delta t_1 [s]: the bottom wall's v_max falls to 0 over it (paper: 0.2)")
      ->capture_default_str()
      ->check(positive_real("a duration", "s", 1e3));
  prep->add_flag("--full-compaction", p->full_compaction,
                 "Run the whole compaction time (paper) instead of ending on the criterion");
  prep->add_option(
          "--perturbation-time", p->perturbation_time,
          "[s], default the paper's; measured on 1000 beads at 1e5 Pa: 0.2 s gives 82 % of "
          "its densification, 0.01 s leaves a sample that creeps (moduli off by 15 %)")
      ->capture_default_str()
      ->check(real_in(0, 1e3, "a duration", "s"));
  prep->add_option("--extra-relaxation", p->extra_relaxation,
                   "Continue relaxing this long [s] past the criterion, to measure its effect")
      ->capture_default_str()
      ->check(real_in(0, 1e3, "a duration", "s"));
  prep->add_option("--extra-pieces", p->extra_pieces,
                   "Record the extra relaxation after each of this many equal pieces")
      ->capture_default_str()
      ->check(integer_in(1, 1'000'000, "a piece count"));
  prep->add_option("--prep-air-damping", p->prep_air_damping,
                   "Air damping during compaction [kg/s]")
      ->capture_default_str()
      ->check(real_in(0, 1e3, "an air damping coefficient", "kg/s"));
  prep->add_option("--servo-gain", p->gain, "Servo gain k_p")
      ->capture_default_str()
      ->check(positive_real("a servo gain", "", 1e3));
  prep->add_option("--threads,-j", p->threads)->capture_default_str()->check(thread_count());
  prep->add_option("--out,-o", p->out, "Sample checkpoint (HDF5)")
      ->capture_default_str()
      ->check(output_file());
  prep->add_option("--records", p->records,
                   "Stage records (HDF5, docs/records-format.md; default: OUT with .h5 -> "
                   ".records.h5)")
      ->check(output_file());
  prep->callback([p] { prepare(*p); });

  auto c = std::make_shared<CyclesOptions>();
  CLI::App* cyc = cmd->add_subcommand("cycles", "Compression and shear cycles, K and G");
  cyc->add_option("sample", c->sample)->capture_default_str()->check(input_file());
  cyc->add_flag("--paper-rate", c->paper_rate, "v_lid = 1e-7 m/s, 0.2 s legs (1e7 steps)");
  cyc->add_option("--transit-times", c->transit_times, "Leg length in wave transit times")
      ->capture_default_str()
      ->check(positive_real("a leg length in transit times", "", 1e6));
  cyc->add_option("--threads,-j", c->threads)->capture_default_str()->check(thread_count());
  cyc->add_option("--records", c->records,
                  "Cycle series and moduli (HDF5; default: SAMPLE with .h5 -> .cycles.h5)")
      ->check(output_file());
  cyc->callback([c] { cycles(*c); });

  auto w = std::make_shared<SweepOptions>();
  CLI::App* sw = cmd->add_subcommand("sweep", "A frequency sweep under the AC wall drive");
  sw->add_option("sample", w->sample)->capture_default_str()->check(input_file());
  sw->add_option("--amplitude", w->amplitude, "A_drive [m]")
      ->capture_default_str()
      ->check(positive_real("a drive amplitude", "m", 1e-2));
  sw->add_option("--from", w->from, "First omega [rad/s]")
      ->capture_default_str()
      ->check(positive_real("an angular frequency", "rad/s", 1e9));
  sw->add_option("--to", w->to, "Last omega [rad/s]")
      ->capture_default_str()
      ->check(positive_real("an angular frequency", "rad/s", 1e9));
  sw->add_option("--count", w->count, "Frequencies")
      ->capture_default_str()
      ->check(integer_in(1, 10'000'000, "a frequency count"));
  sw->add_option("--periods", w->periods, "N")
      ->capture_default_str()
      ->check(integer_in(1, 100'000'000, "a period count"));
  sw->add_option("--averaging", w->averaging, "N'")
      ->capture_default_str()
      ->check(integer_in(1, 100'000'000, "a period count"));
  sw->add_option("--samples", w->samples, "Samples per period")
      ->capture_default_str()
      ->check(integer_in(4, 100'000, "samples per period"));
  sw->add_option("--friction", w->friction, "Override mu_s for the sweep")
      ->check(real_in(0, 1e6, "a friction coefficient", ""));
  sw->add_option("--stress", w->stress, "Bottom servo target [Pa] (default: the sample's)")
      ->check(positive_real("a confining stress", "Pa", 1e10));
  sw->add_option("--boundary", w->boundary,
                 "Bottom wall during the drive: period_servo, reference_servo or fixed")
      ->check(CLI::IsMember({"period_servo", "reference_servo", "fixed"}))
      ->capture_default_str();
  sw->add_option("--servo-gain", w->servo_gain, "k_p of the reference_servo bottom wall")
      ->capture_default_str()
      ->check(positive_real("a servo gain", "", 1e3));
  sw->add_option("--threads,-j", w->threads)->capture_default_str()->check(thread_count());
  sw->add_option("--records", w->records,
                 "Step records and summary (HDF5; default: SAMPLE with .h5 -> .sweep.h5)")
      ->check(output_file());
  sw->add_option("--records-every", w->records_every,
                 "Rewrite the records file after every this many steps (and at the end)")
      ->capture_default_str()
      ->check(integer_in(0, 100'000'000, "a step count (0: only at the end)"));
  sw->callback([w] { sweep(*w); });

  auto records = std::make_shared<std::string>();
  CLI::App* rec = cmd->add_subcommand("records", "Print a protocol results file (HDF5) as JSON");
  rec->add_option("file", *records, "e.g. sample.records.h5, sample.cycles.h5, sample.sweep.h5")
      ->required()
      ->check(input_file());
  rec->callback([records] { show_records(*records); });
}

}  // namespace gs::cli
