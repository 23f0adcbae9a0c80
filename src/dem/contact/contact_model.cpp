#include "dem/contact/contact_model.hpp"

namespace gs::dem {

namespace {
template <bool F, bool R>
ModelVariant with_damping(bool damping) {
  if (damping) return ContactModel<F, R, true>{};
  return ContactModel<F, R, false>{};
}
}  // namespace

ModelVariant select_model(const ContactConstants& c) {
  const bool friction = c.friction > 0, rolling = c.rolling_friction > 0;
  const bool damping = c.damping_factor > 0;
  if (friction && rolling) return with_damping<true, true>(damping);
  if (friction) return with_damping<true, false>(damping);
  if (rolling) return with_damping<false, true>(damping);
  return with_damping<false, false>(damping);
}

}  // namespace gs::dem
