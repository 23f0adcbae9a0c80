#pragma once
// The results files of the `grainsweep protocol` commands (layouts in docs/records-format.md):
// what each command recorded, as records in one HDF5 file, so that the numbers a closing note
// quotes can be read back exactly instead of being parsed from printed text.

#include <nlohmann/json.hpp>

#include <string>
#include <utility>
#include <vector>

#include "dem/build/random_packing.hpp"
#include "io/hdf5/table.hpp"
#include "protocols/ac_drive.hpp"
#include "protocols/preparation.hpp"
#include "protocols/quasistatic.hpp"

namespace gs::protocols {

/// A stage's report with the sample record taken right after it.
struct StageOutcome {
  StageReport report;
  SampleRecord after;
  nlohmann::json to_json() const;  ///< the report's JSON with "sample_after" added
};

/// `protocol prepare`.
struct PreparationResults {
  std::string parameters_json;  ///< the command's options, as JSON text
  dem::RandomPackingReport packing;
  double packing_wall_seconds = 0;
  std::vector<StageOutcome> stages;  ///< in the order run; group names are the stage names
  SampleRecord sample;               ///< the prepared sample (the one in the checkpoint)
  /// Optional continuation past the relaxation criterion, in pieces, each recorded (the
  /// checkpoint holds the sample before it).
  std::vector<StageOutcome> extra_relaxation;
};

/// `protocol cycles`.
struct CycleResults {
  std::string parameters_json;
  CycleSeries compression, shear;
  /// Values derived by the analysis layer (slopes, Y, nu, K, G) by name [SI].
  std::vector<std::pair<std::string, double>> derived;
};

/// `protocol sweep`.
struct SweepResults {
  std::string parameters_json;
  std::vector<AcStepRecord> steps;  ///< in frequency-plan order
  io::ColumnTable summary;          ///< one row per step (analysis results); may be empty
};

void write_results(const std::string& path, const PreparationResults& results);
void write_results(const std::string& path, const CycleResults& results);
void write_results(const std::string& path, const SweepResults& results);

/// Each reader also checks that the file holds that command's results.
PreparationResults read_preparation_results(const std::string& path);
CycleResults read_cycle_results(const std::string& path);
SweepResults read_sweep_results(const std::string& path);

/// Any of the three files as JSON (the records' to_json() forms), for `protocol records`.
nlohmann::json results_file_to_json(const std::string& path);

}  // namespace gs::protocols
