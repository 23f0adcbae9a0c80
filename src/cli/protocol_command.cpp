#include "cli/protocol_command.hpp"

#include <chrono>
#include <cstdio>
#include <memory>
#include <numbers>

#include "analysis/local_strain.hpp"
#include "analysis/moduli.hpp"
#include "analysis/peaks.hpp"
#include "core/error.hpp"
#include "dem/observe/observables.hpp"
#include "io/hdf5/checkpoint.hpp"
#include "io/scene_writer.hpp"
#include "protocols/ac_drive.hpp"
#include "protocols/packing.hpp"
#include "protocols/preparation.hpp"
#include "protocols/quasistatic.hpp"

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
  double stress = 1e5, box = 5e-3, perturbation_time = 0.01, extra_relaxation = 0;
  double prep_air_damping = 2e-5, gain = 0.05;
  std::uint64_t seed = 1;
  int threads = 2;
  std::string out = "sample.h5";
};

/// Packing, compaction, perturbation, relaxation. Compaction and relaxation end on the
/// equilibrium criterion; the perturbation runs `perturbation_time` (the paper: 2 s). With
/// --extra-relaxation T the relaxation continues T more seconds past its criterion, to measure
/// what ending early changed.
void prepare(const PrepareOptions& o) {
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
  json report;
  auto t0 = std::chrono::steady_clock::now();
  protocols::PackingResult packed = protocols::generate_packing(pp);
  dem::DemState& s = packed.state;
  report["packing"] = {{"small", packed.report.small},
                       {"large", packed.report.large},
                       {"packing_fraction", packed.report.packing_fraction},
                       {"wall_seconds", seconds_since(t0)}};
  protocols::StageContext ctx = context(o.threads);
  const double air = s.material.air_damping;
  s.material.air_damping = o.prep_air_damping;
  protocols::CompactionParams c;
  c.stress = o.stress;
  c.servo.gain_p = o.gain;
  const protocols::StageReport rc = protocols::run_compaction(s, c, ctx);
  report["compaction"] = rc.to_json();
  std::printf("compaction: %s (%.4f s simulated, %.1f s wall)\n", rc.reason.c_str(),
              rc.simulated_time, rc.wall_seconds);
  s.material.air_damping = air;
  protocols::PerturbationParams pert;
  pert.stress = o.stress;
  pert.duration = o.perturbation_time;
  pert.servo.gain_p = o.gain;
  const protocols::StageReport rp = protocols::run_perturbation(s, pert, ctx);
  report["perturbation"] = rp.to_json();
  std::printf("perturbation: %s (%.4f s simulated, %.1f s wall)\n", rp.reason.c_str(),
              rp.simulated_time, rp.wall_seconds);
  protocols::RelaxationParams rel;
  rel.stress = o.stress;
  rel.servo.gain_p = o.gain;
  const protocols::StageReport rr = protocols::run_relaxation(s, rel, ctx);
  report["relaxation"] = rr.to_json();
  std::printf("relaxation: %s (%.4f s simulated, %.1f s wall)\n", rr.reason.c_str(),
              rr.simulated_time, rr.wall_seconds);
  const protocols::SampleRecord rec = protocols::record_sample(s);
  report["sample"] = rec.to_json();
  std::printf("sample: %s\n", rec.to_json().dump().c_str());
  io::write_checkpoint(o.out, s, report);
  if (o.extra_relaxation > 0) {
    dem::DemState longer = s;
    protocols::RelaxationParams more = rel;
    more.duration = o.extra_relaxation;
    more.criterion.enabled = false;
    const protocols::StageReport rx = protocols::run_relaxation(longer, more, ctx);
    const protocols::SampleRecord later = protocols::record_sample(longer);
    report["extra_relaxation"] = {{"report", rx.to_json()}, {"sample", later.to_json()}};
    std::printf("after %.4f s more relaxation: height %+.3e (rel), phi %+.3e, Z %+.3e\n",
                rx.simulated_time, later.height / rec.height - 1,
                later.packing_fraction - rec.packing_fraction,
                later.coordination - rec.coordination);
  }
  io::write_json_file(o.out + ".json", report);
  std::printf("wrote %s and %s.json (total %.1f s wall)\n", o.out.c_str(), o.out.c_str(),
              seconds_since(t0));
}

struct CyclesOptions {
  std::string sample = "sample.h5";
  bool paper_rate = false;
  double transit_times = 20;
  int threads = 2;
};

void cycles(const CyclesOptions& o) {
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
}

struct SweepOptions {
  std::string sample = "sample.h5";
  double amplitude = 1e-7, from = 2e4, to = 2.5e5;
  int count = 40, periods = 30, averaging = 20, samples = 50, threads = 2;
  double friction = -1, stress = 0, servo_gain = protocols::AcStepParams{}.servo.gain_p;
};

void sweep(const SweepOptions& o) {
  dem::DemState s = io::read_checkpoint(o.sample);
  if (o.friction >= 0) protocols::override_friction(s, o.friction);
  protocols::AcStepParams p;
  p.stress = o.stress > 0 ? o.stress : dem::wall_stresses(s).normal[1];
  p.amplitude = o.amplitude;
  p.periods = o.periods;
  p.averaging_periods = o.averaging;
  p.samples_per_period = o.samples;
  p.servo.gain_p = o.servo_gain;
  std::vector<double> omegas;
  for (int k = 0; k < o.count; ++k)
    omegas.push_back(o.from + (o.to - o.from) * k / std::max(1, o.count - 1));
  protocols::StageContext ctx = context(o.threads);
  const auto t0 = std::chrono::steady_clock::now();
  std::vector<double> strain(omegas.size());
  analysis::OscillationOptions fit;
  fit.samples_per_period = std::size_t(o.samples);
  fit.periods_averaged = std::size_t(o.averaging);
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
  });
  const analysis::PeakSearch peaks = analysis::find_peaks(omegas, strain);
  std::printf("sweep of %zu frequencies at A = %.3e m: %.1f s wall\n", omegas.size(), o.amplitude,
              seconds_since(t0));
  if (peaks.peaks.empty()) std::printf("no peak: %s\n", peaks.no_peak_reason.c_str());
  for (const analysis::Peak& pk : peaks.peaks)
    std::printf("peak at omega = %.5e +- %.2e rad/s, eps_local = %.4e, Q = %s\n", pk.omega,
                pk.omega_uncertainty, pk.height,
                pk.q_factor ? std::to_string(*pk.q_factor).c_str() : "n/a");
}

}  // namespace

void add_protocol_command(CLI::App& app) {
  CLI::App* cmd = app.add_subcommand("protocol", "Run one stage of the paper's protocol");
  cmd->require_subcommand(1);

  auto p = std::make_shared<PrepareOptions>();
  CLI::App* prep = cmd->add_subcommand("prepare", "Packing, compaction, perturbation, relaxation");
  prep->add_option("--beads", p->beads)->capture_default_str();
  prep->add_option("--stress", p->stress, "Confining stress [Pa]")->capture_default_str();
  prep->add_option("--box", p->box, "Box side lx = lz [m]")->capture_default_str();
  prep->add_option("--seed", p->seed)->capture_default_str();
  prep->add_option("--perturbation-time", p->perturbation_time, "[s] (paper: 2)")
      ->capture_default_str();
  prep->add_option("--extra-relaxation", p->extra_relaxation,
                   "Continue relaxing this long [s] past the criterion, to measure its effect")
      ->capture_default_str();
  prep->add_option("--prep-air-damping", p->prep_air_damping,
                   "Air damping during compaction [kg/s]")
      ->capture_default_str();
  prep->add_option("--servo-gain", p->gain, "Servo gain k_p")->capture_default_str();
  prep->add_option("--threads,-j", p->threads)->capture_default_str();
  prep->add_option("--out,-o", p->out, "Sample checkpoint (HDF5)")->capture_default_str();
  prep->callback([p] { prepare(*p); });

  auto c = std::make_shared<CyclesOptions>();
  CLI::App* cyc = cmd->add_subcommand("cycles", "Compression and shear cycles, K and G");
  cyc->add_option("sample", c->sample)->capture_default_str();
  cyc->add_flag("--paper-rate", c->paper_rate, "v_lid = 1e-7 m/s, 0.2 s legs (1e7 steps)");
  cyc->add_option("--transit-times", c->transit_times, "Leg length in wave transit times")
      ->capture_default_str();
  cyc->add_option("--threads,-j", c->threads)->capture_default_str();
  cyc->callback([c] { cycles(*c); });

  auto w = std::make_shared<SweepOptions>();
  CLI::App* sw = cmd->add_subcommand("sweep", "A frequency sweep under the AC wall drive");
  sw->add_option("sample", w->sample)->capture_default_str();
  sw->add_option("--amplitude", w->amplitude, "A_drive [m]")->capture_default_str();
  sw->add_option("--from", w->from, "First omega [rad/s]")->capture_default_str();
  sw->add_option("--to", w->to, "Last omega [rad/s]")->capture_default_str();
  sw->add_option("--count", w->count, "Frequencies")->capture_default_str();
  sw->add_option("--periods", w->periods, "N")->capture_default_str();
  sw->add_option("--averaging", w->averaging, "N'")->capture_default_str();
  sw->add_option("--samples", w->samples, "Samples per period")->capture_default_str();
  sw->add_option("--friction", w->friction, "Override mu_s for the sweep");
  sw->add_option("--stress", w->stress, "Bottom servo target [Pa] (default: the sample's)");
  sw->add_option("--servo-gain", w->servo_gain, "Bottom servo k_p during the drive")
      ->capture_default_str();
  sw->add_option("--threads,-j", w->threads)->capture_default_str();
  sw->callback([w] { sweep(*w); });
}

}  // namespace gs::cli
