#pragma once
// HDF5 form of the stages' recorded results (docs/records-format.md): one group per record,
// scalars as attributes, series as 1-D float64 datasets with a "units" attribute. Names are the
// keys of the records' to_json(), so the JSON and HDF5 forms read alike.
//
// Every record group carries the string attribute "record_type"; a reader refuses a group of
// another type, a missing or misnamed attribute or dataset, or a series of the wrong length,
// with an InputError naming the file and the object ("res.h5: /compression/stress_Pa: the
// dataset is missing"). Doubles are stored without conversion, so a round trip is bitwise.
//
// The writers and readers hold io::h5::lock_library() themselves; a caller that keeps the
// returned group (or any other handle) must hold it too (see io/hdf5/h5_handle.hpp).

#include <string>

#include "dem/build/random_packing.hpp"
#include "io/hdf5/h5_handle.hpp"
#include "protocols/ac_drive.hpp"
#include "protocols/preparation.hpp"
#include "protocols/quasistatic.hpp"

namespace gs::protocols {

/// Each writer creates group `name` under `parent` and returns it, so that a caller can add
/// children (the CLI stores the sample after each stage inside that stage's report).
io::h5::Group write_record(const io::h5::Group& parent, const std::string& name,
                           const StageReport& record);
io::h5::Group write_record(const io::h5::Group& parent, const std::string& name,
                           const SampleRecord& record);
io::h5::Group write_record(const io::h5::Group& parent, const std::string& name,
                           const dem::RandomPackingReport& record);
/// The stage report goes into the child group "report".
io::h5::Group write_record(const io::h5::Group& parent, const std::string& name,
                           const CycleSeries& record);
/// slab_y is one float64 dataset [slabs, samples]; every slab must have one value per sample.
io::h5::Group write_record(const io::h5::Group& parent, const std::string& name,
                           const AcStepRecord& record);

StageReport read_stage_report(const io::h5::Group& parent, const std::string& name);
SampleRecord read_sample_record(const io::h5::Group& parent, const std::string& name);
dem::RandomPackingReport read_packing_report(const io::h5::Group& parent, const std::string& name);
CycleSeries read_cycle_series(const io::h5::Group& parent, const std::string& name);
AcStepRecord read_ac_step_record(const io::h5::Group& parent, const std::string& name);

}  // namespace gs::protocols
