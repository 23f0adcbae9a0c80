#include "pipeline/stages/dem_stages.hpp"

#include <chrono>
#include <cstdio>
#include <filesystem>

#include "core/error.hpp"
#include "dem/neighbor/spatial_order.hpp"
#include "io/hdf5/checkpoint.hpp"
#include "io/hdf5/snapshot.hpp"
#include "io/sample_file.hpp"
#include "pipeline/graph/stage_params.hpp"
#include "pipeline/hash/sha256.hpp"
#include "pipeline/stages/state_files.hpp"
#include "pipeline/stages/sweep_records.hpp"
#include "protocols/ac_drive.hpp"
#include "protocols/frequency_plan.hpp"
#include "protocols/packing.hpp"
#include "protocols/preparation.hpp"
#include "protocols/quasistatic.hpp"

namespace gs::pipeline {

using Json = nlohmann::json;
using Clock = std::chrono::steady_clock;

namespace {

double seconds_since(Clock::time_point t) {
  return std::chrono::duration<double>(Clock::now() - t).count();
}

/// A stage context whose stop flag is raised only from the progress callback, i.e. at the end
/// of a whole chunk or drive period: a stop then always falls on a boundary that an
/// uninterrupted run also passes, so the checkpoint written there resumes bitwise identically.
struct ContextBridge {
  std::atomic<bool> stop{false};
  protocols::StageContext context;
  ContextBridge(StageEnv& env, std::function<void(const protocols::StageProgress&)> on_progress) {
    context.threads = env.threads;
    context.stop = &stop;
    context.progress = [this, &env, on_progress](const protocols::StageProgress& p) {
      if (env.interrupted()) stop.store(true);
      if (on_progress) on_progress(p);
    };
  }
};

void write_final_state(const std::string& staging, const dem::DemState& state) {
  io::write_checkpoint(staging + "/" + kStateFile, state);
}

}  // namespace

StageResult run_packing_stage(const NodeSpec& node, StageEnv& env, const std::string& staging) {
  (void)env;
  const protocols::PackingParams p = params::packing_from_json(node.params);
  protocols::PackingResult r = protocols::generate_packing(p);
  Artifact a;
  a.summary = {{"beads", r.state.particles.size()},
               {"small_beads", r.report.small},
               {"large_beads", r.report.large},
               {"packing_fraction", r.report.packing_fraction}};
  write_artifact_file(staging + "/" + kDataFile, a);
  write_final_state(staging, r.state);
  return {};
}

StageResult run_sample_file_stage(const NodeSpec& node, const std::string& staging) {
  const std::string path = node.runtime.at("path").get<std::string>();
  const std::string expected = node.params.at("sha256").get<std::string>();
  if (const std::string found = sha256_file_hex(path); found != expected)
    throw InputError(msg("samples.checkpoint \"", path,
                         "\" changed after the workflow was read "
                         "(SHA-256 ",
                         found, ", expected ", expected, "); run again"));
  nlohmann::json extra;
  dem::DemState state = io::read_sample_file(path, &extra);
  // A scene from outside holds its producer's bead order (a LIGGGHTS data file's is the order of
  // insertion), in which the pair pass's partners are scattered over memory: measured on
  // data/bench/packed_4100.json, 2.85e7 bead-steps/s at 1 thread and 2.52e7 at 2 (the threads'
  // bead ranges interleave in space), against 3.12e7 and 4.86e7 in cell order. A checkpoint is
  // kept as it is: its beads are in the order its packing sorted them into.
  if (io::is_scene_file(path)) dem::sort_beads_by_cell(state);
  Artifact a;
  a.summary = {{"stress", node.params.at("stress")},
               {"sample", protocols::record_sample(state).to_json()},
               {"stages", Json::array()},
               {"file", path},
               {"file_extra", extra}};
  write_artifact_file(staging + "/" + kDataFile, a);
  write_final_state(staging, state);
  io::write_snapshot(staging + "/" + kSnapshotFile, state);
  return {};
}

StageResult run_preparation_stage(const Campaign& c, const NodeSpec& node, StageEnv& env,
                                  const std::string& staging) {
  const params::Preparation p = params::preparation_from_json(node.params);
  const Real sim_interval = node.runtime.value("checkpoint_simulated_time", 0.01);
  const Real wall_interval = node.runtime.value("checkpoint_wall_time", 300.0);
  const Real dt_planned[3] = {p.compaction.duration, p.perturbation.duration,
                              p.relaxation.duration};
  const Real total_planned = dt_planned[0] + dt_planned[1] + dt_planned[2];

  StageResult result;
  dem::DemState state;
  int first_stage = 0;
  std::optional<protocols::StageCursor> cursor;
  Json reports = Json::array();
  if (auto cp = load_checkpoint(env.store, node.key, env.warn)) {
    state = std::move(cp->state);
    first_stage = cp->extra.at("stage").get<int>();
    if (!cp->extra.at("cursor").is_null())
      cursor = protocols::StageCursor::from_json(cp->extra.at("cursor"));
    reports = cp->extra.at("reports");
    result.resumed = true;
  } else {
    state = load_entry_state(env.store, c.nodes[node.inputs.at(0)].key);
  }

  static const char* kNames[3] = {"compaction", "perturbation", "relaxation"};
  for (int stage = first_stage; stage < 3; ++stage) {
    Real last_sim = state.time;
    auto last_wall = Clock::now();
    const Real done_before = [&] {
      Real t = 0;
      for (int k = 0; k < stage; ++k) t += dt_planned[k];
      return t;
    }();
    std::int64_t steps_before = state.step;
    ContextBridge bridge(env, [&](const protocols::StageProgress& pr) {
      if (env.progress)
        env.progress({total_planned > 0
                          ? (done_before + pr.fraction * dt_planned[stage]) / total_planned
                          : 1.0,
                      pr.simulated_time + done_before, pr.steps_per_second, kNames[stage]});
    });
    auto& ctx = bridge.context;
    ctx.checkpoint_every = ctx.chunk_steps;
    ctx.checkpoint = [&](const std::string& cursor_json) {
      const bool stopping = ctx.stop_requested();
      if (!stopping && state.time - last_sim < sim_interval &&
          seconds_since(last_wall) < wall_interval)
        return;
      const Json extra = {
          {"stage", stage}, {"cursor", Json::parse(cursor_json)}, {"reports", reports}};
      save_checkpoint(
          env.store, node.key, state, extra,
          {{"stage", kNames[stage]}, {"simulated_time", state.time}, {"step", state.step}});
      last_sim = state.time;
      last_wall = Clock::now();
    };
    protocols::StageReport report;
    if (stage == 0)
      report = protocols::run_compaction(state, p.compaction, ctx, cursor);
    else if (stage == 1)
      report = protocols::run_perturbation(state, p.perturbation, ctx, cursor);
    else
      report = protocols::run_relaxation(state, p.relaxation, ctx, cursor);
    result.steps += state.step - steps_before;
    if (report.end == protocols::StageEnd::stopped) {
      result.status = StageStatus::interrupted;
      return result;
    }
    cursor.reset();
    reports.push_back(report.to_json());
    // Stage boundary: the next stage starts from here after a restart.
    save_checkpoint(env.store, node.key, state,
                    {{"stage", stage + 1}, {"cursor", nullptr}, {"reports", reports}},
                    {{"stage", stage + 1 < 3 ? kNames[stage + 1] : "done"},
                     {"simulated_time", state.time},
                     {"step", state.step}});
    if (env.interrupted()) {
      result.status = StageStatus::interrupted;
      return result;
    }
  }
  const protocols::SampleRecord record = protocols::record_sample(state);
  Artifact a;
  a.summary = {{"stress", p.compaction.stress}, {"sample", record.to_json()}, {"stages", reports}};
  write_artifact_file(staging + "/" + kDataFile, a);
  write_final_state(staging, state);
  io::write_snapshot(staging + "/" + kSnapshotFile, state);
  return result;
}

StageResult run_cycle_stage(const Campaign& c, const NodeSpec& node, StageEnv& env,
                            const std::string& staging) {
  const protocols::CycleParams p = params::cycle_from_json(node.params.at("cycle"));
  dem::DemState state = load_entry_state(env.store, c.nodes[node.inputs.at(0)].key);
  const std::int64_t start = state.step;
  const bool compression = node.kind == StageKind::compression;
  ContextBridge bridge(env, [&](const protocols::StageProgress& pr) {
    if (env.progress)
      env.progress({pr.fraction, pr.simulated_time, pr.steps_per_second, to_string(node.kind)});
  });
  const protocols::CycleSeries series =
      compression ? protocols::run_compression_cycle(state, p, bridge.context)
                  : protocols::run_shear_cycle(state, p, bridge.context);
  StageResult result;
  result.steps = state.step - start;
  if (series.report.end == protocols::StageEnd::stopped || bridge.stop.load()) {
    result.status = StageStatus::interrupted;  // cycles are short: they rerun from the start
    return result;
  }
  Artifact a;
  Json meta = series.to_json();
  for (const char* big : {"time", "strain", "stress"}) meta.erase(big);
  a.summary = {{"stress", node.at.stress}, {"cycle", meta}};
  a.add_table(
      "cycle",
      {{"time", "strain", "stress"}, {"s", "", "Pa"}, {series.time, series.strain, series.stress}});
  write_artifact_file(staging + "/" + kDataFile, a);
  return result;
}

StageResult run_sweep_stage(const Campaign& c, const NodeSpec& node, StageEnv& env,
                            const std::string& staging) {
  const params::Sweep sw = params::sweep_from_json(node.params);
  const protocols::FrequencyPlan plan(sw.omegas, sw.refinement);
  const int every = std::max(1, node.runtime.value("checkpoint_every", 1));
  const std::string partial = env.store.partial_dir(node.key);
  // The grid's planned steps per frequency, for the progress fraction (refinements add to it).
  double total_weight = 0;
  for (Real w : sw.omegas) total_weight += sw.step.periods / w;
  auto restart_file = [&](std::size_t k) { return partial + "/" + msg("state_", k, ".h5"); };
  auto step_file = [&](std::size_t k) { return partial + "/" + msg("step_", k, ".h5"); };
  auto entry_state = [&] {
    dem::DemState s = load_entry_state(env.store, c.nodes[node.inputs.at(0)].key);
    protocols::override_friction(s, sw.friction);
    if (sw.dt > 0) s.settings.dt = sw.dt;
    return s;
  };

  // Only a refined plan looks at the responses; a fixed one never fits them here.
  auto local_strain_of = [&](const protocols::AcStepRecord& r) {
    return plan.refined() ? step_local_strain(r) : 0.0;
  };

  StageResult result;
  dem::DemState state;
  std::vector<protocols::AcStepRecord> records;  // in the order executed
  std::vector<protocols::ExecutedStep> executed;
  std::vector<std::string> record_sums;
  auto add_executed = [&](const protocols::AcStepRecord& r) {
    const std::optional<protocols::PlannedStep> planned = plan.next(executed);
    if (!planned || planned->omega != r.omega)
      throw InputError(msg("step ", executed.size(), " of ", node.label, " (omega = ", r.omega,
                           ") is not the step its frequency plan asks for"));
    executed.push_back({r.omega, local_strain_of(r), planned->level});
  };
  if (auto cp = load_checkpoint(env.store, node.key, env.warn)) {
    const std::size_t done = cp->extra.at("next_step").get<std::size_t>();
    const auto sums = cp->extra.at("record_sha256").get<std::vector<std::string>>();
    bool ok = sums.size() == done;
    for (std::size_t k = 0; ok && k < done; ++k) {
      try {
        ok = sha256_file_hex(step_file(k)) == sums[k];
        if (ok) {
          records.push_back(step_from_artifact(read_artifact_file(step_file(k))));
          add_executed(records.back());
        }
      } catch (const InputError&) {
        ok = false;
      }
    }
    if (ok) {
      state = std::move(cp->state);
      record_sums = sums;
      result.resumed = true;
    } else {
      if (env.warn)
        env.warn(msg("the step records of ", node.label,
                     " do not match its checkpoint; the sweep restarts"));
      env.store.remove_partial(node.key);
      records.clear();
      executed.clear();
    }
  }
  std::filesystem::create_directories(partial);

  double done_weight = 0;
  for (const protocols::AcStepRecord& r : records) done_weight += r.periods / r.omega;
  std::size_t last_checkpoint = records.size();
  std::optional<dem::DemState> boundary;  // state after the last finished step, if not on disk
  auto checkpoint = [&](const dem::DemState& s, std::size_t steps_done) {
    save_checkpoint(env.store, node.key, s,
                    {{"next_step", steps_done},
                     {"record_sha256",
                      std::vector<std::string>(record_sums.begin(),
                                               record_sums.begin() + std::ptrdiff_t(steps_done))}},
                    {{"stage", "sweep"},
                     {"steps_done", steps_done},
                     {"steps_total", std::max(steps_done, plan.grid_size())},
                     {"simulated_time", s.time},
                     {"step", s.step}});
    last_checkpoint = steps_done;
  };
  std::optional<dem::Stepper> stepper;  // one stepper per upward chain of steps
  if (result.resumed) stepper.emplace(state, env.threads);
  // Simulated time this run of the stage has driven: summed per step, since a refinement pass
  // restarts from an earlier step's state (whose clock is behind the last step's).
  Real driven = 0;
  // The plan is walked once per step: `next` is what the steps executed so far ask for.
  for (std::optional<protocols::PlannedStep> next = plan.next(executed); next;) {
    const protocols::PlannedStep planned = *next;
    const std::size_t k = executed.size();
    if (planned.start.from != protocols::StepStart::From::previous || !stepper) {
      stepper.reset();
      state = planned.start.from == protocols::StepStart::From::step
                  ? io::read_checkpoint(restart_file(planned.start.index))
                  : entry_state();
      stepper.emplace(state, env.threads);
    }
    protocols::AcStepParams p = sw.step;
    p.omega = planned.omega;
    const std::int64_t steps_before = state.step;
    const Real time_before = state.time;
    const double weight = p.periods / p.omega;
    auto wall0 = Clock::now();
    ContextBridge bridge(env, [&](const protocols::StageProgress& pr) {
      if (env.progress) {
        const double secs = seconds_since(wall0);
        env.progress({std::min(1.0, (done_weight + pr.fraction * weight) / total_weight),
                      driven + (state.time - time_before),
                      secs > 0 ? double(state.step - steps_before) / secs : 0,
                      planned.level == 0
                          ? msg("omega ", k + 1, "/", plan.grid_size())
                          : msg("refining ", planned.level, ": omega ", planned.omega)});
      }
    });
    protocols::AcStepRecord r = protocols::run_ac_step(*stepper, p, bridge.context);
    result.steps += state.step - steps_before;
    driven += state.time - time_before;
    if (bridge.stop.load()) {
      // The step is incomplete: it is recomputed from the last finished one after a restart.
      if (boundary && last_checkpoint < k) checkpoint(*boundary, k);
      result.status = StageStatus::interrupted;
      return result;
    }
    trim_record(r, sw.series);
    write_artifact_file(step_file(k), step_artifact(r));
    if (plan.refined()) io::write_checkpoint(restart_file(k), state, Json::object());
    record_sums.resize(k);
    record_sums.push_back(sha256_file_hex(step_file(k)));
    executed.push_back({r.omega, local_strain_of(r), planned.level});
    records.push_back(std::move(r));
    done_weight += weight;
    next = plan.next(executed);
    const bool last = !next;
    if ((k + 1 - last_checkpoint) >= std::size_t(every) || last) {
      checkpoint(state, k + 1);
      boundary.reset();
    } else {
      boundary = state;
    }
    if (env.interrupted() && !last) {
      if (boundary && last_checkpoint < k + 1) checkpoint(*boundary, k + 1);
      result.status = StageStatus::interrupted;
      return result;
    }
  }
  // The spectrum is made of the steps no refinement superseded, by increasing frequency.
  const std::vector<std::size_t> accepted = plan.accepted(executed);
  std::vector<protocols::AcStepRecord> spectrum_steps;
  for (std::size_t a : accepted) spectrum_steps.push_back(records[a]);
  std::int64_t unconfined = 0;
  for (const protocols::AcStepRecord& r : spectrum_steps) unconfined += r.confined ? 0 : 1;
  if (unconfined > 0 && env.warn)
    env.warn(msg(node.label, ": ", unconfined, " of ", spectrum_steps.size(),
                 " frequency steps lost their confinement (bottom-wall mean stress further than ",
                 sw.step.confinement_tolerance * 100,
                 " % from sigma); the peak search leaves them out"));
  Json meta = {{"stress", sw.step.stress},
               {"amplitude", sw.step.amplitude},
               {"friction", sw.friction},
               {"boundary", protocols::to_string(sw.step.boundary.kind)},
               {"confinement_tolerance", sw.step.confinement_tolerance},
               {"unconfined_steps", unconfined},
               {"periods", sw.step.periods},
               {"averaging_periods", sw.step.averaging_periods},
               {"samples_per_period", sw.step.samples_per_period},
               {"series", sw.series == SeriesStorage::window ? "window" : "full"},
               {"cost", sweep_cost(records, executed, state.settings.dt, spectrum_steps.size())}};
  if (plan.refined()) {
    meta["refinement"] = params::refinement_to_json(sw.refinement);
    std::vector<Real> omegas;
    std::vector<int> levels;
    for (const protocols::ExecutedStep& e : executed) {
      omegas.push_back(e.omega);
      levels.push_back(e.level);
    }
    meta["executed_omegas"] = omegas;
    meta["executed_levels"] = levels;
  }
  write_artifact_file(staging + "/" + kDataFile, sweep_artifact(spectrum_steps, meta));
  // The sweep ends where its spectrum ends: at the top of its range, not at the end of the last
  // refinement window.
  if (plan.refined() && !accepted.empty() && accepted.back() + 1 != records.size())
    state = io::read_checkpoint(restart_file(accepted.back()));
  write_final_state(staging, state);
  return result;
}

}  // namespace gs::pipeline
