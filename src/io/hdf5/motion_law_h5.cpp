#include "io/hdf5/motion_law_h5.hpp"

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
  h5::fail_plain(g.where(), msg("motion law type \"", type,
                                "\" is unknown; expected fixed, constant_velocity, ramp, sine, "
                                "triangle or servo"));
}

}  // namespace gs::io
