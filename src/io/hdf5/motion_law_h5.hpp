#pragma once
// A wall motion law as an HDF5 group: attribute "type" names the variant (the scene format's
// names), the parameters are double attributes, a ramp's breakpoints are datasets.

#include <string>

#include "dem/walls/motion_law.hpp"
#include "io/hdf5/h5_handle.hpp"

namespace gs::io {

/// Writes `law` as the new group `name` under `parent`.
void write_motion_law(const h5::Group& parent, const std::string& name, const dem::MotionLaw& law);

/// Reads a group written by write_motion_law; an unknown type or missing parameter throws
/// InputError naming the group.
dem::MotionLaw read_motion_law(const h5::Group& parent, const std::string& name);

}  // namespace gs::io
