// Strict reading of TOML tables (toml++), shared by the scene and sweep loaders. A Section wraps
// one table and rejects keys its schema does not list before anything is read, so a typo is an
// unknown key rather than a silent default; every error is a keel::SceneError naming the file,
// the dotted key, the value with its line, and what was expected.
#pragma once
#include <toml++/toml.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <initializer_list>
#include <optional>
#include <string>
#include <string_view>
#include <type_traits>
#include <utility>
#include <vector>

#include "sph/scene.hpp"

namespace keel::toml_schema {

using Names = std::initializer_list<std::string_view>;

// A constraint on a number, with the words that describe it in messages.
struct Range {
  std::string_view text;
  bool (*ok)(double);
};

constexpr Range kAnyNumber{"a number", [](double) { return true; }};
constexpr Range kPositive{"a positive number", [](double v) { return v > 0; }};
constexpr Range kNonNegative{"a number >= 0", [](double v) { return v >= 0; }};
constexpr Range kAboveOne{"a number > 1", [](double v) { return v > 1; }};
constexpr Range kBetweenZeroAndOne{"a number in (0, 1)", [](double v) { return v > 0 && v < 1; }};

// Source path given to override values, so messages can tell them from file lines.
constexpr std::string_view kOverrideSource = "--set";

template <class Range>
std::string join(const Range& names, bool quoted) {
  std::string out;
  for (std::string_view name : names) {
    if (!out.empty()) out += ", ";
    // appended piecewise: GCC 12 warns (-Wrestrict, a false positive) on "\"" + name + "\""
    if (quoted) out += '"';
    out += name;
    if (quoted) out += '"';
  }
  return out;
}

std::string unit_suffix(std::string_view unit);
std::string format(const Vec2& v);

// The value in TOML syntax, numbers in their shortest exact form (0.05, not 0.050000000000000003).
std::string toml_text(const toml::node& node);

// "expected a positive number (m), not a string"
std::string mismatch(const toml::node& node, const std::string& expected);

// "file: key = value (line N): problem"; `node` is null for a missing key.
[[noreturn]] void fail(const std::string& file, const std::string& key, const toml::node* node,
                       const std::string& problem);

std::optional<double> finite_number(const toml::node& node);

// The whole file; "PATH: cannot read WHAT: reason" if it cannot be read.
std::string read_text_file(const std::string& path, std::string_view what);

// toml++ recurses once per dotted-key segment and per nested array or inline table, so deep
// nesting overflows its stack: `text` is refused before parsing ("name:line: refused ...") if it
// holds a key of kMaxNesting or more segments or values nested deeper than kMaxNesting.
constexpr int kMaxNesting = 64;
void check_nesting(const std::string& text, const std::string& name);

// The document in `text` (checked by check_nesting); malformed TOML is "name:line:column: malformed TOML: ...".
toml::table parse_document(const std::string& text, const std::string& name);

// One TOML table, known by its dotted name (e.g. "walls[2]"; "" for the root).
class Section {
 public:
  Section(const toml::table& table, std::string name, std::string file)
      : table_(&table), name_(std::move(name)), file_(std::move(file)) {}

  const std::string& name() const { return name_; }
  const toml::table& table() const { return *table_; }

  std::string dotted(std::string_view key) const {
    return name_.empty() ? std::string(key) : name_ + "." + std::string(key);
  }

  // Rejects the first key that is not in `allowed`, listing the allowed ones.
  void allow(Names allowed) const { allow_only(allowed); }
  void allow(const std::vector<std::string>& allowed) const { allow_only(allowed); }

  // Typed reads: a missing key is an error unless a fallback is given.
  std::optional<double> optional_number(std::string_view key, const Range& range,
                                        std::string_view unit) const {
    const std::string expected = std::string(range.text) + unit_suffix(unit);
    const toml::node* node = find(key, false, expected);
    if (!node) return std::nullopt;
    if (!node->is_number()) fail(key, mismatch(*node, expected));
    const std::optional<double> value = finite_number(*node);
    if (!value || !range.ok(*value)) fail(key, "expected " + expected);
    return value;
  }

  double number(std::string_view key, const Range& range, std::string_view unit,
                std::optional<double> fallback = std::nullopt) const {
    if (const std::optional<double> value = optional_number(key, range, unit)) return *value;
    if (!fallback) missing(key, std::string(range.text) + unit_suffix(unit));
    return *fallback;
  }

  int integer(std::string_view key, const Range& range, int fallback) const {
    const toml::node* node = find(key, false, std::string(range.text));
    if (!node) return fallback;
    if (!node->is_integer()) fail(key, mismatch(*node, std::string(range.text)));
    const int64_t value = *node->value<int64_t>();
    if (!range.ok(static_cast<double>(value))) fail(key, "expected " + std::string(range.text));
    return static_cast<int>(value);
  }

  std::string text(std::string_view key, std::optional<std::string> fallback = std::nullopt) const {
    return string_value(key, fallback, "a string");
  }

  // A name keel turns into a file or column name: letters, digits, '_' and '-' only (no path
  // separator, no CSV delimiter), and none of the names keel writes itself (`reserved`).
  template <class Range>
  std::string output_name(std::string_view key, const Range& reserved) const {
    const std::string value = text(key);
    const bool safe = !value.empty() && std::all_of(value.begin(), value.end(), [](unsigned char c) {
      return std::isalnum(c) || c == '_' || c == '-';
    });
    if (!safe) fail(key, "expected a non-empty name of letters, digits, '_' and '-' (it names an output file or column)");
    if (std::find(std::begin(reserved), std::end(reserved), value) != std::end(reserved))
      fail(key, "expected a name keel does not use itself; reserved: " + join(reserved, true));
    return value;
  }

  std::string choice(std::string_view key, Names options,
                     std::optional<std::string> fallback = std::nullopt) const {
    return choose(key, options, std::move(fallback));
  }

  // One of the names of an enum's table (sph/scene.hpp: Named), as its value.
  template <class E, std::size_t N>
  E choice(std::string_view key, const Named<E> (&table)[N],
           std::type_identity_t<std::optional<E>> fallback = std::nullopt) const {
    std::vector<std::string_view> names;
    for (const Named<E>& n : table) names.push_back(n.name);
    const std::optional<std::string> named = fallback ? std::optional<std::string>(name_of(table, *fallback)) : std::nullopt;
    const std::string value = choose(key, names, named);
    for (const Named<E>& n : table)
      if (value == n.name) return n.value;
    return table[0].value;  // not reached: choose() accepts only the table's names
  }

  template <class Range>
  std::string choose(std::string_view key, const Range& options,
                     std::optional<std::string> fallback = std::nullopt) const {
    const std::string expected = "one of " + join(options, true);
    std::string value = string_value(key, fallback, expected);
    if (std::find(std::begin(options), std::end(options), value) == std::end(options))
      fail(key, "expected " + expected);
    return value;
  }

  bool flag(std::string_view key, bool fallback) const {
    const toml::node* node = find(key, false, "true or false");
    if (!node) return fallback;
    if (!node->is_boolean()) fail(key, mismatch(*node, "true or false"));
    return *node->value<bool>();
  }

  Vec2 pair(std::string_view key, std::string_view unit,
            std::optional<Vec2> fallback = std::nullopt) const {
    const std::string expected = "an [x, z] pair of numbers" + unit_suffix(unit);
    const toml::node* node = find(key, !fallback, expected);
    if (!node) return *fallback;
    if (!node->is_array()) fail(key, mismatch(*node, expected));
    const std::optional<Vec2> value = to_pair(*node);
    if (!value) fail(key, "expected " + expected + not_finite(*node));
    return *value;
  }

  std::vector<Vec2> pairs(std::string_view key, std::size_t min_count, std::string_view unit) const {
    const std::string expected = "an array of at least " + std::to_string(min_count) +
                                 " [x, z] pairs of numbers" + unit_suffix(unit);
    const toml::node* node = find(key, true, expected);
    if (!node->is_array()) fail(key, mismatch(*node, expected));
    const toml::array* array = node->as_array();
    if (array->size() < min_count) fail(key, "expected " + expected);
    std::vector<Vec2> points;
    for (const toml::node& element : *array) {
      const std::optional<Vec2> point = to_pair(element);
      if (!point) fail(key, "expected " + expected + not_finite(element));
      points.push_back(*point);
    }
    return points;
  }

  // An array of strings; absent, it reads as empty.
  std::vector<std::string> texts(std::string_view key) const {
    const std::string expected = "an array of strings";
    const toml::node* node = find(key, false, expected);
    if (!node) return {};
    if (!node->is_array()) fail(key, mismatch(*node, expected));
    std::vector<std::string> values;
    for (const toml::node& element : *node->as_array()) {
      if (!element.is_string()) fail(key, mismatch(element, expected + " (each element a string)"));
      values.push_back(element.as_string()->get());
    }
    return values;
  }

  // The "min" and "max" corners of a box; max must exceed min in both components.
  std::pair<Vec2, Vec2> box(std::string_view unit) const {
    const Vec2 min = pair("min", unit), max = pair("max", unit);
    if (!(max[0] > min[0] && max[1] > min[1]))
      fail("max", "expected greater than " + dotted("min") + " = " + format(min) +
                      " in both components");
    return {min, max};
  }

  // A sub-table; an absent one reads as empty, so its keys take their defaults.
  Section section(std::string_view key) const {
    static const toml::table empty;
    const toml::node* node = find(key, false, "a table");
    if (node && !node->is_table()) fail(key, mismatch(*node, "a table"));
    return Section(node ? *node->as_table() : empty, dotted(key), file_);
  }

  bool has(std::string_view key) const { return table_->contains(key); }

  std::optional<Section> optional_section(std::string_view key) const {
    if (!table_->contains(key)) return std::nullopt;
    return section(key);
  }

  // The tables of an array of tables ([[key]]), named key[0], key[1], ...
  std::vector<Section> sections(std::string_view key, std::size_t min_count) const {
    const std::string expected = "at least " + std::to_string(min_count) + " [[" +
                                 std::string(key) + "]] table(s)";
    const toml::node* node = find(key, min_count > 0, expected);
    if (!node) return {};
    const toml::array* array = node->as_array();
    if (!array) fail(key, mismatch(*node, "an array of tables ([[" + std::string(key) + "]])"));
    if (array->size() < min_count) fail(key, "expected " + expected);
    std::vector<Section> elements;
    for (std::size_t i = 0; i < array->size(); ++i) {
      const std::string element = dotted(key) + "[" + std::to_string(i) + "]";
      const toml::table* table = array->get(i)->as_table();
      if (!table) toml_schema::fail(file_, element, array->get(i), "expected a table");
      elements.emplace_back(*table, element, file_);
    }
    return elements;
  }

  [[noreturn]] void fail(std::string_view key, const std::string& problem) const {
    toml_schema::fail(file_, dotted(key), table_->get(key), problem);
  }

  // An error about this table as a whole (e.g. a fluid region outside the domain).
  [[noreturn]] void fail_here(const std::string& problem) const {
    toml_schema::fail(file_, name_, table_, problem);
  }

 private:
  template <class Keys>
  void allow_only(const Keys& allowed) const {
    for (const auto& [key, node] : *table_) {
      if (std::find(std::begin(allowed), std::end(allowed), key.str()) == std::end(allowed)) {
        const std::string where = name_.empty() ? "at the top level" : "in " + name_;
        fail(key.str(), "unknown key; allowed keys " + where + ": " + join(allowed, false));
      }
    }
  }

  // The node under `key`; null if it is absent and not `required`.
  const toml::node* find(std::string_view key, bool required, const std::string& expected) const {
    const toml::node* node = table_->get(key);
    if (!node && required) missing(key, expected);
    return node;
  }

  [[noreturn]] void missing(std::string_view key, const std::string& expected) const {
    fail(key, "required key is missing; expected " + expected);
  }

  std::string string_value(std::string_view key, const std::optional<std::string>& fallback,
                           const std::string& expected) const {
    const toml::node* node = find(key, !fallback, expected);
    if (!node) return *fallback;
    if (!node->is_string()) fail(key, mismatch(*node, expected));
    return node->as_string()->get();
  }

  // "; inf is not a finite number" when a pair's element is inf or nan, else "".
  static std::string not_finite(const toml::node& pair) {
    const toml::array* array = pair.as_array();
    if (!array) return "";
    for (const toml::node& element : *array)
      if (element.is_floating_point() && !finite_number(element))
        return "; " + toml_text(element) + " is not a finite number";
    return "";
  }

  static std::optional<Vec2> to_pair(const toml::node& node) {
    const toml::array* array = node.as_array();
    if (!array || array->size() != 2) return std::nullopt;
    const std::optional<double> x = finite_number(*array->get(0));
    const std::optional<double> z = finite_number(*array->get(1));
    if (!x || !z) return std::nullopt;
    return Vec2{*x, *z};
  }

  const toml::table* table_;
  std::string name_;
  std::string file_;
};

}  // namespace keel::toml_schema
