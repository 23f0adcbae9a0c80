#pragma once
// The result lay-outs and halo plans of a few recent runs of blocks, for one thin list.
//
// A force pass's records are laid out (j_side_layout.hpp, i_side_layout.hpp), and its halo
// planned (halo_plan.hpp), for the candidates and the threads' runs of blocks as they are. A
// schedule (block_schedule.hpp) moves a boundary back and forth by a block as the runs' times
// change, and the ways with and without the halo keep runs of their own, so the lay-out of a
// set of runs is often wanted again soon after it was replaced: the stepper keeps the last
// few, and forgets them all when the thin list is built again.

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <utility>
#include <vector>

#include "dem/halo_plan.hpp"
#include "dem/i_side_layout.hpp"
#include "dem/j_side_layout.hpp"

namespace gs::dem {

/// The lay-outs of one set of runs (j.split), and its halo plan where one was made.
struct RunsLayout {
  JSideLayout j;
  ISideLayout i;
  HaloPlan halo;
  bool halo_planned = false;
  std::uint64_t last_use = 0;  ///< when it was last used (the stepper's pass count)
};

class LayoutCache {
 public:
  static constexpr std::size_t kCapacity = 4;

  /// Keeps `layout`, forgetting the least recently used one beyond kCapacity.
  void keep(RunsLayout&& layout) {
    kept_.push_back(std::move(layout));
    if (kept_.size() > kCapacity)
      kept_.erase(std::min_element(
          kept_.begin(), kept_.end(),
          [](const RunsLayout& a, const RunsLayout& b) { return a.last_use < b.last_use; }));
  }
  /// The kept lay-out for runs `split`, which the cache then no longer holds; none if none is.
  std::optional<RunsLayout> take(const std::vector<std::size_t>& split) {
    const auto found = std::find_if(kept_.begin(), kept_.end(),
                                    [&](const RunsLayout& l) { return l.j.split == split; });
    if (found == kept_.end()) return std::nullopt;
    std::optional<RunsLayout> taken(std::move(*found));
    kept_.erase(found);
    return taken;
  }
  void clear() { kept_.clear(); }
  std::size_t size() const { return kept_.size(); }

 private:
  std::vector<RunsLayout> kept_;
};

}  // namespace gs::dem
