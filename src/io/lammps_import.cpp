#include "io/lammps_import.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <map>
#include <sstream>
#include <unordered_map>

#include "core/error.hpp"
#include "dem/box/periodic_box.hpp"
#include "io/scene_json.hpp"

namespace gs::io {

namespace {

// --- Text files with line numbers --------------------------------------------------------------

struct Line {
  std::size_t number = 0;
  std::vector<std::string> words;  ///< without a trailing # comment
  std::string comment;             ///< the text after '#', trimmed
};

std::vector<Line> read_lines(const std::string& path, const char* what) {
  std::ifstream in(path);
  if (!in) throw InputError(msg(path, ": cannot open the ", what, " for reading"));
  std::vector<Line> lines;
  std::string text;
  while (std::getline(in, text)) {
    Line line;
    line.number = lines.size() + 1;
    const std::size_t hash = text.find('#');
    if (hash != std::string::npos) {
      line.comment = text.substr(hash + 1);
      text.resize(hash);
      const auto first = line.comment.find_first_not_of(" \t");
      line.comment = first == std::string::npos ? "" : line.comment.substr(first);
      while (!line.comment.empty() && std::isspace(static_cast<unsigned char>(line.comment.back())))
        line.comment.pop_back();
    }
    std::istringstream words(text);
    for (std::string w; words >> w;) line.words.push_back(w);
    lines.push_back(std::move(line));
  }
  return lines;
}

[[noreturn]] void fail_at(const std::string& path, std::size_t line, const std::string& found,
                          const std::string& expected) {
  throw InputError(msg(path, ":", line, ": found ", found, ", expected ", expected));
}

/// A finite number (the whole word).
Real number(const std::string& word, const std::string& path, std::size_t line,
            const std::string& what) {
  char* end = nullptr;
  const Real x = std::strtod(word.c_str(), &end);
  if (word.empty() || *end != '\0' || !std::isfinite(x))
    fail_at(path, line, msg("\"", word, "\""), msg("a finite number (", what, ")"));
  return x;
}

std::int64_t integer(const std::string& word, const std::string& path, std::size_t line,
                     const std::string& what) {
  const Real x = number(word, path, line, what);
  if (x != std::floor(x) || std::abs(x) > 9e15)
    fail_at(path, line, msg("\"", word, "\""), msg("an integer (", what, ")"));
  return static_cast<std::int64_t>(x);
}

// --- Data file ---------------------------------------------------------------------------------

struct Atom {
  std::int64_t id = 0;
  std::int64_t type = 0;
  Real radius = 0, density = 0;
  Vec3 position = Vec3::Zero(), velocity = Vec3::Zero(), spin = Vec3::Zero();
  std::size_t line = 0;
};

struct DataFile {
  Real lo[3] = {0, 0, 0}, hi[3] = {0, 0, 0};
  std::vector<Atom> atoms;
  std::unordered_map<std::int64_t, std::size_t> index;  ///< atom id -> position in atoms
};

bool is_section_header(const Line& l) {
  return !l.words.empty() && std::isupper(static_cast<unsigned char>(l.words[0][0]));
}

DataFile read_data_file(const std::string& path) {
  const std::vector<Line> lines = read_lines(path, "data file");
  DataFile d;
  std::int64_t declared = -1;
  bool box[3] = {false, false, false};
  std::size_t k = 1;  // the first line is the title
  for (; k < lines.size() && !is_section_header(lines[k]); ++k) {
    const auto& w = lines[k].words;
    const std::size_t n = lines[k].number;
    if (w.size() == 2 && w[1] == "atoms") declared = integer(w[0], path, n, "the atom count");
    if (w.size() == 4 && w[2].size() == 3 && w[2].substr(1) == "lo" && w[3].substr(1) == "hi") {
      const int a = w[2][0] - 'x';
      if (a < 0 || a > 2) continue;
      d.lo[a] = number(w[0], path, n, msg(w[2]));
      d.hi[a] = number(w[1], path, n, msg(w[3]));
      if (!(d.hi[a] > d.lo[a]))
        fail_at(path, n, msg(w[2], " ", d.lo[a], " ", w[3], " ", d.hi[a]), "hi above lo");
      box[a] = true;
    }
    if (w.size() == 6 && w[3] == "xy")
      fail_at(path, n, "a triclinic box (xy xz yz)", "an orthogonal box");
  }
  if (declared < 0) fail_at(path, 1, "no \"N atoms\" line in the header", "the atom count");
  for (int a = 0; a < 3; ++a)
    if (!box[a])
      fail_at(path, 1, msg("no \"", char('x' + a), "lo ", char('x' + a), "hi\" line"),
              "the box bounds in the header");
  while (k < lines.size()) {
    const Line& header = lines[k++];
    const std::string name = header.words[0];
    const bool atoms = name == "Atoms", vel = name == "Velocities";
    if (atoms && !header.comment.empty() && header.comment != "granular" &&
        header.comment != "sphere")
      fail_at(path, header.number, msg("atom style \"", header.comment, "\""),
              "granular or sphere (id type diameter density x y z)");
    for (; k < lines.size() && !is_section_header(lines[k]); ++k) {
      const Line& l = lines[k];
      const auto& w = l.words;
      if (w.empty() || !(atoms || vel)) continue;
      if (atoms) {
        if (w.size() != 7 && w.size() != 10)
          fail_at(path, l.number, msg(w.size(), " columns"),
                  "7 or 10 (id type diameter density x y z [ix iy iz], atom_style granular)");
        Atom a;
        a.line = l.number;
        a.id = integer(w[0], path, l.number, "the atom id");
        if (a.id < 1) fail_at(path, l.number, msg("atom id ", a.id), "an atom id of at least 1");
        a.type = integer(w[1], path, l.number, "the atom type");
        const Real diameter = number(w[2], path, l.number, "the diameter");
        a.density = number(w[3], path, l.number, "the density");
        if (!(diameter > 0)) fail_at(path, l.number, msg("diameter ", w[2]), "a positive diameter");
        if (!(a.density > 0)) fail_at(path, l.number, msg("density ", w[3]), "a positive density");
        a.radius = 0.5 * diameter;
        for (int c = 0; c < 3; ++c)
          a.position[c] = number(w[4 + c], path, l.number, msg(char('x' + c)));
        if (!d.index.emplace(a.id, d.atoms.size()).second)
          fail_at(path, l.number, msg("atom id ", a.id, " a second time"), "unique atom ids");
        d.atoms.push_back(a);
      } else {
        if (w.size() != 7 && w.size() != 4)
          fail_at(path, l.number, msg(w.size(), " columns"), "7 (id vx vy vz wx wy wz) or 4");
        const std::int64_t id = integer(w[0], path, l.number, "the atom id");
        const auto it = d.index.find(id);
        if (it == d.index.end())
          fail_at(path, l.number, msg("atom id ", id), "an atom of the Atoms section");
        Atom& a = d.atoms[it->second];
        for (int c = 0; c < 3; ++c) a.velocity[c] = number(w[1 + c], path, l.number, "velocity");
        if (w.size() == 7)
          for (int c = 0; c < 3; ++c) a.spin[c] = number(w[4 + c], path, l.number, "spin");
      }
    }
  }
  if (std::int64_t(d.atoms.size()) != declared)
    fail_at(path, 1, msg(d.atoms.size(), " atoms in the Atoms section"),
            msg(declared, ", the count in the header"));
  return d;
}

// --- Dumps -------------------------------------------------------------------------------------

struct Snapshot {
  std::int64_t timestep = -1;
  std::vector<std::string> columns;
  std::vector<std::vector<Real>> rows;
  std::vector<std::size_t> row_lines;
};

/// The first word of line `at` (0-based), or an error naming the line.
const std::string& first_word(const std::vector<Line>& lines, std::size_t at,
                              const std::string& path) {
  if (at >= lines.size() || lines[at].words.empty())
    fail_at(path, at + 1, at >= lines.size() ? "the end of the file" : "an empty line", "a number");
  return lines[at].words[0];
}

/// The snapshot of a dump at `timestep` (default: the last one). `items` is "ATOMS" (dump
/// custom) or "ENTRIES" (dump local).
Snapshot read_dump(const std::string& path, const std::string& items,
                   std::optional<std::int64_t> timestep) {
  const std::vector<Line> lines = read_lines(path, "dump");
  const std::string count_item = items == "ATOMS" ? "ATOMS" : "ENTRIES";
  Snapshot chosen;
  std::vector<std::int64_t> seen;
  std::size_t k = 0;
  const auto item = [&](std::size_t at, const std::string& name) {
    if (at >= lines.size()) return false;
    const auto& w = lines[at].words;
    std::string joined;
    for (std::size_t i = 1; i < w.size(); ++i) joined += (i > 1 ? " " : "") + w[i];
    return !w.empty() && w[0] == "ITEM:" && joined.rfind(name, 0) == 0;
  };
  while (k < lines.size()) {
    if (lines[k].words.empty()) {
      ++k;
      continue;
    }
    if (!item(k, "TIMESTEP"))
      fail_at(path, lines[k].number,
              "\"" + (lines[k].words.empty() ? "" : lines[k].words[0]) + "\"",
              "ITEM: TIMESTEP (a LAMMPS dump)");
    Snapshot s;
    s.timestep = integer(first_word(lines, k + 1, path), path, k + 2, "the timestep");
    k += 2;
    if (!item(k, "NUMBER OF " + count_item))
      fail_at(path, k < lines.size() ? lines[k].number : lines.size(), "another item",
              "ITEM: NUMBER OF " + count_item + " (a dump " +
                  (items == "ATOMS" ? "custom" : "local") + " file)");
    const std::int64_t count =
        integer(first_word(lines, k + 1, path), path, k + 2, "the row count");
    if (count < 0) fail_at(path, k + 2, msg(count), "a row count of at least 0");
    k += 2;
    if (item(k, "BOX BOUNDS")) k += 4;
    if (!item(k, items))
      fail_at(path, k < lines.size() ? lines[k].number : lines.size(), "another item",
              "ITEM: " + items + " with the column names");
    s.columns.assign(lines[k].words.begin() + 2, lines[k].words.end());
    ++k;
    for (std::int64_t r = 0; r < count; ++r, ++k) {
      if (k >= lines.size())
        fail_at(path, lines.size(), msg(r, " rows at step ", s.timestep),
                msg(count, ", the count in the snapshot's header"));
      const Line& l = lines[k];
      if (l.words.size() != s.columns.size())
        fail_at(path, l.number, msg(l.words.size(), " values"),
                msg(s.columns.size(), ", one per column of the header"));
      std::vector<Real> row;
      for (std::size_t c = 0; c < l.words.size(); ++c)
        row.push_back(number(l.words[c], path, l.number, "column " + s.columns[c]));
      s.rows.push_back(std::move(row));
      s.row_lines.push_back(l.number);
    }
    seen.push_back(s.timestep);
    if (!timestep || s.timestep == *timestep) chosen = std::move(s);
    if (timestep && chosen.timestep == *timestep) break;
  }
  if (seen.empty()) throw InputError(msg(path, ": an empty dump, expected at least one snapshot"));
  if (timestep && chosen.timestep != *timestep) {
    std::string steps;
    for (std::size_t i = 0; i < seen.size() && i < 10; ++i) steps += (i ? ", " : "") + msg(seen[i]);
    throw InputError(msg(path, ": no snapshot at timestep ", *timestep, " (--timestep); it holds ",
                         steps, seen.size() > 10 ? ", ..." : ""));
  }
  return chosen;
}

int column(const Snapshot& s, const std::string& name) {
  const auto it = std::find(s.columns.begin(), s.columns.end(), name);
  return it == s.columns.end() ? -1 : int(it - s.columns.begin());
}

/// Columns of a compute pair/gran/local or wall/gran/local row.
struct LocalLayout {
  int id = -1, vel = -1, history = -1;  ///< first column of each, -1 if absent
};

int keyword_size(const std::string& k) {
  if (k == "pos" || k == "vel") return 6;
  if (k == "id" || k == "force" || k == "force_normal" || k == "force_tangential" ||
      k == "torque" || k == "torque_normal" || k == "torque_tangential" || k == "contactPoint")
    return 3;
  if (k == "ms_id") return 2;
  return 1;  // contactArea, delta, heatFlux (history: inferred)
}

LocalLayout local_layout(const std::vector<std::string>& fields, std::size_t columns,
                         const std::string& path, const std::string& option) {
  const std::vector<std::string>& order = gran_local_keywords();
  std::vector<int> present(order.size(), 0);
  for (const std::string& f : fields) {
    const auto it = std::find(order.begin(), order.end(), f);
    if (it == order.end()) {
      std::string names;
      for (const auto& k : order) names += (names.empty() ? "" : " ") + k;
      throw InputError(msg(option, ": found \"", f, "\", expected keywords of compute ",
                           "pair/gran/local (", names, ")"));
    }
    if (present[std::size_t(it - order.begin())]++)
      throw InputError(msg(option, ": found \"", f, "\" twice, expected each keyword once"));
  }
  int fixed = 0;
  for (std::size_t k = 0; k < order.size(); ++k)
    if (present[k] && order[k] != "history") fixed += keyword_size(order[k]);
  const bool has_history = std::find(fields.begin(), fields.end(), "history") != fields.end();
  const int history_size = has_history ? int(columns) - fixed : 0;
  if ((has_history && history_size < 3) || (!has_history && int(columns) != fixed))
    throw InputError(msg(path, ": found ", columns, " columns, expected ",
                         has_history ? msg(fixed, " plus at least 3 of the history") : msg(fixed),
                         " for the fields ", option, " (the keywords of the compute command)"));
  LocalLayout l;
  int at = 0;
  for (std::size_t k = 0; k < order.size(); ++k) {
    if (!present[k]) continue;
    if (order[k] == "id") l.id = at;
    if (order[k] == "vel") l.vel = at;
    if (order[k] == "history") l.history = at;
    at += order[k] == "history" ? history_size : keyword_size(order[k]);
  }
  if (l.id < 0 || l.history < 0)
    throw InputError(msg(option, ": the fields need \"id\" and \"history\" (compute ... id ... ",
                         "history) to give the contacts' shear histories"));
  return l;
}

Json vec(const Vec3& v) {
  return Json::array({v.x(), v.y(), v.z()});
}

}  // namespace

const std::vector<std::string>& gran_local_keywords() {
  // compute_pair_gran_local.cpp (LIGGGHTS 3.8): columns in this order; heatFlux is written last.
  static const std::vector<std::string> order = {
      "pos",          "vel",           "id",
      "force",        "force_normal",  "force_tangential",
      "torque",       "torque_normal", "torque_tangential",
      "history",      "contactArea",   "delta",
      "contactPoint", "ms_id",         "heatFlux"};
  return order;
}

std::vector<std::string> default_gran_local_fields() {
  return {"pos", "vel", "id", "force", "torque", "history", "contactArea"};
}

ImportedScene import_lammps(const LammpsImport& o) {
  DataFile data = read_data_file(o.data_file);
  std::vector<Atom>& atoms = data.atoms;
  if (atoms.empty()) throw InputError(msg(o.data_file, ": no atoms, expected at least one"));
  ImportedScene out;

  const auto check_timestep = [&](const Snapshot& s, const std::string& path) {
    if (out.timestep >= 0 && s.timestep != out.timestep)
      throw InputError(msg(path, ": the snapshot is at timestep ", s.timestep,
                           ", the other dumps' at ", out.timestep,
                           "; choose a common one with --timestep"));
    out.timestep = s.timestep;
  };
  const auto atom_of = [&](Real id, const std::string& path, std::size_t line) -> Atom& {
    const auto it = data.index.find(static_cast<std::int64_t>(id));
    if (it == data.index.end() || id != std::floor(id))
      fail_at(path, line, msg("atom id ", id), msg("an atom id of the data file ", o.data_file));
    return atoms[it->second];
  };

  if (!o.atom_dump.empty()) {
    const Snapshot s = read_dump(o.atom_dump, "ATOMS", o.timestep);
    check_timestep(s, o.atom_dump);
    const int id = column(s, "id");
    if (id < 0)
      throw InputError(msg(o.atom_dump, ": no column \"id\", expected dump custom with id"));
    int x = column(s, "x");
    if (x < 0) x = column(s, "xu");
    const int y = x >= 0 ? x + 1 : -1;
    if (x >= 0 && !(s.columns[y] == "y" || s.columns[y] == "yu"))
      throw InputError(msg(o.atom_dump, ": the column after ", s.columns[x], " is ", s.columns[y],
                           ", expected the positions as consecutive columns x y z"));
    const int v = column(s, "vx"), w = column(s, "omegax"), r = column(s, "radius"),
              diameter = column(s, "diameter");
    std::vector<char> seen(atoms.size(), 0);
    for (std::size_t k = 0; k < s.rows.size(); ++k) {
      const std::vector<Real>& row = s.rows[k];
      Atom& a = atom_of(row[std::size_t(id)], o.atom_dump, s.row_lines[k]);
      seen[std::size_t(&a - atoms.data())] = 1;
      if (x >= 0)
        a.position = Vec3(row[std::size_t(x)], row[std::size_t(x) + 1], row[std::size_t(x) + 2]);
      if (v >= 0)
        a.velocity = Vec3(row[std::size_t(v)], row[std::size_t(v) + 1], row[std::size_t(v) + 2]);
      if (w >= 0)
        a.spin = Vec3(row[std::size_t(w)], row[std::size_t(w) + 1], row[std::size_t(w) + 2]);
      const Real radius = r >= 0          ? row[std::size_t(r)]
                          : diameter >= 0 ? 0.5 * row[std::size_t(diameter)]
                                          : a.radius;
      if (!(radius > 0))
        fail_at(o.atom_dump, s.row_lines[k], msg("radius ", radius), "a positive radius");
      a.radius = radius;
    }
    for (std::size_t k = 0; k < atoms.size(); ++k)
      if (!seen[k])
        fail_at(o.data_file, atoms[k].line,
                msg("atom ", atoms[k].id, ", missing from the dump ", o.atom_dump, " at timestep ",
                    s.timestep),
                "every atom of the data file in the atom dump");
  }

  // One material: one type and one density.
  for (const Atom& a : atoms) {
    if (a.type != atoms[0].type)
      fail_at(o.data_file, a.line,
              msg("atom type ", a.type, " (atom ", atoms[0].id, " has ", atoms[0].type, ")"),
              "one atom type: a scene has one bead material");
    if (a.density != atoms[0].density)
      fail_at(o.data_file, a.line,
              msg("density ", a.density, " (atom ", atoms[0].id, " has ", atoms[0].density, ")"),
              "one density: a scene has one bead material");
  }

  const Real lx = data.hi[0] - data.lo[0], lz = data.hi[2] - data.lo[2];
  const dem::PeriodicBox box(lx, lz);
  const Real wall_y[2] = {o.bottom_y.value_or(data.lo[1]), o.top_y.value_or(data.hi[1])};
  if (!(wall_y[1] > wall_y[0]))
    throw InputError(
        msg("--top ", wall_y[1], ": expected a top wall above the bottom wall at ", wall_y[0]));
  // Positions relative to the box origin (only shifted when the box does not start at 0).
  for (Atom& a : atoms) {
    if (data.lo[0] != 0) a.position.x() -= data.lo[0];
    if (data.lo[2] != 0) a.position.z() -= data.lo[2];
  }
  const auto gap = [&](const Atom& a, const Atom& b) {
    return box.minimum_image(a.position - b.position).norm() - (a.radius + b.radius);
  };
  const auto wall_overlap = [&](const Atom& a, int side) {
    return side == 0 ? a.radius - (a.position.y() - wall_y[0])
                     : a.radius + (a.position.y() - wall_y[1]);
  };

  Json history = Json::array();
  if (!o.pair_dump.empty()) {
    const Snapshot s = read_dump(o.pair_dump, "ENTRIES", o.timestep);
    check_timestep(s, o.pair_dump);
    const LocalLayout l =
        local_layout(o.pair_fields, s.columns.size(), o.pair_dump, "--pair-fields");
    for (std::size_t k = 0; k < s.rows.size(); ++k) {
      const std::vector<Real>& row = s.rows[k];
      const Vec3 xi(row[std::size_t(l.history)], row[std::size_t(l.history) + 1],
                    row[std::size_t(l.history) + 2]);
      if (xi == Vec3::Zero()) continue;  // no spring to carry over
      const Atom& i = atom_of(row[std::size_t(l.id)], o.pair_dump, s.row_lines[k]);
      const Atom& j = atom_of(row[std::size_t(l.id) + 1], o.pair_dump, s.row_lines[k]);
      if (!(gap(i, j) < 0))
        fail_at(o.pair_dump, s.row_lines[k],
                msg("a shear history for atoms ", i.id, " and ", j.id, ", which are ", gap(i, j),
                    " m apart in the imported positions"),
                "touching atoms (dumps and data of the same timestep)");
      history.push_back({{"i", i.id - 1}, {"j", j.id - 1}, {"xi", vec(xi)}});
      ++out.pair_histories;
    }
  }
  Json wall_velocity[2];
  if (!o.wall_dump.empty()) {
    const Snapshot s = read_dump(o.wall_dump, "ENTRIES", o.timestep);
    check_timestep(s, o.wall_dump);
    const LocalLayout l =
        local_layout(o.wall_fields, s.columns.size(), o.wall_dump, "--wall-fields");
    for (const std::string& name : o.wall_meshes)
      if (name != "bottom" && name != "top")
        throw InputError(msg("--wall-meshes: found \"", name, "\", expected bottom or top"));
    for (std::size_t k = 0; k < s.rows.size(); ++k) {
      const std::vector<Real>& row = s.rows[k];
      const std::size_t line = s.row_lines[k];
      // wall/gran/local id columns: mesh index, triangle id, atom id.
      const Atom& a = atom_of(row[std::size_t(l.id) + 2], o.wall_dump, line);
      int side = -1;
      if (!o.wall_meshes.empty()) {
        const Real mesh = row[std::size_t(l.id)];
        if (mesh < 0 || mesh >= Real(o.wall_meshes.size()) || mesh != std::floor(mesh))
          fail_at(o.wall_dump, line, msg("mesh index ", mesh),
                  msg("an index below ", o.wall_meshes.size(), " (--wall-meshes)"));
        side = o.wall_meshes[std::size_t(mesh)] == "bottom" ? 0 : 1;
      } else {
        const bool touches[2] = {wall_overlap(a, 0) > 0, wall_overlap(a, 1) > 0};
        const bool history_given = row[std::size_t(l.history)] != 0 ||
                                   row[std::size_t(l.history) + 1] != 0 ||
                                   row[std::size_t(l.history) + 2] != 0;
        if (!touches[0] && !touches[1] && !history_given) continue;  // a near row, no contact
        if (touches[0] == touches[1])
          fail_at(o.wall_dump, line,
                  msg("a wall contact of atom ", a.id, ", which touches ",
                      touches[0] ? "both walls" : "neither wall", " (bottom y = ", wall_y[0],
                      ", top y = ", wall_y[1], ")"),
                  "a bead touching one wall (or give --wall-meshes)");
        side = touches[0] ? 0 : 1;
      }
      if (l.vel >= 0) {
        const Vec3 v(row[std::size_t(l.vel)], row[std::size_t(l.vel) + 1],
                     row[std::size_t(l.vel) + 2]);
        if (v.z() != 0)
          fail_at(o.wall_dump, line, msg("wall velocity z = ", v.z()),
                  "walls moving in x and y only");
        // A mesh interpolates its node velocities to the contact point, so the contacts of one
        // translating mesh agree to rounding: the first one's is taken.
        if (wall_velocity[side].is_null()) wall_velocity[side] = Json::array({v.x(), v.y()});
        const Vec3 first(wall_velocity[side][0].get<Real>(), wall_velocity[side][1].get<Real>(), 0);
        if ((v - first).norm() > 1e-9 * first.norm() + 1e-15)
          fail_at(o.wall_dump, line, msg("wall velocity (", v.x(), ", ", v.y(), ")"),
                  msg("the velocity of the wall's other contacts, ", wall_velocity[side].dump(),
                      " (a plane wall moves as a whole)"));
      }
      const Vec3 xi(row[std::size_t(l.history)], row[std::size_t(l.history) + 1],
                    row[std::size_t(l.history) + 2]);
      if (xi == Vec3::Zero())
        continue;  // also the near, untouching rows of contact_distance_factor
      if (!(wall_overlap(a, side) > 0))
        fail_at(o.wall_dump, line,
                msg("a wall contact of atom ", a.id, " at a gap of ", -wall_overlap(a, side),
                    " m from the ", side ? "top" : "bottom", " wall at y = ", wall_y[side]),
                "a bead touching its wall (check --bottom, --top and --wall-meshes)");
      history.push_back({{"i", a.id - 1}, {"wall", side ? "top" : "bottom"}, {"xi", vec(xi)}});
      ++out.wall_histories;
    }
  }

  Json doc = o.base.is_object() ? o.base : Json::object();
  for (const char* key : {"generator", "particles", "tangential_history"}) doc.erase(key);
  if (!doc.contains("material") || !doc["material"].is_object()) doc["material"] = Json::object();
  doc["material"]["density"] = atoms[0].density;
  doc["box"] = {{"lx", lx}, {"lz", lz}};
  if (!doc.contains("walls") || !doc["walls"].is_object()) doc["walls"] = Json::object();
  for (int side = 0; side < 2; ++side) {
    Json& wall = doc["walls"][side ? "top" : "bottom"];
    if (!wall.is_object()) wall = Json::object();
    wall["y"] = wall_y[side];
    if (!wall_velocity[side].is_null()) {
      wall["velocity_x"] = wall_velocity[side][0];
      wall["velocity_y"] = wall_velocity[side][1];
    }
  }
  if (!doc.contains("steps") && !doc.contains("end_time")) doc["steps"] = 0;
  Json particles = Json::array();
  for (const Atom& a : atoms)
    particles.push_back({{"id", a.id - 1},
                         {"radius", a.radius},
                         {"position", vec(a.position)},
                         {"velocity", vec(a.velocity)},
                         {"angular_velocity", vec(a.spin)}});
  doc["particles"] = std::move(particles);
  if (!history.empty()) doc["tangential_history"] = std::move(history);
  try {
    (void)parse_scene(doc);
  } catch (const InputError& e) {
    throw InputError(msg("the imported scene: ", e.what()));
  }
  out.beads = atoms.size();
  out.scene = std::move(doc);
  return out;
}

}  // namespace gs::io
