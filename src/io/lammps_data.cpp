#include "io/lammps_data.hpp"

#include <cmath>
#include <cstdio>
#include <limits>
#include <numbers>
#include <sstream>

#include "core/error.hpp"
#include "io/atomic_write.hpp"

namespace gs::io {

namespace {

/// The material's density where the bead's mass is the one Particles::add gives it (every
/// bead of a scene), so that the density reads back exactly; else the bead's mass over volume.
double bead_density(const dem::DemState& s, std::size_t k) {
  const dem::Particles& p = s.particles;
  dem::Particles check;
  check.add(0, p.radius[k], s.material.density, Vec3::Zero());
  if (check.mass[0] == p.mass[k]) return s.material.density;
  return p.mass[k] / (4.0 / 3.0 * std::numbers::pi * std::pow(p.radius[k], 3));
}

}  // namespace

void write_lammps_data(const std::string& path, const dem::DemState& s) {
  std::ostringstream out;
  out.precision(std::numeric_limits<double>::max_digits10);
  const dem::Particles& p = s.particles;
  out << "LIGGGHTS data file written by grainsweep (atom_style sphere, units si)\n\n";
  out << p.size() << " atoms\n1 atom types\n\n";
  out << 0.0 << ' ' << s.box.lx() << " xlo xhi\n";
  out << s.walls[0].y << ' ' << s.walls[1].y << " ylo yhi\n";
  out << 0.0 << ' ' << s.box.lz() << " zlo zhi\n\nAtoms\n\n";
  for (std::size_t k = 0; k < p.size(); ++k) {
    const Vec3& x = p.position[k];
    out << p.id[k] + 1 << " 1 " << 2 * p.radius[k] << ' ' << bead_density(s, k) << ' ' << x.x()
        << ' ' << x.y() << ' ' << x.z() << '\n';
  }
  out << "\nVelocities\n\n";
  for (std::size_t k = 0; k < p.size(); ++k) {
    const Vec3 &v = p.velocity[k], &w = p.angular_velocity[k];
    out << p.id[k] + 1 << ' ' << v.x() << ' ' << v.y() << ' ' << v.z() << ' ' << w.x() << ' '
        << w.y() << ' ' << w.z() << '\n';
  }
  write_text_atomically(path, out.str());
}

}  // namespace gs::io
