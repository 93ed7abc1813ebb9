// Schema keys, their fluent modifiers and the describing helpers shared by validation, typed
// builders and the Markdown renderer.
#include "io/case/schema.hpp"

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <utility>

namespace mtsflow::io::schema {

namespace {

Key leaf(std::string name, Kind kind, std::string unit, std::string description) {
  Key k;
  k.name = std::move(name);
  k.kind = kind;
  k.unit = std::move(unit);
  k.description = std::move(description);
  return k;
}

std::string with_bounds(std::string text, const Key& key) {
  const std::string b = describe_range(key);
  return b.empty() ? text : text + " " + b;
}

}  // namespace

Key&& Key::required() && {
  is_required = true;
  return std::move(*this);
}
Key&& Key::default_to(Default value) && {
  default_value = std::move(value);
  return std::move(*this);
}
Key&& Key::above(double lo) && {
  min = Bound{lo, false};
  return std::move(*this);
}
Key&& Key::at_least(double lo) && {
  min = Bound{lo, true};
  return std::move(*this);
}
Key&& Key::below(double hi) && {
  max = Bound{hi, false};
  return std::move(*this);
}
Key&& Key::at_most(double hi) && {
  max = Bound{hi, true};
  return std::move(*this);
}
Key&& Key::in_range(double lo, double hi) && {
  min = Bound{lo, true};
  max = Bound{hi, true};
  return std::move(*this);
}
Key&& Key::not_empty() && {
  non_empty = true;
  return std::move(*this);
}
Key&& Key::at_least_count(std::size_t n) && {
  min_count = n;
  return std::move(*this);
}
Key&& Key::when(std::string sibling, std::vector<std::string> values) && {
  used_when = Condition{std::move(sibling), std::move(values)};
  return std::move(*this);
}

const Key* Key::child(std::string_view child_name) const {
  for (const Key& c : children) {
    if (c.name == child_name) return &c;
  }
  return nullptr;
}

Key string(std::string name, std::string description) {
  return leaf(std::move(name), Kind::string, "", std::move(description));
}
Key one_of(std::string name, std::vector<std::string> allowed, std::string description) {
  Key k = leaf(std::move(name), Kind::string_enum, "", std::move(description));
  k.allowed = std::move(allowed);
  return k;
}
Key integer(std::string name, std::string unit, std::string description) {
  return leaf(std::move(name), Kind::integer, std::move(unit), std::move(description));
}
Key floating(std::string name, std::string unit, std::string description) {
  return leaf(std::move(name), Kind::floating, std::move(unit), std::move(description));
}
Key boolean(std::string name, std::string description) {
  return leaf(std::move(name), Kind::boolean, "", std::move(description));
}
Key float_array(std::string name, std::size_t length, std::string unit, std::string description) {
  Key k = leaf(std::move(name), Kind::float_array, std::move(unit), std::move(description));
  k.length = length;
  return k;
}
Key integer_array(std::string name, std::size_t length, std::string unit, std::string description) {
  Key k = leaf(std::move(name), Kind::integer_array, std::move(unit), std::move(description));
  k.length = length;
  return k;
}
Key table(std::string name, std::string description, std::vector<Key> children) {
  Key k = leaf(std::move(name), Kind::table, "", std::move(description));
  k.children = std::move(children);
  return k;
}
Key table_array(std::string name, std::string description, std::vector<Key> children) {
  Key k = leaf(std::move(name), Kind::table_array, "", std::move(description));
  k.children = std::move(children);
  return k;
}

std::size_t levenshtein(std::string_view a, std::string_view b) {
  std::vector<std::size_t> row(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diagonal = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t above = row[j];
      const std::size_t substitute = diagonal + (a[i - 1] == b[j - 1] ? 0 : 1);
      row[j] = std::min({above + 1, row[j - 1] + 1, substitute});
      diagonal = above;
    }
  }
  return row[b.size()];
}

std::string closest_match(std::string_view word, const std::vector<std::string>& candidates) {
  const std::size_t limit = std::max<std::size_t>(2, word.size() / 3);
  std::string best;
  std::size_t best_distance = limit + 1;
  for (const std::string& c : candidates) {
    const std::size_t d = levenshtein(word, c);
    if (d < best_distance) {
      best_distance = d;
      best = c;
    }
  }
  return best;
}

std::string describe_expected(const Key& key) {
  switch (key.kind) {
    case Kind::string:
      return key.non_empty ? "a non-empty string" : "a string";
    case Kind::string_enum: {
      std::string s = "one of ";
      for (std::size_t i = 0; i < key.allowed.size(); ++i) {
        s += (i ? ", '" : "'") + key.allowed[i] + "'";
      }
      return s;
    }
    case Kind::integer:
      return with_bounds("an integer", key);
    case Kind::floating:
      return with_bounds("a float", key);
    case Kind::boolean:
      return "a boolean";
    case Kind::float_array:
      return with_bounds(key.length == 0 ? std::string("a non-empty array of floats")
                                         : "an array of " + std::to_string(key.length) + " floats",
                         key);
    case Kind::integer_array:
      return with_bounds("an array of " + std::to_string(key.length) + " integers", key);
    case Kind::table:
      return "a table";
    case Kind::table_array:
      return key.min_count > 0 ? "an array of at least " + std::to_string(key.min_count) +
                                     " tables [[" + key.name + "]]"
                               : "an array of tables [[" + key.name + "]]";
  }
  return {};
}

std::string describe_range(const Key& key) {
  const auto num = [](double v) { return format_number(v); };
  if (key.min && key.max) {
    return std::string("in ") + (key.min->inclusive ? "[" : "(") + num(key.min->value) + ", " +
           num(key.max->value) + (key.max->inclusive ? "]" : ")");
  }
  if (key.min) return (key.min->inclusive ? ">= " : "> ") + num(key.min->value);
  if (key.max) return (key.max->inclusive ? "<= " : "< ") + num(key.max->value);
  return {};
}

std::string format_number(double value) {
  if (std::abs(value) < 1e15 && value == std::trunc(value)) {
    return std::to_string(static_cast<std::int64_t>(value));  // 1000000, not 1e+06
  }
  std::array<char, 32> buf{};
  const auto [end, ec] = std::to_chars(buf.data(), buf.data() + buf.size(), value);
  return ec == std::errc{} ? std::string(buf.data(), end) : std::string("?");
}

std::string describe_value(const toml::node& node) {
  switch (node.type()) {
    case toml::node_type::string:
      return "\"" + node.as_string()->get() + "\"";
    case toml::node_type::integer:
      return std::to_string(node.as_integer()->get());
    case toml::node_type::floating_point:
      return format_number(node.as_floating_point()->get());
    case toml::node_type::boolean:
      return node.as_boolean()->get() ? "true" : "false";
    case toml::node_type::table:
      return "a table";
    case toml::node_type::array: {
      const toml::array& arr = *node.as_array();
      if (arr.is_array_of_tables() && !arr.empty()) return "an array of tables";
      std::string s = "[";
      for (std::size_t i = 0; i < arr.size(); ++i) {
        if (i) s += ", ";
        s += describe_value(arr[i]);
      }
      return s + "]";
    }
    case toml::node_type::date:
      return "a date";
    case toml::node_type::time:
      return "a time";
    case toml::node_type::date_time:
      return "a date-time";
    case toml::node_type::none:
      break;
  }
  return "nothing";
}

SourcePos position(const toml::source_region& region) {
  return {region.begin.line, region.begin.column};
}

}  // namespace mtsflow::io::schema
