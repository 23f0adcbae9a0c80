#include "io/csv_writer.hpp"

#include <cstdio>
#include <limits>

#include "core/error.hpp"
#include "dem/walls/wall_motion.hpp"
#include "io/atomic_write.hpp"

namespace gs::io {

CsvWriter::CsvWriter(const std::string& path, const std::vector<std::string>& columns)
    : path_(path), temporary_(temporary_path(path)) {
  out_.open(temporary_, std::ios::binary | std::ios::trunc);
  if (!out_) throw InputError(msg(temporary_, ": cannot open for writing"));
  out_.precision(std::numeric_limits<double>::max_digits10);
  for (std::size_t c = 0; c < columns.size(); ++c) out_ << (c ? "," : "") << columns[c];
  out_ << '\n';
}

CsvWriter::~CsvWriter() {
  // Reached without close() only when the run stopped early (an error is unwinding): what was
  // written is kept for diagnosis, but never under the final name, which promises a whole run.
  if (closed_) return;
  out_.close();
  std::rename(temporary_.c_str(), (path_ + ".partial").c_str());
}

void CsvWriter::cells(const std::vector<std::string>& row) {
  for (std::size_t c = 0; c < row.size(); ++c) out_ << (c ? "," : "") << row[c];
  out_ << '\n';
}

void CsvWriter::close() {
  if (closed_) return;
  closed_ = true;
  out_.close();
  if (!out_)
    throw InputError(msg(path_, ": could not finish writing (disk full or no permission?)"));
  commit_file(temporary_, path_);
  // What an earlier run that stopped early left is superseded by this complete file.
  std::remove((path_ + ".partial").c_str());
}

std::vector<std::string> ParticleRows::columns() {
  return {"step",   "time_s", "id",     "radius_m", "x_m",      "y_m",     "z_m",
          "vx_m_s", "vy_m_s", "vz_m_s", "wx_rad_s", "wy_rad_s", "wz_rad_s"};
}

void ParticleRows::write(CsvWriter& csv, const dem::DemState& s) {
  const dem::Particles& p = s.particles;
  for (std::size_t k = 0; k < p.size(); ++k) {
    const Vec3 &x = p.position[k], &v = p.velocity[k], &w = p.angular_velocity[k];
    csv.row(s.step, s.time, p.id[k], p.radius[k], x.x(), x.y(), x.z(), v.x(), v.y(), v.z(), w.x(),
            w.y(), w.z());
  }
}

std::vector<std::string> WallRows::columns() {
  return {"step",
          "time_s",
          "wall",
          "y_m",
          "x_m",
          "vy_m_s",
          "vx_m_s",
          "fx_N",
          "fy_N",
          "fz_N",
          "normal_stress_Pa",
          "shear_stress_Pa",
          "contacts"};
}

void WallRows::write(CsvWriter& csv, const dem::DemState& s) {
  for (int side = 0; side < 2; ++side) {
    const dem::Wall& w = s.walls[side];
    csv.row(s.step, s.time, side == 0 ? "bottom" : "top", w.y, w.x, w.velocity_y, w.velocity_x,
            w.force.x(), w.force.y(), w.force.z(), dem::wall_normal_stress(w, side, s.box),
            dem::wall_shear_stress(w, s.box), w.contacts);
  }
}

}  // namespace gs::io
