// Helpers of the strict TOML reader; see toml_section.hpp.
#include "scene/toml_section.hpp"

#include <cerrno>
#include <charconv>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace keel::toml_schema {
namespace {

// The shortest decimal that reads back as `v`, kept a TOML float (a trailing ".0" if needed).
std::string float_text(double v) {
  if (!std::isfinite(v)) return std::isnan(v) ? "nan" : (v > 0 ? "inf" : "-inf");
  char buffer[32];
  const auto end = std::to_chars(buffer, buffer + sizeof buffer, v).ptr;
  std::string text(buffer, end);
  if (text.find_first_of(".e") == std::string::npos) text += ".0";
  return text;
}

// The value as TOML, shortened so a long points array does not swamp the message.
std::string render(const toml::node& node) {
  constexpr std::size_t kMaxChars = 60;
  const std::string text = toml_text(node);
  return text.size() > kMaxChars ? text.substr(0, kMaxChars) + "..." : text;
}

// Where a node came from: its line in the file, or the --set override that made it. Every
// parsed node has a line; one without was made by an override (a table of a --set key's path).
std::string origin(const toml::node& node) {
  const toml::source_region& source = node.source();
  if (source.begin.line == 0 || (source.path && *source.path == kOverrideSource)) return " (from --set)";
  return " (line " + std::to_string(source.begin.line) + ")";
}

}  // namespace

std::string toml_text(const toml::node& node) {
  if (const auto* value = node.as_floating_point()) return float_text(value->get());
  if (const toml::array* array = node.as_array()) {
    std::string text = "[";
    for (std::size_t k = 0; k < array->size(); ++k) text += (k ? ", " : "") + toml_text(*array->get(k));
    return text + "]";
  }
  std::ostringstream os;
  node.visit([&os](const auto& concrete) { os << concrete; });
  return os.str();
}

std::string unit_suffix(std::string_view unit) {
  return unit.empty() ? "" : " (" + std::string(unit) + ")";
}

std::string format(const Vec2& v) {
  std::ostringstream os;
  os << "[" << v[0] << ", " << v[1] << "]";
  return os.str();
}

std::string mismatch(const toml::node& node, const std::string& expected) {
  std::ostringstream type;
  type << node.type();
  const std::string name = type.str();
  const bool vowel = std::string_view("aeiou").find(name.front()) != std::string_view::npos;
  return "expected " + expected + ", not " + (vowel ? "an " : "a ") + name;
}

[[noreturn]] void fail(const std::string& file, const std::string& key, const toml::node* node,
                       const std::string& problem) {
  std::string message = file + ": " + key;
  if (node) {
    if (!node->is_table()) message += " = " + render(*node);
    message += origin(*node);
  }
  throw SceneError(message + ": " + problem);
}

std::optional<double> finite_number(const toml::node& node) {
  // value<double>() also converts integers; it is empty for one a double cannot hold exactly.
  const std::optional<double> value = node.is_number() ? node.value<double>() : std::nullopt;
  return value && std::isfinite(*value) ? value : std::nullopt;
}

std::string read_text_file(const std::string& path, std::string_view what) {
  std::ifstream in(path, std::ios::binary);
  const std::string cannot = path + ": cannot read " + std::string(what) + ": ";
  if (!in) throw SceneError(cannot + std::strerror(errno));
  // A directory opens as a stream but yields nothing; say so rather than "missing key".
  if (std::filesystem::is_directory(path)) throw SceneError(cannot + "it is a directory");
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

// Counts, outside strings and comments, the dots of each run between = , [ ] { } and line ends
// (a float's dot counts once, harmlessly) and the depth of open brackets.
void check_nesting(const std::string& text, const std::string& name) {
  int line = 1, dots = 0, depth = 0;
  char quote = 0;  // the open string's quote character
  bool comment = false;
  for (std::size_t k = 0; k < text.size(); ++k) {
    const char c = text[k];
    if (c == '\n') ++line, dots = 0, comment = false;  // a string may span lines ("""...""")
    if (comment) continue;
    if (quote) {
      if (c == '\\' && quote == '"') ++k;  // an escape in a basic string
      else if (c == quote) quote = 0;
      continue;
    }
    if (c == '"' || c == '\'') quote = c;
    else if (c == '#') comment = true;
    else if (c == '.') ++dots;
    else if (c == '[' || c == '{') ++depth, dots = 0;
    else if (c == ']' || c == '}') --depth, dots = 0;
    else if (c == '=' || c == ',') dots = 0;
    if (dots >= kMaxNesting || depth > kMaxNesting)
      throw SceneError(name + ":" + std::to_string(line) + ": refused before parsing: a dotted key of more than " +
                       std::to_string(kMaxNesting) + " segments or values nested more than " +
                       std::to_string(kMaxNesting) + " deep");
  }
}

toml::table parse_document(const std::string& text, const std::string& name) {
  check_nesting(text, name);
  try {
    return toml::parse(text, name);
  } catch (const toml::parse_error& error) {
    const toml::source_position& at = error.source().begin;
    throw SceneError(name + ":" + std::to_string(at.line) + ":" + std::to_string(at.column) +
                     ": malformed TOML: " + std::string(error.description()));
  }
}


}  // namespace keel::toml_schema
