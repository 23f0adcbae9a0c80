#include "io/material_json.hpp"

#include "core/error.hpp"

namespace gs::io {

void parse_material(JsonReader& r, dem::Material& m) {
  m.youngs_modulus = r.positive_number("youngs_modulus", m.youngs_modulus);
  m.poisson_ratio = r.number("poisson_ratio", m.poisson_ratio, -1.0, 0.5);
  if (!(m.poisson_ratio > -1 && m.poisson_ratio < 0.5))
    r.fail(
        "poisson_ratio", msg(m.poisson_ratio),
        "a value in (-1, 0.5): outside it a bulk or shear modulus would be negative or infinite");
  m.density = r.positive_number("density", m.density);
  m.friction = r.number("friction", m.friction, 0.0);
  m.rolling_friction = r.number("rolling_friction", m.rolling_friction, 0.0);
  const char* damping_keys[] = {"restitution", "loss_coefficient", "damping_beta"};
  int given = 0;
  for (const char* key : damping_keys) given += r.has(key);
  if (given > 1)
    r.fail(r.has("damping_beta") ? "damping_beta" : "loss_coefficient",
           "more than one of restitution, loss_coefficient and damping_beta",
           "one of them (they are forms of the same collision damping)");
  m.restitution = r.number("restitution", m.restitution, 0.0, 1.0);
  if (!(m.restitution > 0))
    r.fail("restitution", msg(m.restitution), "a restitution coefficient in (0, 1]");
  for (const char* key : {"loss_coefficient", "damping_beta"}) {
    if (!r.has(key)) continue;
    const Real beta = r.number(key, 0.0163, 0.0, 1.0);
    if (!(beta < 1)) r.fail(key, msg(beta), "|beta| in [0, 1)");
    m.restitution = dem::restitution_from_beta(beta);
  }
  m.air_damping = r.number("air_damping", m.air_damping, 0.0);
  r.finish();
}

}  // namespace gs::io
