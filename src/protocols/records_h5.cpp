#include "protocols/records_h5.hpp"

#include <climits>

#include "core/error.hpp"

namespace gs::protocols {

namespace h5 = io::h5;

namespace {

constexpr const char* kStageReport = "stage_report";
constexpr const char* kSampleRecord = "sample_record";
constexpr const char* kPackingReport = "packing_report";
constexpr const char* kCycleSeries = "cycle_series";
constexpr const char* kAcStepRecord = "ac_step_record";

h5::Where attribute_where(const h5::Object& object, const std::string& name) {
  h5::Where w = object.where();
  w.path += "@" + name;
  return w;
}

h5::Group create_record(const h5::Group& parent, const std::string& name, const char* type) {
  h5::Group g = parent.create_group(name);
  h5::write_attribute(g, "record_type", type);
  return g;
}

/// Opens a record group and checks its type, so that, e.g., a stage report is never read as a
/// sample record with zeros where its fields would be.
h5::Group open_record(const h5::Group& parent, const std::string& name, const char* type) {
  h5::Group g = parent.open_group(name);
  const std::string found = h5::read_string_attribute(g, "record_type");
  if (found != type)
    h5::fail_plain(g.where(),
                   msg("holds a record of type \"", found, "\", expected \"", type, "\""));
  return g;
}

int read_int32_attribute(const h5::Object& object, const std::string& name) {
  const std::int64_t v = h5::read_int_attribute(object, name);
  if (v < INT_MIN || v > INT_MAX)
    h5::fail_plain(attribute_where(object, name), msg("= ", v, " does not fit an int"));
  return static_cast<int>(v);
}

/// The series length stored on the group; every series dataset must have exactly this many
/// values, so a truncated or mismatched series is an error rather than a silently short vector.
std::size_t read_sample_count(const h5::Group& g) {
  const std::int64_t n = h5::read_int_attribute(g, "samples");
  if (n < 0) h5::fail_plain(attribute_where(g, "samples"), msg("= ", n, " is negative"));
  return static_cast<std::size_t>(n);
}

void write_series(const h5::Group& g, const std::string& name, const std::vector<Real>& values,
                  const char* units) {
  const h5::Dataset d = h5::write_array<double>(g, name, values);
  h5::write_attribute(d, "units", units);
}

/// The units are checked too: a dataset whose units differ means something else.
void check_units(const h5::Group& g, const std::string& name, const char* units) {
  const h5::Dataset d = g.open_dataset(name);
  const std::string found = h5::read_string_attribute(d, "units");
  if (found != units)
    h5::fail_plain(attribute_where(d, "units"),
                   msg("is \"", found, "\", expected \"", units, "\""));
}

std::vector<Real> read_series(const h5::Group& g, const std::string& name, std::size_t samples,
                              const char* units) {
  std::vector<Real> values = h5::read_array<double>(g, name, samples);
  check_units(g, name, units);
  return values;
}

StageEnd parse_stage_end(const h5::Group& g) {
  const std::string text = h5::read_string_attribute(g, "end");
  for (StageEnd e : {StageEnd::completed, StageEnd::criterion, StageEnd::stopped})
    if (text == to_string(e)) return e;
  h5::fail_plain(attribute_where(g, "end"),
                 msg("is \"", text, "\", expected completed, criterion or stopped"));
}

}  // namespace

// --- StageReport --------------------------------------------------------------------------------

h5::Group write_record(const h5::Group& parent, const std::string& name, const StageReport& r) {
  const auto lock = h5::lock_library();
  h5::Group g = create_record(parent, name, kStageReport);
  h5::write_attribute(g, "stage", r.stage);
  h5::write_attribute(g, "end", to_string(r.end));
  h5::write_attribute(g, "reason", r.reason);
  h5::write_attribute(g, "simulated_time_s", r.simulated_time);
  h5::write_attribute(g, "steps", r.steps);
  h5::write_attribute(g, "wall_seconds", r.wall_seconds);
  return g;
}

StageReport read_stage_report(const h5::Group& parent, const std::string& name) {
  const auto lock = h5::lock_library();
  const h5::Group g = open_record(parent, name, kStageReport);
  StageReport r;
  r.stage = h5::read_string_attribute(g, "stage");
  r.end = parse_stage_end(g);
  r.reason = h5::read_string_attribute(g, "reason");
  r.simulated_time = h5::read_double_attribute(g, "simulated_time_s");
  r.steps = h5::read_int_attribute(g, "steps");
  r.wall_seconds = h5::read_double_attribute(g, "wall_seconds");
  return r;
}

// --- SampleRecord -------------------------------------------------------------------------------

h5::Group write_record(const h5::Group& parent, const std::string& name, const SampleRecord& r) {
  const auto lock = h5::lock_library();
  h5::Group g = create_record(parent, name, kSampleRecord);
  h5::write_attribute(g, "height_m", r.height);
  h5::write_attribute(g, "packing_fraction", r.packing_fraction);
  h5::write_attribute(g, "coordination", r.coordination);
  h5::write_attribute(g, "coordination_without_rattlers", r.coordination_without_rattlers);
  h5::write_attribute(g, "rattlers", r.rattlers);
  h5::write_attribute(g, "small_beads", r.small_beads);
  h5::write_attribute(g, "large_beads", r.large_beads);
  h5::write_attribute(g, "mass_kg", r.mass);
  h5::write_attribute(g, "stress_bottom_Pa", r.stress_bottom);
  h5::write_attribute(g, "stress_top_Pa", r.stress_top);
  h5::write_attribute(g, "kinetic_translational_J", r.kinetic_translational);
  h5::write_attribute(g, "kinetic_rotational_J", r.kinetic_rotational);
  h5::write_attribute(g, "elastic_energy_J", r.elastic_energy);
  return g;
}

SampleRecord read_sample_record(const h5::Group& parent, const std::string& name) {
  const auto lock = h5::lock_library();
  const h5::Group g = open_record(parent, name, kSampleRecord);
  SampleRecord r;
  r.height = h5::read_double_attribute(g, "height_m");
  r.packing_fraction = h5::read_double_attribute(g, "packing_fraction");
  r.coordination = h5::read_double_attribute(g, "coordination");
  r.coordination_without_rattlers = h5::read_double_attribute(g, "coordination_without_rattlers");
  r.rattlers = h5::read_int_attribute(g, "rattlers");
  r.small_beads = h5::read_int_attribute(g, "small_beads");
  r.large_beads = h5::read_int_attribute(g, "large_beads");
  r.mass = h5::read_double_attribute(g, "mass_kg");
  r.stress_bottom = h5::read_double_attribute(g, "stress_bottom_Pa");
  r.stress_top = h5::read_double_attribute(g, "stress_top_Pa");
  r.kinetic_translational = h5::read_double_attribute(g, "kinetic_translational_J");
  r.kinetic_rotational = h5::read_double_attribute(g, "kinetic_rotational_J");
  r.elastic_energy = h5::read_double_attribute(g, "elastic_energy_J");
  return r;
}

// --- RandomPackingReport ------------------------------------------------------------------------

h5::Group write_record(const h5::Group& parent, const std::string& name,
                       const dem::RandomPackingReport& r) {
  const auto lock = h5::lock_library();
  h5::Group g = create_record(parent, name, kPackingReport);
  h5::write_attribute(g, "small", r.small);
  h5::write_attribute(g, "large", r.large);
  h5::write_attribute(g, "packing_fraction", r.packing_fraction);
  return g;
}

dem::RandomPackingReport read_packing_report(const h5::Group& parent, const std::string& name) {
  const auto lock = h5::lock_library();
  const h5::Group g = open_record(parent, name, kPackingReport);
  dem::RandomPackingReport r;
  r.small = h5::read_int_attribute(g, "small");
  r.large = h5::read_int_attribute(g, "large");
  r.packing_fraction = h5::read_double_attribute(g, "packing_fraction");
  return r;
}

// --- CycleSeries --------------------------------------------------------------------------------

h5::Group write_record(const h5::Group& parent, const std::string& name, const CycleSeries& r) {
  const auto lock = h5::lock_library();
  const h5::Where where = parent.where().child(name);
  if (r.strain.size() != r.time.size() || r.stress.size() != r.time.size())
    h5::fail_plain(where, msg("series of unequal lengths: time ", r.time.size(), ", strain ",
                              r.strain.size(), ", stress ", r.stress.size()));
  h5::Group g = create_record(parent, name, kCycleSeries);
  h5::write_attribute(g, "kind", r.kind);
  h5::write_attribute(g, "lid_speed_m_s", r.lid_speed);
  h5::write_attribute(g, "leg_time_s", r.leg_time);
  h5::write_attribute(g, "reference_height_m", r.reference_height);
  h5::write_attribute(g, "inertial_number", r.inertial_number);
  h5::write_attribute(g, "wave_speed_estimate_m_s", r.wave_speed_estimate);
  h5::write_attribute(g, "samples", std::int64_t(r.time.size()));
  write_series(g, "time_s", r.time, "s");
  write_series(g, "strain", r.strain, "1");
  write_series(g, "stress_Pa", r.stress, "Pa");
  write_record(g, "report", r.report);
  return g;
}

CycleSeries read_cycle_series(const h5::Group& parent, const std::string& name) {
  const auto lock = h5::lock_library();
  const h5::Group g = open_record(parent, name, kCycleSeries);
  CycleSeries r;
  r.kind = h5::read_string_attribute(g, "kind");
  r.lid_speed = h5::read_double_attribute(g, "lid_speed_m_s");
  r.leg_time = h5::read_double_attribute(g, "leg_time_s");
  r.reference_height = h5::read_double_attribute(g, "reference_height_m");
  r.inertial_number = h5::read_double_attribute(g, "inertial_number");
  r.wave_speed_estimate = h5::read_double_attribute(g, "wave_speed_estimate_m_s");
  const std::size_t n = read_sample_count(g);
  r.time = read_series(g, "time_s", n, "s");
  r.strain = read_series(g, "strain", n, "1");
  r.stress = read_series(g, "stress_Pa", n, "Pa");
  r.report = read_stage_report(g, "report");
  return r;
}

// --- AcStepRecord -------------------------------------------------------------------------------

namespace {

/// The per-sample series of an AC step, in one place so that writer and reader agree.
struct AcSeries {
  const char* name;
  const char* units;
  std::vector<Real> AcStepRecord::*member;
};

constexpr AcSeries kAcSeries[] = {
    {"time_s", "s", &AcStepRecord::time},
    {"layer_height_m", "m", &AcStepRecord::layer_height},
    {"coordination", "1", &AcStepRecord::coordination},
    {"slipping_ratio", "1", &AcStepRecord::slipping_ratio},
    {"layer_kinetic_J", "J", &AcStepRecord::layer_kinetic},
    {"total_kinetic_J", "J", &AcStepRecord::total_kinetic},
    {"bottom_y_m", "m", &AcStepRecord::bottom_y},
    {"top_y_m", "m", &AcStepRecord::top_y},
    {"bottom_stress_Pa", "Pa", &AcStepRecord::bottom_stress},
    {"top_stress_Pa", "Pa", &AcStepRecord::top_stress},
};

struct AcConfinement {
  const char* name;
  Real AcStepRecord::*member;
};

constexpr AcConfinement kAcConfinement[] = {
    {"bottom_mean_stress_Pa", &AcStepRecord::bottom_mean_stress},
    {"bottom_period_min_Pa", &AcStepRecord::bottom_period_min},
    {"bottom_period_max_Pa", &AcStepRecord::bottom_period_max},
    {"top_mean_stress_Pa", &AcStepRecord::top_mean_stress},
    {"top_period_min_Pa", &AcStepRecord::top_period_min},
    {"top_period_max_Pa", &AcStepRecord::top_period_max},
    {"bottom_travel_m", &AcStepRecord::bottom_travel},
};

}  // namespace

h5::Group write_record(const h5::Group& parent, const std::string& name, const AcStepRecord& r) {
  const auto lock = h5::lock_library();
  const h5::Where where = parent.where().child(name);
  const std::size_t n = r.time.size();
  for (const AcSeries& s : kAcSeries)
    if ((r.*s.member).size() != n)
      h5::fail_plain(
          where, msg("series ", s.name, " has ", (r.*s.member).size(), " samples, time_s has ", n));
  std::vector<double> slabs;
  slabs.reserve(r.slab_y.size() * n);
  for (std::size_t k = 0; k < r.slab_y.size(); ++k) {
    if (r.slab_y[k].size() != n)
      h5::fail_plain(where,
                     msg("slab ", k, " has ", r.slab_y[k].size(), " samples, time_s has ", n));
    slabs.insert(slabs.end(), r.slab_y[k].begin(), r.slab_y[k].end());
  }
  h5::Group g = create_record(parent, name, kAcStepRecord);
  h5::write_attribute(g, "stress_Pa", r.stress);
  h5::write_attribute(g, "omega_rad_s", r.omega);
  h5::write_attribute(g, "amplitude_m", r.amplitude);
  h5::write_attribute(g, "drive_strain", r.drive_strain);
  h5::write_attribute(g, "start_time_s", r.start_time);
  h5::write_attribute(g, "mean_height_m", r.mean_height);
  h5::write_attribute(g, "periods", std::int64_t(r.periods));
  h5::write_attribute(g, "averaging_periods", std::int64_t(r.averaging_periods));
  h5::write_attribute(g, "samples_per_period", std::int64_t(r.samples_per_period));
  h5::write_attribute(g, "layer_beads", r.layer_beads);
  h5::write_attribute(g, "layer_mass_kg", r.layer_mass);
  h5::write_attribute(g, "sample_mass_kg", r.sample_mass);
  h5::write_attribute(g, "wall_seconds", r.wall_seconds);
  for (const AcConfinement& c : kAcConfinement) h5::write_attribute(g, c.name, r.*c.member);
  h5::write_attribute(g, "confined", std::int64_t(r.confined));
  h5::write_attribute(g, "drives", std::int64_t(r.drives));
  h5::write_attribute(g, "dem_steps", r.dem_steps);
  h5::write_attribute(g, "settled", std::int64_t(r.settled));
  h5::write_attribute(g, "samples", std::int64_t(n));
  h5::write_attribute(g, "slabs", std::int64_t(r.slab_y.size()));
  for (const AcSeries& s : kAcSeries) write_series(g, s.name, r.*s.member, s.units);
  const h5::Dataset d = h5::write_array_nd<double>(g, "slab_y_m", slabs, {r.slab_y.size(), n});
  h5::write_attribute(d, "units", "m");
  return g;
}

AcStepRecord read_ac_step_record(const h5::Group& parent, const std::string& name) {
  const auto lock = h5::lock_library();
  const h5::Group g = open_record(parent, name, kAcStepRecord);
  AcStepRecord r;
  r.stress = h5::read_double_attribute(g, "stress_Pa");
  r.omega = h5::read_double_attribute(g, "omega_rad_s");
  r.amplitude = h5::read_double_attribute(g, "amplitude_m");
  r.drive_strain = h5::read_double_attribute(g, "drive_strain");
  r.start_time = h5::read_double_attribute(g, "start_time_s");
  r.mean_height = h5::read_double_attribute(g, "mean_height_m");
  r.periods = read_int32_attribute(g, "periods");
  r.averaging_periods = read_int32_attribute(g, "averaging_periods");
  r.samples_per_period = read_int32_attribute(g, "samples_per_period");
  r.layer_beads = h5::read_int_attribute(g, "layer_beads");
  r.layer_mass = h5::read_double_attribute(g, "layer_mass_kg");
  r.sample_mass = h5::read_double_attribute(g, "sample_mass_kg");
  r.wall_seconds = h5::read_double_attribute(g, "wall_seconds");
  for (const AcConfinement& c : kAcConfinement) r.*c.member = h5::read_double_attribute(g, c.name);
  r.confined = h5::read_int_attribute(g, "confined") != 0;
  r.drives = int(h5::read_int_attribute(g, "drives"));
  r.dem_steps = h5::read_int_attribute(g, "dem_steps");
  r.settled = h5::read_int_attribute(g, "settled") != 0;
  const std::size_t n = read_sample_count(g);
  const std::int64_t slabs = h5::read_int_attribute(g, "slabs");
  if (slabs < 0) h5::fail_plain(attribute_where(g, "slabs"), msg("= ", slabs, " is negative"));
  for (const AcSeries& s : kAcSeries) r.*s.member = read_series(g, s.name, n, s.units);
  const std::vector<double> flat =
      h5::read_array_nd<double>(g, "slab_y_m", {hsize_t(slabs), hsize_t(n)});
  check_units(g, "slab_y_m", "m");
  r.slab_y.resize(std::size_t(slabs));
  for (std::size_t k = 0; k < r.slab_y.size(); ++k)
    r.slab_y[k].assign(flat.begin() + std::ptrdiff_t(k * n),
                       flat.begin() + std::ptrdiff_t((k + 1) * n));
  return r;
}

}  // namespace gs::protocols
