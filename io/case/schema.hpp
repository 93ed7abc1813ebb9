#pragma once
// A small schema engine for TOML input files: a tree of tables, arrays of tables and typed leaf
// keys, each with a unit, a default or "required", a range or allowed values and a one-line
// description. The same tree validates a parsed file (collecting every problem), fills in the
// defaults and renders the Markdown reference of the format.
//
// A schema is written as nested calls, one line per key:
//   table("time", "Physical time stepping.", {
//       floating("step_s", "s", "Physical time step.").above(0.0).required(),
//       integer("steps", "", "Number of physical steps.").at_least(1).required(),
//   }).required()
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <variant>
#include <vector>

#include <toml++/toml.h>

#include "io/case/problems.hpp"

namespace mtsflow::io::schema {

enum class Kind {
  string,
  string_enum,
  integer,
  floating,
  boolean,
  float_array,
  integer_array,
  table,
  table_array
};

/// One end of a numeric range.
struct Bound {
  double value = 0.0;
  bool inclusive = true;
};

/// A default value; monostate means "no default".
using Default = std::variant<std::monostate, std::string, std::int64_t, double, bool,
                             std::vector<double>, std::vector<std::int64_t>>;

/// The key is used only when the sibling key `sibling` (a string, in the same table) has one of
/// `values`; otherwise giving it is an error. `required` then means "required when used".
struct Condition {
  std::string sibling;
  std::vector<std::string> values;
};

struct Key {
  std::string name;
  Kind kind = Kind::string;
  std::string unit;         ///< SI unit, empty when dimensionless or not a number
  std::string description;  ///< one line
  bool is_required = false;
  Default default_value;
  std::vector<std::string> allowed;  ///< string_enum
  std::optional<Bound> min, max;     ///< integer, floating, and array elements
  std::size_t length = 0;            ///< fixed-length arrays; 0: any non-zero length
  bool non_empty = false;            ///< string
  std::size_t min_count = 0;         ///< table_array
  std::optional<Condition> used_when;
  std::vector<Key> children;  ///< table, table_array

  // Fluent modifiers, for writing a schema one key a line.
  Key&& required() &&;
  Key&& default_to(Default value) &&;
  template <std::size_t N>  // a string literal (a const char* overload would catch integer 0)
  Key&& default_to(const char (&text)[N]) && {
    return std::move(*this).default_to(Default(std::string(text)));
  }
  Key&& above(double lo) &&;                ///< > lo
  Key&& at_least(double lo) &&;             ///< >= lo
  Key&& below(double hi) &&;                ///< < hi
  Key&& at_most(double hi) &&;              ///< <= hi
  Key&& in_range(double lo, double hi) &&;  ///< [lo, hi]
  Key&& not_empty() &&;
  Key&& at_least_count(std::size_t n) &&;
  Key&& when(std::string sibling, std::vector<std::string> values) &&;

  const Key* child(std::string_view child_name) const;
};

Key string(std::string name, std::string description);
Key one_of(std::string name, std::vector<std::string> allowed, std::string description);
Key integer(std::string name, std::string unit, std::string description);
Key floating(std::string name, std::string unit, std::string description);
Key boolean(std::string name, std::string description);
Key float_array(std::string name, std::size_t length, std::string unit, std::string description);
Key integer_array(std::string name, std::size_t length, std::string unit, std::string description);
Key table(std::string name, std::string description, std::vector<Key> children);
Key table_array(std::string name, std::string description, std::vector<Key> children);

/// Validates `doc` against the table `root`, adding every problem found to `problems`: unknown
/// keys (with a suggestion), wrong types, out-of-range values, missing required keys and keys
/// that do not apply (Condition).
void validate(const Key& root, const toml::table& doc, Problems& problems);

/// Inserts the defaults of absent keys (and creates absent optional tables, filled with their
/// defaults) so that a validated document can be read without further fallbacks.
void apply_defaults(const Key& root, toml::table& doc);

/// The Markdown reference of every table under `root` (root itself is not a section).
std::string render_markdown(const Key& root);

/// Replaces the text between `<!-- BEGIN GENERATED -->` and `<!-- END GENERATED -->` in `doc`
/// with `generated`; throws InputError when the markers are missing.
std::string splice_generated(std::string_view doc, std::string_view generated);
/// The text between the markers (without them), or nullopt when they are missing.
std::optional<std::string> extract_generated(std::string_view doc);

// Helpers shared with typed builders, so that their messages read like the engine's.

/// Edit distance (insertions, deletions, substitutions) between two strings.
std::size_t levenshtein(std::string_view a, std::string_view b);
/// The candidate closest to `word` when close enough (distance <= max(2, len/3)), else empty.
std::string closest_match(std::string_view word, const std::vector<std::string>& candidates);
/// "a float > 0", "an integer >= 1", "one of 'a', 'b'", "an array of 3 floats", ...
std::string describe_expected(const Key& key);
/// The numeric range alone: "> 0", ">= 1", "in [0, 0.3]"; empty when unbounded.
std::string describe_range(const Key& key);
/// A short rendering of a value: -0.1, "text", [1, 2, 3], a table.
std::string describe_value(const toml::node& node);
/// Shortest round-trip decimal form of a double.
std::string format_number(double value);
SourcePos position(const toml::source_region& region);

}  // namespace mtsflow::io::schema
