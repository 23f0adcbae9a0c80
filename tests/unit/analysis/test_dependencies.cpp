// The layers of ARCHITECTURE.md, checked on the sources: every project include of a layer names
// itself or a layer below it (core <- dem <- io <- protocols <- pipeline <- cli, with analysis on
// core alone). src/analysis depends on nothing in the DEM code: every include in it must be a
// standard, Eigen, nlohmann or Boost.Math header or one of analysis/ and core/, and its CMake
// target may link only grainsweep_core, nlohmann_json and Boost's headers.

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <regex>
#include <set>
#include <sstream>
#include <string>

namespace {

namespace fs = std::filesystem;

std::string read(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

TEST(Dependencies, AnalysisIncludesOnlyAnalysisAndCore) {
  const fs::path dir = fs::path(GS_SOURCE_DIR) / "src" / "analysis";
  ASSERT_TRUE(fs::is_directory(dir)) << dir;
  const std::regex quoted(R"(#\s*include\s*"([^"]+)\")");
  const std::regex angled(R"(#\s*include\s*<([^>]+)>)");
  int files = 0;
  for (const auto& entry : fs::directory_iterator(dir)) {
    const auto ext = entry.path().extension();
    if (ext != ".hpp" && ext != ".cpp") continue;
    ++files;
    const std::string text = read(entry.path());
    for (std::sregex_iterator it(text.begin(), text.end(), quoted), end; it != end; ++it) {
      const std::string inc = (*it)[1];
      EXPECT_TRUE(inc.rfind("analysis/", 0) == 0 || inc.rfind("core/", 0) == 0)
          << entry.path().filename() << " includes \"" << inc << "\"";
    }
    for (std::sregex_iterator it(text.begin(), text.end(), angled), end; it != end; ++it) {
      const std::string inc = (*it)[1];
      EXPECT_TRUE(inc.find('/') == std::string::npos || inc.rfind("Eigen/", 0) == 0 ||
                  inc.rfind("nlohmann/", 0) == 0 || inc.rfind("boost/math/", 0) == 0)
          << entry.path().filename() << " includes <" << inc << ">";
    }
  }
  EXPECT_GT(files, 20);
}

TEST(Dependencies, EveryLayerIncludesOnlyItselfAndTheLayersBelow) {
  const std::map<std::string, std::set<std::string>> allowed = {
      {"core", {"core"}},
      {"dem", {"core", "dem"}},
      {"analysis", {"core", "analysis"}},
      {"io", {"core", "dem", "io"}},
      {"protocols", {"core", "dem", "io", "analysis", "protocols"}},
      {"pipeline", {"core", "dem", "io", "analysis", "protocols", "pipeline"}},
      {"cli", {"core", "dem", "io", "analysis", "protocols", "pipeline", "cli"}}};
  const std::regex quoted(R"(#\s*include\s*"([a-z_]+)/[^"]+")");
  for (const auto& [layer, below] : allowed) {
    const fs::path dir = fs::path(GS_SOURCE_DIR) / "src" / layer;
    ASSERT_TRUE(fs::is_directory(dir)) << dir;
    int files = 0;
    for (const auto& entry : fs::recursive_directory_iterator(dir)) {
      const auto ext = entry.path().extension();
      if (ext != ".hpp" && ext != ".cpp" && ext != ".in") continue;
      ++files;
      const std::string text = read(entry.path());
      for (std::sregex_iterator it(text.begin(), text.end(), quoted), end; it != end; ++it)
        EXPECT_TRUE(below.count((*it)[1].str()))
            << entry.path().lexically_relative(GS_SOURCE_DIR) << " (" << layer << ") includes "
            << (*it)[0].str();
    }
    EXPECT_GT(files, 0) << layer;
  }
}

TEST(Dependencies, AnalysisTargetLinksOnlyCoreAndJson) {
  const std::string cmake = read(fs::path(GS_SOURCE_DIR) / "src" / "analysis" / "CMakeLists.txt");
  const std::regex link(R"(target_link_libraries\s*\(\s*grainsweep_analysis([^)]*)\))");
  std::smatch m;
  ASSERT_TRUE(std::regex_search(cmake, m, link));
  std::istringstream words(m[1].str());
  for (std::string w; words >> w;) {
    EXPECT_TRUE(w == "PUBLIC" || w == "PRIVATE" || w == "INTERFACE" || w == "grainsweep_core" ||
                w == "nlohmann_json::nlohmann_json" || w == "Boost::headers")
        << "grainsweep_analysis links " << w;
  }
}

}  // namespace
