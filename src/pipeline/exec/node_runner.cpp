#include "pipeline/exec/node_runner.hpp"

#include <chrono>
#include <ctime>

#include "core/error.hpp"
#include "pipeline/stages/stage.hpp"
#include "pipeline/store/entry_lock.hpp"

namespace gs::pipeline {

using Clock = std::chrono::steady_clock;

std::string utc_now() {
  const std::time_t t = std::time(nullptr);
  std::tm tm{};
  gmtime_r(&t, &tm);
  char buffer[32];
  std::strftime(buffer, sizeof buffer, "%Y-%m-%dT%H:%M:%SZ", &tm);
  return buffer;
}

std::size_t resolve_node(const Campaign& c, const std::string& name) {
  if (const std::size_t k = c.find(name); k != Campaign::npos) return k;
  const bool hex = name.size() >= 8 && name.size() <= 64 &&
                   name.find_first_not_of("0123456789abcdef") == std::string::npos;
  if (hex) {
    std::size_t found = Campaign::npos;
    int matches = 0;
    for (std::size_t k = 0; k < c.nodes.size(); ++k)
      if (c.nodes[k].key.compare(0, name.size(), name) == 0) {
        found = k;
        ++matches;
      }
    if (matches == 1) return found;
    if (matches > 1)
      throw InputError(msg("node ", name, ": ", matches, " nodes of campaign ", c.name,
                           " have keys starting with it; give more digits"));
  }
  std::string similar;
  int shown = 0;
  const std::string head = name.substr(0, name.find('/'));
  for (const NodeSpec& n : c.nodes)
    if (shown < 8 && n.label.compare(0, head.size(), head) == 0) {
      similar += "\n  " + n.label;
      ++shown;
    }
  throw InputError(msg("node ", name, ": no node of campaign ", c.name,
                       " has this label or key (grainsweep status lists them)",
                       similar.empty() ? "" : "; labels that start alike:", similar));
}

NodeReport compute_node(const Campaign& c, std::size_t k, CacheStore& store,
                        const ComputeOptions& opt, RunObserver& obs) {
  const NodeSpec& node = c.nodes[k];
  NodeReport r;
  auto stop_requested = [&] { return opt.interrupt && opt.interrupt->load(); };
  if (stop_requested()) {
    r.outcome = NodeOutcome::interrupted;  // never started
    return r;
  }
  EntryLock lock(store.root(), node.key);
  const std::string me = describe_this_process(opt.command) + " computing " + node.label;
  try {
    if (!lock.try_lock(me)) {
      const std::string holder = lock.holder();
      if (!opt.wait_for_lock) {
        r.outcome = NodeOutcome::busy;
        r.error = msg("being computed by ", holder);
        return r;
      }
      obs.warning(msg(node.label, " is being computed by ", holder, "; waiting for it"));
      if (!lock.lock(me, opt.interrupt)) {
        r.outcome = NodeOutcome::interrupted;
        return r;
      }
    }
    if (store.lookup(node.key, node.label)) {
      r.outcome = NodeOutcome::cached;  // another process finished it while we waited
      return r;
    }
  } catch (const std::exception& e) {
    r.outcome = NodeOutcome::failed;
    r.error = e.what();
    return r;
  }

  const bool dem = node.dem();
  obs.started(node, dem);
  const auto t0 = Clock::now();
  std::string staging;
  try {
    StageEnv env{store, dem ? opt.threads : 1, opt.interrupt,
                 [&obs, &node](const NodeProgress& p) { obs.progress(node, p); },
                 [&obs](const std::string& w) { obs.warning(w); }};
    staging = store.stage(node.key);
    const StageResult result = run_stage(c, k, env, staging);
    r.steps = result.steps;
    r.resumed = result.resumed;
    r.wall_seconds = std::chrono::duration<double>(Clock::now() - t0).count();
    if (result.status == StageStatus::interrupted) {
      store.discard(staging);
      r.outcome = NodeOutcome::interrupted;
      return r;
    }
    std::vector<std::string> input_keys;
    for (std::size_t in : node.inputs) input_keys.push_back(c.nodes[in].key);
    store.commit(staging, node.key,
                 {{"kind", to_string(node.kind)},
                  {"label", node.label},
                  {"stage_version", stage_version(node.kind)},
                  {"key_schema", kKeySchemaVersion},
                  {"params", node.params},
                  {"inputs", input_keys},
                  {"created_utc", utc_now()},
                  {"wall_seconds", r.wall_seconds},
                  {"threads", dem ? opt.threads : 1},
                  {"dem_steps", r.steps},
                  {"resumed", r.resumed}});
    store.remove_partial(node.key);
    r.outcome = NodeOutcome::ran;
  } catch (const std::exception& e) {
    if (!staging.empty()) store.discard(staging);
    r.outcome = NodeOutcome::failed;
    r.error = e.what();
    r.wall_seconds = std::chrono::duration<double>(Clock::now() - t0).count();
  }
  return r;
}

}  // namespace gs::pipeline
