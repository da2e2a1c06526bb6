#include "bt/console_logger.hpp"

#include <fmt/format.h>

namespace c2f::bt {

void ConsoleLogger::on_transition(const Transition& t) {
  fmt::print(out_, "[{:9.3f} s] {:<48} {} -> {}\n", t.time_s, t.path, to_string(t.previous), to_string(t.current));
}

}  // namespace c2f::bt
