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

/// Writes a scalar result's fields (analysis/fields.hpp) as the columns of a one-row table.
struct RowWriter {
  Table& out;
  std::string prefix;
  void operator()(const char* key, double v) const { out.add_scalar(prefix + key, v); }
  void operator()(const char* key, const std::optional<double>& v) const {
    out.add_scalar(prefix + key, value_or_nan(v));
  }
  template <std::integral I>
  void operator()(const char* key, I v) const {
    out.add_scalar(prefix + key, static_cast<double>(v));
  }
  void operator()(const char* key, const Choice& c) const { out.add_scalar(prefix + key, c.code); }
  void operator()(const char*, const Harmonics& h) const {
    for (std::size_t k = 0; k < h.amplitudes.size(); ++k) {
      out.add_scalar(prefix + "amplitude_" + std::to_string(k + 1), h.amplitudes[k]);
      out.add_scalar(prefix + "phase_" + std::to_string(k + 1), h.phases[k]);
    }
  }
  template <ScalarResult T>
  void operator()(const char* key, const T& nested) const {
    fields(nested, RowWriter{out, prefix + key + "_"});
  }
};

/// Writes a series result's columns (analysis/fields.hpp) as table columns.
struct ColumnWriter {
  Table& out;
  void operator()(const char* key, const std::vector<double>& v) const { out.add_column(key, v); }
  void operator()(const char* key, const IfAny& v) const {
    if (!v.values.empty()) out.add_column(key, v.values);
  }
};

template <class T>
Table column_table(const T& result) {
  Table t;
  columns(result, ColumnWriter{t});
  return t;
}

}  // namespace

template <ScalarResult T>
Table to_table(const T& result) {
  Table t;
  fields(result, RowWriter{t, ""});
  return t;
}
template Table to_table(const SineFit&);
template Table to_table(const OscillationFit&);
template Table to_table(const CycleFit&);
template Table to_table(const ElasticModuli&);
template Table to_table(const PowerLawFit&);
template Table to_table(const SoundSpeed&);
template Table to_table(const Peak&);

Table to_table(const ModeShape& m) {
  return column_table(m);
}

Table to_table(const Spectrum& s) {
  return column_table(s);
}

Table to_table(const PeakSearch& s) {
  // One row per peak, the columns of a peak's one-row table (its fields' order).
  const Table blank = to_table(Peak{});
  std::vector<std::vector<double>> values(blank.cols());
  for (const Peak& p : s.peaks) {
    const Table row = to_table(p);
    for (std::size_t c = 0; c < row.cols(); ++c) values[c].push_back(row.column(c).front());
  }
  Table t;
  for (std::size_t c = 0; c < blank.cols(); ++c) t.add_column(blank.names()[c], values[c]);
  return t;
}

Table to_table(const ModeTracking& tr) {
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
  Table t;
  t.add_column("mode_id", id);
  t.add_column("step", step);
  t.add_column("drive_strain", drive);
  t.add_column("omega", omega);
  t.add_column("peak_height", height);
  t.add_column("fate", fate);
  t.add_column("merged_into", merged);
  t.add_column("end_step", end);
  return t;
}

Table to_table(const SofteningOnset& s) {
  Table t;
  t.add_scalar("onset", value_or_nan(s.onset));
  t.add_scalar("plateau_omega", s.plateau_omega);
  t.add_scalar("threshold_omega", s.threshold_omega);
  t.add_scalar("bracket_index", s.onset ? static_cast<double>(s.bracket_index) : -1.0);
  return t;
}

Table to_table(const HertzCollapse& h) {
  return column_table(h);
}

Table collapse_summary_table(const HertzCollapse& h) {
  Table t;
  t.add_scalar("spread_scaled", h.spread_scaled);
  t.add_scalar("spread_unscaled", value_or_nan(h.spread_unscaled));
  t.add_scalar("quality", value_or_nan(h.quality));
  t.add_scalar("overlap_points_scaled", static_cast<double>(h.overlap_points_scaled));
  t.add_scalar("overlap_points_unscaled", static_cast<double>(h.overlap_points_unscaled));
  return t;
}

}  // namespace gs::analysis
