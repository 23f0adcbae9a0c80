#pragma once
// How a wall moves along one axis. Prescribed laws are exact functions of time (no accumulated
// drift); the stress servo is a feedback law whose state lives in the wall.

#include <variant>
#include <vector>

#include "core/types.hpp"

namespace gs::dem {

/// The wall does not move.
struct FixedLaw {};

/// x(t) = start + velocity (t - t0).
struct ConstantVelocityLaw {
  Real start = 0, velocity = 0, t0 = 0;  // [m], [m/s], [s]
};

/// Piecewise-linear position through (times[k], positions[k]); held constant outside.
struct RampLaw {
  std::vector<Real> times;      ///< strictly increasing [s]
  std::vector<Real> positions;  ///< [m]
};

/// x(t) = base + amplitude sin(omega (t - t0) + phase): the AC drive and the perturbation.
struct SineLaw {
  Real base = 0, amplitude = 0, omega = 0, t0 = 0, phase = 0;  // [m], [m], [rad/s], [s], [rad]
};

/// The paper's quasi-static cycle: move at `velocity` for leg_time, back for 2 leg_time, forward
/// again for leg_time, then rest at the start position. Displacement peaks at +-velocity*leg_time.
struct TriangleLaw {
  Real start = 0, velocity = 0, leg_time = 0, t0 = 0;  // [m], [m/s] (signed), [s], [s]
};

/// Stress servo along the wall normal (only for the y motion).
///
/// Controller: with the stress the beads exert on the wall sigma (compressive positive), the
/// target sigma_t and the relative error e = (sigma_t - sigma) / sigma_t, the wall moves into the
/// sample at
///     v_in = v_max clamp(kp e + ki integral(e dt), -1, 1)
/// while it touches at least one bead, and at v_max while it touches none (free approach).
/// Working on the relative error makes one gain serve every confining stress while the sample is
/// loose (e ~ 1: the wall moves at kp v_max). Near the target the loop has the time constant
/// tau = l_y sigma_t / (M v_max kp) for a sample of height l_y and modulus M; it must stay above
/// the wave transit time l_y / c, or the wall and the sample's first mode feed each other.
/// The integral is frozen while the command saturates (anti-windup). The velocity computed from
/// the stress at time t moves the wall over [t, t + dt].
struct ServoLaw {
  Real target_stress = 0;  ///< sigma_t [Pa], > 0
  Real max_speed = 6.0;    ///< v_max [m/s]
  Real gain_p = 0.02;      ///< kp [-]
  Real gain_i = 0.0;       ///< ki [1/s]
  // Controller state (part of the dynamical state, checkpointed).
  Real integral = 0;  ///< integral of e dt [s]
};

using MotionLaw =
    std::variant<FixedLaw, ConstantVelocityLaw, RampLaw, SineLaw, TriangleLaw, ServoLaw>;

/// Position at time t of a prescribed law (FixedLaw and ServoLaw return `current`).
Real prescribed_position(const MotionLaw& law, Real t, Real current);

/// True for the laws whose position is a function of time.
inline bool is_prescribed(const MotionLaw& law) {
  return !std::holds_alternative<FixedLaw>(law) && !std::holds_alternative<ServoLaw>(law);
}

}  // namespace gs::dem
