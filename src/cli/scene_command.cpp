#include "cli/scene_command.hpp"

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <memory>

#include "cli/embedded_defaults.hpp"
#include "cli/option_checks.hpp"
#include "cli/subcommand.hpp"
#include "dem/integrate/time_step_rule.hpp"
#include "dem/observe/observables.hpp"
#include "dem/stepper.hpp"
#include "io/contact_csv.hpp"
#include "io/csv_writer.hpp"
#include "io/scene_json.hpp"

namespace gs::cli {

namespace {

struct SceneOptions {
  std::string file;
  int threads = 0;
  bool quiet = false;
  bool evaluate = false;  // steps = 0 whatever the scene says
};

void print_state(const dem::DemState& s) {
  const dem::WallStresses w = dem::wall_stresses(s);
  const dem::ContactCounts c = dem::count_contacts(s);
  std::printf("step %10lld  t = %.6e s  bottom %.4e Pa  top %.4e Pa  Z = %.3f  phi = %.4f\n",
              static_cast<long long>(s.step), s.time, w.normal[0], w.normal[1], c.coordination(),
              dem::packing_fraction(s));
}

void print_summary(const dem::DemState& s) {
  const dem::WallStresses w = dem::wall_stresses(s);
  const dem::ContactCounts c = dem::count_contacts(s);
  const dem::EnergyBreakdown e = dem::energy(s);
  std::printf("summary:\n");
  std::printf("  beads                      %zu\n", s.particles.size());
  std::printf("  sample height l_y          %.6e m\n", s.walls[1].y - s.walls[0].y);
  std::printf("  bottom wall stress         %.6e Pa\n", w.normal[0]);
  std::printf("  top wall stress            %.6e Pa\n", w.normal[1]);
  for (int side = 0; side < 2; ++side)
    if (const auto* servo = std::get_if<dem::ServoLaw>(&s.walls[side].normal_law))
      std::printf("  %-6s servo target         %.6e Pa (error %.3f %%)\n", side ? "top" : "bottom",
                  servo->target_stress,
                  100 * (w.normal[side] - servo->target_stress) / servo->target_stress);
  std::printf("  packing fraction           %.5f\n", dem::packing_fraction(s));
  std::printf("  coordination number        %.4f (walls included %.4f; without %d rattlers %.4f)\n",
              c.coordination(), c.coordination_with_walls(), int(c.rattlers),
              c.coordination_without_rattlers);
  std::printf("  contacts                   %d bead-bead (%d slipping, ratio %.4f), %d wall\n",
              int(c.pair_contacts), int(c.pair_slipping), c.slipping_ratio(), int(c.wall_contacts));
  std::printf("  kinetic energy             %.6e J translational, %.6e J rotational\n",
              e.translational, e.rotational);
  std::printf("  elastic energy             %.6e J normal, %.6e J tangential\n", e.normal_elastic,
              e.tangential_elastic);
}

int run_scene(const SceneOptions& opt) {
  io::Scene scene = opt.file.empty() ? io::parse_scene(io::Json::parse(kDefaultSceneJson))
                                     : io::load_scene(opt.file);
  if (opt.evaluate) scene.steps = 0;
  const int threads = opt.threads > 0 ? opt.threads : scene.threads;
  dem::DemState& s = scene.state;
  std::printf("grainsweep scene: %s\n",
              scene.description.empty()
                  ? (opt.file.empty() ? "(embedded default)" : opt.file.c_str())
                  : scene.description.c_str());
  std::printf("  %zu beads, box %.4e x %.4e m, dt = %.3e s, %lld steps, %d thread(s)\n",
              s.particles.size(), s.box.lx(), s.box.lz(), s.settings.dt,
              static_cast<long long>(scene.steps), threads);
  if (const auto rule = dem::time_step_rule(s))
    if (const std::string w = dem::time_step_warning(s.settings.dt, *rule); !w.empty())
      std::printf("warning: %s\n", w.c_str());

  std::unique_ptr<io::ParticleCsv> particle_csv;
  std::unique_ptr<io::WallCsv> wall_csv;
  std::unique_ptr<io::ContactCsv> contact_csv;
  std::unique_ptr<io::BeadForceCsv> bead_force_csv;
  if (!scene.output.directory.empty()) {
    const std::string& dir = scene.output.directory;
    std::error_code ec;
    std::filesystem::create_directories(dir, ec);
    if (ec || !std::filesystem::is_directory(dir))
      throw InputError(msg("output.directory: cannot create ", dir, " (",
                           ec ? ec.message() : "a file of that name exists", ")"));
    if (scene.output.particles)
      particle_csv = std::make_unique<io::ParticleCsv>(dir + "/particles.csv");
    if (scene.output.walls) wall_csv = std::make_unique<io::WallCsv>(dir + "/walls.csv");
    if (scene.output.contacts)
      contact_csv = std::make_unique<io::ContactCsv>(dir + "/contacts.csv");
    if (scene.output.bead_forces)
      bead_force_csv = std::make_unique<io::BeadForceCsv>(dir + "/bead_forces.csv");
  }
  dem::Stepper stepper(s, threads);
  // Each output chunk's last step is recorded for these (the steps in between are not).
  stepper.set_record_contacts(contact_csv || bead_force_csv);
  stepper.evaluate_forces();  // set-up, outside the timed loop; with steps 0 the only evaluation
  auto write = [&] {
    if (particle_csv) particle_csv->write(s);
    if (wall_csv) wall_csv->write(s);
    if (contact_csv) contact_csv->write(s, stepper.candidates(), stepper.contact_record());
    if (bead_force_csv) bead_force_csv->write(s, stepper.contact_record());
  };
  write();
  const std::int64_t chunk =
      scene.output.every > 0 ? scene.output.every : std::max<std::int64_t>(1, scene.steps / 10);
  double wall_seconds = 0;
  std::int64_t done = 0;
  while (done < scene.steps) {
    const std::int64_t n = std::min(chunk, scene.steps - done);
    const auto t0 = std::chrono::steady_clock::now();
    stepper.run(n);
    wall_seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    done += n;
    if (scene.output.every > 0 || done == scene.steps) write();
    if (!opt.quiet) print_state(s);
  }
  if (particle_csv) particle_csv->close();
  if (wall_csv) wall_csv->close();
  if (contact_csv) contact_csv->close();
  if (bead_force_csv) bead_force_csv->close();
  print_summary(s);
  const double speed =
      wall_seconds > 0 ? double(done) * double(s.particles.size()) / wall_seconds : 0;
  std::printf("steps=%lld wall_s=%.3f particle_steps_per_s=%.4e\n", static_cast<long long>(done),
              wall_seconds, speed);
  return 0;
}

}  // namespace

void add_scene_command(CLI::App& app) {
  auto [cmd, opt] = add_subcommand<SceneOptions>(app, "scene",
                                                 "Run one DEM scene described in JSON "
                                                 "(the embedded default scene without FILE)");
  cmd->add_option("file", opt->file, "Scene JSON (docs/scene-format.md)")->check(input_file());
  cmd->add_option("--threads,-j", opt->threads, "Worker threads (default: the scene's)")
      ->check(thread_count());
  cmd->add_flag("--quiet,-q", opt->quiet, "Print only the summary");
  cmd->add_flag("--evaluate", opt->evaluate,
                "Only evaluate the forces of the state as given (steps 0: no history increment) "
                "and write the outputs of step 0");
  cmd->callback([opt] { run_scene(*opt); });
}

}  // namespace gs::cli
