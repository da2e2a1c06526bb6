#pragma once
// Internal: splits a script into tokens, each with its 1-based column.
#include <string>
#include <string_view>
#include <vector>

#include "bt/script/value.hpp"

namespace c2f::bt::script {

enum class TokenKind { kNumber, kString, kName, kTrue, kFalse, kSymbol, kEnd };

struct Token {
  TokenKind kind = TokenKind::kEnd;
  std::string text;  // the symbol ("+=", "(") or the name; the string's contents for kString
  Value number;      // int64 or double for kNumber
  int column = 0;
};

/// Throws ScriptError on an unterminated string, a malformed number or an unknown character.
std::vector<Token> tokenize(std::string_view code);

}  // namespace c2f::bt::script
