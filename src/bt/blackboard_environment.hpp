#pragma once
// The script Environment over a node's blackboard scope (internal to c2f_bt).
#include "bt/blackboard.hpp"
#include "bt/script/environment.hpp"

namespace c2f::bt {

/// Names resolve as Blackboard::get_entry does ("@k" is the root's k). Blackboard type errors
/// become ScriptError (column 0). Each access looks the name up; BoundScript caches it.
class BlackboardEnvironment : public script::Environment {
 public:
  explicit BlackboardEnvironment(Blackboard& blackboard) : blackboard_(blackboard) {}
  std::optional<script::Value> get(std::string_view name) const override;
  void set(std::string_view name, const script::Value& v) override;
  std::optional<std::int64_t> enum_value(std::string_view name) const override;

 protected:
  Blackboard& blackboard() const { return blackboard_; }

 private:
  Blackboard& blackboard_;
};

}  // namespace c2f::bt
