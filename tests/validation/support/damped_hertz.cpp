#include "damped_hertz.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace gs::validation {

namespace {
struct Deriv {
  double dx, dv;
};
}  // namespace

DampedHertzReference damped_hertz_reference(double restitution, double h) {
  const double log_e = std::log(restitution);
  const double beta = -log_e / std::sqrt(log_e * log_e + std::numbers::pi * std::numbers::pi);
  const double c = 2.0 * std::sqrt(1.25) * beta;
  auto force = [c](double x, double v) {
    if (x <= 0) return 0.0;
    return std::pow(x, 1.5) + c * std::pow(x, 0.25) * v;
  };
  auto f = [&](double x, double v) { return Deriv{v, -force(x, v)}; };

  DampedHertzReference out;
  double x = 0, v = 1, t = 0;
  double f_prev = 0;
  for (;;) {
    const Deriv k1 = f(x, v);
    const Deriv k2 = f(x + 0.5 * h * k1.dx, v + 0.5 * h * k1.dv);
    const Deriv k3 = f(x + 0.5 * h * k2.dx, v + 0.5 * h * k2.dv);
    const Deriv k4 = f(x + h * k3.dx, v + h * k3.dv);
    const double x_new = x + h / 6 * (k1.dx + 2 * k2.dx + 2 * k3.dx + k4.dx);
    const double v_new = v + h / 6 * (k1.dv + 2 * k2.dv + 2 * k3.dv + k4.dv);
    if (x_new <= 0 && t > 0) {
      // Linear interpolation of the crossing: the force vanishes there, so v is nearly constant.
      const double s = x / (x - x_new);
      out.duration = t + s * h;
      out.restitution = -(v + s * (v_new - v));
      out.abs_impulse += 0.5 * std::abs(f_prev) * s * h;
      out.net_impulse += 0.5 * f_prev * s * h;
      break;
    }
    const double f_new = force(x_new, v_new);
    out.abs_impulse += 0.5 * (std::abs(f_prev) + std::abs(f_new)) * h;
    out.net_impulse += 0.5 * (f_prev + f_new) * h;
    out.mean_overlap += 0.5 * (std::abs(f_prev) * x + std::abs(f_new) * x_new) * h;
    out.max_overlap = std::max(out.max_overlap, x_new);
    out.max_force = std::max(out.max_force, f_new);
    f_prev = f_new;
    x = x_new;
    v = v_new;
    t += h;
  }
  out.mean_overlap /= out.abs_impulse;
  return out;
}

HertzScales hertz_scales(double y, double r, double m, double v0) {
  const double k = 4.0 / 3.0 * y * std::sqrt(r);
  HertzScales s;
  s.length = std::pow(m * v0 * v0 / k, 0.4);
  s.time = s.length / v0;
  s.force = m * v0 / s.time;
  return s;
}

double hertz_max_overlap(double y, double r, double m, double v0) {
  return std::pow(15.0 * m * v0 * v0 / (16.0 * y * std::sqrt(r)), 0.4);
}

double hertz_max_force(double y, double r, double max_overlap) {
  return 4.0 / 3.0 * y * std::sqrt(r) * std::pow(max_overlap, 1.5);
}

double hertz_contact_duration(double y, double r, double m, double v0) {
  return 2.868265699 * std::pow(m * m / (r * y * y * v0), 0.2);
}

}  // namespace gs::validation
