#include "impact_rig.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace gs::validation {

using dem::DemState;

double effective_youngs_same_material(double youngs, double poisson) {
  // 1/Y* = (1 - nu^2)/Y + (1 - nu^2)/Y (Johnson 1985, Eq. 4.22 for two bodies).
  return 1.0 / (2.0 * (1.0 - poisson * poisson) / youngs);
}

double sphere_mass(double radius, double density) {
  return density * 4.0 / 3.0 * std::numbers::pi * radius * radius * radius;
}

double sphere_inertia(double radius, double density) {
  return 0.4 * sphere_mass(radius, density) * radius * radius;
}

DemState pair_along_x(const dem::Material& material, const Sphere& a, const Sphere& b, double gap,
                      double dt) {
  DemState s;
  s.material = material;
  s.settings.dt = dt;
  const double r_max = std::max(a.radius, b.radius);
  s.settings.skin = 0.1 * r_max;
  // Wide enough for both spheres and a unique minimum image (2 (2 r_max + skin) at least).
  const double lx = 2.0 * (a.radius + b.radius) + 6.0 * r_max;
  s.box = dem::PeriodicBox(lx, 5.0 * r_max);
  s.walls[dem::bottom].y = 0;
  s.walls[dem::top].y = 6.0 * r_max;
  const double y = 3.0 * r_max, z = 2.5 * r_max, x_contact = 0.5 * lx;
  s.particles.add(0, a.radius, a.density, Vec3(x_contact - 0.5 * gap - a.radius, y, z), a.velocity,
                  a.spin);
  s.particles.add(1, b.radius, b.density, Vec3(x_contact + 0.5 * gap + b.radius, y, z), b.velocity,
                  b.spin);
  return s;
}

DemState sphere_above_floor(const dem::Material& material, const Sphere& sp, double gap,
                            double dt) {
  DemState s;
  s.material = material;
  s.settings.dt = dt;
  s.settings.skin = 0.1 * sp.radius;
  s.box = dem::PeriodicBox(5.0 * sp.radius, 5.0 * sp.radius);
  s.walls[dem::bottom].y = 0;
  s.walls[dem::top].y = 10.0 * sp.radius;
  s.particles.add(0, sp.radius, sp.density, Vec3(2.5 * sp.radius, sp.radius + gap, 2.5 * sp.radius),
                  sp.velocity, sp.spin);
  return s;
}

double pair_overlap(const DemState& s) {
  const auto& p = s.particles;
  return p.radius[0] + p.radius[1] - s.box.minimum_image(p.position[0] - p.position[1]).norm();
}

double floor_overlap(const DemState& s) {
  return s.particles.radius[0] - (s.particles.position[0].y() - s.walls[dem::bottom].y);
}

ContactRecord follow_contact(dem::Stepper& stepper,
                             const std::function<double(const DemState&)>& overlap,
                             const std::function<double(const DemState&)>& normal_force,
                             std::int64_t max_steps) {
  ContactRecord rec;
  const DemState& s = stepper.state();
  double d_prev = overlap(s), t_prev = s.time;
  bool touched = false;
  std::int64_t after = 0;
  for (std::int64_t k = 0; k < max_steps; ++k) {
    stepper.run(1);
    const double d = overlap(s), t = s.time;
    if (d > 0) {
      if (!touched) rec.start = t_prev + (t - t_prev) * (-d_prev) / (d - d_prev);
      touched = true;
      ++rec.steps_in_contact;
      rec.max_overlap = std::max(rec.max_overlap, d);
      rec.max_force = std::max(rec.max_force, normal_force(s));
    } else if (touched) {
      if (after == 0) rec.end = t_prev + (t - t_prev) * d_prev / (d_prev - d);
      if (++after > 2) {
        rec.completed = true;
        return rec;
      }
    }
    d_prev = d;
    t_prev = t;
  }
  return rec;
}

}  // namespace gs::validation
