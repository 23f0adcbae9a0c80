#include "dem/observe/pass_footprint.hpp"

#include <algorithm>

#include "dem/stepper.hpp"

namespace gs::dem {

PassFootprint pass_footprint(const Stepper& stepper) {
  const DemState& s = stepper.state();
  const CandidateLanes& lanes = stepper.candidates().lanes;
  const JSideLayout& j = stepper.j_side_layout();
  const ISideLayout& i = stepper.i_side_layout();
  const std::size_t beads = s.particles.size(), padded = lanes.padded_size();
  const bool friction = s.material.friction > 0;  // as select_model compiles the history in
  PassFootprint f;
  f.beads = beads * (sizeof(PairBead) + 2 * sizeof(Index));
  const bool coded = lanes.coded && stepper.pair_tables();
  const std::size_t constants = coded ? sizeof(std::uint8_t) : 4 * sizeof(Real);
  f.candidates =
      padded * (2 * sizeof(Index) + 2 * sizeof(std::int8_t) + constants +
                (friction ? 3 * sizeof(Real) : 0) + sizeof(ContactStatus) + sizeof(Index));
  const std::size_t runs = std::max<std::size_t>(1, j.split.size() - 1);
  std::size_t records = j.ring_size > 0 ? runs * j.ring_size + j.far_records() : padded;
  for (std::size_t ring : i.ring_size) records += ring;
  if (i.ring_size.empty() || *std::min_element(i.ring_size.begin(), i.ring_size.end()) == 0)
    records += padded;
  f.results = records * sizeof(SideResult);
  return f;
}

}  // namespace gs::dem
