#include "protocols/packing.hpp"

#include "dem/neighbor/spatial_order.hpp"

namespace gs::protocols {

PackingResult generate_packing(const PackingParams& p) {
  PackingResult out;
  dem::DemState& s = out.state;
  s.material = p.material;
  s.settings = p.settings;
  s.box = dem::PeriodicBox(p.lx, p.lz);
  s.walls[0].y = 0;
  s.walls[1].y = p.height;
  dem::RandomPackingSpec spec;
  spec.count = p.count;
  spec.radius_small = p.radius_small;
  spec.radius_large = p.radius_large;
  spec.mass_fraction_small = p.mass_fraction_small;
  spec.seed = p.seed;
  spec.y_low = 0;
  spec.y_high = p.height;
  out.report = dem::insert_random_packing(s, spec);
  // Slots in cell order (layers in y): neighbours in space are then neighbours in memory, which
  // the stepper's pair pass reads about 10 % faster on the dense bench scene; compaction shrinks
  // the sample roughly affinely, so the layering survives it. Ids keep the insertion order.
  dem::sort_beads_by_cell(s);
  return out;
}

}  // namespace gs::protocols
