#pragma once
// Snapshots: one frame of a DemState in an H5MD 1.1 layout (de Buyl, Colberg & Hoefling,
// Comput. Phys. Commun. 185, 1546 (2014)) that h5py, pyh5md or MDAnalysis can read, with an
// XDMF sidecar so that ParaView opens the beads as a point cloud. Unlike a checkpoint, a snapshot
// is for looking at, not for resuming (docs/checkpoint-format.md lists what each holds).
//
// Layout (every time-dependent element holds one frame: value has a leading dimension of 1,
// step and time have one entry):
//   h5md/                  @version = [1, 1]; author/@name; creator/@name, @version;
//                          modules/units/@version = [1, 0], @system = "SI"
//   particles/all/box/     @dimension = 3, @boundary = ["periodic", "none", "periodic"],
//                          edges = [lx, y_top - y_bottom, lz] [m], offset = [0, y_bottom, 0] [m]
//   particles/all/{position, velocity, angular_velocity}/value  1 x N x 3 float64
//   particles/all/image/value   1 x N x 3 int32 (periodic image counts in x and z)
//   particles/all/{radius}/value 1 x N float64; id/value 1 x N int64
//   observables/wall_{bottom,top}_{y,x}/value            1 float64 [m]
//   observables/wall_{bottom,top}_{normal,shear}_stress  1 float64 [Pa] (compressive positive)
// Every value dataset carries the H5MD units attribute "unit" (SI, e.g. "m s-1") when it has one.

#include <string>

#include "dem/state/dem_state.hpp"

namespace gs::io {

struct SnapshotInfo {
  std::string author = "grainsweep";  ///< h5md/author/@name
};

/// Writes the snapshot at `path` and the sidecar at xdmf_path(path), both atomically (each via
/// "<name>.tmp" and a rename). Throws InputError when the files cannot be written.
void write_snapshot(const std::string& path, const dem::DemState& state,
                    const SnapshotInfo& info = {});

/// "<path minus .h5>.xdmf" ("<path>.xdmf" when path does not end in .h5).
std::string xdmf_path(const std::string& h5_path);

}  // namespace gs::io
