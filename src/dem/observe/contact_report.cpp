#include "dem/observe/contact_report.hpp"

#include <cmath>

#include "core/error.hpp"
#include "dem/walls/wall_motion.hpp"

namespace gs::dem {

namespace {

ContactReportRow split(Index i, const Vec3& force, const Vec3& n, Real overlap, const Vec3& xi,
                       ContactStatus status) {
  ContactReportRow row;
  row.i = i;
  row.overlap = overlap;
  row.normal_force = force.dot(n) * n;
  row.tangential_force = force - row.normal_force;
  row.xi = xi;
  row.slipping = status == ContactStatus::slipping;
  return row;
}

}  // namespace

std::vector<ContactReportRow> contact_report(const DemState& s, const ContactCandidates& cand,
                                             const ContactRecord& record) {
  GS_ASSERT(record.valid, "contact_report needs a recorded force evaluation");
  const Particles& p = s.particles;
  const CandidateLanes& lanes = cand.lanes;
  std::vector<ContactReportRow> rows;
  for (std::size_t t = 0; t < cand.size(); ++t) {
    if (lanes.status[t] == ContactStatus::open) continue;
    const Index i = lanes.i[t], j = lanes.j[t];
    // The same separation as the pair kernel: x_i - x_j plus j's periodic image offset.
    const Vec3 d = p.position[i] - p.position[j] + Vec3(lanes.offset_x(t), 0.0, lanes.offset_z(t));
    const Real distance = d.norm();
    const SideResult& r = lanes.i_side[t];
    ContactReportRow row = split(i, Vec3(r.force[0], r.force[1], r.force[2]), d / distance,
                                 lanes.radius_sum[t] - distance,
                                 s.pairs.tangential_displacement[cand.pair[t]], lanes.status[t]);
    row.j = j;
    // j's record holds the torque on j negated (contacts.hpp, SideResult).
    const SideResult& rj = lanes.j_side[lanes.j_slot[t]];
    row.torque_i = Vec3(r.torque[0], r.torque[1], r.torque[2]);
    row.torque_j = -Vec3(rj.torque[0], rj.torque[1], rj.torque[2]);
    rows.push_back(row);
  }
  for (int side = 0; side < 2; ++side) {
    const Vec3 n(0, inward_normal_y(side), 0);
    for (std::size_t k = 0; k < p.size(); ++k) {
      const ContactStatus status = s.wall_contacts.status[side][k];
      if (status == ContactStatus::open) continue;
      const Real overlap = p.radius[k] - n.y() * (p.position[k].y() - s.walls[side].y);
      ContactReportRow row = split(Index(k), record.wall_force[side][k], n, overlap,
                                   s.wall_contacts.tangential_displacement[side][k], status);
      row.wall = side;
      row.torque_i = record.wall_torque[side][k];
      rows.push_back(row);
    }
  }
  return rows;
}

}  // namespace gs::dem
