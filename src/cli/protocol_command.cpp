#include "cli/protocol_command.hpp"

#include <cstdio>
#include <filesystem>
#include <limits>
#include <memory>

#include "cli/campaign_runner.hpp"
#include "cli/command_exit.hpp"
#include "cli/common_options.hpp"
#include "cli/option_checks.hpp"
#include "cli/subcommand.hpp"
#include "core/error.hpp"
#include "io/atomic_write.hpp"
#include "io/hdf5/checkpoint.hpp"
#include "io/sample_file.hpp"
#include "pipeline/stages/state_files.hpp"
#include "pipeline/store/cache_store.hpp"
#include "pipeline/workflow/workflow_source.hpp"

namespace gs::cli {

namespace {

using Json = nlohmann::json;
namespace fs = std::filesystem;

/// What every protocol command shares: the cache it runs against (the one `grainsweep run`
/// uses by default, so a protocol run and a workflow share their nodes) and its threads.
struct Common {
  std::string cache = "grainsweep-cache";
  std::string workflow_out;  ///< empty: beside the sample, see workflow_path()
  int threads = 2;
  double interval = 30;
};

void add_common_options(CLI::App* cmd, Common& c) {
  add_cache_option(cmd, c.cache);
  cmd->add_option("--threads,-j", c.threads)->capture_default_str()->check(thread_count());
  cmd->add_option("--workflow-out", c.workflow_out,
                  "Where the one-sample workflow this command runs is written (default: beside "
                  "the sample, e.g. sample.sweep.json)")
      ->check(output_file());
  add_progress_interval_option(cmd, c.interval);
}

/// `sample` with its ".h5" replaced by "." + command + ".json" (sample.h5 -> sample.sweep.json).
std::string workflow_path(const Common& c, const std::string& sample, const std::string& command) {
  if (!c.workflow_out.empty()) return c.workflow_out;
  const bool h5 = sample.size() > 3 && sample.compare(sample.size() - 3, 3, ".h5") == 0;
  return (h5 ? sample.substr(0, sample.size() - 3) : sample) + "." + command + ".json";
}

/// Writes the workflow, then validates, expands and runs it as `grainsweep run` would: the
/// command's options are fields of that one document, and what they leave out takes the
/// workflow's defaults (docs/workflow-format.md).
pipeline::LoadedWorkflow run_workflow(const Json& doc, const std::string& file, const Common& c,
                                      int stepper_threads, int& exit_code) {
  io::write_text_atomically(file, doc.dump(2) + "\n");
  const pipeline::LoadedWorkflow w = pipeline::load_campaign(file);
  std::printf("grainsweep protocol: workflow %s (%zu nodes), cache %s\n", file.c_str(),
              w.campaign.nodes.size(), c.cache.c_str());
  std::fflush(stdout);
  pipeline::RunOptions options;
  options.threads = c.threads;
  options.stepper_threads = std::min(stepper_threads, c.threads);
  const LocalRun run = run_here(w, {c.cache, false}, options, c.interval, false);
  exit_code = run.signal_exit != 0 ? run.signal_exit : run.report.complete() ? 0 : 1;
  return w;
}

const pipeline::NodeSpec& only_node(const pipeline::Campaign& c, pipeline::StageKind kind) {
  for (const pipeline::NodeSpec& n : c.nodes)
    if (n.kind == kind) return n;
  GS_ASSERT(false, "a protocol campaign without its node");
}

void print_then_hint(const std::string& workflow, const Common& c) {
  std::printf(
      "results are cache entries: grainsweep export %s --cache %s --to DIR writes their "
      "tables, grainsweep report ... draws them\n",
      workflow.c_str(), c.cache.c_str());
}

// --- prepare --------------------------------------------------------------------------------

struct PrepareOptions {
  Common common;
  std::int64_t beads = 0;
  double stress = 1e5, box = 0, height = 0, compaction_time = 0, perturbation_time = 0,
         relaxation_time = 0, gain = 0;
  bool full_compaction = false;
  std::uint64_t seed = 1;
  std::string out = "sample.h5";
  CLI::Option *beads_given = nullptr, *box_given = nullptr, *height_given = nullptr,
              *compaction_given = nullptr, *perturbation_given = nullptr,
              *relaxation_given = nullptr, *gain_given = nullptr;
};

Json prepare_workflow(const PrepareOptions& o) {
  Json samples = {{"seeds", {o.seed}}, {"stresses", {o.stress}}};
  if (*o.beads_given) samples["count"] = o.beads;
  if (*o.box_given) samples["box"]["lx"] = samples["box"]["lz"] = o.box;
  if (*o.height_given) samples["box"]["height"] = o.height;
  Json prep = Json::object();
  if (*o.compaction_given) prep["compaction"]["duration"] = o.compaction_time;
  if (o.full_compaction) prep["compaction"]["criterion"]["enabled"] = false;
  if (*o.perturbation_given) prep["perturbation"]["duration"] = o.perturbation_time;
  if (*o.relaxation_given) prep["relaxation"]["duration"] = o.relaxation_time;
  if (*o.gain_given)
    for (const char* stage : {"compaction", "perturbation", "relaxation"})
      prep[stage]["servo"]["gain_p"] = o.gain;
  Json doc = {{"name", "protocol-prepare"},
              {"description", "grainsweep protocol prepare: one sample, prepared"},
              {"samples", samples},
              {"cycles", {{"enabled", false}}}};
  if (!prep.empty()) doc["preparation"] = prep;
  return doc;
}

int prepare(const PrepareOptions& o) {
  require_output_file(o.out + ".json", "--out (its JSON record)");
  const std::string file = workflow_path(o.common, o.out, "prepare");
  int code = 0;
  const pipeline::LoadedWorkflow w = run_workflow(prepare_workflow(o), file, o.common, 1024, code);
  if (code != 0) return code;
  const pipeline::CacheStore store(o.common.cache);
  const pipeline::NodeSpec& node = only_node(w.campaign, pipeline::StageKind::preparation);
  const pipeline::Artifact a = pipeline::load_entry_artifact(store, node.key);
  for (const Json& stage : a.summary.at("stages"))
    std::printf(
        "%s: %s (%.4g s simulated, %lld steps)\n", stage.at("stage").get<std::string>().c_str(),
        stage.at("reason").get<std::string>().c_str(), stage.at("simulated_time_s").get<double>(),
        static_cast<long long>(stage.at("steps").get<std::int64_t>()));
  std::printf("sample: %s\n", a.summary.at("sample").dump().c_str());
  // The record travels in the checkpoint, so `protocol cycles|sweep` know the sample's stress.
  const Json record = {{"stress", a.summary.at("stress")},
                       {"sample", a.summary.at("sample")},
                       {"stages", a.summary.at("stages")},
                       {"workflow", file},
                       {"cache_key", node.key}};
  io::write_checkpoint(o.out, pipeline::load_entry_state(store, node.key), record);
  io::write_text_atomically(o.out + ".json", record.dump(2) + "\n");
  std::printf("wrote %s and %s.json\n", o.out.c_str(), o.out.c_str());
  print_then_hint(file, o.common);
  return 0;
}

// --- a prepared sample's workflows ----------------------------------------------------------

/// The samples block of a workflow on a sample file: its confining stress from --stress, else
/// from the record `protocol prepare` wrote into it.
Json sample_file_block(const std::string& sample, double stress) {
  if (!(stress > 0)) {
    Json extra;
    (void)io::read_sample_file(sample, &extra);
    if (!extra.is_object() || !extra.contains("stress") || !extra.at("stress").is_number())
      throw InputError(msg("--stress: ", sample,
                           " records no confining stress (it was not written by protocol "
                           "prepare); give the stress it was prepared at, in Pa"));
    stress = extra.at("stress").get<double>();
  }
  return {{"checkpoint", fs::absolute(sample).string()}, {"stresses", {stress}}};
}

struct CyclesOptions {
  Common common;
  std::string sample = "sample.h5";
  bool paper_rate = false;
  double transit_times = 0, stress = 0;
  CLI::Option* transit_given = nullptr;
};

int cycles(const CyclesOptions& o) {
  Json cyc = Json::object();
  if (o.paper_rate) cyc["paper_rate"] = true;
  if (*o.transit_given) cyc["transit_times"] = o.transit_times;
  const Json doc = {{"name", "protocol-cycles"},
                    {"description", "grainsweep protocol cycles: K and G of one sample"},
                    {"samples", sample_file_block(o.sample, o.stress)},
                    {"cycles", cyc}};
  const std::string file = workflow_path(o.common, o.sample, "cycles");
  int code = 0;
  // Compression and shear are independent: one stepper thread each, side by side.
  const pipeline::LoadedWorkflow w = run_workflow(doc, file, o.common, 1, code);
  if (code != 0) return code;
  const pipeline::CacheStore store(o.common.cache);
  const pipeline::Artifact a =
      pipeline::load_entry_artifact(store, only_node(w.campaign, pipeline::StageKind::moduli).key);
  if (!a.summary.value("available", false)) {
    std::printf("no moduli: %s\n", a.summary.value("reason", std::string("?")).c_str());
    return 1;
  }
  const Json& m = a.summary.at("moduli");
  for (const char* cycle : {"compression", "shear"})
    std::printf("%s: slope %.5e +- %.2e Pa, hysteresis %.4f, r^2 %.4f\n", cycle,
                m.at(cycle).at("slope").get<double>(), m.at(cycle).at("slope_stderr").get<double>(),
                m.at(cycle).at("hysteresis_ratio").get<double>(),
                m.at(cycle).at("r_squared").get<double>());
  std::printf("Y = %.5e Pa, nu = %.4f, K = %.5e Pa, G = %.5e Pa\n", m.at("young").get<double>(),
              m.at("poisson").get<double>(), m.at("bulk").get<double>(),
              m.at("shear_modulus").get<double>());
  if (const Json& other = a.summary.at("other_shear_reading"); other.contains("shear_modulus"))
    std::printf("the other reading of eq. (7): Y = %.5e Pa, nu = %.4f, K = %.5e Pa, G = %.5e Pa\n",
                other.at("young").get<double>(), other.at("poisson").get<double>(),
                other.at("bulk").get<double>(), other.at("shear_modulus").get<double>());
  print_then_hint(file, o.common);
  return 0;
}

struct SweepOptions {
  Common common;
  std::string sample = "sample.h5";
  double amplitude = 1e-7, from = 0, to = 0, step = 0, friction = 0, stress = 0, servo_gain = 0,
         section = 0, omega_max = 0;
  int count = 0, periods = 0, averaging = 0, samples = 0;
  std::string spacing = "linear", boundary;
  CLI::Option *from_given = nullptr, *to_given = nullptr, *count_given = nullptr,
              *step_given = nullptr, *periods_given = nullptr, *averaging_given = nullptr,
              *samples_given = nullptr, *friction_given = nullptr, *boundary_given = nullptr,
              *gain_given = nullptr, *section_given = nullptr, *omega_max_given = nullptr;
};

Json sweep_block(const SweepOptions& o) {
  Json s = {{"name", "protocol"}, {"amplitudes", {o.amplitude}}};
  if (*o.from_given || *o.to_given || *o.count_given || *o.step_given) {
    if (!*o.from_given || !*o.to_given)
      throw InputError(
          "--from and --to: expected both, with --count or --step (without any of "
          "them the sweep takes the paper's plan)");
    if (!(o.to > o.from))
      throw InputError(
          msg("--to: found ", o.to, ", expected a frequency above --from = ", o.from, " rad/s"));
    Json f = {{"from", o.from}, {"to", o.to}};
    if (*o.step_given) {
      f["step"] = o.step;
    } else {
      f["count"] = *o.count_given ? o.count : 40;
      f["spacing"] = o.spacing;
    }
    s["frequencies"] = f;
  }
  if (*o.periods_given) s["periods"] = o.periods;
  if (*o.averaging_given) s["averaging_periods"] = o.averaging;
  if (*o.periods_given && *o.averaging_given && o.averaging > o.periods)
    throw InputError(msg("--averaging: found ", o.averaging, ", expected at most --periods = ",
                         o.periods, " (the averaging window is the last N' of the N periods)"));
  if (*o.samples_given) s["samples_per_period"] = o.samples;
  if (*o.friction_given) s["friction"] = {o.friction};
  if (*o.boundary_given) s["boundary"]["kind"] = o.boundary;
  if (*o.gain_given) s["boundary"]["reference_servo"]["gain_p"] = o.servo_gain;
  if (*o.section_given) s["probe"]["section_thickness"] = o.section;
  return s;
}

int sweep(const SweepOptions& o) {
  // The options' own checks first: they need no file.
  const Json block = sweep_block(o);
  Json doc = {{"name", "protocol-sweep"},
              {"description", "grainsweep protocol sweep: one sample, one amplitude"},
              {"samples", sample_file_block(o.sample, o.stress)},
              {"cycles", {{"enabled", false}}},
              {"sweeps", {block}}};
  if (*o.omega_max_given) doc["analysis"]["peaks"]["omega_max"] = o.omega_max;
  const std::string file = workflow_path(o.common, o.sample, "sweep");
  int code = 0;
  const pipeline::LoadedWorkflow w = run_workflow(doc, file, o.common, 1024, code);
  if (code != 0) return code;
  const pipeline::CacheStore store(o.common.cache);
  const pipeline::Artifact spectrum = pipeline::load_entry_artifact(
      store, only_node(w.campaign, pipeline::StageKind::spectrum).key);
  const ColumnTable& t = spectrum.table("spectrum");
  std::printf("%12s %14s %14s %10s %10s\n", "omega_rad_s", "eps_local", "eps_drive", "<Z_c>",
              "<SCR>");
  const std::vector<double>& omega = t.column("omega");
  for (std::size_t k = 0; k < omega.size(); ++k)
    std::printf("%12.5e %14.6e %14.6e %10.4f %10.5f\n", omega[k], t.column("local_strain")[k],
                t.column("drive_strain")[k], t.column("coordination")[k],
                t.column("slipping_ratio")[k]);
  const pipeline::Artifact peaks =
      pipeline::load_entry_artifact(store, only_node(w.campaign, pipeline::StageKind::peaks).key);
  if (!peaks.summary.value("available", false)) {
    std::printf("no peak search: %s\n", peaks.summary.value("reason", std::string("?")).c_str());
  } else {
    const ColumnTable& p = peaks.table("peaks");
    const std::vector<double>& at = p.column("omega");
    if (at.empty())
      std::printf("no peak: %s\n", peaks.summary.value("no_peak_reason", std::string()).c_str());
    for (std::size_t k = 0; k < at.size(); ++k)
      std::printf("peak at omega = %.5e +- %.2e rad/s, eps_local = %.4e, Q = %.4g\n", at[k],
                  p.column("omega_uncertainty")[k], p.column("height")[k], p.column("q_factor")[k]);
  }
  print_then_hint(file, o.common);
  return 0;
}

}  // namespace

void add_protocol_command(CLI::App& app) {
  CLI::App* cmd = app.add_subcommand(
      "protocol",
      "Run one stage of the paper's protocol on one sample: a one-sample workflow run through "
      "the pipeline, with the workflow's defaults and cache");
  cmd->require_subcommand(1);

  auto [prep, p] = add_subcommand<PrepareOptions>(*cmd, "prepare",
                                                  "Packing, compaction, perturbation, relaxation");
  p->beads_given =
      prep->add_option("--beads", p->beads, "Bead count (default: the workflow's, 4100)")
          ->check(integer_in(1, 10'000'000, "a bead count"));
  prep->add_option("--stress", p->stress, "Confining stress [Pa]")
      ->capture_default_str()
      ->check(positive_real("a confining stress", "Pa", 1e10));
  p->box_given = prep->add_option("--box", p->box, "Box side lx = lz [m] (default: 1e-2)")
                     ->check(positive_real("a box side", "m", 10));
  p->height_given =
      prep->add_option("--height", p->height, "Wall gap at insertion [m] (default: 2.5e-2)")
          ->check(positive_real("a wall gap", "m", 10));
  prep->add_option("--seed", p->seed)
      ->capture_default_str()
      ->check(integer_in(0, std::numeric_limits<std::int64_t>::max(), "a seed"));
  p->compaction_given =
      prep->add_option("--compaction-time", p->compaction_time,
                       "Delta t_1 [s]: the bottom wall's v_max falls to 0 over it (paper: 0.2)")
          ->check(positive_real("a duration", "s", 1e3));
  prep->add_flag("--full-compaction", p->full_compaction,
                 "Run the whole compaction time (paper) instead of ending on the criterion");
  p->perturbation_given =
      prep->add_option("--perturbation-time", p->perturbation_time,
                       "[s] (default: the paper's 2 s; measured on 1000 beads at 1e5 Pa: 0.2 s "
                       "gives 82 % of its densification)")
          ->check(real_in(0, 1e3, "a duration", "s"));
  p->relaxation_given =
      prep->add_option("--relaxation-time", p->relaxation_time,
                       "Longest relaxation [s]; it ends earlier on the equilibrium criterion")
          ->check(real_in(0, 1e3, "a duration", "s"));
  p->gain_given = prep->add_option("--servo-gain", p->gain, "Servo gain k_p of all three stages")
                      ->check(positive_real("a servo gain", "", 1e3));
  prep->add_option("--out,-o", p->out, "Sample checkpoint (HDF5)")
      ->capture_default_str()
      ->check(output_file());
  add_common_options(prep, p->common);
  exit_with(prep, [p] { return prepare(*p); });

  auto [cyc, c] =
      add_subcommand<CyclesOptions>(*cmd, "cycles", "Compression and shear cycles, K and G");
  cyc->add_option("sample", c->sample)->capture_default_str()->check(input_file());
  cyc->add_option("--stress", c->stress, "The sample's confining stress [Pa] (default: its record)")
      ->check(positive_real("a confining stress", "Pa", 1e10));
  cyc->add_flag("--paper-rate", c->paper_rate, "v_lid = 1e-7 m/s, 0.2 s legs (1e7 steps)");
  c->transit_given =
      cyc->add_option("--transit-times", c->transit_times, "Leg length in wave transit times")
          ->check(positive_real("a leg length in transit times", "", 1e6));
  add_common_options(cyc, c->common);
  exit_with(cyc, [c] { return cycles(*c); });

  auto [sw, w] =
      add_subcommand<SweepOptions>(*cmd, "sweep", "A frequency sweep under the AC wall drive");
  sw->add_option("sample", w->sample)->capture_default_str()->check(input_file());
  sw->add_option("--amplitude", w->amplitude, "A_drive [m]")
      ->capture_default_str()
      ->check(positive_real("a drive amplitude", "m", 1e-2));
  w->from_given = sw->add_option("--from", w->from, "First omega [rad/s]")
                      ->check(positive_real("an angular frequency", "rad/s", 1e9));
  w->to_given = sw->add_option("--to", w->to, "Last omega [rad/s]")
                    ->check(positive_real("an angular frequency", "rad/s", 1e9));
  w->count_given = sw->add_option("--count", w->count, "Frequencies from --from to --to (40)")
                       ->check(integer_in(1, 10'000'000, "a frequency count"));
  w->step_given = sw->add_option("--step", w->step, "Delta omega [rad/s], instead of --count")
                      ->check(positive_real("a frequency step", "rad/s", 1e9));
  sw->add_option("--spacing", w->spacing, "Spacing of --count frequencies")
      ->check(CLI::IsMember({"linear", "log"}))
      ->capture_default_str();
  w->periods_given = sw->add_option("--periods", w->periods, "N (default: the paper's 100)")
                         ->check(integer_in(1, 100'000'000, "a period count"));
  w->averaging_given = sw->add_option("--averaging", w->averaging, "N' (default: 60)")
                           ->check(integer_in(1, 100'000'000, "a period count"));
  w->samples_given = sw->add_option("--samples", w->samples, "Samples per period (default: 50)")
                         ->check(integer_in(4, 100'000, "samples per period"));
  w->friction_given = sw->add_option("--friction", w->friction, "mu_s during the sweep")
                          ->check(real_in(0, 1e6, "a friction coefficient", ""));
  sw->add_option("--stress", w->stress, "The sample's confining stress [Pa] (default: its record)")
      ->check(positive_real("a confining stress", "Pa", 1e10));
  w->boundary_given =
      sw->add_option("--boundary", w->boundary,
                     "Bottom wall during the drive: period_servo (default), reference_servo, fixed")
          ->check(CLI::IsMember({"period_servo", "reference_servo", "fixed"}));
  w->gain_given = sw->add_option("--servo-gain", w->servo_gain, "k_p of the reference_servo wall")
                      ->check(positive_real("a servo gain", "", 1e3));
  w->section_given =
      sw->add_option("--section-thickness", w->section,
                     "Thickness of the sections that bound the probe layer [m] (default: 7e-4)")
          ->check(positive_real("a thickness", "m", 1));
  w->omega_max_given =
      sw->add_option("--omega-max", w->omega_max,
                     "Upper end of the peak search [rad/s] (default: the paper's 2.5e5)")
          ->check(positive_real("an angular frequency", "rad/s", 1e9));
  add_common_options(sw, w->common);
  exit_with(sw, [w] { return sweep(*w); });
}

}  // namespace gs::cli
