#include "bt/script/script_error.hpp"

#include <fmt/format.h>

namespace c2f::bt::script {

ScriptError::ScriptError(const std::string& message_in, int column_in)
    : std::runtime_error(column_in > 0 ? fmt::format("{} (column {})", message_in, column_in) : message_in),
      column(column_in),
      message_(message_in) {}

}  // namespace c2f::bt::script
