#pragma once
// What every protocol stage receives from its caller (CLI, test or workflow engine): threads,
// a stop request checked at step boundaries, a progress callback and a checkpoint hook.

#include <atomic>
#include <cstdint>
#include <functional>
#include <string>

#include "core/types.hpp"

namespace gs::protocols {

struct StageProgress {
  std::string stage;        ///< e.g. "compaction"
  double fraction = 0;      ///< of the stage's planned steps, in [0, 1]
  Real simulated_time = 0;  ///< stage time elapsed [s]
  double steps_per_second = 0;
};

struct StageContext {
  int threads = 1;
  const std::atomic<bool>* stop = nullptr;  ///< when set, the stage returns at a step boundary
  std::function<void(const StageProgress&)> progress;
  /// Called every `checkpoint_every` steps of a long stage (and when stopping), with the stage's
  /// own resumable cursor serialised as JSON text; the caller writes a checkpoint.
  std::function<void(const std::string& cursor_json)> checkpoint;
  std::int64_t checkpoint_every = 0;  ///< 0: never
  std::int64_t chunk_steps = 2000;    ///< steps between progress reports and criterion checks

  bool stop_requested() const { return stop && stop->load(std::memory_order_relaxed); }
};

/// How a stage ended.
enum class StageEnd { completed, criterion, stopped };
const char* to_string(StageEnd end);

}  // namespace gs::protocols
