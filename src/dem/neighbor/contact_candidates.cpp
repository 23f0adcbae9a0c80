#include "dem/neighbor/contact_candidates.hpp"

#include <oneapi/tbb/parallel_for.h>

#include <algorithm>
#include <bit>
#include <cstdint>

#include "dem/contact/mixing.hpp"

namespace gs::dem {

namespace {
constexpr std::size_t kBlock = 256;  // beads per task; fixed, so the output never depends on it

bool same_bits(Real a, Real b) {
  return std::bit_cast<std::uint64_t>(a) == std::bit_cast<std::uint64_t>(b);
}

}  // namespace

void code_pair_constants(CandidateLanes& l, std::size_t candidates) {
  PairTable& table = l.pair_table;
  table = PairTable{};
  l.coded = false;
  const auto matches = [&](std::size_t code, std::size_t t) {
    return same_bits(table.radius_sum[code], l.radius_sum[t]) &&
           same_bits(table.normal[code], l.normal[t]) &&
           same_bits(table.damping[code], l.damping[t]) &&
           same_bits(table.rolling_lever[code], l.rolling_lever[t]);
  };
  std::size_t kinds = 0, last = 0;  // codes 1..kinds are in use; last: the previous candidate's
  for (std::size_t t = 0; t < candidates; ++t) {
    std::size_t code = last;
    if (code == 0 || !matches(code, t)) {
      code = 1;
      while (code <= kinds && !matches(code, t)) ++code;
      if (code > kinds) {
        if (code == PairTable::kEntries) {
          std::fill(l.pair_code.begin(), l.pair_code.end(), std::uint8_t(0));
          table = PairTable{};
          return;
        }
        kinds = code;
        table.radius_sum[code] = l.radius_sum[t];
        table.normal[code] = l.normal[t];
        table.damping[code] = l.damping[t];
        table.rolling_lever[code] = l.rolling_lever[t];
      }
    }
    l.pair_code[t] = std::uint8_t(code);
    last = code;
  }
  l.coded = true;
}

void build_contact_candidates(const DemState& s, const ContactConstants& c,
                              ContactCandidates& out) {
  const Particles& p = s.particles;
  const PairContacts& pairs = s.pairs;
  const std::size_t n = p.size();
  const Real margin = s.settings.contact_margin();
  const std::size_t blocks = (n + kBlock - 1) / kBlock;
  std::vector<std::vector<Index>> block_pairs(blocks);
  std::vector<Index> count(n, 0);
  tbb::parallel_for(std::size_t(0), blocks, [&](std::size_t b) {
    const std::size_t end = std::min(n, (b + 1) * kBlock);
    for (std::size_t i = b * kBlock; i < end; ++i) {
      for (Index k = pairs.first_of[i]; k < pairs.first_of[i + 1]; ++k) {
        const Index j = pairs.j[k];
        const Real reach = p.radius[i] + p.radius[j] + margin;
        if (s.box.minimum_image(p.position[i] - p.position[j]).squaredNorm() < reach * reach) {
          block_pairs[b].push_back(k);
          ++count[i];
        }
      }
    }
  });
  out.pair.clear();
  for (const auto& b : block_pairs) out.pair.insert(out.pair.end(), b.begin(), b.end());
  const std::size_t m = out.pair.size();
  out.first_of.assign(n + 1, 0);
  for (std::size_t i = 0; i < n; ++i) out.first_of[i + 1] = out.first_of[i] + count[i];
  out.j.resize(m);
  CandidateLanes& l = out.lanes;
  l.resize_for_fill(m);
  l.box_x = s.box.lx();
  l.box_z = s.box.lz();
  const std::size_t padded = l.padded_size();
  tbb::parallel_for(std::size_t(0), m, [&](std::size_t t) {
    const Index k = out.pair[t];
    const Index i = pairs.i[k], j = pairs.j[k];
    out.j[t] = j;
    const PeriodicBox::Image image = s.box.image_of(p.position[i] - p.position[j]);
    const ContactCoefficients cc =
        pair_coefficients(c, p.radius[i], p.radius[j], p.mass[i], p.mass[j]);
    l.i[t] = i;
    l.j[t] = j;
    l.image_x[t] = image.x;
    l.image_z[t] = image.z;
    l.radius_sum[t] = cc.radius_sum;
    l.normal[t] = cc.normal;
    l.damping[t] = cc.damping;
    l.rolling_lever[t] = cc.rolling_lever;
    const Vec3& xi = pairs.tangential_displacement[k];
    l.xi_x[t] = xi.x();
    l.xi_y[t] = xi.y();
    l.xi_z[t] = xi.z();
    l.status[t] = pairs.status[k];
  });
  code_pair_constants(l, m);
  out.as_j_start.assign(n + 1, 0);
  for (Index j : out.j) ++out.as_j_start[j + 1];
  for (std::size_t q = 0; q < n; ++q) out.as_j_start[q + 1] += out.as_j_start[q];
  out.as_j.resize(m);
  std::vector<Index> fill(out.as_j_start.begin(), out.as_j_start.end() - 1);
  for (std::size_t t = 0; t < m; ++t) out.as_j[fill[out.j[t]]++] = Index(t);
  l.j_slot.resize(padded);
  for (std::size_t e = 0; e < m; ++e) l.j_slot[out.as_j[e]] = Index(e);
  for (std::size_t t = m; t < padded; ++t) l.j_slot[t] = Index(t);
}

}  // namespace gs::dem
