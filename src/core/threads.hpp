#pragma once
// The largest worker-thread count any command or scene accepts. More threads than cores only
// adds scheduling overhead, and a mistyped count (100000) would otherwise start that many
// threads and stall the machine; four per hardware thread leaves room for oversubscription
// experiments.

#include <algorithm>
#include <thread>

namespace gs {

inline int hardware_threads() {
  return int(std::max(1u, std::thread::hardware_concurrency()));
}

inline int max_worker_threads() {
  return 4 * hardware_threads();
}

}  // namespace gs
