#include "io/scene_contacts.hpp"

#include <array>
#include <cmath>
#include <map>
#include <set>
#include <unordered_map>
#include <utility>

#include "dem/state/pair_history.hpp"
#include "dem/walls/wall_motion.hpp"

namespace gs::io {

using namespace gs::dem;

const char* wall_name(int side) {
  return side == bottom ? "bottom" : "top";
}

namespace {

/// Bead ids to slots, for the fields that refer to beads by id.
class BeadIds {
 public:
  explicit BeadIds(const Particles& p) {
    for (std::size_t k = 0; k < p.size(); ++k) {
      const auto [it, fresh] = slot_.emplace(p.id[k], k);
      if (!fresh)
        throw InputError(msg("particles[", k, "].id: found ", p.id[k], ", which particles[",
                             it->second, "] has too; beads referred to by id need unique ids"));
    }
  }

  /// The slot of the bead whose id is `value` (at `path`).
  std::size_t slot(const Json& value, const std::string& path) const {
    bool integral = value.is_number_integer();
    if (value.is_number_float()) {
      const double d = value.get<double>();
      integral = std::isfinite(d) && d == std::floor(d) && std::abs(d) < 9e15;
    }
    if (!integral) throw InputError(msg(path, ": found ", describe(value), ", expected a bead id"));
    const auto id = value.is_number_float() ? static_cast<std::int64_t>(value.get<double>())
                                            : value.get<std::int64_t>();
    const auto it = slot_.find(id);
    if (it == slot_.end())
      throw InputError(msg(path, ": found ", id, ", expected the id of a bead in \"particles\""));
    return it->second;
  }

 private:
  std::unordered_map<std::int64_t, std::size_t> slot_;
};

/// The slots listed in the array `key` of e (non-empty, each id once).
std::vector<std::size_t> bead_list(JsonReader& e, const std::string& key, const BeadIds& ids) {
  const Json& list = e.array(key);
  if (list.empty()) e.fail(key, "an empty array", "a non-empty array of bead ids");
  std::vector<std::size_t> slots;
  std::set<std::size_t> seen;
  for (std::size_t k = 0; k < list.size(); ++k) {
    const std::string where = msg(e.child_path(key), "[", k, "]");
    const std::size_t slot = ids.slot(list[k], where);
    if (!seen.insert(slot).second)
      throw InputError(msg(where, ": found ", describe(list[k]),
                           " a second time, expected each id once in the list"));
    slots.push_back(slot);
  }
  return slots;
}

void parse_history(const Json& list, const std::string& path, DemState& s, const BeadIds& ids) {
  if (!list.is_array())
    throw InputError(msg(path, ": found ", describe(list), ", expected an array"));
  if (list.empty()) return;
  if (!(s.material.friction > 0))
    throw InputError(msg(path, ": found ", list.size(),
                         " histories, expected none: material.friction is 0, so the contacts "
                         "have no tangential spring"));
  const Particles& p = s.particles;
  const std::size_t n = p.size();
  s.wall_contacts.resize(n);
  std::vector<PairHistory> pairs;
  std::set<std::pair<std::size_t, std::size_t>> seen_pairs;
  std::vector<char> seen_wall[2] = {std::vector<char>(n, 0), std::vector<char>(n, 0)};
  for (std::size_t k = 0; k < list.size(); ++k) {
    JsonReader e(list[k], msg(path, "[", k, "]"));
    const std::size_t i = ids.slot(e.raw("i"), e.child_path("i"));
    const bool to_wall = e.has("wall");
    if (to_wall == e.has("j"))
      e.fail(to_wall ? "j" : "wall", to_wall ? "both \"j\" and \"wall\"" : "neither",
             "exactly one of \"j\" (the partner bead's id) and \"wall\" (\"bottom\" or \"top\")");
    if (!e.has("xi")) e.fail("xi", "nothing", "an array of 3 numbers [m] (required)");
    const Vec3 xi = e.vec3("xi", Vec3::Zero());
    if (to_wall) {
      const int side = e.choice("wall", {"bottom", "top"}) == "bottom" ? bottom : top;
      const Real overlap =
          p.radius[i] - inward_normal_y(side) * (p.position[i].y() - s.walls[side].y);
      if (!(overlap > 0))
        e.fail("wall",
               msg("\"", wall_name(side), "\" at a gap of ", -overlap, " m from bead ", p.id[i]),
               "a wall bead i touches (a history needs a touching contact)");
      if (seen_wall[side][i]++)
        e.fail("wall", msg("\"", wall_name(side), "\" for bead ", p.id[i], " a second time"),
               "one history per contact");
      s.wall_contacts.tangential_displacement[side][i] = xi;
      s.wall_contacts.status[side][i] = ContactStatus::sticking;
    } else {
      const std::size_t j = ids.slot(e.raw("j"), e.child_path("j"));
      if (j == i) e.fail("j", msg(p.id[j], ", the id of bead i itself"), "another bead's id");
      const Real distance = s.box.minimum_image(p.position[i] - p.position[j]).norm();
      const Real radius_sum = p.radius[i] + p.radius[j];
      if (!(distance < radius_sum))
        e.fail("j", msg(p.id[j], " at a gap of ", distance - radius_sum, " m from bead ", p.id[i]),
               "a bead touching bead i (a history needs a touching contact)");
      if (!seen_pairs.insert({std::min(i, j), std::max(i, j)}).second)
        e.fail("j", msg(p.id[j], " with bead ", p.id[i], " a second time"),
               "one history per contact (given as i, j or as j, i)");
      pairs.push_back({Index(i), Index(j), xi, ContactStatus::sticking});
    }
    e.finish();
  }
  set_pair_history(s, std::move(pairs));
}

void parse_external_forces(const Json& list, const std::string& path, DemState& s,
                           const BeadIds& ids) {
  if (!list.is_array())
    throw InputError(msg(path, ": found ", describe(list), ", expected an array"));
  if (list.empty()) return;
  s.loads.external_force.assign(s.particles.size(), Vec3::Zero());
  for (std::size_t k = 0; k < list.size(); ++k) {
    JsonReader e(list[k], msg(path, "[", k, "]"));
    const std::vector<std::size_t> slots = bead_list(e, "ids", ids);
    if (!e.has("force")) e.fail("force", "nothing", "an array of 3 numbers [N] (required)");
    const Vec3 f = e.vec3("force", Vec3::Zero());
    e.finish();
    for (std::size_t slot : slots) s.loads.external_force[slot] += f;
  }
}

void parse_force_constraints(const Json& list, const std::string& path, DemState& s,
                             const BeadIds& ids) {
  if (!list.is_array())
    throw InputError(msg(path, ": found ", describe(list), ", expected an array"));
  if (list.empty()) return;
  s.loads.zeroed_force_axes.assign(s.particles.size(), 0);
  for (std::size_t k = 0; k < list.size(); ++k) {
    JsonReader e(list[k], msg(path, "[", k, "]"));
    const std::vector<std::size_t> slots = bead_list(e, "ids", ids);
    const Json& components = e.array("components");
    const std::string where = e.child_path("components");
    const std::string expected = "a non-empty array of distinct \"x\", \"y\", \"z\"";
    if (components.empty())
      throw InputError(msg(where, ": found an empty array, expected ", expected));
    std::uint8_t axes = 0;
    for (std::size_t c = 0; c < components.size(); ++c) {
      const Json& v = components[c];
      int axis = -1;
      if (v.is_string()) {
        const std::string name = v.get<std::string>();
        axis = name == "x" ? 0 : name == "y" ? 1 : name == "z" ? 2 : -1;
      }
      if (axis < 0 || (axes & (1u << axis)))
        throw InputError(msg(where, "[", c, "]: found ", describe(v), ", expected ", expected));
      axes = std::uint8_t(axes | (1u << axis));
    }
    e.finish();
    for (std::size_t slot : slots) s.loads.zeroed_force_axes[slot] |= axes;
  }
}

Json vec(const Vec3& v) {
  return Json::array({v.x(), v.y(), v.z()});
}

/// Beads grouped by equal values, groups in slot order of their first bead, skipping `none`.
template <class T, class Key, class Write>
void write_groups(const std::vector<T>& per_bead, const T& none, const Particles& p, Key key,
                  Write write, Json& out) {
  std::map<decltype(key(none)), std::size_t> group_of;
  std::vector<std::pair<T, Json>> groups;
  for (std::size_t k = 0; k < per_bead.size(); ++k) {
    if (per_bead[k] == none) continue;
    const auto [it, fresh] = group_of.emplace(key(per_bead[k]), groups.size());
    if (fresh) groups.emplace_back(per_bead[k], Json::array());
    groups[it->second].second.push_back(p.id[k]);
  }
  for (auto& [value, ids] : groups) out.push_back(write(std::move(ids), value));
}

}  // namespace

void parse_bead_references(JsonReader& root, DemState& s) {
  const bool any = root.has("tangential_history") || root.has("external_forces") ||
                   root.has("force_constraints");
  if (!any) return;
  const BeadIds ids(s.particles);
  if (root.has("tangential_history"))
    parse_history(root.raw("tangential_history"), "tangential_history", s, ids);
  if (root.has("external_forces"))
    parse_external_forces(root.raw("external_forces"), "external_forces", s, ids);
  if (root.has("force_constraints"))
    parse_force_constraints(root.raw("force_constraints"), "force_constraints", s, ids);
}

void write_bead_references(const DemState& s, Json& doc) {
  const Particles& p = s.particles;
  Json history = Json::array();
  for (std::size_t k = 0; k < s.pairs.size(); ++k)
    if (s.pairs.tangential_displacement[k] != Vec3::Zero())
      history.push_back({{"i", p.id[s.pairs.i[k]]},
                         {"j", p.id[s.pairs.j[k]]},
                         {"xi", vec(s.pairs.tangential_displacement[k])}});
  for (int side = 0; side < 2; ++side) {
    const auto& xi = s.wall_contacts.tangential_displacement[side];
    for (std::size_t k = 0; k < xi.size(); ++k)
      if (xi[k] != Vec3::Zero())
        history.push_back({{"i", p.id[k]}, {"wall", wall_name(side)}, {"xi", vec(xi[k])}});
  }
  if (!history.empty()) doc["tangential_history"] = std::move(history);

  Json forces = Json::array();
  write_groups(
      s.loads.external_force, Vec3(Vec3::Zero()), p,
      [](const Vec3& f) {
        return std::array<Real, 3>{f.x(), f.y(), f.z()};
      },
      [](Json ids, const Vec3& f) {
        return Json{{"ids", std::move(ids)}, {"force", vec(f)}};
      },
      forces);
  if (!forces.empty()) doc["external_forces"] = std::move(forces);

  Json constraints = Json::array();
  write_groups(
      s.loads.zeroed_force_axes, std::uint8_t(0), p, [](std::uint8_t axes) { return axes; },
      [](Json ids, std::uint8_t axes) {
        Json components = Json::array();
        for (int a = 0; a < 3; ++a)
          if (axes & (1u << a)) components.push_back(std::string(1, char('x' + a)));
        return Json{{"ids", std::move(ids)}, {"components", std::move(components)}};
      },
      constraints);
  if (!constraints.empty()) doc["force_constraints"] = std::move(constraints);
}

}  // namespace gs::io
