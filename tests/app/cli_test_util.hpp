#pragma once
// Runs the built c2f binary and captures its exit code and output.
#include <filesystem>
#include <string>
#include <vector>

namespace c2f::app::testing {

struct CommandResult {
  int exit_code = -1;
  std::string out;
  std::string err;
};

/// Runs `c2f args...` (each argument shell-quoted) in the current directory.
CommandResult run_c2f(const std::vector<std::string>& args);

/// A fresh directory under the system temp dir, removed by the destructor.
class TempDir {
 public:
  TempDir();
  ~TempDir();
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;
  const std::filesystem::path& path() const { return path_; }
  /// Writes `text` to `name` inside the directory and returns the full path.
  std::string write(const std::string& name, const std::string& text) const;

 private:
  std::filesystem::path path_;
};

/// `<root BTCPP_format="4" main_tree_to_execute="Main"><BehaviorTree ID="Main">` + body + closing tags,
/// with body starting on line 3.
std::string main_tree(const std::string& body);

}  // namespace c2f::app::testing
