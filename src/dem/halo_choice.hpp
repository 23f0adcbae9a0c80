#pragma once
// Whether a multi-run force pass uses the halo (halo_plan.hpp), chosen by measuring.
//
// The halo trades the lines that cross between the cores during a pass for work of its own: the
// candidates across a run boundary evaluated twice and the ghost records copied. Which costs
// less depends on the boundary's size against the runs' work and on how far apart the host
// placed the cores, which can change while a run goes on. So the stepper times its force passes
// in both ways, in alternated stretches, keeps the faster for a while, and measures again. The
// choice changes only who computes what: every pass gives the same bits either way.

#include <algorithm>
#include <cstdint>
#include <vector>

namespace gs::dem {

/// How the stepper decides whether a multi-run force pass uses the halo.
enum class HaloMode {
  measured,  ///< the faster way, as HaloChoice measures it (the default)
  always,
  never,  ///< the runs read and write each other's records during the pass
  /// Both ways in alternated stretches throughout, every pass time kept (for benchmarks: the
  /// two ways compared in one run, each stretch next to the other in time).
  compared,
};

class HaloChoice {
 public:
  static constexpr int kStretch = 12;  ///< passes per measured stretch (the first not counted)
  /// Stretches per measurement, alternating the two ways: each pair of them is one comparison
  /// of the two ways next to each other in time, and the measurement is the median of those.
  static constexpr int kStretches = 16;
  static constexpr std::int64_t kHold = 3000;  ///< passes the faster way is kept before the next
  /// Passes with the halo, then as many without, before the first measurement: the first
  /// passes of a run have cold caches, and each way balances its runs of blocks with a schedule
  /// of its own (block_schedule.hpp), which starts even and moves a boundary by one block at a
  /// time, so a way measured before its runs were balanced looks slower than it is. (Seen at
  /// 4100 beads and 2 threads with only the halo settled: the halo chosen in 2 of 3 runs while
  /// 3-6 % slower than without; with both settled, none chosen in 3 of 3.)
  static constexpr std::int64_t kSettle = 200;

  /// keep: measure throughout and keep every pass time (HaloMode::compared).
  explicit HaloChoice(bool keep = false)
      : keep_(keep), measuring_(keep), settle_left_(keep ? 0 : 2 * kSettle) {}

  /// Whether the next pass uses the halo.
  bool next() const {
    if (settle_left_ > 0) return settle_left_ > kSettle;
    return measuring_ ? (stretch_ % 2 == 0) : chosen_;
  }

  /// The pass that next() chose took `seconds` [s].
  void record(double seconds) {
    if (settle_left_ > 0) {
      if (--settle_left_ == 0) start_measuring();
      return;
    }
    if (!measuring_) {
      if (++held_ >= kHold) start_measuring();
      return;
    }
    if (pass_ > 0) {
      stretch_times_.push_back(seconds);
      if (keep_) (stretch_ % 2 == 0 ? kept_with_ : kept_without_).push_back(seconds);
    }
    if (++pass_ < kStretch) return;
    pass_ = 0;
    // The median pass of a stretch with the halo, then the gain of the halo over the stretch
    // without that follows it.
    if (stretch_ % 2 == 0)
      with_median_ = median(stretch_times_);
    else
      gains_.push_back(median(stretch_times_) / with_median_);
    stretch_times_.clear();
    if (++stretch_ < kStretches) return;
    chosen_ = median(gains_) >= 1;
    measuring_ = false;
    held_ = 0;
    ++measurements_;
    if (keep_) start_measuring();
  }

  /// The way the last measurement chose, and how many measurements were completed.
  bool chosen() const { return chosen_; }
  std::int64_t measurements() const { return measurements_; }
  /// With keep: the median pass time with and without the halo over every measurement [s].
  double median_with() const { return kept_with_.empty() ? 0 : median(kept_with_); }
  double median_without() const { return kept_without_.empty() ? 0 : median(kept_without_); }

 private:
  void start_measuring() {
    measuring_ = true;
    stretch_ = pass_ = 0;
    stretch_times_.clear();
    gains_.clear();
  }
  static double median(std::vector<double> v) {
    std::nth_element(v.begin(), v.begin() + std::ptrdiff_t(v.size() / 2), v.end());
    return v[v.size() / 2];
  }

  bool keep_ = false, measuring_ = false, chosen_ = true;
  int stretch_ = 0, pass_ = 0;
  std::int64_t settle_left_ = 0, held_ = 0, measurements_ = 0;
  std::vector<double> stretch_times_;  ///< pass times of the current stretch [s]
  double with_median_ = 0;             ///< of the last stretch with the halo [s]
  std::vector<double> gains_;          ///< pass time without over with, per pair of stretches
  std::vector<double> kept_with_, kept_without_;  ///< with keep: of every measurement [s]
};

}  // namespace gs::dem
