#include "protocols/results_files.hpp"

#include <cstdio>

#include "core/error.hpp"
#include "protocols/records_file.hpp"
#include "protocols/records_h5.hpp"

namespace gs::protocols {

namespace h5 = io::h5;

namespace {

constexpr const char* kPrepare = "protocol prepare";
constexpr const char* kCycles = "protocol cycles";
constexpr const char* kSweep = "protocol sweep";

/// Zero-padded so that HDF5's alphabetical listing (h5ls, h5py) is also the run order.
std::string numbered(const char* prefix, std::size_t k) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%s_%04zu", prefix, k);
  return buffer;
}

void require_content(const h5::Group& root, const char* expected) {
  const std::string content = h5::read_string_attribute(root, "content");
  if (content != expected)
    h5::fail_plain(root.where(),
                   msg("holds the results of \"", content, "\", expected \"", expected, "\""));
}

std::int64_t read_count(const h5::Group& g, const char* name) {
  const std::int64_t n = h5::read_int_attribute(g, name);
  if (n < 0) {
    h5::Where w = g.where();
    w.path += std::string("@") + name;
    h5::fail_plain(w, msg("= ", n, " is negative"));
  }
  return n;
}

void write_outcome(const h5::Group& parent, const std::string& name, const StageOutcome& o) {
  const h5::Group g = write_record(parent, name, o.report);
  write_record(g, "sample_after", o.after);
}

StageOutcome read_outcome(const h5::Group& parent, const std::string& name) {
  return {read_stage_report(parent, name),
          read_sample_record(parent.open_group(name), "sample_after")};
}

}  // namespace

// --- protocol prepare ---------------------------------------------------------------------------

void write_results(const std::string& path, const PreparationResults& r) {
  std::vector<std::string> names;
  for (const StageOutcome& o : r.stages) {
    const std::string& n = o.report.stage;
    if (n.empty() || n == "packing" || n == "sample" || n == "extra_relaxation" ||
        n.find('/') != std::string::npos)
      throw InputError(msg(path, ": a stage named \"", n, "\" cannot be stored (reserved or not a ",
                           "valid group name)"));
    names.push_back(n);
  }
  write_records_file(path, kPrepare, [&](const h5::Group& root) {
    h5::write_attribute(root, "parameters", r.parameters_json);
    h5::write_attribute(root, "stages", names);
    const h5::Group packing = write_record(root, "packing", r.packing);
    h5::write_attribute(packing, "wall_seconds", r.packing_wall_seconds);
    for (const StageOutcome& o : r.stages) write_outcome(root, o.report.stage, o);
    write_record(root, "sample", r.sample);
    const h5::Group extra = root.create_group("extra_relaxation");
    h5::write_attribute(extra, "pieces", std::int64_t(r.extra_relaxation.size()));
    for (std::size_t k = 0; k < r.extra_relaxation.size(); ++k)
      write_outcome(extra, numbered("piece", k), r.extra_relaxation[k]);
  });
}

PreparationResults read_preparation_results(const std::string& path) {
  PreparationResults r;
  read_records_file(path, [&](const h5::Group& root) {
    require_content(root, kPrepare);
    r.parameters_json = h5::read_string_attribute(root, "parameters");
    r.packing = read_packing_report(root, "packing");
    r.packing_wall_seconds = h5::read_double_attribute(root.open_group("packing"), "wall_seconds");
    for (const std::string& name : h5::read_string_array_attribute(root, "stages"))
      r.stages.push_back(read_outcome(root, name));
    r.sample = read_sample_record(root, "sample");
    const h5::Group extra = root.open_group("extra_relaxation");
    const std::int64_t pieces = read_count(extra, "pieces");
    for (std::int64_t k = 0; k < pieces; ++k)
      r.extra_relaxation.push_back(read_outcome(extra, numbered("piece", std::size_t(k))));
  });
  return r;
}

// --- protocol cycles ----------------------------------------------------------------------------

void write_results(const std::string& path, const CycleResults& r) {
  write_records_file(path, kCycles, [&](const h5::Group& root) {
    h5::write_attribute(root, "parameters", r.parameters_json);
    write_record(root, "compression", r.compression);
    write_record(root, "shear", r.shear);
    const h5::Group derived = root.create_group("derived");
    std::vector<std::string> names;
    for (const auto& [name, value] : r.derived) {
      if (name == "names")
        throw InputError(msg(path, ": a derived value cannot be named \"names\""));
      h5::write_attribute(derived, name, value);
      names.push_back(name);
    }
    h5::write_attribute(derived, "names", names);
  });
}

CycleResults read_cycle_results(const std::string& path) {
  CycleResults r;
  read_records_file(path, [&](const h5::Group& root) {
    require_content(root, kCycles);
    r.parameters_json = h5::read_string_attribute(root, "parameters");
    r.compression = read_cycle_series(root, "compression");
    r.shear = read_cycle_series(root, "shear");
    const h5::Group derived = root.open_group("derived");
    for (const std::string& name : h5::read_string_array_attribute(derived, "names"))
      r.derived.emplace_back(name, h5::read_double_attribute(derived, name));
  });
  return r;
}

// --- protocol sweep -----------------------------------------------------------------------------

void write_results(const std::string& path, const SweepResults& r) {
  write_records_file(path, kSweep, [&](const h5::Group& root) {
    h5::write_attribute(root, "parameters", r.parameters_json);
    const h5::Group steps = root.create_group("steps");
    h5::write_attribute(steps, "count", std::int64_t(r.steps.size()));
    for (std::size_t k = 0; k < r.steps.size(); ++k)
      write_record(steps, numbered("step", k), r.steps[k]);
    io::write_table(root, "summary", r.summary.names, r.summary.columns, r.summary.units);
  });
}

SweepResults read_sweep_results(const std::string& path) {
  SweepResults r;
  read_records_file(path, [&](const h5::Group& root) {
    require_content(root, kSweep);
    r.parameters_json = h5::read_string_attribute(root, "parameters");
    const h5::Group steps = root.open_group("steps");
    const std::int64_t count = read_count(steps, "count");
    for (std::int64_t k = 0; k < count; ++k)
      r.steps.push_back(read_ac_step_record(steps, numbered("step", std::size_t(k))));
    r.summary = io::read_table(root, "summary");
  });
  return r;
}

// --- JSON view ----------------------------------------------------------------------------------

nlohmann::json StageOutcome::to_json() const {
  nlohmann::json j = report.to_json();
  j["sample_after"] = after.to_json();
  return j;
}

nlohmann::json results_file_to_json(const std::string& path) {
  using nlohmann::json;
  const std::string content = read_records_file(path, [](const h5::Group&) {});
  json j;
  j["content"] = content;
  if (content == kPrepare) {
    const PreparationResults r = read_preparation_results(path);
    j["parameters"] = json::parse(r.parameters_json);
    j["packing"] = {{"small", r.packing.small},
                    {"large", r.packing.large},
                    {"packing_fraction", r.packing.packing_fraction},
                    {"wall_seconds", r.packing_wall_seconds}};
    for (const StageOutcome& o : r.stages) j["stages"].push_back(o.to_json());
    j["sample"] = r.sample.to_json();
    j["extra_relaxation"] = json::array();
    for (const StageOutcome& o : r.extra_relaxation) j["extra_relaxation"].push_back(o.to_json());
  } else if (content == kCycles) {
    const CycleResults r = read_cycle_results(path);
    j["parameters"] = json::parse(r.parameters_json);
    j["compression"] = r.compression.to_json();
    j["shear"] = r.shear.to_json();
    for (const auto& [name, value] : r.derived) j["derived"][name] = value;
  } else if (content == kSweep) {
    const SweepResults r = read_sweep_results(path);
    j["parameters"] = json::parse(r.parameters_json);
    for (const AcStepRecord& step : r.steps) j["steps"].push_back(step.to_json());
    for (std::size_t c = 0; c < r.summary.names.size(); ++c)
      j["summary"][r.summary.names[c]] = r.summary.columns[c];
  } else {
    throw InputError(msg(path, ": holds \"", content,
                         "\", not the results of protocol prepare, cycles or sweep"));
  }
  return j;
}

}  // namespace gs::protocols
