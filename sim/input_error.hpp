#pragma once
// The one error type for bad simulation input (catalogue, scene): its message names the file,
// the line and the field, e.g. "sim/scenes/x.xml:12: Object 'x_mm': expected a number, got 'abc'".
#include <stdexcept>
#include <string>

namespace c2f::sim {

class InputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace c2f::sim
