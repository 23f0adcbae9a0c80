#include "dem/walls/wall_motion.hpp"

#include <algorithm>

namespace gs::dem {

void advance_wall(Wall& w, Real t, Real dt) {
  if (const auto* servo = std::get_if<ServoLaw>(&w.normal_law)) {
    (void)servo;
    w.y += w.velocity_y * dt;
  } else if (is_prescribed(w.normal_law)) {
    const Real y_new = prescribed_position(w.normal_law, t + dt, w.y);
    w.velocity_y = (y_new - w.y) / dt;
    w.y = y_new;
  } else {
    w.velocity_y = 0;  // a stopped wall must not keep its last velocity in the contact damping
  }
  if (is_prescribed(w.tangential_law)) {
    const Real x_new = prescribed_position(w.tangential_law, t + dt, w.x);
    w.velocity_x = (x_new - w.x) / dt;
    w.x = x_new;
  } else {
    w.velocity_x = 0;
  }
}

void update_servo(Wall& w, int side, const PeriodicBox& box, Real dt) {
  auto* servo = std::get_if<ServoLaw>(&w.normal_law);
  if (!servo) return;
  Real v_in;
  if (w.contacts == 0) {
    v_in = servo->max_speed;  // free approach until the wall meets the sample
  } else {
    const Real error =
        (servo->target_stress - wall_normal_stress(w, side, box)) / servo->target_stress;
    const Real command = servo->gain_p * error + servo->gain_i * servo->integral;
    const Real clamped = std::clamp(command, -1.0, 1.0);
    if (clamped == command) servo->integral += error * dt;  // anti-windup: frozen while saturated
    v_in = servo->max_speed * clamped;
  }
  w.velocity_y = inward_normal_y(side) * v_in;
}

}  // namespace gs::dem
