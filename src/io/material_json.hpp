#pragma once
// The bead material as JSON, for scenes and workflows alike: one set of keys, one set of valid
// ranges.

#include "dem/material.hpp"
#include "io/json_reader.hpp"

namespace gs::io {

/// Reads `youngs_modulus` (> 0 Pa), `poisson_ratio` (in (-1, 0.5)), `density` (> 0 kg/m^3),
/// `friction` and `rolling_friction` (>= 0), the collision damping as `restitution` e in (0, 1]
/// or as the paper's loss coefficient |beta| in [0, 1) (`loss_coefficient`, or its older name
/// `damping_beta`; only one of the three), and `air_damping` (>= 0 kg/s). Absent keys keep the
/// value in `m`; an unknown key or a value out of range fails naming the field.
void parse_material(JsonReader& r, dem::Material& m);

}  // namespace gs::io
