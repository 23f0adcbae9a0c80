#include "io/hdf5/motion_law_h5.hpp"

#include <cmath>
#include <iterator>
#include <stdexcept>
#include <variant>

#include "core/error.hpp"
#include "core/field_list.hpp"

namespace gs::io {

using namespace gs::dem;

namespace {

// Each law's stored members, in the variant's order; the group's attribute "type" names the
// alternative (the scene format's names).
template <class F>
void fields(const FixedLaw&, F&&) {}
GS_DESCRIBE(ConstantVelocityLaw, start, velocity, t0)
GS_DESCRIBE(RampLaw, times, positions)
GS_DESCRIBE(SineLaw, base, amplitude, omega, t0, phase)
GS_DESCRIBE(TriangleLaw, start, velocity, leg_time, t0)
GS_DESCRIBE(ServoLaw, target_stress, max_speed, gain_p, gain_i, integral)
GS_DESCRIBE(PeriodServoLaw, target_stress, compliance, gain_p, gain_i, max_speed, period_steps,
            history, filled, next, sum, integral)

constexpr const char* kLawTypes[] = {"fixed", "constant_velocity", "ramp", "sine", "triangle",
                                     "servo", "period_servo"};
static_assert(std::size(kLawTypes) == std::variant_size_v<MotionLaw>);

/// Scalars as attributes, breakpoints and rings as datasets.
struct MemberWriter {
  const h5::Group& g;
  void operator()(const char* key, Real v) const { h5::write_attribute(g, key, v); }
  void operator()(const char* key, std::int64_t v) const { h5::write_attribute(g, key, v); }
  void operator()(const char* key, const std::vector<Real>& v) const {
    h5::write_array<double>(g, key, v);
  }
};

struct MemberReader {
  const h5::Group& g;
  void operator()(const char* key, Real& v) const { v = h5::read_double_attribute(g, key); }
  void operator()(const char* key, std::int64_t& v) const { v = h5::read_int_attribute(g, key); }
  void operator()(const char* key, std::vector<Real>& v) const {
    v = h5::read_array<double>(g, key);
  }
};

/// The stored state must be one the law's step can use: matching breakpoints, a ring of
/// floor(period_steps) + 1 entries with its cursors inside it. A law of parameters only has
/// nothing to check.
template <class Law>
void check(const h5::Group&, const Law&) {}
void check(const h5::Group& g, const RampLaw& ramp) {
  if (ramp.positions.size() != ramp.times.size())
    h5::fail_plain(g.where(), msg("ramp: ", ramp.positions.size(), " positions for ",
                                  ramp.times.size(), " times, expected one per time"));
}
void check(const h5::Group& g, const PeriodServoLaw& servo) {
  if (!(servo.period_steps >= 1 && servo.period_steps < 1e12))
    h5::fail_plain(g.where(), msg("period servo: period_steps = ", servo.period_steps,
                                  ", expected a drive period of at least one step"));
  const auto size = std::int64_t(std::floor(servo.period_steps)) + 1;
  if (std::int64_t(servo.history.size()) != size)
    h5::fail_plain(g.where(), msg("period servo: history holds ", servo.history.size(),
                                  " stresses, expected floor(period_steps) + 1 = ", size));
  if (servo.filled < 0 || servo.filled > size || servo.next < 0 || servo.next >= size)
    h5::fail_plain(g.where(),
                   msg("period servo state: filled ", servo.filled, ", next ", servo.next,
                       ": expected 0 <= next < ", size, " and 0 <= filled <= ", size));
}

template <std::size_t I = 0>
MotionLaw read_alternative(const h5::Group& g, std::size_t index) {
  if constexpr (I < std::variant_size_v<MotionLaw>) {
    if (index != I) return read_alternative<I + 1>(g, index);
    std::variant_alternative_t<I, MotionLaw> law;
    fields(law, MemberReader{g});
    check(g, law);
    return law;
  } else {
    throw std::logic_error("read_alternative: index past the motion-law variant");
  }
}

}  // namespace

void write_motion_law(const h5::Group& parent, const std::string& name, const MotionLaw& law) {
  const h5::Group g = parent.create_group(name);
  h5::write_attribute(g, "type", kLawTypes[law.index()]);
  std::visit([&g](const auto& l) { fields(l, MemberWriter{g}); }, law);
}

MotionLaw read_motion_law(const h5::Group& parent, const std::string& name) {
  const h5::Group g = parent.open_group(name);
  const std::string type = h5::read_string_attribute(g, "type");
  for (std::size_t k = 0; k < std::size(kLawTypes); ++k)
    if (type == kLawTypes[k]) return read_alternative(g, k);
  std::string known = kLawTypes[0];
  for (std::size_t k = 1; k < std::size(kLawTypes); ++k)
    known += (k + 1 < std::size(kLawTypes) ? ", " : " or ") + std::string(kLawTypes[k]);
  h5::fail_plain(g.where(), msg("motion law type \"", type, "\" is unknown; expected ", known));
}

}  // namespace gs::io
