#pragma once
#include <stdexcept>
#include <string>

namespace c2f::perception {

/// A model file that is missing, unreadable, corrupt or of the wrong kind; what() names the file.
class ModelError : public std::runtime_error {
 public:
  explicit ModelError(const std::string& what) : std::runtime_error(what) {}
};

}  // namespace c2f::perception
