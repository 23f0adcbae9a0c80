#include "dem/walls/wall_motion.hpp"

#include <algorithm>

namespace gs::dem {

void advance_wall(Wall& w, Real t, Real dt) {
  if (is_servo(w.normal_law)) {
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

namespace {

void update_period_servo(Wall& w, PeriodServoLaw& servo, int side, const PeriodicBox& box,
                         Real dt) {
  const Real stress = wall_normal_stress(w, side, box);
  const std::size_t slot = std::size_t(servo.next);
  const auto size = std::int64_t(servo.history.size());
  if (servo.filled == size) servo.sum -= servo.history[slot];
  servo.history[slot] = stress;
  servo.sum += stress;
  servo.filled = std::min(servo.filled + 1, size);
  if (++servo.next == size) {
    servo.next = 0;
    // Summed afresh once a period, so that the running sum's rounding never accumulates.
    Real exact = 0;
    for (Real s : servo.history) exact += s;
    servo.sum = exact;
  }
  const Real error = servo.target_stress - servo.mean_stress();
  servo.integral += error * dt;
  // No free approach at v_max when the wall touches nothing: under a strong drive the sample
  // leaves a wall for part of each period, and only the period mean says whether it is confined.
  const Real period = servo.period_steps * dt;
  const Real command = servo.compliance * (servo.gain_p * error / period +
                                           servo.gain_i * servo.integral / (period * period));
  w.velocity_y = inward_normal_y(side) * std::clamp(command, -servo.max_speed, servo.max_speed);
}

}  // namespace

void update_servo(Wall& w, int side, const PeriodicBox& box, Real dt) {
  if (auto* period_servo = std::get_if<PeriodServoLaw>(&w.normal_law)) {
    update_period_servo(w, *period_servo, side, box, dt);
    return;
  }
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
