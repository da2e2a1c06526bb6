#pragma once
// The one exception type of the expression language.
#include <stdexcept>
#include <string>

namespace c2f::bt::script {

/// Thrown by Program::compile (syntax errors, too-deep nesting) and Program::evaluate (type
/// errors, unknown variables, `=` on a missing entry). `column` is the 1-based byte column in
/// the script text of the offending token (0 when unknown); what() is "message (column N)".
struct ScriptError : std::runtime_error {
  ScriptError(const std::string& message, int column_in);
  /// The message without the "(column N)" suffix.
  const std::string& message() const { return message_; }
  int column;

 private:
  std::string message_;
};

}  // namespace c2f::bt::script
