#include "bt/ports.hpp"

namespace c2f::bt {

std::string_view to_string(PortDirection direction) {
  switch (direction) {
    case PortDirection::kInput: return "input";
    case PortDirection::kOutput: return "output";
    case PortDirection::kInOut: return "inout";
  }
  return "input";
}

bool is_blackboard_pointer(std::string_view text, std::string* key) {
  while (!text.empty() && text.front() == ' ') text.remove_prefix(1);
  while (!text.empty() && text.back() == ' ') text.remove_suffix(1);
  if (text.size() < 3 || text.front() != '{' || text.back() != '}') return false;
  std::string_view inner = text.substr(1, text.size() - 2);
  while (!inner.empty() && inner.front() == ' ') inner.remove_prefix(1);
  while (!inner.empty() && inner.back() == ' ') inner.remove_suffix(1);
  if (inner.empty()) return false;
  if (key != nullptr) *key = std::string(inner);
  return true;
}

}  // namespace c2f::bt
