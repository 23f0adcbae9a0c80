#include "dem/walls/motion_law.hpp"

#include <algorithm>
#include <cmath>

namespace gs::dem {

namespace {

Real ramp_position(const RampLaw& r, Real t) {
  if (r.times.empty()) return 0;
  if (t <= r.times.front()) return r.positions.front();
  if (t >= r.times.back()) return r.positions.back();
  const auto hi = std::upper_bound(r.times.begin(), r.times.end(), t);
  const std::size_t k = static_cast<std::size_t>(hi - r.times.begin());
  const Real s = (t - r.times[k - 1]) / (r.times[k] - r.times[k - 1]);
  return r.positions[k - 1] + s * (r.positions[k] - r.positions[k - 1]);
}

Real triangle_displacement(const TriangleLaw& tr, Real t) {
  const Real tau = t - tr.t0, T = tr.leg_time, v = tr.velocity;
  if (tau <= 0) return 0;
  if (tau <= T) return v * tau;
  if (tau <= 3 * T) return v * (2 * T - tau);
  if (tau <= 4 * T) return v * (tau - 4 * T);
  return 0;
}

}  // namespace

void PeriodServoLaw::restart_window(Real steps, Real stress) {
  period_steps = std::max<Real>(1, steps);
  const std::size_t size = std::size_t(std::floor(period_steps)) + 1;
  history.assign(size, stress);
  filled = std::int64_t(size);
  next = 0;
  sum = stress * Real(size);
}

Real PeriodServoLaw::mean_stress() const {
  if (filled <= 0) return 0;
  if (filled < std::int64_t(history.size())) return sum / Real(filled);
  // Full ring: the oldest entry (at `next`) counts with the fractional part of T / dt.
  const Real whole = std::floor(period_steps), fraction = period_steps - whole;
  return (sum - (1 - fraction) * history[std::size_t(next)]) / period_steps;
}

Real prescribed_position(const MotionLaw& law, Real t, Real current) {
  struct Visitor {
    Real t, current;
    Real operator()(const FixedLaw&) const { return current; }
    Real operator()(const ServoLaw&) const { return current; }
    Real operator()(const PeriodServoLaw&) const { return current; }
    Real operator()(const ConstantVelocityLaw& c) const {
      return c.start + c.velocity * (t - c.t0);
    }
    Real operator()(const RampLaw& r) const { return ramp_position(r, t); }
    Real operator()(const SineLaw& s) const {
      return s.base + s.amplitude * std::sin(s.omega * (t - s.t0) + s.phase);
    }
    Real operator()(const TriangleLaw& tr) const { return tr.start + triangle_displacement(tr, t); }
  };
  return std::visit(Visitor{t, current}, law);
}

}  // namespace gs::dem
