#pragma once
// Umbrella header for the analysis library: pure functions from arrays and tables to numbers,
// independent of the DEM code.

#include "analysis/columns.hpp"
#include "analysis/detrend.hpp"
#include "analysis/hertz_scaling.hpp"
#include "analysis/json.hpp"
#include "analysis/local_strain.hpp"
#include "analysis/mode_tracking.hpp"
#include "analysis/moduli.hpp"
#include "analysis/peaks.hpp"
#include "analysis/power_law.hpp"
#include "analysis/sine_fit.hpp"
#include "analysis/softening.hpp"
#include "analysis/sound_speed.hpp"
#include "analysis/spectrum.hpp"
#include "analysis/student_t.hpp"
#include "core/column_table.hpp"
