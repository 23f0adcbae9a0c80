#pragma once
// Puts a measured number both in the test log (stdout) and in the XML report (RecordProperty).

#include <gtest/gtest.h>

#include <iomanip>
#include <iostream>
#include <sstream>
#include <string>

namespace gs::validation {

inline void report(const std::string& key, double value) {
  std::ostringstream text;
  text << std::setprecision(10) << value;
  ::testing::Test::RecordProperty(key, text.str());
  std::cout << "[measured] " << key << " = " << text.str() << std::endl;
}

}  // namespace gs::validation
