#include "dem/block_schedule.hpp"

#include <algorithm>

namespace gs::dem {

void BlockSchedule::reset(std::size_t blocks, int threads) {
  split_.resize(std::size_t(threads) + 1);
  for (int t = 0; t <= threads; ++t) split_[t] = blocks * std::size_t(t) / std::size_t(threads);
  busy_.assign(std::size_t(threads), RunBusy{});
  calls_ = 0;
}

void BlockSchedule::rebalance_split(std::vector<std::size_t>& split,
                                    const std::vector<double>& busy) {
  for (std::size_t k = 1; k < busy.size(); ++k) {
    const std::size_t left = split[k] - split[k - 1], right = split[k + 1] - split[k];
    const double t_left = busy[k - 1], t_right = busy[k];
    // A moved block costs what a block of the run that takes it costs now.
    if (t_left > t_right && left > 1 && right > 0) {
      const double moved = t_right / double(right);
      if (std::max(t_left - t_left / double(left), t_right + moved) < t_left) --split[k];
    } else if (t_right > t_left && right > 1 && left > 0) {
      const double moved = t_left / double(left);
      if (std::max(t_right - t_right / double(right), t_left + moved) < t_right) ++split[k];
    }
  }
}

void BlockSchedule::rebalance() {
  std::vector<double> busy(busy_.size());
  for (std::size_t t = 0; t < busy.size(); ++t) busy[t] = busy_[t].seconds;
  rebalance_split(split_, busy);
  busy_.assign(busy_.size(), RunBusy{});
  calls_ = 0;
}

}  // namespace gs::dem
