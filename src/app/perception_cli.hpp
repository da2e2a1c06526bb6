#pragma once
// Shared by `c2f collect`, `c2f train` and `c2f eval`: the scene and object list, error
// reporting with the bad-input exit code, and the dataset files.
#include <fmt/format.h>

#include <filesystem>
#include <functional>
#include <opencv2/core.hpp>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "app/commands.hpp"
#include "perception/model_error.hpp"
#include "sim/input_error.hpp"
#include "sim/scene.hpp"

namespace c2f::app {

/// Bad command-line values: reported like other bad input.
class UsageError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Runs `body`; sim::InputError, perception::ModelError, UsageError, cv::Exception and other
/// exceptions become a message on stderr and exit code 2.
inline void run_reporting_errors(CommandContext& context, const std::function<int()>& body) {
  try {
    context.exit_code = body();
  } catch (const cv::Exception& e) {
    fmt::print(stderr, "c2f: {}\n", e.err.empty() ? e.what() : e.err);
    context.exit_code = kExitBadInput;
  } catch (const std::exception& e) {
    fmt::print(stderr, "c2f: {}\n", e.what());
    context.exit_code = kExitBadInput;
  }
}

/// The scene, with its catalogue replaced by `catalogue_path` when that is not empty.
inline sim::Scene load_scene_for_perception(const std::string& scene_path, const std::string& catalogue_path) {
  sim::Scene scene = sim::load_scene(scene_path);
  if (!catalogue_path.empty()) scene.catalogue = sim::load_catalogue(catalogue_path);
  return scene;
}

/// The named objects ("a,b,c"), or every catalogue object when `names` is empty.
inline std::vector<sim::ObjectSpec> select_objects(const sim::Catalogue& catalogue, const std::string& names) {
  std::vector<sim::ObjectSpec> out;
  if (names.empty()) return catalogue.objects;
  std::stringstream list(names);
  std::string name;
  while (std::getline(list, name, ',')) {
    if (name.empty()) continue;
    const sim::ObjectSpec* spec = catalogue.find(name);
    if (!spec) {
      throw UsageError(
          fmt::format("--objects: unknown object '{}' (catalogue {}: {})", name, catalogue.path, catalogue.names()));
    }
    out.push_back(*spec);
  }
  if (out.empty()) throw UsageError("--objects: no object named");
  return out;
}

/// Opens a dataset file written by `c2f collect`; throws UsageError naming it otherwise.
inline cv::FileStorage open_dataset(const std::string& path, const std::string& kind) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) {
    throw UsageError(fmt::format("{}: dataset not found (make it with `c2f collect {}`)", path, kind));
  }
  cv::FileStorage fs;
  try {
    fs.open(path, cv::FileStorage::READ);
  } catch (const cv::Exception& e) {
    throw UsageError(fmt::format("{}: not a readable dataset ({})", path, e.err));
  }
  if (!fs.isOpened()) {
    throw UsageError(fmt::format("{}: dataset not found (make it with `c2f collect {}`)", path, kind));
  }
  const std::string found = fs["kind"].isString() ? static_cast<std::string>(fs["kind"]) : "";
  if (found != kind) {
    throw UsageError(fmt::format("{}: not a '{}' dataset (kind '{}')", path, kind, found));
  }
  return fs;
}

/// Reads matrix `name` from a dataset, checking its type and columns; throws UsageError.
inline cv::Mat read_matrix(const cv::FileStorage& fs, const std::string& path, const std::string& name, int cols) {
  cv::Mat m;
  try {
    fs[name] >> m;
  } catch (const cv::Exception& e) {
    throw UsageError(fmt::format("{}: field '{}' is corrupt ({})", path, name, e.err));
  }
  if (m.empty() || m.type() != CV_32F || m.cols != cols) {
    throw UsageError(fmt::format("{}: field '{}' is missing or not a {}-column float matrix", path, name, cols));
  }
  return m;
}

}  // namespace c2f::app
