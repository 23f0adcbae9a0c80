#include "io/hdf5/motion_law_h5.hpp"

#include <cmath>

#include "core/error.hpp"

namespace gs::io {

using namespace gs::dem;

namespace {

struct LawWriter {
  const h5::Group& g;
  void operator()(const FixedLaw&) const { h5::write_attribute(g, "type", "fixed"); }
  void operator()(const ConstantVelocityLaw& c) const {
    h5::write_attribute(g, "type", "constant_velocity");
    h5::write_attribute(g, "start", c.start);
    h5::write_attribute(g, "velocity", c.velocity);
    h5::write_attribute(g, "t0", c.t0);
  }
  void operator()(const RampLaw& r) const {
    h5::write_attribute(g, "type", "ramp");
    h5::write_array<double>(g, "times", r.times);
    h5::write_array<double>(g, "positions", r.positions);
  }
  void operator()(const SineLaw& s) const {
    h5::write_attribute(g, "type", "sine");
    h5::write_attribute(g, "base", s.base);
    h5::write_attribute(g, "amplitude", s.amplitude);
    h5::write_attribute(g, "omega", s.omega);
    h5::write_attribute(g, "t0", s.t0);
    h5::write_attribute(g, "phase", s.phase);
  }
  void operator()(const TriangleLaw& t) const {
    h5::write_attribute(g, "type", "triangle");
    h5::write_attribute(g, "start", t.start);
    h5::write_attribute(g, "velocity", t.velocity);
    h5::write_attribute(g, "leg_time", t.leg_time);
    h5::write_attribute(g, "t0", t.t0);
  }
  void operator()(const ServoLaw& s) const {
    h5::write_attribute(g, "type", "servo");
    h5::write_attribute(g, "target_stress", s.target_stress);
    h5::write_attribute(g, "max_speed", s.max_speed);
    h5::write_attribute(g, "gain_p", s.gain_p);
    h5::write_attribute(g, "gain_i", s.gain_i);
    h5::write_attribute(g, "integral", s.integral);
  }
  void operator()(const PeriodServoLaw& s) const {
    h5::write_attribute(g, "type", "period_servo");
    h5::write_attribute(g, "target_stress", s.target_stress);
    h5::write_attribute(g, "compliance", s.compliance);
    h5::write_attribute(g, "gain_p", s.gain_p);
    h5::write_attribute(g, "gain_i", s.gain_i);
    h5::write_attribute(g, "max_speed", s.max_speed);
    h5::write_attribute(g, "period_steps", s.period_steps);
    h5::write_array<double>(g, "history", s.history);
    h5::write_attribute(g, "filled", s.filled);
    h5::write_attribute(g, "next", s.next);
    h5::write_attribute(g, "sum", s.sum);
    h5::write_attribute(g, "integral", s.integral);
  }
};

}  // namespace

void write_motion_law(const h5::Group& parent, const std::string& name, const MotionLaw& law) {
  const h5::Group g = parent.create_group(name);
  std::visit(LawWriter{g}, law);
}

MotionLaw read_motion_law(const h5::Group& parent, const std::string& name) {
  const h5::Group g = parent.open_group(name);
  const std::string type = h5::read_string_attribute(g, "type");
  auto number = [&](const char* key) { return h5::read_double_attribute(g, key); };
  if (type == "fixed") return FixedLaw{};
  if (type == "constant_velocity")
    return ConstantVelocityLaw{number("start"), number("velocity"), number("t0")};
  if (type == "ramp") {
    RampLaw ramp;
    ramp.times = h5::read_array<double>(g, "times");
    ramp.positions = h5::read_array<double>(g, "positions", ramp.times.size());
    return ramp;
  }
  if (type == "sine")
    return SineLaw{number("base"), number("amplitude"), number("omega"), number("t0"),
                   number("phase")};
  if (type == "triangle")
    return TriangleLaw{number("start"), number("velocity"), number("leg_time"), number("t0")};
  if (type == "servo") {
    ServoLaw servo;
    servo.target_stress = number("target_stress");
    servo.max_speed = number("max_speed");
    servo.gain_p = number("gain_p");
    servo.gain_i = number("gain_i");
    servo.integral = number("integral");
    return servo;
  }
  if (type == "period_servo") {
    PeriodServoLaw servo;
    servo.target_stress = number("target_stress");
    servo.compliance = number("compliance");
    servo.gain_p = number("gain_p");
    servo.gain_i = number("gain_i");
    servo.max_speed = number("max_speed");
    servo.period_steps = number("period_steps");
    if (!(servo.period_steps >= 1 && servo.period_steps < 1e12))
      h5::fail_plain(g.where(), msg("period servo: period_steps = ", servo.period_steps,
                                    ", expected a drive period of at least one step"));
    const auto size = std::int64_t(std::floor(servo.period_steps)) + 1;
    servo.history = h5::read_array<double>(g, "history", std::size_t(size));
    servo.filled = h5::read_int_attribute(g, "filled");
    servo.next = h5::read_int_attribute(g, "next");
    servo.sum = number("sum");
    servo.integral = number("integral");
    if (servo.filled < 0 || servo.filled > size || servo.next < 0 || servo.next >= size)
      h5::fail_plain(g.where(),
                     msg("period servo state: filled ", servo.filled, ", next ", servo.next,
                         ": expected 0 <= next < ", size, " and 0 <= filled <= ", size));
    return servo;
  }
  h5::fail_plain(g.where(), msg("motion law type \"", type,
                                "\" is unknown; expected fixed, constant_velocity, ramp, sine, "
                                "triangle, servo or period_servo"));
}

}  // namespace gs::io
