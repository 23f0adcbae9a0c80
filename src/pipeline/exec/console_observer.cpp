#include "pipeline/exec/console_observer.hpp"

#include <cmath>
#include <string>

namespace gs::pipeline {

using Clock = std::chrono::steady_clock;

std::string format_duration(double s) {
  char buffer[48];
  if (!std::isfinite(s)) return "?";
  if (s < 60) {
    std::snprintf(buffer, sizeof buffer, "%.1fs", s);
  } else if (s < 3600) {
    std::snprintf(buffer, sizeof buffer, "%dm%02ds", int(s / 60), int(s) % 60);
  } else {
    std::snprintf(buffer, sizeof buffer, "%dh%02dm%02ds", int(s / 3600), int(s / 60) % 60,
                  int(s) % 60);
  }
  return buffer;
}

std::string format_count(std::int64_t n) {
  std::string digits = std::to_string(n < 0 ? -n : n), out;
  for (std::size_t k = 0; k < digits.size(); ++k) {
    if (k > 0 && (digits.size() - k) % 3 == 0) out += ',';
    out += digits[k];
  }
  return n < 0 ? "-" + out : out;
}

ConsoleObserver::ConsoleObserver(std::FILE* out, double interval, bool quiet)
    : out_(out), interval_(interval), quiet_(quiet) {}

void ConsoleObserver::started(const NodeSpec& node, bool dem) {
  std::lock_guard<std::mutex> guard(mutex_);
  running_[node.label] = {Clock::now(), Clock::now()};
  if (quiet_) return;
  if (dem)
    std::fprintf(out_, "[start ] %s (%s beads, est. %s DEM steps)\n", node.label.c_str(),
                 format_count(node.beads).c_str(), format_count(node.estimated_steps).c_str());
  std::fflush(out_);
}

void ConsoleObserver::progress(const NodeSpec& node, const NodeProgress& p) {
  std::lock_guard<std::mutex> guard(mutex_);
  auto it = running_.find(node.label);
  if (it == running_.end() || quiet_ || !node.dem()) return;
  const auto now = Clock::now();
  if (std::chrono::duration<double>(now - it->second.last_print).count() < interval_) return;
  it->second.last_print = now;
  const double elapsed = std::chrono::duration<double>(now - it->second.start).count();
  const double eta = p.fraction > 1e-6 ? elapsed * (1 - p.fraction) / p.fraction : NAN;
  std::fprintf(out_, "[%5.1f%%] %s  %s  t_sim = %.4e s  %.3g steps/s  ETA %s\n", 100 * p.fraction,
               node.label.c_str(), p.phase.c_str(), p.simulated_time, p.steps_per_second,
               format_duration(eta).c_str());
  std::fflush(out_);
}

void ConsoleObserver::finished(const NodeSpec& node, const NodeReport& r) {
  std::lock_guard<std::mutex> guard(mutex_);
  running_.erase(node.label);
  if (quiet_ && r.outcome != NodeOutcome::failed) return;
  switch (r.outcome) {
    case NodeOutcome::cached:
      std::fprintf(out_, "[cached] %s\n", node.label.c_str());
      break;
    case NodeOutcome::ran:
      std::fprintf(out_, "[done  ] %s  %s%s\n", node.label.c_str(),
                   format_duration(r.wall_seconds).c_str(), r.resumed ? " (resumed)" : "");
      break;
    case NodeOutcome::failed:
      std::fprintf(out_, "[FAILED] %s: %s\n", node.label.c_str(), r.error.c_str());
      break;
    case NodeOutcome::interrupted:
      std::fprintf(out_, "[stop  ] %s (checkpoint kept)\n", node.label.c_str());
      break;
    case NodeOutcome::skipped:
      std::fprintf(out_, "[skip  ] %s (an input is missing)\n", node.label.c_str());
      break;
    case NodeOutcome::busy:
      std::fprintf(out_, "[busy  ] %s: %s\n", node.label.c_str(), r.error.c_str());
      break;
    case NodeOutcome::pending:
      break;
  }
  std::fflush(out_);
}

void ConsoleObserver::warning(const std::string& text) {
  std::lock_guard<std::mutex> guard(mutex_);
  std::fprintf(stderr, "grainsweep: warning: %s\n", text.c_str());
}

void ConsoleObserver::event(const NodeSpec& node, const std::string& tag, const std::string& text) {
  std::lock_guard<std::mutex> guard(mutex_);
  if (quiet_ && tag != "FAILED") return;
  std::fprintf(out_, "[%-6s] %s: %s\n", tag.c_str(), node.label.c_str(), text.c_str());
  std::fflush(out_);
}

void print_run_summary(std::FILE* out, const Campaign& c, const RunReport& report) {
  if (report.executor.empty())
    std::fprintf(out,
                 "\nsummary of campaign %s (%d threads: %d DEM state(s) at once x %d stepper "
                 "thread(s); at most %d were alive)\n",
                 c.name.c_str(), report.threads, report.dem_states, report.stepper_threads,
                 report.peak_dem_states);
  else
    std::fprintf(out, "\nsummary of campaign %s (%s)\n", c.name.c_str(), report.executor.c_str());
  std::fprintf(out, "%-11s %10s %14s  %s\n", "outcome", "wall", "DEM steps", "node");
  for (std::size_t k = 0; k < c.nodes.size(); ++k) {
    const NodeReport& r = report.nodes[k];
    std::fprintf(out, "%-11s %10s %14s  %s%s%s%s\n", to_string(r.outcome),
                 r.outcome == NodeOutcome::ran ? format_duration(r.wall_seconds).c_str() : "-",
                 r.steps ? format_count(r.steps).c_str() : "-", c.nodes[k].label.c_str(),
                 r.resumed ? " (resumed)" : "", r.note.empty() ? "" : "  ", r.note.c_str());
  }
  const int failed = report.count(NodeOutcome::failed),
            stopped = report.count(NodeOutcome::interrupted),
            skipped = report.count(NodeOutcome::skipped);
  if (failed || stopped || skipped)
    std::fprintf(out, "failed: %d, interrupted: %d, skipped: %d\n", failed, stopped, skipped);
  std::fprintf(out, "wall time: %s\n", format_duration(report.wall_seconds).c_str());
  std::fprintf(out, "nodes run: %d, reused from cache: %d, total: %zu\n",
               report.count(NodeOutcome::ran), report.count(NodeOutcome::cached), c.nodes.size());
  std::fflush(out);
}

}  // namespace gs::pipeline
