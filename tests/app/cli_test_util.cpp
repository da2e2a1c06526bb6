#include "cli_test_util.hpp"

#include <sys/wait.h>
#include <unistd.h>
#include <cstdlib>
#include <fstream>
#include <sstream>

namespace c2f::app::testing {
namespace {

std::string quote(const std::string& s) {
  std::string q(1, '\'');
  for (char c : s) {
    if (c == '\'')
      q.append("'\\''");
    else
      q.push_back(c);
  }
  q.push_back('\'');
  return q;
}

std::string slurp(const std::filesystem::path& p) {
  std::ifstream in(p);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

}  // namespace

TempDir::TempDir() {
  // Unique per process and instance; deterministic naming is not needed for correctness.
  static int counter = 0;
  path_ = std::filesystem::temp_directory_path() /
          ("c2f_app_test_" + std::to_string(::getpid()) + "_" + std::to_string(counter++));
  std::filesystem::create_directories(path_);
}

TempDir::~TempDir() {
  std::error_code ec;
  std::filesystem::remove_all(path_, ec);
}

std::string TempDir::write(const std::string& name, const std::string& text) const {
  const auto p = path_ / name;
  std::ofstream(p) << text;
  return p.string();
}

CommandResult run_c2f(const std::vector<std::string>& args) {
  TempDir io;
  const auto out = io.path() / "out";
  const auto err = io.path() / "err";
  std::string cmd = quote(C2F_BINARY);
  for (const auto& a : args) {
    cmd.push_back(' ');
    cmd.append(quote(a));
  }
  cmd.append(" >").append(quote(out.string()));
  cmd.append(" 2>").append(quote(err.string()));
  cmd.append(" </dev/null");
  const int status = std::system(cmd.c_str());
  CommandResult r;
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
  r.out = slurp(out);
  r.err = slurp(err);
  return r;
}

std::string main_tree(const std::string& body) {
  return "<root BTCPP_format=\"4\" main_tree_to_execute=\"Main\">\n"
         "  <BehaviorTree ID=\"Main\">\n" +
         body +
         "\n  </BehaviorTree>\n"
         "</root>\n";
}

}  // namespace c2f::app::testing
