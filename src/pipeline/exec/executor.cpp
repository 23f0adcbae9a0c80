#include "pipeline/exec/executor.hpp"

#include <oneapi/tbb/flow_graph.h>
#include <oneapi/tbb/global_control.h>
#include <oneapi/tbb/task_arena.h>

#include <algorithm>
#include <chrono>
#include <memory>
#include <mutex>
#include <thread>

#include "core/enum_names.hpp"
#include "core/error.hpp"
#include "pipeline/exec/node_runner.hpp"

namespace gs::pipeline {

namespace flow = tbb::flow;
using Clock = std::chrono::steady_clock;

const char* to_string(NodeOutcome o) {
  static constexpr EnumName<NodeOutcome> kNames[] = {
      {NodeOutcome::pending, "pending"}, {NodeOutcome::cached, "cached"},
      {NodeOutcome::ran, "ran"},         {NodeOutcome::interrupted, "interrupted"},
      {NodeOutcome::failed, "failed"},   {NodeOutcome::skipped, "skipped"},
      {NodeOutcome::busy, "busy"}};
  return enum_name(kNames, o);
}

int RunReport::count(NodeOutcome o) const {
  return int(std::ranges::count(nodes, o, &NodeReport::outcome));
}

bool RunReport::complete() const {
  return count(NodeOutcome::ran) + count(NodeOutcome::cached) == int(nodes.size());
}

int default_threads() {
  return std::max(1u, std::thread::hardware_concurrency());
}

namespace {

/// What travels along an edge: the key of the artifact a node left in the cache (empty when
/// it has none: failed, interrupted or skipped), and which node sent it.
struct Msg {
  std::size_t node = 0;
  bool ok = true;
  std::string key;
};
struct Token {};

class Run {
 public:
  Run(const Campaign& c, CacheStore& store, const RunOptions& opt, RunObserver& obs)
      : c_(c),
        store_(store),
        opt_(opt),
        obs_(obs),
        reports_(c.nodes.size()),
        arrived_(c.nodes.size(), 0),
        input_failed_(c.nodes.size(), false) {}

  RunReport go() {
    RunReport report;
    report.threads = opt_.threads > 0 ? opt_.threads : default_threads();
    report.stepper_threads = std::clamp(opt_.stepper_threads, 1, report.threads);
    report.dem_states = opt_.max_dem_states > 0
                            ? std::min(opt_.max_dem_states, report.threads / report.stepper_threads)
                            : report.threads / report.stepper_threads;
    report.dem_states = std::max(1, report.dem_states);
    stepper_threads_ = report.stepper_threads;
    const auto t0 = Clock::now();
    // A DEM node's stepper runs its per-step passes on stepper_threads - 1 threads of its own
    // (dem/run_team.hpp) beside the thread running the node, so the L DEM nodes step on L *
    // stepper_threads <= threads threads whatever TBB's workers do. An analysis node running
    // meanwhile takes one of TBB's workers beside them, so that more than `threads` threads may
    // then be busy. Its rarer passes (list builds) run in a task_arena of its own
    // that the node's thread enters, its other slots filled by TBB's workers. The graph's own
    // thread waits in this arena and does not join another, so counting it among the `threads`
    // could leave such a pass without a helper. One more than `threads` lets `threads` workers
    // run while that thread waits.
    tbb::global_control workers(tbb::global_control::max_allowed_parallelism,
                                std::size_t(report.threads) + 1);
    tbb::task_arena arena(report.threads);
    arena.execute([&] { run_graph(report.dem_states); });
    report.nodes = reports_;
    report.peak_dem_states = peak_dem_;
    report.wall_seconds = std::chrono::duration<double>(Clock::now() - t0).count();
    return report;
  }

 private:
  using Gate = flow::multifunction_node<Msg, std::tuple<Msg, Msg>>;
  using Work = flow::function_node<Msg, Msg>;

  /// Orders the DEM nodes waiting for a state: the one heading the longest chain of DEM work
  /// first, so that a campaign's longest node does not start last and set its wall time alone.
  /// `lower(a, b)`: node a has the lower priority (the shorter chain; on a tie, the later node).
  struct LongestChainFirst {
    const std::vector<double>* chain;
    bool lower(std::size_t a, std::size_t b) const {
      const double ca = (*chain)[a], cb = (*chain)[b];
      return ca != cb ? ca < cb : a > b;
    }
    bool operator()(const Msg& a, const Msg& b) const { return lower(a.node, b.node); }
  };
  using DemQueue = flow::priority_queue_node<Msg, LongestChainFirst>;
  using DemJoin = flow::join_node<std::tuple<Msg, Token>, flow::reserving>;
  using DemWork = flow::function_node<std::tuple<Msg, Token>, flow::continue_msg>;

  /// Bead-steps of each node plus those of its longest chain of consumers (nodes are in
  /// topological order, so consumers come later).
  std::vector<double> chain_work(const std::vector<std::vector<std::size_t>>& consumers) const {
    std::vector<double> chain(c_.nodes.size(), 0.0);
    for (std::size_t k = c_.nodes.size(); k-- > 0;) {
      double below = 0.0;
      for (std::size_t consumer : consumers[k]) below = std::max(below, chain[consumer]);
      chain[k] = double(c_.nodes[k].estimated_steps) *
                     double(std::max<std::int64_t>(1, c_.nodes[k].beads)) +
                 below;
    }
    return chain;
  }

  void run_graph(int tokens) {
    flow::graph g;
    const std::size_t n = c_.nodes.size();
    const auto consumers = c_.consumers();
    const std::vector<double> chain = chain_work(consumers);
    const LongestChainFirst order{&chain};
    flow::buffer_node<Token> pool(g);
    DemQueue dem_queue(g, order);
    DemJoin dem_join(g);
    std::vector<std::unique_ptr<Gate>> gates(n);
    std::vector<std::unique_ptr<Work>> works(n);
    std::vector<std::unique_ptr<flow::broadcast_node<Msg>>> dem_done(n);
    DemWork dem_work(g, flow::unlimited,
                     [this, &pool, &dem_done](const std::tuple<Msg, Token>& in) {
                       const std::size_t k = std::get<0>(in).node;
                       const Msg out = work(k);
                       pool.try_put(Token{});  // the state is gone: let the next DEM node start
                       dem_done[k]->try_put(out);
                       return flow::continue_msg();
                     });
    flow::make_edge(dem_queue, flow::input_port<0>(dem_join));
    flow::make_edge(pool, flow::input_port<1>(dem_join));
    flow::make_edge(dem_join, dem_work);

    // Nodes made ready by one completion arrive at the queue one by one, and the first ones take
    // the free states before the queue can order them: the DEM gates' tasks therefore run in the
    // same order, so that the longest chains also arrive first.
    std::vector<std::size_t> by_chain;
    for (std::size_t k = 0; k < n; ++k)
      if (c_.nodes[k].dem()) by_chain.push_back(k);
    std::sort(by_chain.begin(), by_chain.end(),
              [&](std::size_t a, std::size_t b) { return order.lower(a, b); });
    std::vector<flow::node_priority_t> priority(n, flow::no_priority);
    for (std::size_t rank = 0; rank < by_chain.size(); ++rank)
      priority[by_chain[rank]] = flow::node_priority_t(rank + 1);
    for (std::size_t k = 0; k < n; ++k) {
      gates[k] = std::make_unique<Gate>(
          g, flow::serial,
          [this, k](const Msg& m, Gate::output_ports_type& out) { gate(k, m, out); }, priority[k]);
      if (c_.nodes[k].dem()) {
        dem_done[k] = std::make_unique<flow::broadcast_node<Msg>>(g);
        flow::make_edge(flow::output_port<0>(*gates[k]), dem_queue);
      } else {
        works[k] =
            std::make_unique<Work>(g, flow::serial, [this](const Msg& m) { return work(m.node); });
        flow::make_edge(flow::output_port<0>(*gates[k]), *works[k]);
      }
    }
    for (std::size_t k = 0; k < n; ++k)
      for (std::size_t consumer : consumers[k]) {
        flow::make_edge(flow::output_port<1>(*gates[k]), *gates[consumer]);
        if (c_.nodes[k].dem())
          flow::make_edge(*dem_done[k], *gates[consumer]);
        else
          flow::make_edge(*works[k], *gates[consumer]);
      }
    bool fired = false;
    flow::input_node<Msg> source(g, [&fired](tbb::flow_control& fc) -> Msg {
      if (fired) {
        fc.stop();
        return {};
      }
      fired = true;
      return {Campaign::npos, true, ""};
    });
    for (std::size_t k = 0; k < n; ++k)
      if (c_.nodes[k].inputs.empty()) flow::make_edge(source, *gates[k]);
    for (int t = 0; t < tokens; ++t) pool.try_put(Token{});
    source.activate();
    g.wait_for_all();
  }

  /// Serial per node: counts the inputs, then decides what happens to the node.
  void gate(std::size_t k, const Msg& m, Gate::output_ports_type& out) {
    const NodeSpec& node = c_.nodes[k];
    if (!m.ok) input_failed_[k] = true;
    // The stage reads its inputs by the keys in its spec; the keys that arrive must be those.
    if (m.ok && m.node != Campaign::npos)
      GS_ASSERT(m.key == c_.nodes[m.node].key, "edge from ", c_.nodes[m.node].label,
                " carried another key");
    const std::size_t expected = node.inputs.empty() ? 1 : node.inputs.size();
    if (++arrived_[k] < expected) return;
    NodeReport& r = reports_[k];
    if (input_failed_[k]) {
      r.outcome = NodeOutcome::skipped;
      obs_.finished(node, r);
      std::get<1>(out).try_put({k, false, ""});
      return;
    }
    // Only a check here: a corrupt entry is removed by work(), under the node's entry lock.
    bool cached = false;
    try {
      cached = store_.check(node.key).state == CacheStore::State::valid;
    } catch (const std::exception& e) {
      obs_.warning(msg("cannot check the cache entry of ", node.label, ": ", e.what()));
    }
    if (cached) {
      r.outcome = NodeOutcome::cached;
      obs_.finished(node, r);
      std::get<1>(out).try_put({k, true, node.key});
      return;
    }
    std::get<0>(out).try_put({k, true, ""});
  }

  Msg work(std::size_t k) {
    const NodeSpec& node = c_.nodes[k];
    const bool dem = node.dem();
    if (dem) {
      const int now = ++live_dem_;
      int peak = peak_dem_.load();
      while (now > peak && !peak_dem_.compare_exchange_weak(peak, now)) {
      }
    }
    ComputeOptions options;
    options.threads = stepper_threads_;
    options.interrupt = opt_.interrupt;
    NodeReport& r = reports_[k];
    r = compute_node(c_, k, store_, options, obs_);
    if (dem) --live_dem_;
    obs_.finished(node, r);
    const bool ok = r.outcome == NodeOutcome::ran || r.outcome == NodeOutcome::cached;
    return {k, ok, ok ? node.key : std::string()};
  }

  const Campaign& c_;
  CacheStore& store_;
  const RunOptions& opt_;
  RunObserver& obs_;
  std::vector<NodeReport> reports_;
  std::vector<std::size_t> arrived_;  // each touched only by its node's serial gate
  std::vector<char> input_failed_;    // char, not bool: distinct elements, no shared bits
  int stepper_threads_ = 1;
  std::atomic<int> live_dem_{0}, peak_dem_{0};
};

}  // namespace

RunReport execute(const Campaign& campaign, CacheStore& store, const RunOptions& options,
                  RunObserver& observer) {
  return Run(campaign, store, options, observer).go();
}

}  // namespace gs::pipeline
