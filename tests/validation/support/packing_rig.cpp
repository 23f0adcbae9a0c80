#include "packing_rig.hpp"

#include <algorithm>

#include "dem/build/random_packing.hpp"
#include "dem/stepper.hpp"

namespace gs::validation {

dem::DemState compressed_packing(const PackingRecipe& recipe, int threads) {
  dem::DemState s;
  s.settings.dt = recipe.dt;
  s.box = dem::PeriodicBox(recipe.lx, recipe.lz);
  s.walls[dem::bottom].y = 0;
  s.walls[dem::top].y = recipe.insert_height;
  dem::ServoLaw servo;
  servo.target_stress = recipe.target_stress;
  servo.max_speed = recipe.max_speed;
  servo.gain_p = recipe.gain_p;
  s.walls[dem::top].normal_law = servo;

  dem::RandomPackingSpec spec;
  spec.count = recipe.count;
  spec.seed = recipe.seed;
  spec.y_low = 0;
  spec.y_high = recipe.insert_height;
  dem::insert_random_packing(s, spec);

  const dem::Material paper = s.material;
  s.material.restitution = 0.3;   // strong collision damping: the packing settles quickly
  s.material.air_damping = 1e-5;  // [kg/s], ~35 /s on a 0.3 mm bead
  dem::Stepper stepper(s, threads);
  stepper.run(recipe.compression_steps);
  s.material = paper;
  return s;
}

double max_speed(const dem::DemState& s) {
  double v = 0;
  for (const Vec3& u : s.particles.velocity) v = std::max(v, u.norm());
  return v;
}

}  // namespace gs::validation
