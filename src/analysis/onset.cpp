#include "analysis/onset.hpp"

#include "core/error.hpp"

namespace gs::analysis {

double resonance_onset(std::span<const double> omega, std::span<const double> y, std::size_t from,
                       std::size_t top, double fraction) {
  GS_ASSERT(omega.size() == y.size(), "resonance_onset: omega and y differ in length");
  GS_ASSERT(from <= top && top < y.size(), "resonance_onset: needs from <= top < size");
  std::size_t low = from;
  for (std::size_t k = from; k <= top; ++k)
    if (y[k] < y[low]) low = k;
  const double level = fraction * y[top];
  if (y[low] >= level) return omega[low];
  for (std::size_t k = low; k < top; ++k)
    if (y[k] < level && y[k + 1] >= level)
      return omega[k] + (level - y[k]) / (y[k + 1] - y[k]) * (omega[k + 1] - omega[k]);
  return omega[top];  // not reached: y[top] >= level whenever fraction <= 1
}

}  // namespace gs::analysis
