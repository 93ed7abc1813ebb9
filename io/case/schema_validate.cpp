// Validation of a parsed TOML document against a schema, and filling in of defaults.
#include <algorithm>
#include <cmath>
#include <string>
#include <utility>

#include "io/case/schema.hpp"

namespace mtsflow::io::schema {

namespace {

enum class Applies { yes, no, unknown };

std::string join_path(const std::string& prefix, std::string_view name) {
  return prefix.empty() ? std::string(name) : prefix + "." + std::string(name);
}

std::string type_name(const toml::node& node) {
  switch (node.type()) {
    case toml::node_type::string:
      return "a string ";
    case toml::node_type::integer:
      return "an integer ";
    case toml::node_type::floating_point:
      return "a float ";
    case toml::node_type::boolean:
      return "a boolean ";
    case toml::node_type::array:
      return node.as_array()->is_array_of_tables() ? "" : "an array ";
    default:
      return "";
  }
}

/// Whether `key` applies in `table`, judged by its Condition on a sibling key.
Applies applies(const Key& key, const Key& table_spec, const toml::table& table) {
  if (!key.used_when) return Applies::yes;
  const Condition& cond = *key.used_when;
  std::optional<std::string> value;
  if (const toml::node* node = table.get(cond.sibling)) {
    if (const auto* s = node->as_string()) value = s->get();
  } else if (const Key* sibling = table_spec.child(cond.sibling)) {
    if (const auto* d = std::get_if<std::string>(&sibling->default_value)) value = *d;
  }
  if (!value) return Applies::unknown;
  if (const Key* sibling = table_spec.child(cond.sibling);
      sibling && sibling->kind == Kind::string_enum &&
      std::find(sibling->allowed.begin(), sibling->allowed.end(), *value) ==
          sibling->allowed.end()) {
    return Applies::unknown;  // the sibling itself is reported as invalid
  }
  const bool listed =
      std::find(cond.values.begin(), cond.values.end(), *value) != cond.values.end();
  return listed ? Applies::yes : Applies::no;
}

std::string current_value(const Key& key, const Key& table_spec, const toml::table& table) {
  const std::string& sibling = key.used_when->sibling;
  if (const toml::node* node = table.get(sibling)) {
    if (const auto* s = node->as_string()) return s->get();
  }
  const Key* spec = table_spec.child(sibling);
  const auto* d = spec ? std::get_if<std::string>(&spec->default_value) : nullptr;
  return d ? *d : std::string();
}

bool within(const Key& key, double v) {
  if (!std::isfinite(v)) return false;
  if (key.min && !(key.min->inclusive ? v >= key.min->value : v > key.min->value)) return false;
  if (key.max && !(key.max->inclusive ? v <= key.max->value : v < key.max->value)) return false;
  return true;
}

/// The value of a numeric node, with integers accepted where floats are expected.
std::optional<double> number(const toml::node& node, bool integers_only) {
  if (const auto* i = node.as_integer()) return static_cast<double>(i->get());
  if (integers_only) return std::nullopt;
  if (const auto* f = node.as_floating_point()) return f->get();
  return std::nullopt;
}

class Validator {
 public:
  explicit Validator(Problems& problems) : problems_(problems) {}

  void table(const Key& spec, const toml::table& t, const std::string& prefix) {
    for (auto&& [k, node] : t) {
      const std::string path = join_path(prefix, k.str());
      const Key* key = spec.child(k.str());
      if (!key) {
        unknown(spec, k, path);
        continue;
      }
      if (applies(*key, spec, t) == Applies::no) {
        problems_.add(position(k.source()), "key '" + path + "' is not used when " +
                                                key->used_when->sibling + " = '" +
                                                current_value(*key, spec, t) + "'");
        continue;
      }
      check(*key, node, path);
    }
    for (const Key& key : spec.children) {
      if (!key.is_required || t.contains(key.name)) continue;
      const Applies a = applies(key, spec, t);
      if (a == Applies::no || a == Applies::unknown) continue;
      std::string why = "required";
      if (key.used_when) {
        why += " when " + key.used_when->sibling + " = '" + current_value(key, spec, t) + "'";
      }
      problems_.add(position(t.source()), "key '" + join_path(prefix, key.name) +
                                              "' is missing: expected " + describe_expected(key) +
                                              " (" + why + ")");
    }
  }

 private:
  void unknown(const Key& spec, const toml::key& k, const std::string& path) {
    std::vector<std::string> names;
    for (const Key& c : spec.children) names.push_back(c.name);
    std::string message = "unknown key '" + path + "'";
    if (const std::string m = closest_match(k.str(), names); !m.empty()) {
      message += "; did you mean '" + m + "'?";
    }
    problems_.add(position(k.source()), message);
  }

  void wrong(const Key& key, const toml::node& node, const std::string& path, bool show_type) {
    problems_.add(position(node.source()),
                  "key '" + path + "': expected " + describe_expected(key) + ", found " +
                      (show_type ? type_name(node) : std::string()) + describe_value(node));
  }

  void check(const Key& key, const toml::node& node, const std::string& path) {
    switch (key.kind) {
      case Kind::string:
        if (!node.is_string()) return wrong(key, node, path, true);
        if (key.non_empty && node.as_string()->get().empty()) wrong(key, node, path, false);
        return;
      case Kind::string_enum:
        return check_enum(key, node, path);
      case Kind::integer:
      case Kind::floating: {
        const auto v = number(node, key.kind == Kind::integer);
        if (!v) return wrong(key, node, path, true);
        if (!within(key, *v)) wrong(key, node, path, false);
        return;
      }
      case Kind::boolean:
        if (!node.is_boolean()) wrong(key, node, path, true);
        return;
      case Kind::float_array:
      case Kind::integer_array:
        return check_array(key, node, path);
      case Kind::table:
        if (const auto* t = node.as_table()) return table(key, *t, path);
        return wrong(key, node, path, true);
      case Kind::table_array:
        return check_table_array(key, node, path);
    }
  }

  void check_enum(const Key& key, const toml::node& node, const std::string& path) {
    const auto* s = node.as_string();
    if (!s) return wrong(key, node, path, true);
    if (std::find(key.allowed.begin(), key.allowed.end(), s->get()) != key.allowed.end()) return;
    std::string message = "key '" + path + "': expected " + describe_expected(key) + ", found " +
                          describe_value(node);
    if (const std::string m = closest_match(s->get(), key.allowed); !m.empty()) {
      message += "; did you mean '" + m + "'?";
    }
    problems_.add(position(node.source()), message);
  }

  void check_array(const Key& key, const toml::node& node, const std::string& path) {
    const auto* arr = node.as_array();
    if (!arr) return wrong(key, node, path, true);
    bool ok = key.length == 0 ? !arr->empty() : arr->size() == key.length;
    for (const toml::node& e : *arr) {
      const auto v = number(e, key.kind == Kind::integer_array);
      ok = ok && v && within(key, *v);
    }
    if (!ok) wrong(key, node, path, false);
  }

  void check_table_array(const Key& key, const toml::node& node, const std::string& path) {
    const auto* arr = node.as_array();
    if (!arr || (!arr->empty() && !arr->is_array_of_tables())) {
      return wrong(key, node, path, true);
    }
    if (arr->size() < key.min_count) {
      problems_.add(position(node.source()), "key '" + path + "': expected " +
                                                 describe_expected(key) + ", found an empty array");
    }
    for (std::size_t i = 0; i < arr->size(); ++i) {
      table(key, *(*arr)[i].as_table(), path + "[" + std::to_string(i) + "]");
    }
  }

  Problems& problems_;
};

void insert_default(toml::table& t, const std::string& name, const Default& d) {
  std::visit(
      [&](const auto& v) {
        using T = std::decay_t<decltype(v)>;
        if constexpr (std::is_same_v<T, std::monostate>) {
          return;
        } else if constexpr (std::is_same_v<T, std::vector<double>> ||
                             std::is_same_v<T, std::vector<std::int64_t>>) {
          toml::array arr;
          for (const auto& x : v) arr.push_back(x);
          t.insert(name, std::move(arr));
        } else {
          t.insert(name, v);
        }
      },
      d);
}

void defaults(const Key& spec, toml::table& t) {
  for (const Key& key : spec.children) {
    if (applies(key, spec, t) != Applies::yes) continue;
    toml::node* node = t.get(key.name);
    if (key.kind == Kind::table) {
      if (!node && !key.is_required) node = &t.insert(key.name, toml::table{}).first->second;
      if (node && node->is_table()) defaults(key, *node->as_table());
    } else if (key.kind == Kind::table_array) {
      if (auto* arr = node ? node->as_array() : nullptr) {
        for (toml::node& e : *arr) {
          if (auto* et = e.as_table()) defaults(key, *et);
        }
      }
    } else if (!node) {
      insert_default(t, key.name, key.default_value);
    }
  }
}

}  // namespace

void validate(const Key& root, const toml::table& doc, Problems& problems) {
  Validator(problems).table(root, doc, "");
}

void apply_defaults(const Key& root, toml::table& doc) {
  defaults(root, doc);
}

}  // namespace mtsflow::io::schema
