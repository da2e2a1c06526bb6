#pragma once
// The one exception type of the trial database. Commands map it to exit code 2 (bad input:
// not a c2f database, newer version, read-only, locked, malformed query arguments).
#include <stdexcept>
#include <string>

namespace c2f::db {

class DbError : public std::runtime_error {
 public:
  explicit DbError(const std::string& message) : std::runtime_error(message) {}
};

}  // namespace c2f::db
