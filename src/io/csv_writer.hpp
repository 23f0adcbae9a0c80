#pragma once
// The one CSV writer: a header row (SI units in the column names), then rows streamed to a
// temporary file that close() syncs and renames into place (io/atomic_write.hpp), so a reader
// never sees a half-written file under the final name.

#include <fstream>
#include <string>
#include <vector>

#include "dem/state/dem_state.hpp"

namespace gs::io {

class CsvWriter {
 public:
  CsvWriter(const std::string& path, const std::vector<std::string>& columns);
  /// Without close() (a run that stopped early) the file is left as "<path>.partial".
  ~CsvWriter();
  CsvWriter(const CsvWriter&) = delete;
  CsvWriter& operator=(const CsvWriter&) = delete;

  /// Numbers with 17 significant digits, so that they read back exactly.
  template <class... Values>
  void row(const Values&... values) {
    bool first = true;
    ((out_ << (first ? "" : ",") << values, first = false), ...);
    out_ << '\n';
  }
  /// A row of cells already formatted (and quoted where they need it).
  void cells(const std::vector<std::string>& row);
  void close();

 private:
  std::string path_, temporary_;
  std::ofstream out_;
  bool closed_ = false;
};

/// One CSV file of rows drawn from the state at each output step: `Rows` gives the header
/// (`columns()`) and the rows (`write(csv, inputs...)`).
template <class Rows>
class StateCsv {
 public:
  explicit StateCsv(const std::string& path) : csv_(path, Rows::columns()) {}
  template <class... Inputs>
  void write(const Inputs&... inputs) {
    Rows::write(csv_, inputs...);
  }
  void close() { csv_.close(); }

 private:
  CsvWriter csv_;
};

/// particles.csv: step, time_s, id, radius_m, x_m..z_m, vx_m_s.., wx_rad_s..
struct ParticleRows {
  static std::vector<std::string> columns();
  static void write(CsvWriter& csv, const dem::DemState& state);
};
using ParticleCsv = StateCsv<ParticleRows>;

/// walls.csv: step, time_s, wall, y_m, x_m, vy_m_s, vx_m_s, fx_N, fy_N, fz_N, normal_stress_Pa,
/// shear_stress_Pa, contacts
struct WallRows {
  static std::vector<std::string> columns();
  static void write(CsvWriter& csv, const dem::DemState& state);
};
using WallCsv = StateCsv<WallRows>;

}  // namespace gs::io
