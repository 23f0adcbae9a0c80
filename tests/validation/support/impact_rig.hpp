#pragma once
// Set-ups for single impacts (two spheres, or a sphere on the bottom wall) and a recorder that
// follows one contact step by step.
//
// Walls are made of the bead material (src/dem/walls/wall.hpp): a bead-wall contact has the same
// effective modulus Y* = Y / (2 (1 - nu^2)) as two beads, with R* = R and m* = m of the bead. The
// closed forms of the tests use these values, not those of a rigid wall.

#include <cstdint>
#include <functional>

#include "dem/state/dem_state.hpp"
#include "dem/stepper.hpp"

namespace gs::validation {

struct Sphere {
  double radius = 0;   ///< [m]
  double density = 0;  ///< [kg/m^3]
  Vec3 velocity = Vec3::Zero();
  Vec3 spin = Vec3::Zero();
};

/// Y* of two bodies of one material [Pa], computed here from its definition.
double effective_youngs_same_material(double youngs, double poisson);
double sphere_mass(double radius, double density);
double sphere_inertia(double radius, double density);  ///< 2/5 m r^2

/// Sphere a at the left of sphere b on a line along x through the box centre, surfaces `gap`
/// apart; walls far away; box and skin scaled to the spheres.
dem::DemState pair_along_x(const dem::Material& material, const Sphere& a, const Sphere& b,
                           double gap, double dt);

/// One sphere whose lowest point is `gap` above the bottom wall (y = 0); top wall far away.
dem::DemState sphere_above_floor(const dem::Material& material, const Sphere& s, double gap,
                                 double dt);

/// Overlap of beads 0 and 1 [m] (minimum image).
double pair_overlap(const dem::DemState& s);
/// Overlap of bead 0 with the bottom wall [m].
double floor_overlap(const dem::DemState& s);

struct ContactRecord {
  double start = 0, end = 0;  ///< overlap zero crossings, interpolated between steps [s]
  double max_overlap = 0;     ///< [m]
  double max_force = 0;       ///< max of the sampled normal force [N]
  std::int64_t steps_in_contact = 0;
  bool completed = false;  ///< the contact opened again within the step budget
  double duration() const { return end - start; }
};

/// Steps until one contact has opened again (plus two steps), sampling overlap(state) and
/// normal_force(state) after every step; the state must start before the contact.
ContactRecord follow_contact(dem::Stepper& stepper,
                             const std::function<double(const dem::DemState&)>& overlap,
                             const std::function<double(const dem::DemState&)>& normal_force,
                             std::int64_t max_steps);

}  // namespace gs::validation
