#pragma once
#include <cstdio>
#include <fstream>
#include <string>

namespace c2f::sim::test {

inline std::string source_path(const std::string& rel) { return std::string(C2F_SOURCE_DIR) + "/" + rel; }

/// Writes `text` to a uniquely named file under the build's temp dir and returns its path.
inline std::string write_temp(const std::string& name, const std::string& text) {
  const std::string path = std::string(::testing::TempDir()) + name;
  std::ofstream(path) << text;
  return path;
}

}  // namespace c2f::sim::test
