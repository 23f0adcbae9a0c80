#include "pipeline/report/export.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <map>
#include <set>

#include "core/error.hpp"
#include "io/atomic_write.hpp"
#include "io/hdf5/checkpoint.hpp"
#include "io/hdf5/snapshot.hpp"
#include "pipeline/hash/sha256.hpp"
#include "pipeline/provenance.hpp"
#include "pipeline/report/csv_table.hpp"
#include "pipeline/report/long_table.hpp"
#include "pipeline/stages/state_files.hpp"

namespace gs::pipeline {

namespace fs = std::filesystem;
using Json = nlohmann::json;

namespace {

using Row = LongTable::Row;

std::string c(double x) {
  return CsvTable::cell(x);
}
std::string c(const std::string& s) {
  return CsvTable::cell(s);
}

/// A JSON value as one cell: numbers exactly, booleans as 1/0, text quoted where needed.
std::string json_cell(const Json& j) {
  if (j.is_boolean()) return j.get<bool>() ? "1" : "0";
  if (j.is_number()) return c(j.get<double>());
  if (j.is_string()) return c(j.get<std::string>());
  return c(j.dump());
}

/// The coordinates the node has, in a fixed order: sweep, seed, stress_Pa, amplitude_m,
/// friction (a node of one sample has no sweep, amplitude or friction; a mode-tracking node no
/// amplitude; a collapse node no stress or amplitude).
Row coordinates(const NodeCoordinates& at) {
  Row row;
  if (!at.sweep.empty()) row.emplace_back("sweep", c(at.sweep));
  row.emplace_back("seed", std::to_string(at.seed));
  if (std::isfinite(at.stress)) row.emplace_back("stress_Pa", c(at.stress));
  if (std::isfinite(at.amplitude)) row.emplace_back("amplitude_m", c(at.amplitude));
  if (std::isfinite(at.friction)) row.emplace_back("friction", c(at.friction));
  return row;
}

Row with(Row row, std::string name, std::string cell) {
  row.emplace_back(std::move(name), std::move(cell));
  return row;
}

/// The workflow's settings that figure captions name: samples, preparation, sweep plans.
Json campaign_description(const Workflow& w) {
  const protocols::PackingParams& p = w.samples.packing;
  Json sweeps = Json::array();
  for (const SweepSpec& s : w.sweeps)
    sweeps.push_back({{"name", s.name},
                      {"stresses_Pa", s.stresses},
                      {"amplitudes_m", s.amplitudes},
                      {"friction", s.friction},
                      {"frequencies", s.omegas.size()},
                      {"omega_from_rad_s", s.omegas.empty() ? 0.0 : s.omegas.front()},
                      {"omega_to_rad_s", s.omegas.empty() ? 0.0 : s.omegas.back()},
                      {"periods", s.step.periods},
                      {"averaging_periods", s.step.averaging_periods},
                      {"samples_per_period", s.step.samples_per_period}});
  return {
      {"name", w.name},
      {"description", w.description},
      {"samples",
       {{"seeds", w.samples.seeds},
        {"beads", p.count},
        {"box_m", {{"lx", p.lx}, {"lz", p.lz}, {"height", p.height}}},
        {"stresses_Pa", w.samples.stresses},
        {"friction", p.material.friction}}},
      {"preparation_s",
       {{"compaction", w.preparation.compaction.duration},
        {"perturbation", w.preparation.perturbation.duration},
        {"relaxation", w.preparation.relaxation.duration}}},
      {"cycles", w.cycles.enabled},
      {"sweeps", sweeps},
      {"analysis",
       {{"softening_axis", w.analysis.softening_axis == StrainAxisChoice::local_strain
                               ? "local_strain"
                               : "drive_strain"},
        {"hertz_axis",
         w.analysis.hertz_axis == StrainAxisChoice::local_strain ? "local_strain" : "drive_strain"},
        {"hertz_mode", w.analysis.hertz_mode}}}};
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
  std::set<std::string> computed_by;  // distinct provenance records of the entries, as JSON
  for (std::size_t k = 0; k < campaign.nodes.size(); ++k) {
    // Export only reads: a corrupt entry is reported as missing and left for run to replace.
    const CacheStore::Check check =
        store.exists() ? store.check(campaign.nodes[k].key) : CacheStore::Check{};
    have[k] = check.state == CacheStore::State::valid;
    if (check.state == CacheStore::State::corrupt)
      store.warn(msg(check.problem, "; rerun the workflow to recompute ", campaign.nodes[k].label));
    if (!have[k]) {
      report.missing.push_back(campaign.nodes[k].label);
      continue;
    }
    const Json m = store.manifest(campaign.nodes[k].key);
    computed_by.insert(m.contains("provenance") ? m.at("provenance").dump()
                                                : Json({{"recorded", false}}).dump());
  }
  const std::vector<std::string> sample = {"seed", "stress_Pa"},
                                 step = {"sweep", "seed", "stress_Pa", "amplitude_m", "friction"},
                                 group = {"sweep", "seed", "stress_Pa", "friction"},
                                 branch = {"seed", "friction", "axis"};
  auto plus = [](std::vector<std::string> a, std::initializer_list<std::string> b) {
    a.insert(a.end(), b);
    return a;
  };
  LongTable samples(sample), moduli(plus(sample, {"note"})),
      power_laws({"seed", "quantity", "note"}), cycles(plus(sample, {"test"})), steps(step),
      peaks(plus(step, {"drive_strain", "peak"})), modes(plus(group, {"amplitude_m"})),
      softening(group), collapse(plus(branch, {"note"})), collapse_points(branch),
      layer(plus(group, {"mode"}));
  std::map<std::string, LongTable> spectra;        // file stem -> the sweep's rows of steps
  std::map<std::string, LongTable> other_tables;   // "<kind>_<table>.csv" of further node kinds
  std::map<std::size_t, ColumnTable> sweep_steps;  // sweep node -> its per-step scalars
  Json summary = {
      {"workflow", workflow.name}, {"nodes", campaign.nodes.size()}, {"missing", report.missing}};
  Json sweeps = Json::object(), power_law_summary = Json::object(), collapses = Json::object();

  for (std::size_t k = 0; k < campaign.nodes.size(); ++k) {
    if (!have[k]) continue;
    const NodeSpec& n = campaign.nodes[k];
    const Row at = coordinates(n.at);
    switch (n.kind) {
      case StageKind::packing:
        break;
      case StageKind::sample_file:
      case StageKind::preparation: {
        const Artifact a = load_entry_artifact(store, n.key);
        // Every field of the sample record, under the record's own key (its unit included).
        Row row = at;
        for (const auto& [name, value] : a.summary.at("sample").items())
          row.emplace_back(name, json_cell(value));
        // What the preparation cost (its stages may end early on their equilibrium criteria):
        // the prepared state's step count, which a resumed preparation carries on.
        row.emplace_back("preparation_dem_steps",
                         json_cell(Json(load_entry_state(store, n.key).step)));
        samples.add(row);
        const std::string snap = dir + "/snapshots/" + file_stem(n.label);
        fs::create_directories(snap);
        for (const char* f : {"snapshot.h5", "snapshot.xdmf"})
          fs::copy_file(store.entry_dir(n.key) + "/" + f, snap + "/" + f,
                        fs::copy_options::overwrite_existing);
        report.files.push_back("snapshots/" + file_stem(n.label) + "/snapshot.xdmf");
        break;
      }
      case StageKind::compression:
      case StageKind::shear: {
        const Artifact a = load_entry_artifact(store, n.key);
        append_table_rows(cycles, with(at, "test", to_string(n.kind)), a.table("cycle"), {},
                          "cycle_");
        break;
      }
      case StageKind::moduli: {
        const Artifact a = load_entry_artifact(store, n.key);
        if (!a.summary.value("available", false)) {
          moduli.add(with(at, "note", c(a.summary.value("reason", ""))));
          break;
        }
        // The shear reading the workflow did not choose (docs/analysis.md), beside the chosen one.
        Row lead = with(at, "note", "ok");
        const ColumnTable* other = a.has_table("moduli_other_shear_reading")
                                       ? &a.table("moduli_other_shear_reading")
                                       : nullptr;
        for (const char* name : {"bulk", "shear_modulus"}) {
          double value = std::numeric_limits<double>::quiet_NaN();
          for (std::size_t k = 0; other && k < other->names.size(); ++k)
            if (other->names[k] == name && !other->columns[k].empty())
              value = other->columns[k].front();
          lead = with(lead, std::string(name) + "_other_shear_reading_Pa", c(value));
        }
        append_table_rows(moduli, lead, a.table("moduli"));
        break;
      }
      case StageKind::moduli_vs_stress: {
        const Artifact a = load_entry_artifact(store, n.key);
        const Json fits = a.summary.value("power_law", Json::object());
        power_law_summary["seed " + std::to_string(n.at.seed)] = fits;
        for (const auto& [quantity, fit] : fits.items()) {
          const Row row = with(at, "quantity", c(quantity));
          if (a.has_table("power_law_" + quantity))
            append_table_rows(power_laws, with(row, "note", "ok"),
                              a.table("power_law_" + quantity));
          else
            power_laws.add(with(row, "note", c(fit.value("reason", ""))));
        }
        break;
      }
      case StageKind::sweep: {
        const Artifact a = load_entry_artifact(store, n.key);
        Sha256 h;
        digest_tables(a, h);
        sweeps[n.label] = {{"series_sha256", to_hex(h.digest())},
                           {"final_state_sha256", state_digest(load_entry_state(store, n.key))}};
        if (a.summary.contains("cost")) {
          // What the sweep cost, less its wall time: an export is the same bytes on every run.
          Json cost = a.summary.at("cost");
          cost.erase("wall_seconds");
          sweeps[n.label]["cost"] = cost;
        }
        sweep_steps[k] = a.table("steps");
        if (workflow.outputs.snapshot_sweep_end) {
          const std::string snap = dir + "/snapshots/" + file_stem(n.label);
          fs::create_directories(snap);
          io::write_snapshot(snap + "/snapshot.h5", load_entry_state(store, n.key));
          report.files.push_back("snapshots/" + file_stem(n.label) + "/snapshot.xdmf");
        }
        break;
      }
      case StageKind::spectrum: {
        // One row per AC step: the spectrum's measured values, then the step's own record
        // (mean height, layer mass, ... and whatever else the sweep stores per step).
        const Artifact a = load_entry_artifact(store, n.key);
        const ColumnTable& t = a.table("spectrum");
        const auto sweep = sweep_steps.find(n.inputs.at(0));
        LongTable& per_sweep = spectra.try_emplace(file_stem(n.label), step).first->second;
        const auto& omega = t.column("omega");
        for (std::size_t r = 0; r < omega.size(); ++r) {
          Row row = at;
          append_cells(row, t, r);
          if (sweep != sweep_steps.end()) {
            const auto& step_omega = sweep->second.column("omega");
            const auto s = std::find(step_omega.begin(), step_omega.end(), omega[r]);
            if (s != step_omega.end())
              append_cells(row, sweep->second, std::size_t(s - step_omega.begin()),
                           {"amplitude", "first_row", "rows"});
          }
          steps.add(row);
          per_sweep.add(row);
        }
        break;
      }
      case StageKind::peaks: {
        const Artifact a = load_entry_artifact(store, n.key);
        if (!a.has_table("peaks")) break;
        const ColumnTable& t = a.table("peaks");
        const Row row = with(at, "drive_strain", json_cell(a.summary.at("drive_strain")));
        for (std::size_t r = 0; r < t.column("omega").size(); ++r) {
          Row p = with(row, "peak", std::to_string(r));
          append_cells(p, t, r);
          peaks.add(p);
        }
        break;
      }
      case StageKind::mode_tracking: {
        const Artifact a = load_entry_artifact(store, n.key);
        if (!a.has_table("modes")) break;
        const ColumnTable& t = a.table("modes");
        const auto amplitudes = a.summary.at("amplitudes").get<std::vector<double>>();
        const auto& step = t.column("step");
        for (std::size_t r = 0; r < step.size(); ++r) {
          const auto s = std::size_t(step[r]);
          Row row =
              with(at, "amplitude_m", c(s < amplitudes.size() ? amplitudes[s] : std::nan("")));
          append_cells(row, t, r);
          modes.add(row);
        }
        append_table_rows(softening, at, a.table("softening"));
        break;
      }
      case StageKind::hertz_collapse: {
        const Artifact a = load_entry_artifact(store, n.key);
        const Row row = with(at, "axis", c(a.summary.value("axis", "")));
        if (!a.summary.value("available", false)) {
          collapse.add(with(row, "note", c(a.summary.value("reason", ""))));
          collapses[n.label] = {{"available", false}, {"reason", a.summary.value("reason", "")}};
          break;
        }
        // One row per branch: a tracked mode collapsed over the stresses.
        const ColumnTable& t = a.table("collapse");
        append_table_rows(collapse, with(row, "note", "ok"), t);
        Json branches = Json::array();
        for (std::size_t r = 0; r < t.column("mode_id").size(); ++r)
          branches.push_back({{"mode_id", t.column("mode_id").at(r)},
                              {"curves", t.column("curves").at(r)},
                              {"spread_scaled", t.column("spread_scaled").at(r)},
                              {"quality", t.column("quality").at(r)}});
        collapses[n.label] = {{"available", true}, {"branches", branches}};
        append_table_rows(collapse_points, row, a.table("scaled"));
        break;
      }
      case StageKind::layer_stats: {
        const Artifact a = load_entry_artifact(store, n.key);
        if (!a.has_table("layer")) break;
        append_table_rows(layer, with(at, "mode", json_cell(a.summary.value("mode", Json(0)))),
                          a.table("layer"));
        break;
      }
      default: {
        // A node kind without a table of its own above: each of its tables, as stored.
        const Artifact a = load_entry_artifact(store, n.key);
        for (const auto& [name, t] : a.tables)
          append_table_rows(other_tables[std::string(to_string(n.kind)) + "_" + name + ".csv"], at,
                            t);
        break;
      }
    }
  }
  const std::pair<const char*, LongTable*> tables[] = {
      {"samples.csv", &samples},       {"moduli_vs_stress.csv", &moduli},
      {"power_laws.csv", &power_laws}, {"cycles.csv", &cycles},
      {"steps.csv", &steps},           {"peaks.csv", &peaks},
      {"modes.csv", &modes},           {"softening.csv", &softening},
      {"collapse.csv", &collapse},     {"collapse_points.csv", &collapse_points},
      {"layer_stats.csv", &layer}};
  for (const auto& [name, table] : tables) {
    table->write(dir + "/" + name);
    report.files.push_back(name);
  }
  for (const auto& [name, table] : other_tables) {
    table.write(dir + "/" + name);
    report.files.push_back(name);
  }
  fs::create_directories(dir + "/spectra");
  for (const auto& [stem, table] : spectra) {
    table.write(dir + "/spectra/" + stem + ".csv");
    report.files.push_back("spectra/" + stem + ".csv");
  }
  Json computed = Json::array();
  for (const std::string& p : computed_by) computed.push_back(Json::parse(p));
  summary["provenance"] = {{"exported_by", provenance()}, {"computed_by", computed}};
  summary["campaign"] = campaign_description(workflow);
  summary["power_laws"] = power_law_summary;
  summary["collapse"] = collapses;
  summary["sweeps"] = sweeps;
  io::write_text_atomically(dir + "/summary.json", summary.dump(2) + '\n');
  report.files.push_back("summary.json");
  return report;
}

}  // namespace gs::pipeline
