#include "io/hdf5/state_layout.hpp"

#include <cmath>

#include "core/error.hpp"

namespace gs::io {

using namespace gs::dem;

namespace {

class LayoutCheck {
 public:
  explicit LayoutCheck(const std::string& context) : context_(context) {}

  template <class... Parts>
  [[noreturn]] void fail(const Parts&... parts) const {
    throw InputError(msg(context_, ": inconsistent state: ", parts...));
  }

  void size(const char* name, std::size_t actual, std::size_t expected) const {
    if (actual != expected) fail(name, " has ", actual, " entries, expected ", expected);
  }

  void statuses(const char* name, const std::vector<ContactStatus>& values) const {
    for (std::size_t k = 0; k < values.size(); ++k)
      if (static_cast<unsigned>(values[k]) > static_cast<unsigned>(ContactStatus::slipping))
        fail(name, "[", k, "] = ", static_cast<unsigned>(values[k]),
             " is not a contact status (0 open, 1 sticking, 2 slipping)");
  }

  /// offsets[0] = 0, non-decreasing, offsets[n] = total.
  void offsets(const char* name, const std::vector<Index>& offsets, std::size_t total) const {
    if (offsets.front() != 0) fail(name, "[0] = ", offsets.front(), ", expected 0");
    for (std::size_t p = 1; p < offsets.size(); ++p)
      if (offsets[p] < offsets[p - 1])
        fail(name, " decreases at entry ", p, " (", offsets[p - 1], " then ", offsets[p], ")");
    if (std::size_t(offsets.back()) != total)
      fail(name, " ends at ", offsets.back(), ", expected the pair count ", total);
  }

 private:
  const std::string& context_;
};

void check_particles(const Particles& p, const LayoutCheck& check) {
  const std::size_t n = p.size();
  check.size("particles.id", p.id.size(), n);
  check.size("particles.image", p.image.size(), n);
  check.size("particles.velocity", p.velocity.size(), n);
  check.size("particles.angular_velocity", p.angular_velocity.size(), n);
  check.size("particles.force", p.force.size(), n);
  check.size("particles.torque", p.torque.size(), n);
  check.size("particles.radius", p.radius.size(), n);
  check.size("particles.mass", p.mass.size(), n);
  check.size("particles.inv_mass", p.inv_mass.size(), n);
  check.size("particles.inv_inertia", p.inv_inertia.size(), n);
}

void check_pairs(const PairContacts& pairs, std::size_t n, const LayoutCheck& check) {
  const std::size_t count = pairs.size();
  check.size("pairs.j", pairs.j.size(), count);
  check.size("pairs.tangential_displacement", pairs.tangential_displacement.size(), count);
  check.size("pairs.status", pairs.status.size(), count);
  check.statuses("pairs.status", pairs.status);
  if (pairs.first_of.empty()) {
    check.size("pairs.i (no list built)", count, 0);
    return;
  }
  check.size("pairs.first_of", pairs.first_of.size(), n + 1);
  check.offsets("pairs.first_of", pairs.first_of, count);
  for (std::size_t row = 0; row < n; ++row) {
    for (Index k = pairs.first_of[row]; k < pairs.first_of[row + 1]; ++k) {
      if (pairs.i[k] != Index(row))
        check.fail("pairs.i[", k, "] = ", pairs.i[k], " but first_of places pair ", k, " in row ",
                   row);
      const Index j = pairs.j[k];
      if (j <= Index(row) || std::size_t(j) >= n)
        check.fail("pairs.j[", k, "] = ", j, " is outside (i, N) = (", row, ", ", n, ")");
      if (k > pairs.first_of[row] && j <= pairs.j[k - 1])
        check.fail("pairs.j is not strictly increasing within row ", row, " at pair ", k);
    }
  }
}

}  // namespace

void check_state_layout(const DemState& s, const std::string& context) {
  const LayoutCheck check(context);
  const std::size_t n = s.particles.size();
  check_particles(s.particles, check);
  check_pairs(s.pairs, n, check);
  if (s.list_valid && s.position_at_build.size() == n && n > 0 && s.pairs.first_of.empty())
    check.fail("the neighbour list is marked valid but pairs.first_of is empty");
  const std::size_t wall_size = s.wall_contacts.status[0].size();
  if (wall_size != 0) check.size("wall_contacts.status[bottom]", wall_size, n);
  for (int w = 0; w < 2; ++w) {
    check.size(w ? "wall_contacts.status[top]" : "wall_contacts.status[bottom]",
               s.wall_contacts.status[w].size(), wall_size);
    check.size(w ? "wall_contacts.tangential_displacement[top]"
                 : "wall_contacts.tangential_displacement[bottom]",
               s.wall_contacts.tangential_displacement[w].size(), wall_size);
    check.statuses(w ? "wall_contacts.status[top]" : "wall_contacts.status[bottom]",
                   s.wall_contacts.status[w]);
    if (s.walls[w].contacts < 0)
      check.fail("walls[", w, "].contacts = ", s.walls[w].contacts, " is negative");
  }
  const Real lx = s.box.lx(), lz = s.box.lz();
  if (!(lx > 0) || !(lz > 0) || !std::isfinite(lx) || !std::isfinite(lz))
    check.fail("box lengths lx = ", lx, " m, lz = ", lz, " m must be positive and finite");
}

}  // namespace gs::io
