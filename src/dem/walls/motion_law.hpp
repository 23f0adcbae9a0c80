#pragma once
// How a wall moves along one axis. Prescribed laws are exact functions of time (no accumulated
// drift); the stress servo is a feedback law whose state lives in the wall.

#include <cstdint>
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

/// Stress servo on the drive-period mean of the wall stress, for a wall facing an AC drive.
///
/// The wall must hold the static confining stress while the drive compacts the sample, yet must
/// not move at the drive frequency, where a moving wall would absorb the waves (a servo that reads
/// the instantaneous stress is a dashpot of impedance sigma_t / (kp v_max) at every frequency).
/// This law reads only the mean stress over the last drive period T, a boxcar of T / dt steps
/// (the oldest of the floor(T / dt) + 1 stored values weighted by the fractional part), whose
/// transfer function sin(pi w/omega) / (pi w/omega) vanishes at the drive frequency omega and at
/// all its harmonics: at omega the wall is clamped, whatever the gains.
/// With e = sigma_t - mean (compressive positive, [Pa]) and the sample's compliance
/// C = l_y / M [m/Pa] (an estimate of the P-wave modulus M; the affine one is an upper bound, so
/// the loop is at most as fast as designed), the wall moves into the sample at
///     v_in = clamp(C (gain_p e / T + gain_i integral(e dt) / T^2), -v_max, v_max),
/// i.e. it corrects a fraction gain_p of the stress error per drive period. A continuous-time
/// model of the loop (sample as a spring, boxcar feedback) is stable for gain_p up to about 2;
/// the integral removes the lag behind a steadily compacting sample. Unlike ServoLaw there is no
/// free approach at v_max while the wall touches nothing: a strong drive lifts the sample off the
/// wall for part of each period, and slamming in at v_max then would be a large disturbance.
struct PeriodServoLaw {
  Real target_stress = 0;  ///< sigma_t [Pa], > 0
  Real compliance = 0;     ///< C = l_y / M [m/Pa], > 0
  Real gain_p = 1.0;       ///< fraction of the error corrected per period [-]
  Real gain_i = 0.2;       ///< integral gain per period^2 [-]
  Real max_speed = 6.0;    ///< v_max [m/s]
  Real period_steps = 1;   ///< T / dt, the drive period in steps (>= 1)
  // Controller state (part of the dynamical state, checkpointed).
  std::vector<Real> history;  ///< the last floor(period_steps) + 1 wall stresses, a ring [Pa]
  std::int64_t filled = 0;    ///< entries of `history` written so far (saturates at its size)
  std::int64_t next = 0;      ///< ring position of the next entry (the oldest once full)
  Real sum = 0;               ///< sum of the valid entries [Pa]
  Real integral = 0;          ///< integral of e dt [Pa s]

  /// The mean over the last period (over the entries so far while the ring fills).
  Real mean_stress() const;
  /// Starts a new averaging window of `steps` (T / dt) steps whose entries all hold `stress`, so
  /// that the mean is continuous across a change of drive frequency.
  void restart_window(Real steps, Real stress);
};

using MotionLaw = std::variant<FixedLaw, ConstantVelocityLaw, RampLaw, SineLaw, TriangleLaw,
                               ServoLaw, PeriodServoLaw>;

/// Position at time t of a prescribed law (FixedLaw and ServoLaw return `current`).
Real prescribed_position(const MotionLaw& law, Real t, Real current);

/// True for the stress-controlled laws (their velocity is chosen from the wall stress).
inline bool is_servo(const MotionLaw& law) {
  return std::holds_alternative<ServoLaw>(law) || std::holds_alternative<PeriodServoLaw>(law);
}

/// True for the laws whose position is a function of time.
inline bool is_prescribed(const MotionLaw& law) {
  return !std::holds_alternative<FixedLaw>(law) && !is_servo(law);
}

}  // namespace gs::dem
