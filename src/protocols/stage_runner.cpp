#include "protocols/stage_runner.hpp"

#include <chrono>
#include <cmath>

#include "core/error.hpp"
#include "dem/observe/observables.hpp"
#include "dem/stepper.hpp"

namespace gs::protocols {

bool equilibrium_holds(const dem::DemState& s, const EquilibriumCriterion& c, StageCursor& cur,
                       Real stage_time, std::string& detail) {
  bool ok = true;
  const dem::WallStresses w = dem::wall_stresses(s);
  Real worst_stress = 0;
  for (int side = 0; side < 2; ++side)
    if (const auto* servo = std::get_if<dem::ServoLaw>(&s.walls[side].normal_law))
      worst_stress = std::max(
          worst_stress, std::abs(w.normal[side] - servo->target_stress) / servo->target_stress);
  ok = ok && worst_stress < c.stress_tolerance;
  const dem::EnergyBreakdown e = dem::energy(s);
  const Real elastic = e.normal_elastic + e.tangential_elastic;
  const Real kinetic_ratio = elastic > 0 ? e.translational / elastic : HUGE_VAL;
  ok = ok && kinetic_ratio < c.kinetic_ratio;

  const Real height = s.walls[1].y - s.walls[0].y;
  cur.check_times.push_back(stage_time);
  cur.check_heights.push_back(height);
  // Keep the newest sample at or before (now - window) as the window's reference.
  while (cur.check_times.size() > 1 && cur.check_times[1] <= stage_time - c.window) {
    cur.check_times.erase(cur.check_times.begin());
    cur.check_heights.erase(cur.check_heights.begin());
  }
  Real height_change = HUGE_VAL;
  if (cur.check_times.front() <= stage_time - c.window)
    height_change = std::abs(height - cur.check_heights.front()) / height;
  ok = ok && height_change < c.height_tolerance;
  detail = msg("stress error ", worst_stress, " (tol ", c.stress_tolerance, "), KE/elastic ",
               kinetic_ratio, " (tol ", c.kinetic_ratio, "), height change over ", c.window, " s ",
               height_change, " (tol ", c.height_tolerance, ")");
  return ok;
}

StageReport run_stage_loop(dem::DemState& s, const StageLoop& loop, StageContext& ctx,
                           std::optional<StageCursor> resume) {
  StageCursor cur;
  if (resume) {
    cur = *resume;
  } else {
    cur.start_time = s.time;
    cur.start_height = s.walls[1].y - s.walls[0].y;
    if (loop.configure) loop.configure(s, cur);
  }
  const Real dt = s.settings.dt;
  const std::int64_t total = std::llround(loop.duration / dt);
  const std::int64_t check_steps =
      std::max<std::int64_t>(1, std::llround(loop.criterion.check_interval / dt));
  const std::int64_t chunk = std::max<std::int64_t>(1, ctx.chunk_steps);
  dem::Stepper stepper(s, ctx.threads);
  StageReport report;
  report.stage = loop.name;
  const auto t0 = std::chrono::steady_clock::now();
  std::int64_t steps_this_call = 0, last_checkpoint = cur.steps_done;
  auto checkpoint = [&] {
    if (ctx.checkpoint) ctx.checkpoint(cur.to_json().dump());
    last_checkpoint = cur.steps_done;
  };
  while (cur.steps_done < total) {
    if (ctx.stop_requested()) {
      checkpoint();
      report.end = StageEnd::stopped;
      break;
    }
    const Real stage_time = Real(cur.steps_done) * dt;
    if (loop.before_chunk) loop.before_chunk(s, stage_time);
    const std::int64_t to_check = check_steps - cur.steps_done % check_steps;
    const std::int64_t n = std::min({chunk, total - cur.steps_done, to_check});
    const std::int64_t done = stepper.run(n, ctx.stop);
    cur.steps_done += done;
    steps_this_call += done;
    if (done < n) continue;  // stopped inside the chunk: handled at the loop head
    const Real now = Real(cur.steps_done) * dt;
    if (loop.criterion.enabled && cur.steps_done % check_steps == 0) {
      std::string detail;
      cur.passed_checks =
          equilibrium_holds(s, loop.criterion, cur, now, detail) ? cur.passed_checks + 1 : 0;
      if (cur.passed_checks >= loop.criterion.consecutive && now >= loop.criterion.min_duration) {
        report.end = StageEnd::criterion;
        report.reason = msg("equilibrium at stage time ", now, " s: ", detail);
        break;
      }
    }
    if (ctx.progress) {
      const double secs =
          std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      ctx.progress({loop.name, double(cur.steps_done) / double(std::max<std::int64_t>(total, 1)),
                    now, secs > 0 ? double(steps_this_call) / secs : 0});
    }
    if (ctx.checkpoint_every > 0 && cur.steps_done - last_checkpoint >= ctx.checkpoint_every)
      checkpoint();
  }
  if (report.end == StageEnd::completed && report.reason.empty())
    report.reason = msg("planned duration ", loop.duration, " s reached");
  report.steps = cur.steps_done;
  report.simulated_time = Real(cur.steps_done) * dt;
  report.wall_seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return report;
}

}  // namespace gs::protocols
