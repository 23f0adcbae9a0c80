#include "cli/import_command.hpp"

#include <cstdio>
#include <memory>
#include <sstream>

#include "cli/subcommand.hpp"
#include "io/lammps_import.hpp"
#include "io/scene_json.hpp"
#include "io/scene_writer.hpp"

namespace gs::cli {

namespace {

struct ImportOptions {
  io::LammpsImport import;
  std::string base, out = "imported_scene.json", pair_fields, wall_fields, wall_meshes;
  std::int64_t timestep = -1;
  double bottom = 0, top = 0;
  bool has_bottom = false, has_top = false;
};

std::vector<std::string> words(const std::string& text) {
  std::vector<std::string> out;
  std::istringstream in(text);
  for (std::string w; in >> w;) out.push_back(w);
  return out;
}

void run_import(ImportOptions& o, const char* code) {
  io::LammpsImport& in = o.import;
  if (!o.base.empty()) in.base = io::read_json_file(o.base);
  if (!o.pair_fields.empty()) in.pair_fields = words(o.pair_fields);
  if (!o.wall_fields.empty()) in.wall_fields = words(o.wall_fields);
  if (!o.wall_meshes.empty()) {
    std::string list = o.wall_meshes;
    for (char& c : list)
      if (c == ',') c = ' ';
    in.wall_meshes = words(list);
  }
  if (o.timestep >= 0) in.timestep = o.timestep;
  if (o.has_bottom) in.bottom_y = o.bottom;
  if (o.has_top) in.top_y = o.top;
  const io::ImportedScene scene = io::import_lammps(in);
  io::write_json_file(o.out, scene.scene);
  std::printf("grainsweep import %s: %zu beads, %zu bead-bead and %zu bead-wall histories", code,
              scene.beads, scene.pair_histories, scene.wall_histories);
  if (scene.timestep >= 0)
    std::printf(" (dumps at timestep %lld)", static_cast<long long>(scene.timestep));
  std::printf("\nwrote %s\n", o.out.c_str());
}

void add_code(CLI::App& import, const char* code, const char* description) {
  auto [cmd, o] = add_subcommand<ImportOptions>(import, code, description);
  cmd->add_option("--data", o->import.data_file,
                  "LAMMPS data file, atom_style granular or sphere (id type diameter density x y "
                  "z; e.g. from write_data)")
      ->required();
  cmd->add_option("--atoms", o->import.atom_dump,
                  "dump custom with id and any of x y z (or xu yu zu), vx vy vz, omegax omegay "
                  "omegaz, radius: overrides the data file's values");
  cmd->add_option("--pairs", o->import.pair_dump,
                  "dump local of compute pair/gran/local with id and history: the bead-bead shear "
                  "histories");
  cmd->add_option("--pair-fields", o->pair_fields,
                  "the keywords of that compute command (default: its defaults, pos vel id force "
                  "torque history contactArea)");
  cmd->add_option("--walls", o->import.wall_dump,
                  "dump local of compute wall/gran/local with id and history: the bead-wall shear "
                  "histories (and, with vel, the walls' velocities)");
  cmd->add_option("--wall-fields", o->wall_fields, "the keywords of that compute command");
  cmd->add_option("--wall-meshes", o->wall_meshes,
                  "the wall (bottom or top) of each mesh of fix wall/gran, in order, e.g. "
                  "bottom,top (default: the wall each bead touches)");
  cmd->add_option("--timestep", o->timestep, "the dumps' snapshot (default: each dump's last)");
  cmd->add_option_function<double>(
      "--bottom", [o](double y) { o->bottom = y, o->has_bottom = true; },
      "bottom wall plane y [m] (default: the data file's ylo)");
  cmd->add_option_function<double>(
      "--top", [o](double y) { o->top = y, o->has_top = true; },
      "top wall plane y [m] (default: the data file's yhi)");
  cmd->add_option("--base", o->base,
                  "scene JSON giving everything the files do not (material, dt, wall motion, "
                  "steps, output...); its particles are replaced");
  cmd->add_option("--out,-o", o->out, "scene JSON to write")->capture_default_str();
  cmd->callback([o, code] { run_import(*o, code); });
}

}  // namespace

void add_import_command(CLI::App& app) {
  CLI::App* import = app.add_subcommand(
      "import", "Turn a LIGGGHTS / LAMMPS state into a scene JSON (docs/scene-format.md)");
  import->require_subcommand(1);
  add_code(*import, "liggghts", "LIGGGHTS 3.x: data file, atom dump, pair/wall contact dumps");
  add_code(*import, "lammps",
           "LAMMPS (granular atom style): the same files and dump formats as liggghts");
}

}  // namespace gs::cli
