#include "analysis/columns.hpp"

#include <concepts>
#include <limits>
#include <string>

#include "analysis/fields.hpp"

namespace gs::analysis {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

double value_or_nan(const std::optional<double>& v) {
  return v ? *v : kNaN;
}

/// Writes a scalar result's fields (analysis/fields.hpp) as the columns of a one-row table,
/// with the units of `units` (the result's units_of).
struct RowWriter {
  ColumnTable& out;
  std::string prefix;
  FieldUnits units;
  void add(const char* key, double v) const {
    out.add_scalar(prefix + key, v, unit_of(units, key));
  }
  void operator()(const char* key, double v) const { add(key, v); }
  void operator()(const char* key, const std::optional<double>& v) const {
    add(key, value_or_nan(v));
  }
  template <std::integral I>
  void operator()(const char* key, I v) const {
    add(key, static_cast<double>(v));
  }
  void operator()(const char* key, const Choice& c) const { add(key, c.code); }
  void operator()(const char*, const Harmonics& h) const {
    for (std::size_t k = 0; k < h.amplitudes.size(); ++k) {
      out.add_scalar(prefix + "amplitude_" + std::to_string(k + 1), h.amplitudes[k]);
      out.add_scalar(prefix + "phase_" + std::to_string(k + 1), h.phases[k], "rad");
    }
  }
  template <ScalarResult T>
  void operator()(const char* key, const T& nested) const {
    fields(nested, RowWriter{out, prefix + key + "_", units_of(nested)});
  }
};

/// Writes a series result's columns (analysis/fields.hpp) as table columns.
struct ColumnWriter {
  ColumnTable& out;
  FieldUnits units;
  void operator()(const char* key, const std::vector<double>& v) const {
    out.add_column(key, v, unit_of(units, key));
  }
  void operator()(const char* key, const IfAny& v) const {
    if (!v.values.empty()) (*this)(key, v.values);
  }
};

template <class T>
ColumnTable column_table(const T& result) {
  ColumnTable t;
  columns(result, ColumnWriter{t, units_of(result)});
  return t;
}

}  // namespace

template <ScalarResult T>
ColumnTable to_table(const T& result) {
  ColumnTable t;
  fields(result, RowWriter{t, "", units_of(result)});
  return t;
}
template ColumnTable to_table(const SineFit&);
template ColumnTable to_table(const OscillationFit&);
template ColumnTable to_table(const CycleFit&);
template ColumnTable to_table(const ElasticModuli&);
template ColumnTable to_table(const PowerLawFit&);
template ColumnTable to_table(const SoundSpeed&);
template ColumnTable to_table(const Peak&);

ColumnTable to_table(const ModeShape& m) {
  return column_table(m);
}

ColumnTable to_table(const Spectrum& s) {
  return column_table(s);
}

ColumnTable to_table(const PeakSearch& s) {
  // One row per peak, the columns of a peak's one-row table (its fields' order).
  ColumnTable t = to_table(Peak{});
  for (std::vector<double>& c : t.columns) c.clear();
  for (const Peak& p : s.peaks) {
    const ColumnTable row = to_table(p);
    for (std::size_t c = 0; c < row.cols(); ++c) t.columns[c].push_back(row.columns[c].front());
  }
  return t;
}

ColumnTable to_table(const ModeTracking& tr) {
  std::vector<double> id, step, drive, omega, height, fate, merged, end;
  for (const TrackedMode& m : tr.modes) {
    for (std::size_t k = 0; k < m.steps.size(); ++k) {
      id.push_back(m.id);
      step.push_back(static_cast<double>(m.steps[k]));
      drive.push_back(m.drive_strain[k]);
      omega.push_back(m.omega[k]);
      height.push_back(m.peak_height[k]);
      fate.push_back(static_cast<double>(m.fate));
      merged.push_back(m.merged_into ? *m.merged_into : -1.0);
      end.push_back(m.end_step ? static_cast<double>(*m.end_step) : -1.0);
    }
  }
  ColumnTable t;
  t.add_column("mode_id", id);
  t.add_column("step", step);
  t.add_column("drive_strain", drive);
  t.add_column("omega", omega, "rad s-1");
  t.add_column("peak_height", height);
  t.add_column("fate", fate);
  t.add_column("merged_into", merged);
  t.add_column("end_step", end);
  return t;
}

ColumnTable to_table(const SofteningOnset& s) {
  ColumnTable t;
  t.add_scalar("onset", value_or_nan(s.onset));
  t.add_scalar("plateau_omega", s.plateau_omega, "rad s-1");
  t.add_scalar("threshold_omega", s.threshold_omega, "rad s-1");
  t.add_scalar("bracket_index", s.onset ? static_cast<double>(s.bracket_index) : -1.0);
  return t;
}

ColumnTable to_table(const HertzCollapse& h) {
  return column_table(h);
}

ColumnTable collapse_summary_table(const HertzCollapse& h) {
  ColumnTable t;
  t.add_scalar("spread_scaled", h.spread_scaled);
  t.add_scalar("spread_unscaled", value_or_nan(h.spread_unscaled));
  t.add_scalar("quality", value_or_nan(h.quality));
  t.add_scalar("overlap_points_scaled", static_cast<double>(h.overlap_points_scaled));
  t.add_scalar("overlap_points_unscaled", static_cast<double>(h.overlap_points_unscaled));
  return t;
}

}  // namespace gs::analysis
