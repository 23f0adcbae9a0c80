#include "pipeline/report/export.hpp"

#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>

#include "core/error.hpp"
#include "io/hdf5/atomic_write.hpp"
#include "io/hdf5/checkpoint.hpp"
#include "io/hdf5/snapshot.hpp"
#include "pipeline/hash/sha256.hpp"
#include "pipeline/report/csv_table.hpp"
#include "pipeline/stages/state_files.hpp"

namespace gs::pipeline {

namespace fs = std::filesystem;
using Json = nlohmann::json;

namespace {

std::string c(double x) {
  return CsvTable::cell(x);
}
std::string c(const std::string& s) {
  return CsvTable::cell(s);
}
double num(const Json& j) {
  return j.is_number() ? j.get<double>() : std::nan("");
}

/// "spectrum/main/s1/100kPa/A=1e-07/mu=0.22" -> "main_s1_100kPa_A=1e-07_mu=0.22".
std::string file_stem(const std::string& label) {
  std::string s = label.substr(label.find('/') + 1);
  for (char& ch : s)
    if (ch == '/') ch = '_';
  return s;
}

/// SHA-256 over the little-endian bytes of every column of every table, in order: equal
/// digests mean bitwise-equal data.
void digest_tables(const Artifact& a, Sha256& h) {
  for (const auto& [name, t] : a.tables) {
    h.update(name);
    for (std::size_t col = 0; col < t.columns.size(); ++col) {
      h.update(t.names[col]);
      for (double v : t.columns[col]) {
        std::uint64_t bits;
        std::memcpy(&bits, &v, 8);
        std::uint8_t bytes[8];
        for (int b = 0; b < 8; ++b) bytes[b] = std::uint8_t(bits >> (8 * b));
        h.update(std::span<const std::uint8_t>(bytes, 8));
      }
    }
  }
}

void digest_vectors(const std::vector<Vec3>& v, Sha256& h) {
  for (const Vec3& x : v)
    for (int k = 0; k < 3; ++k) {
      std::uint64_t bits;
      const double d = x[k];
      std::memcpy(&bits, &d, 8);
      std::uint8_t bytes[8];
      for (int b = 0; b < 8; ++b) bytes[b] = std::uint8_t(bits >> (8 * b));
      h.update(std::span<const std::uint8_t>(bytes, 8));
    }
}

std::string state_digest(const dem::DemState& s) {
  Sha256 h;
  digest_vectors(s.particles.position, h);
  digest_vectors(s.particles.velocity, h);
  digest_vectors(s.particles.angular_velocity, h);
  digest_vectors(s.pairs.tangential_displacement, h);
  h.update(msg(s.step, " ", CsvTable::cell(s.time), " ", CsvTable::cell(s.walls[0].y), " ",
               CsvTable::cell(s.walls[1].y)));
  return to_hex(h.digest());
}

}  // namespace

ExportReport export_campaign(const Workflow& workflow, const Campaign& campaign, CacheStore& store,
                             const std::string& dir) {
  ExportReport report;
  fs::create_directories(dir);
  std::vector<char> have(campaign.nodes.size(), 0);
  for (std::size_t k = 0; k < campaign.nodes.size(); ++k) {
    // Export only reads: a corrupt entry is reported as missing and left for run to replace.
    const CacheStore::Check check =
        store.exists() ? store.check(campaign.nodes[k].key) : CacheStore::Check{};
    have[k] = check.state == CacheStore::State::valid;
    if (check.state == CacheStore::State::corrupt)
      store.warn(msg(check.problem, "; rerun the workflow to recompute ", campaign.nodes[k].label));
    if (!have[k]) report.missing.push_back(campaign.nodes[k].label);
  }
  CsvTable samples({"seed", "stress_Pa", "height_m", "packing_fraction", "coordination",
                    "coordination_without_rattlers", "rattlers", "small_beads", "large_beads",
                    "mass_kg", "stress_bottom_Pa", "stress_top_Pa"});
  CsvTable moduli({"seed", "stress_Pa", "bulk_modulus_Pa", "shear_modulus_Pa", "young_Pa",
                   "poisson", "compression_slope_Pa", "shear_slope_Pa", "compression_r2",
                   "shear_r2", "note"});
  CsvTable peaks({"sweep", "seed", "stress_Pa", "amplitude_m", "friction", "drive_strain", "peak",
                  "omega_rad_s", "height", "omega_uncertainty_rad_s", "prominence",
                  "half_power_width_rad_s", "q_factor", "refined"});
  CsvTable modes({"sweep", "seed", "stress_Pa", "friction", "mode_id", "step", "amplitude_m",
                  "drive_strain", "omega_rad_s", "peak_height", "fate", "merged_into"});
  CsvTable softening({"sweep", "seed", "stress_Pa", "friction", "mode_id", "onset_strain",
                      "plateau_omega_rad_s", "threshold_omega_rad_s"});
  CsvTable collapse({"sweep", "seed", "friction", "mode", "axis", "spread_scaled",
                     "spread_unscaled", "quality", "overlap_points_scaled",
                     "overlap_points_unscaled", "note"});
  CsvTable collapse_points(
      {"sweep", "seed", "friction", "stress_Pa", "scaled_strain", "scaled_omega_rad_s"});
  CsvTable layer({"sweep", "seed", "stress_Pa", "friction", "amplitude_m", "drive_strain",
                  "omega_rad_s", "local_strain", "coordination", "slipping_ratio", "v_local_m_s",
                  "v_drive_m_s", "velocity_ratio"});
  Json summary = {
      {"workflow", workflow.name}, {"nodes", campaign.nodes.size()}, {"missing", report.missing}};
  Json sweeps = Json::object(), power_laws = Json::object(), collapses = Json::object();
  fs::create_directories(dir + "/spectra");

  for (std::size_t k = 0; k < campaign.nodes.size(); ++k) {
    if (!have[k]) continue;
    const NodeSpec& n = campaign.nodes[k];
    const NodeCoordinates& at = n.at;
    const std::string seed = std::to_string(at.seed);
    switch (n.kind) {
      case StageKind::preparation: {
        const Artifact a = load_entry_artifact(store, n.key);
        const Json& s = a.summary.at("sample");
        samples.add(
            {seed, c(at.stress), c(num(s.value("height", Json()))),
             c(num(s.value("packing_fraction", Json()))), c(num(s.value("coordination", Json()))),
             c(num(s.value("coordination_without_rattlers", Json()))),
             c(num(s.value("rattlers", Json()))), c(num(s.value("small_beads", Json()))),
             c(num(s.value("large_beads", Json()))), c(num(s.value("mass", Json()))),
             c(num(s.value("stress_bottom", Json()))), c(num(s.value("stress_top", Json())))});
        const std::string snap = dir + "/snapshots/" + file_stem(n.label);
        fs::create_directories(snap);
        for (const char* f : {"snapshot.h5", "snapshot.xdmf"})
          fs::copy_file(store.entry_dir(n.key) + "/" + f, snap + "/" + f,
                        fs::copy_options::overwrite_existing);
        report.files.push_back("snapshots/" + file_stem(n.label) + "/snapshot.xdmf");
        break;
      }
      case StageKind::moduli: {
        const Artifact a = load_entry_artifact(store, n.key);
        if (!a.summary.value("available", false)) {
          moduli.add({seed, c(at.stress), "", "", "", "", "", "", "", "",
                      c(a.summary.value("reason", ""))});
          break;
        }
        const io::ColumnTable& t = a.table("moduli");
        auto v = [&](const char* name) { return c(column(t, name).at(0)); };
        moduli.add({seed, c(at.stress), v("bulk"), v("shear_modulus"), v("young"), v("poisson"),
                    v("compression_slope"), v("shear_slope"), v("compression_r_squared"),
                    v("shear_r_squared"), ""});
        break;
      }
      case StageKind::moduli_vs_stress: {
        const Artifact a = load_entry_artifact(store, n.key);
        power_laws["seed " + seed] = a.summary.value("power_law", Json());
        break;
      }
      case StageKind::sweep: {
        const Artifact a = load_entry_artifact(store, n.key);
        Sha256 h;
        digest_tables(a, h);
        sweeps[n.label] = {{"series_sha256", to_hex(h.digest())},
                           {"final_state_sha256", state_digest(load_entry_state(store, n.key))}};
        if (workflow.outputs.snapshot_sweep_end) {
          const std::string snap = dir + "/snapshots/" + file_stem(n.label);
          fs::create_directories(snap);
          io::write_snapshot(snap + "/snapshot.h5", load_entry_state(store, n.key));
          report.files.push_back("snapshots/" + file_stem(n.label) + "/snapshot.xdmf");
        }
        break;
      }
      case StageKind::spectrum: {
        const Artifact a = load_entry_artifact(store, n.key);
        const io::ColumnTable& t = a.table("spectrum");
        CsvTable out({"omega_rad_s", "local_strain", "phase_rad", "drive_strain", "transfer",
                      "coordination", "slipping_ratio", "layer_kinetic_energy_J"});
        const auto& omega = column(t, "omega");
        for (std::size_t r = 0; r < omega.size(); ++r)
          out.add({c(omega[r]), c(column(t, "local_strain")[r]), c(column(t, "phase")[r]),
                   c(column(t, "drive_strain")[r]), c(column(t, "transfer")[r]),
                   c(column(t, "coordination")[r]), c(column(t, "slipping_ratio")[r]),
                   c(column(t, "kinetic_energy")[r])});
        const std::string file = "spectra/" + file_stem(n.label) + ".csv";
        out.write(dir + "/" + file);
        report.files.push_back(file);
        break;
      }
      case StageKind::peaks: {
        const Artifact a = load_entry_artifact(store, n.key);
        if (!a.has_table("peaks")) break;
        const io::ColumnTable& t = a.table("peaks");
        const auto& omega = column(t, "omega");
        for (std::size_t r = 0; r < omega.size(); ++r)
          peaks.add({c(at.sweep), seed, c(at.stress), c(at.amplitude), c(at.friction),
                     c(num(a.summary.value("drive_strain", Json()))), std::to_string(r),
                     c(omega[r]), c(column(t, "height")[r]), c(column(t, "omega_uncertainty")[r]),
                     c(column(t, "prominence")[r]), c(column(t, "half_power_width")[r]),
                     c(column(t, "q_factor")[r]), c(column(t, "refined")[r])});
        break;
      }
      case StageKind::mode_tracking: {
        const Artifact a = load_entry_artifact(store, n.key);
        if (!a.has_table("modes")) break;
        const io::ColumnTable& t = a.table("modes");
        const auto amplitudes = a.summary.at("amplitudes").get<std::vector<double>>();
        const auto& id = column(t, "mode_id");
        for (std::size_t r = 0; r < id.size(); ++r) {
          const auto step = std::size_t(column(t, "step")[r]);
          modes.add({c(at.sweep), seed, c(at.stress), c(at.friction), c(id[r]), c(double(step)),
                     c(step < amplitudes.size() ? amplitudes[step] : std::nan("")),
                     c(column(t, "drive_strain")[r]), c(column(t, "omega")[r]),
                     c(column(t, "peak_height")[r]), c(column(t, "fate")[r]),
                     c(column(t, "merged_into")[r])});
        }
        const io::ColumnTable& s = a.table("softening");
        for (std::size_t r = 0; r < column(s, "mode_id").size(); ++r)
          softening.add({c(at.sweep), seed, c(at.stress), c(at.friction),
                         c(column(s, "mode_id")[r]), c(column(s, "onset")[r]),
                         c(column(s, "plateau_omega")[r]), c(column(s, "threshold_omega")[r])});
        break;
      }
      case StageKind::hertz_collapse: {
        const Artifact a = load_entry_artifact(store, n.key);
        const std::string mode = std::to_string(a.summary.value("mode", 0));
        const std::string axis = a.summary.value("axis", "");
        if (!a.summary.value("available", false)) {
          collapse.add({c(at.sweep), seed, c(at.friction), mode, axis, "", "", "", "", "",
                        c(a.summary.value("reason", ""))});
          collapses[n.label] = {{"available", false}, {"reason", a.summary.value("reason", "")}};
          break;
        }
        const io::ColumnTable& t = a.table("collapse");
        auto v = [&](const char* name) { return c(column(t, name).at(0)); };
        collapse.add({c(at.sweep), seed, c(at.friction), mode, axis, v("spread_scaled"),
                      v("spread_unscaled"), v("quality"), v("overlap_points_scaled"),
                      v("overlap_points_unscaled"), ""});
        collapses[n.label] = {{"available", true},
                              {"spread_scaled", column(t, "spread_scaled").at(0)},
                              {"quality", num(Json(column(t, "quality").at(0)))}};
        const io::ColumnTable& p = a.table("scaled");
        for (std::size_t r = 0; r < column(p, "stress").size(); ++r)
          collapse_points.add({c(at.sweep), seed, c(at.friction), c(column(p, "stress")[r]),
                               c(column(p, "scaled_strain")[r]), c(column(p, "scaled_omega")[r])});
        break;
      }
      case StageKind::layer_stats: {
        const Artifact a = load_entry_artifact(store, n.key);
        if (!a.has_table("layer")) break;
        const io::ColumnTable& t = a.table("layer");
        for (std::size_t r = 0; r < column(t, "amplitude").size(); ++r) {
          std::vector<std::string> row = {c(at.sweep), seed, c(at.stress), c(at.friction)};
          for (const char* name :
               {"amplitude", "drive_strain", "omega", "local_strain", "coordination",
                "slipping_ratio", "v_local", "v_drive", "velocity_ratio"})
            row.push_back(c(column(t, name)[r]));
          layer.add(std::move(row));
        }
        break;
      }
      default:
        break;
    }
  }
  const std::pair<const char*, CsvTable*> tables[] = {{"samples.csv", &samples},
                                                      {"moduli_vs_stress.csv", &moduli},
                                                      {"peaks.csv", &peaks},
                                                      {"modes.csv", &modes},
                                                      {"softening.csv", &softening},
                                                      {"collapse.csv", &collapse},
                                                      {"collapse_points.csv", &collapse_points},
                                                      {"layer_stats.csv", &layer}};
  for (const auto& [name, table] : tables) {
    table->write(dir + "/" + name);
    report.files.push_back(name);
  }
  summary["power_laws"] = power_laws;
  summary["collapse"] = collapses;
  summary["sweeps"] = sweeps;
  io::write_atomically(dir + "/summary.json", [&](const std::string& temporary) {
    std::ofstream out(temporary);
    out << summary.dump(2) << '\n';
    if (!out.flush()) throw InputError(msg("cannot write ", temporary));
  });
  report.files.push_back("summary.json");
  return report;
}

}  // namespace gs::pipeline
