#pragma once
// Which contact terms a specialisation of the force loop contains (contact_model.hpp): a term
// that is off is compiled out, so it costs nothing in the hot loop.

namespace gs::dem {

template <bool Friction, bool Rolling, bool Damping>
struct ContactModel {
  static constexpr bool has_friction = Friction;  ///< tangential spring + history (mu_s > 0)
  static constexpr bool has_rolling = Rolling;    ///< CDT rolling resistance (mu_r > 0)
  static constexpr bool has_damping = Damping;    ///< collision damping (e < 1)
};

}  // namespace gs::dem
