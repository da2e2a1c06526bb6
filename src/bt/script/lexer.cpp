#include "bt/script/lexer.hpp"

#include <fmt/format.h>
#include <array>
#include <cerrno>
#include <charconv>

#include "bt/script/script_error.hpp"

namespace c2f::bt::script {
namespace {

bool is_digit(char c) { return c >= '0' && c <= '9'; }
bool is_hex_digit(char c) { return is_digit(c) || (c >= 'a' && c <= 'f') || (c >= 'A' && c <= 'F'); }
bool is_name_start(char c) { return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || c == '_' || c == '@'; }
bool is_name_char(char c) { return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || c == '_' || is_digit(c); }
bool is_space(char c) { return c == ' ' || c == '\t' || c == '\n' || c == '\r' || c == '\f' || c == '\v'; }

// Longest match first.
constexpr std::array<std::string_view, 29> kSymbols = {":=", "+=", "-=", "*=", "/=", "==", "!=", "<=", ">=", "&&",
                                                       "||", "..", "=",  "+",  "-",  "*",  "/",  "<",  ">",  "!",
                                                       "~",  "&",  "|",  "^",  "?",  ":",  ";",  "(",  ")"};

Token lex_number(std::string_view code, std::size_t& i) {
  const std::size_t start = i;
  Token token{TokenKind::kNumber, {}, {}, static_cast<int>(start + 1)};
  const auto fail = [&](const std::string& what) {
    throw ScriptError(fmt::format("{} '{}'", what, code.substr(start, i - start + 1)), static_cast<int>(start + 1));
  };
  if (code[i] == '0' && i + 1 < code.size() && (code[i + 1] == 'x' || code[i + 1] == 'X')) {
    i += 2;
    const std::size_t digits = i;
    while (i < code.size() && is_hex_digit(code[i])) ++i;
    if (i == digits) fail("hexadecimal literal without digits");
    std::uint64_t value = 0;
    const auto [ptr, ec] = std::from_chars(code.data() + digits, code.data() + i, value, 16);
    if (ec != std::errc{} || value > static_cast<std::uint64_t>(INT64_MAX)) {
      fail("hexadecimal literal out of range");
    }
    token.number = static_cast<std::int64_t>(value);
  } else {
    while (i < code.size() && is_digit(code[i])) ++i;
    bool real = false;
    // A fraction needs digits after the point; "1..2" is a concatenation.
    if (i + 1 < code.size() && code[i] == '.' && is_digit(code[i + 1])) {
      real = true;
      ++i;
      while (i < code.size() && is_digit(code[i])) ++i;
    }
    if (i < code.size() && (code[i] == 'e' || code[i] == 'E')) {
      std::size_t j = i + 1;
      if (j < code.size() && (code[j] == '+' || code[j] == '-')) ++j;
      if (j < code.size() && is_digit(code[j])) {
        real = true;
        i = j;
        while (i < code.size() && is_digit(code[i])) ++i;
      }
    }
    const char* first = code.data() + start;
    const char* last = code.data() + i;
    if (real) {
      double value = 0.0;
      const auto [ptr, ec] = std::from_chars(first, last, value);
      if (ec != std::errc{} || ptr != last) fail("malformed real literal");
      token.number = value;
    } else {
      std::int64_t value = 0;
      const auto [ptr, ec] = std::from_chars(first, last, value);
      if (ec != std::errc{} || ptr != last) fail("integer literal out of range");
      token.number = value;
    }
  }
  if (i < code.size() && (is_name_char(code[i]) || (code[i] == '.' && !(i + 1 < code.size() && code[i + 1] == '.')))) {
    fail("invalid suffix on number literal");
  }
  return token;
}

}  // namespace

std::vector<Token> tokenize(std::string_view code) {
  std::vector<Token> tokens;
  std::size_t i = 0;
  while (i < code.size()) {
    const char c = code[i];
    const int column = static_cast<int>(i + 1);
    if (is_space(c)) {
      ++i;
    } else if (is_digit(c)) {
      tokens.push_back(lex_number(code, i));
    } else if (is_name_start(c)) {
      const std::size_t start = i++;
      while (i < code.size() && is_name_char(code[i])) ++i;
      std::string name(code.substr(start, i - start));
      if (name == "@") throw ScriptError("'@' must be followed by a name", column);
      const TokenKind kind = name == "true" ? TokenKind::kTrue : name == "false" ? TokenKind::kFalse : TokenKind::kName;
      tokens.push_back(Token{kind, std::move(name), {}, column});
    } else if (c == '\'' || c == '"') {
      const std::size_t close = code.find(c, i + 1);
      if (close == std::string_view::npos) throw ScriptError("unterminated string literal", column);
      tokens.push_back(Token{TokenKind::kString, std::string(code.substr(i + 1, close - i - 1)), {}, column});
      i = close + 1;
    } else {
      bool matched = false;
      for (const std::string_view symbol : kSymbols) {
        if (code.substr(i, symbol.size()) == symbol) {
          tokens.push_back(Token{TokenKind::kSymbol, std::string(symbol), {}, column});
          i += symbol.size();
          matched = true;
          break;
        }
      }
      if (!matched) {
        const unsigned char byte = static_cast<unsigned char>(c);
        throw ScriptError(byte >= 0x20 && byte < 0x7f ? fmt::format("unexpected character '{}'", c)
                                                      : fmt::format("unexpected byte 0x{:02x}", byte),
                          column);
      }
    }
  }
  tokens.push_back(Token{TokenKind::kEnd, {}, {}, static_cast<int>(code.size() + 1)});
  return tokens;
}

}  // namespace c2f::bt::script
