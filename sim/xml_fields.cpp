#include "sim/xml_fields.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <string_view>

namespace c2f::sim {

std::string XmlSource::where(const tinyxml2::XMLElement& e) const { return fmt::format("{}:{}", path, e.GetLineNum()); }

void XmlSource::fail(const tinyxml2::XMLElement& e, const std::string& field, const std::string& message) const {
  if (field.empty()) throw InputError(fmt::format("{}: <{}>: {}", where(e), e.Name(), message));
  throw InputError(fmt::format("{}: <{}> '{}': {}", where(e), e.Name(), field, message));
}

namespace {

/// tinyxml2's parse error in words, with the element it names ("XMLElement name=Object").
std::string parse_error_words(const tinyxml2::XMLDocument& doc) {
  const std::string_view raw = doc.ErrorStr() != nullptr ? doc.ErrorStr() : "";
  const auto at = raw.find("XMLElement name=");
  const std::string element =
      at == std::string_view::npos ? std::string("an element") : fmt::format("<{}>", raw.substr(at + 16));
  switch (doc.ErrorID()) {
    case tinyxml2::XML_ERROR_PARSING_ELEMENT:
      return fmt::format("{} is not closed, or its content is malformed", element);
    case tinyxml2::XML_ERROR_PARSING_ATTRIBUTE:
      return fmt::format("malformed attribute in {} (unquoted value?)", element);
    case tinyxml2::XML_ERROR_MISMATCHED_ELEMENT: return fmt::format("closing tag does not match {}", element);
    case tinyxml2::XML_ERROR_PARSING_COMMENT: return "unterminated comment (<!-- without -->)";
    case tinyxml2::XML_ERROR_PARSING: return "the file ends inside an element (truncated?), or has stray markup";
    case tinyxml2::XML_ERROR_EMPTY_DOCUMENT: return "no XML element (empty file?)";
    default: return doc.ErrorName();
  }
}

}  // namespace

void load_xml(tinyxml2::XMLDocument& doc, const std::string& path) {
  std::error_code error;
  if (std::filesystem::is_directory(path, error)) {
    throw InputError(fmt::format("{}: is a directory, not an XML file", path));
  }
  if (!std::filesystem::exists(path, error)) throw InputError(fmt::format("{}: No such file", path));
  const tinyxml2::XMLError err = doc.LoadFile(path.c_str());
  if (err == tinyxml2::XML_ERROR_FILE_NOT_FOUND || err == tinyxml2::XML_ERROR_FILE_COULD_NOT_BE_OPENED ||
      err == tinyxml2::XML_ERROR_FILE_READ_ERROR)
    throw InputError(fmt::format("{}: cannot read the file: {}", path, std::strerror(errno)));
  if (err != tinyxml2::XML_SUCCESS)
    throw InputError(
        fmt::format("{}:{}: malformed XML: {}", path, std::max(1, doc.ErrorLineNum()), parse_error_words(doc)));
  if (doc.RootElement() == nullptr) throw InputError(fmt::format("{}: no root element", path));
}

std::optional<std::string> text_attr(const tinyxml2::XMLElement& e, const char* name) {
  const char* v = e.Attribute(name);
  if (v == nullptr) return std::nullopt;
  return std::string(v);
}

std::string required_text(const XmlSource& src, const tinyxml2::XMLElement& e, const char* name) {
  auto v = text_attr(e, name);
  if (!v || v->empty()) src.fail(e, name, "required attribute is missing");
  return *v;
}

std::optional<double> parse_number(const std::string& text) {
  std::size_t b = text.find_first_not_of(" \t");
  std::size_t end = text.find_last_not_of(" \t");
  if (b == std::string::npos) return std::nullopt;
  const char* first = text.data() + b;
  const char* last = text.data() + end + 1;
  double value = 0;
  auto [ptr, ec] = std::from_chars(first, last, value);
  if (ec != std::errc() || ptr != last || !std::isfinite(value)) return std::nullopt;
  return value;
}

std::optional<std::vector<double>> parse_tuple(const std::string& text) {
  std::vector<double> out;
  std::size_t start = 0;
  while (true) {
    const std::size_t semi = text.find(';', start);
    auto v = parse_number(text.substr(start, semi == std::string::npos ? std::string::npos : semi - start));
    if (!v) return std::nullopt;
    out.push_back(*v);
    if (semi == std::string::npos) break;
    start = semi + 1;
  }
  return out;
}

double number_attr(const XmlSource& src, const tinyxml2::XMLElement& e, const char* name,
                   std::optional<double> default_value) {
  auto text = text_attr(e, name);
  if (!text) {
    if (default_value) return *default_value;
    src.fail(e, name, "required attribute is missing");
  }
  auto v = parse_number(*text);
  if (!v) src.fail(e, name, fmt::format("expected a number, got '{}'", *text));
  return *v;
}

int int_attr(const XmlSource& src, const tinyxml2::XMLElement& e, const char* name, std::optional<int> default_value) {
  const double v = number_attr(src, e, name, default_value ? std::optional<double>(*default_value) : std::nullopt);
  if (v != std::floor(v) || std::abs(v) > 1e9) src.fail(e, name, fmt::format("expected an integer, got {}", v));
  return static_cast<int>(v);
}

Range range_attr(const XmlSource& src, const tinyxml2::XMLElement& e, const char* name,
                 std::optional<Range> default_value) {
  auto text = text_attr(e, name);
  if (!text) {
    if (default_value) return *default_value;
    src.fail(e, name, "required attribute is missing");
  }
  const std::size_t dots = text->find("..");
  if (dots == std::string::npos) {
    auto v = parse_number(*text);
    if (!v) src.fail(e, name, fmt::format("expected a number or a range 'lo..hi', got '{}'", *text));
    return {*v, *v};
  }
  auto lo = parse_number(text->substr(0, dots));
  auto hi = parse_number(text->substr(dots + 2));
  if (!lo || !hi) src.fail(e, name, fmt::format("expected a range 'lo..hi', got '{}'", *text));
  if (*lo > *hi) src.fail(e, name, fmt::format("range '{}' has lo > hi", *text));
  return {*lo, *hi};
}

std::vector<double> tuple_attr(const XmlSource& src, const tinyxml2::XMLElement& e, const char* name,
                               std::size_t count) {
  const std::string text = required_text(src, e, name);
  auto v = parse_tuple(text);
  if (!v) src.fail(e, name, fmt::format("expected numbers separated by ';', got '{}'", text));
  if (count != 0 && v->size() != count)
    src.fail(e, name, fmt::format("expected {} numbers separated by ';', got '{}'", count, text));
  return *v;
}

void check_attributes(const XmlSource& src, const tinyxml2::XMLElement& e, const std::vector<std::string>& allowed) {
  for (const tinyxml2::XMLAttribute* a = e.FirstAttribute(); a != nullptr; a = a->Next()) {
    if (std::find(allowed.begin(), allowed.end(), a->Name()) == allowed.end()) {
      std::string known;
      for (const auto& s : allowed) known += (known.empty() ? "" : ", ") + s;
      src.fail(e, a->Name(), fmt::format("unknown attribute (known: {})", known));
    }
  }
}

}  // namespace c2f::sim
