#include "pipeline/stages/sweep_records.hpp"

#include <algorithm>

#include "analysis/local_strain.hpp"
#include "core/error.hpp"

namespace gs::pipeline {

using protocols::AcStepRecord;

namespace {

struct SeriesField {
  const char* name;
  const char* unit;
  std::vector<Real> AcStepRecord::*member;
};

constexpr SeriesField kSeries[] = {
    {"time", "s", &AcStepRecord::time},
    {"layer_height", "m", &AcStepRecord::layer_height},
    {"coordination", "", &AcStepRecord::coordination},
    {"slipping_ratio", "", &AcStepRecord::slipping_ratio},
    {"layer_kinetic", "J", &AcStepRecord::layer_kinetic},
    {"total_kinetic", "J", &AcStepRecord::total_kinetic},
    {"bottom_y", "m", &AcStepRecord::bottom_y},
    {"top_y", "m", &AcStepRecord::top_y},
    {"bottom_stress", "Pa", &AcStepRecord::bottom_stress},
    {"top_stress", "Pa", &AcStepRecord::top_stress},
};

struct ScalarField {
  const char* name;
  const char* unit;
  double (*get)(const AcStepRecord&);
  void (*set)(AcStepRecord&, double);
};

#define GS_SCALAR(field, unit, type)                                                            \
  ScalarField {                                                                                 \
#field, unit,                                                                               \
        [](const AcStepRecord&                                                                  \
               r) { return double(r.field); }, [](AcStepRecord & r,                             \
                                                  double v) { r.field = static_cast<type>(v); } \
  }

const ScalarField kScalars[] = {
    GS_SCALAR(stress, "Pa", Real),
    GS_SCALAR(omega, "rad s-1", Real),
    GS_SCALAR(amplitude, "m", Real),
    GS_SCALAR(drive_strain, "", Real),
    GS_SCALAR(start_time, "s", Real),
    GS_SCALAR(mean_height, "m", Real),
    GS_SCALAR(periods, "", int),
    GS_SCALAR(averaging_periods, "", int),
    GS_SCALAR(samples_per_period, "", int),
    GS_SCALAR(layer_beads, "", std::int64_t),
    GS_SCALAR(layer_mass, "kg", Real),
    GS_SCALAR(sample_mass, "kg", Real),
    GS_SCALAR(bottom_mean_stress, "Pa", Real),
    GS_SCALAR(bottom_period_min, "Pa", Real),
    GS_SCALAR(bottom_period_max, "Pa", Real),
    GS_SCALAR(top_mean_stress, "Pa", Real),
    GS_SCALAR(top_period_min, "Pa", Real),
    GS_SCALAR(top_period_max, "Pa", Real),
    GS_SCALAR(bottom_travel, "m", Real),
    GS_SCALAR(confined, "", bool),
    GS_SCALAR(drives, "", int),
    GS_SCALAR(dem_steps, "", std::int64_t),
    GS_SCALAR(settled, "", bool),
};
#undef GS_SCALAR

ColumnTable series_table(const AcStepRecord& r) {
  ColumnTable t;
  for (const SeriesField& f : kSeries) {
    t.names.push_back(f.name);
    t.units.push_back(f.unit);
    t.columns.push_back(r.*f.member);
  }
  for (std::size_t s = 0; s < r.slab_y.size(); ++s) {
    t.names.push_back("slab_" + std::to_string(s));
    t.units.push_back("m");
    t.columns.push_back(r.slab_y[s]);
  }
  return t;
}

void series_from_table(const ColumnTable& t, std::size_t first, std::size_t count,
                       AcStepRecord& r) {
  auto slice = [&](const std::vector<double>& c) {
    return std::vector<Real>(c.begin() + std::ptrdiff_t(first),
                             c.begin() + std::ptrdiff_t(first + count));
  };
  for (const SeriesField& f : kSeries) r.*f.member = slice(t.column(f.name));
  r.slab_y.clear();
  for (std::size_t s = 0;; ++s) {
    const std::string name = "slab_" + std::to_string(s);
    if (std::find(t.names.begin(), t.names.end(), name) == t.names.end()) break;
    r.slab_y.push_back(slice(t.column(name)));
  }
}

}  // namespace

std::vector<RecordColumn> ac_step_scalar_columns() {
  std::vector<RecordColumn> out;
  for (const ScalarField& f : kScalars) out.push_back({f.name, f.unit});
  return out;
}

std::vector<RecordColumn> ac_step_series_columns() {
  std::vector<RecordColumn> out;
  for (const SeriesField& f : kSeries) out.push_back({f.name, f.unit});
  return out;
}

void trim_record(AcStepRecord& r, SeriesStorage storage) {
  if (storage == SeriesStorage::full) return;
  const std::size_t keep =
      std::size_t(std::min(r.periods, r.averaging_periods + 1)) * std::size_t(r.samples_per_period);
  if (r.time.size() <= keep) return;
  const std::ptrdiff_t drop = std::ptrdiff_t(r.time.size() - keep);
  for (const SeriesField& f : kSeries) {
    auto& v = r.*f.member;
    v.erase(v.begin(), v.begin() + drop);
  }
  for (auto& v : r.slab_y) v.erase(v.begin(), v.begin() + drop);
}

Artifact step_artifact(const AcStepRecord& r) {
  Artifact a;
  for (const ScalarField& f : kScalars) a.summary[f.name] = f.get(r);
  a.summary["wall_seconds"] = r.wall_seconds;
  a.add_table("series", series_table(r));
  return a;
}

AcStepRecord step_from_artifact(const Artifact& a) {
  AcStepRecord r;
  for (const ScalarField& f : kScalars) f.set(r, a.summary.at(f.name).get<double>());
  r.wall_seconds = a.summary.value("wall_seconds", 0.0);
  const ColumnTable& t = a.table("series");
  series_from_table(t, 0, t.columns.empty() ? 0 : t.columns[0].size(), r);
  return r;
}

Artifact sweep_artifact(const std::vector<AcStepRecord>& records, const nlohmann::json& meta) {
  Artifact a;
  a.summary = meta;
  ColumnTable steps;
  for (const ScalarField& f : kScalars) {
    steps.names.push_back(f.name);
    steps.units.push_back(f.unit);
    steps.columns.emplace_back();
  }
  steps.names.insert(steps.names.end(), {"first_row", "rows"});
  steps.units.insert(steps.units.end(), {"", ""});
  steps.columns.resize(steps.names.size());
  ColumnTable series;
  std::vector<double> wall;
  std::size_t row = 0;
  for (std::size_t k = 0; k < records.size(); ++k) {
    const AcStepRecord& r = records[k];
    std::size_t c = 0;
    for (const ScalarField& f : kScalars) steps.columns[c++].push_back(f.get(r));
    steps.columns[c++].push_back(double(row));
    steps.columns[c++].push_back(double(r.time.size()));
    const ColumnTable t = series_table(r);
    if (k == 0) {
      series.names = t.names;
      series.units = t.units;
      series.names.push_back("step");
      series.units.push_back("");
      series.columns.resize(series.names.size());
    } else if (t.names.size() + 1 != series.names.size()) {
      throw InputError("sweep: the steps of one sweep recorded different slab counts");
    }
    for (std::size_t col = 0; col < t.columns.size(); ++col)
      series.columns[col].insert(series.columns[col].end(), t.columns[col].begin(),
                                 t.columns[col].end());
    series.columns.back().insert(series.columns.back().end(), r.time.size(), double(k));
    row += r.time.size();
    wall.push_back(r.wall_seconds);
  }
  a.summary["wall_seconds_per_step"] = wall;
  a.add_table("steps", std::move(steps));
  a.add_table("series", std::move(series));
  return a;
}

std::size_t sweep_step_count(const Artifact& sweep) {
  return sweep.table("steps").column("omega").size();
}

AcStepRecord sweep_step(const Artifact& sweep, std::size_t k) {
  const ColumnTable& steps = sweep.table("steps");
  AcStepRecord r;
  for (const ScalarField& f : kScalars) f.set(r, steps.column(f.name).at(k));
  const auto first = std::size_t(steps.column("first_row").at(k));
  const auto rows = std::size_t(steps.column("rows").at(k));
  series_from_table(sweep.table("series"), first, rows, r);
  return r;
}

double step_local_strain(const AcStepRecord& r) {
  analysis::OscillationOptions opt;
  opt.samples_per_period = std::size_t(r.samples_per_period);
  opt.periods_averaged = std::size_t(r.averaging_periods);
  opt.t0 = r.time.empty() ? 0.0 : r.time.front() - r.start_time;
  return analysis::local_strain(r.layer_height, r.omega, opt).amplitude;
}

nlohmann::json sweep_cost(const std::vector<AcStepRecord>& records,
                          const std::vector<protocols::ExecutedStep>& executed, double dt,
                          std::size_t spectrum_steps) {
  std::vector<std::int64_t> steps_per_level, dem_per_level;
  std::int64_t dem_steps = 0, periods = 0;
  double wall = 0;
  for (std::size_t k = 0; k < records.size(); ++k) {
    const auto level = std::size_t(k < executed.size() ? executed[k].level : 0);
    if (steps_per_level.size() <= level) {
      steps_per_level.resize(level + 1, 0);
      dem_per_level.resize(level + 1, 0);
    }
    ++steps_per_level[level];
    dem_per_level[level] += records[k].dem_steps;
    dem_steps += records[k].dem_steps;
    periods += records[k].periods;
    wall += records[k].wall_seconds;
  }
  return {{"executed_steps", records.size()},
          {"spectrum_steps", spectrum_steps},
          {"dem_steps", dem_steps},
          {"dt", dt},
          {"simulated_time", double(dem_steps) * dt},
          {"periods", periods},
          {"wall_seconds", wall},
          {"steps_per_level", steps_per_level},
          {"dem_steps_per_level", dem_per_level}};
}

}  // namespace gs::pipeline
