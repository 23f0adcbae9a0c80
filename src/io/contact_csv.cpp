#include "io/contact_csv.hpp"

#include "dem/observe/contact_report.hpp"
#include "io/scene_contacts.hpp"

namespace gs::io {

std::vector<std::string> ContactRows::columns() {
  return {"step",    "time_s",  "i",       "j",     "overlap_m", "fnx_N",   "fny_N",
          "fnz_N",   "ftx_N",   "fty_N",   "ftz_N", "tix_N_m",   "tiy_N_m", "tiz_N_m",
          "tjx_N_m", "tjy_N_m", "tjz_N_m", "xix_m", "xiy_m",     "xiz_m",   "slipping"};
}

void ContactRows::write(CsvWriter& csv, const dem::DemState& s,
                        const dem::ContactCandidates& candidates,
                        const dem::ContactRecord& record) {
  const dem::Particles& p = s.particles;
  for (const dem::ContactReportRow& c : dem::contact_report(s, candidates, record)) {
    const std::string partner =
        c.wall < 0 ? std::to_string(p.id[c.j]) : std::string("wall:") + wall_name(c.wall);
    const Vec3 &fn = c.normal_force, &ft = c.tangential_force, &ti = c.torque_i, &tj = c.torque_j;
    csv.row(s.step, s.time, p.id[c.i], partner, c.overlap, fn.x(), fn.y(), fn.z(), ft.x(), ft.y(),
            ft.z(), ti.x(), ti.y(), ti.z(), tj.x(), tj.y(), tj.z(), c.xi.x(), c.xi.y(), c.xi.z(),
            int(c.slipping));
  }
}

std::vector<std::string> BeadForceRows::columns() {
  return {"step", "time_s", "id", "fx_N", "fy_N", "fz_N", "tx_N_m", "ty_N_m", "tz_N_m"};
}

void BeadForceRows::write(CsvWriter& csv, const dem::DemState& s,
                          const dem::ContactRecord& record) {
  const dem::Particles& p = s.particles;
  for (std::size_t k = 0; k < p.size(); ++k) {
    const Vec3 &f = record.contact_force[k], &t = record.contact_torque[k];
    csv.row(s.step, s.time, p.id[k], f.x(), f.y(), f.z(), t.x(), t.y(), t.z());
  }
}

}  // namespace gs::io
