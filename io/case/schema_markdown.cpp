// Markdown reference rendered from a schema, and splicing it into a hand-written document.
#include <string>

#include "engine/core/error.hpp"
#include "io/case/schema.hpp"

namespace mtsflow::io::schema {

namespace {

constexpr std::string_view begin_marker = "<!-- BEGIN GENERATED -->";
constexpr std::string_view end_marker = "<!-- END GENERATED -->";

std::string code(const std::string& s) {
  return "`" + s + "`";
}

std::string type_text(const Key& key) {
  switch (key.kind) {
    case Kind::string:
    case Kind::string_enum:
      return "string";
    case Kind::integer:
      return "integer";
    case Kind::floating:
      return "float";
    case Kind::boolean:
      return "boolean";
    case Kind::float_array:
      return key.length == 0 ? std::string("float[]") : "float[" + std::to_string(key.length) + "]";
    case Kind::integer_array:
      return "integer[" + std::to_string(key.length) + "]";
    case Kind::table:
      return "table";
    case Kind::table_array:
      return "array of tables";
  }
  return {};
}

template <class T>
std::string list(const std::vector<T>& v) {
  std::string s = "[";
  for (std::size_t i = 0; i < v.size(); ++i) {
    s += (i ? ", " : "") + format_number(static_cast<double>(v[i]));
  }
  return s + "]";
}

std::string default_text(const Default& d) {
  struct Visitor {
    std::string operator()(std::monostate) const { return {}; }
    std::string operator()(const std::string& s) const { return "\"" + s + "\""; }
    std::string operator()(std::int64_t i) const { return std::to_string(i); }
    std::string operator()(double x) const { return format_number(x); }
    std::string operator()(bool b) const { return b ? "true" : "false"; }
    std::string operator()(const std::vector<double>& v) const { return list(v); }
    std::string operator()(const std::vector<std::int64_t>& v) const { return list(v); }
  };
  return std::visit(Visitor{}, d);
}

std::string condition_text(const Key& key) {
  if (!key.used_when) return {};
  std::string s = " if " + code(key.used_when->sibling) + " = ";
  for (std::size_t i = 0; i < key.used_when->values.size(); ++i) {
    s += (i ? ", " : "") + code("\"" + key.used_when->values[i] + "\"");
  }
  return s;
}

std::string requirement_text(const Key& key) {
  const std::string d = default_text(key.default_value);
  std::string s = key.is_required ? "required" : d.empty() ? "optional" : code(d);
  s += condition_text(key);
  return s;
}

std::string allowed_text(const Key& key) {
  std::string s;
  if (key.kind == Kind::string_enum) {
    for (std::size_t i = 0; i < key.allowed.size(); ++i) {
      s += (i ? ", " : "") + code("\"" + key.allowed[i] + "\"");
    }
  } else if (key.kind == Kind::string && key.non_empty) {
    s = "non-empty";
  } else {
    s = describe_range(key);
    if (!s.empty() && (key.kind == Kind::float_array || key.kind == Kind::integer_array)) {
      s = "each " + s;
    }
  }
  return s.empty() ? "—" : s;
}

std::string escape(const std::string& s) {
  std::string out;
  for (char c : s) {
    if (c == '|') out += '\\';
    out += c;
  }
  return out;
}

void section(const Key& spec, const std::string& path, std::string& out) {
  const bool is_array = spec.kind == Kind::table_array;
  out += "### " + code(is_array ? "[[" + path + "]]" : "[" + path + "]") + "\n\n";
  std::string presence = spec.is_required ? "Required" : "Optional";
  if (is_array && spec.min_count > 0) {
    presence += "; at least " + std::to_string(spec.min_count);
  }
  out += escape(spec.description) + " " + presence + ".\n\n";
  bool any_leaf = false;
  for (const Key& key : spec.children) {
    if (key.kind == Kind::table || key.kind == Kind::table_array) continue;
    if (!any_leaf) {
      out += "| Key | Type | Unit | Default | Allowed | Description |\n";
      out += "|---|---|---|---|---|---|\n";
      any_leaf = true;
    }
    out += "| " + code(key.name) + " | " + type_text(key) + " | " +
           (key.unit.empty() ? "—" : key.unit) + " | " + requirement_text(key) + " | " +
           allowed_text(key) + " | " + escape(key.description) + " |\n";
  }
  if (any_leaf) out += "\n";
  for (const Key& key : spec.children) {
    if (key.kind == Kind::table || key.kind == Kind::table_array) {
      section(key, path + "." + key.name, out);
    }
  }
}

}  // namespace

std::string render_markdown(const Key& root) {
  std::string out;
  for (const Key& key : root.children) {
    if (key.kind == Kind::table || key.kind == Kind::table_array) section(key, key.name, out);
  }
  return out;
}

std::optional<std::string> extract_generated(std::string_view doc) {
  const std::size_t b = doc.find(begin_marker);
  if (b == std::string_view::npos) return std::nullopt;
  const std::size_t start = doc.find('\n', b);
  const std::size_t e = doc.find(end_marker, b);
  if (start == std::string_view::npos || e == std::string_view::npos || e < start) {
    return std::nullopt;
  }
  return std::string(doc.substr(start + 1, e - start - 1));
}

std::string splice_generated(std::string_view doc, std::string_view generated) {
  const std::size_t b = doc.find(begin_marker);
  const std::size_t e = b == std::string_view::npos ? b : doc.find(end_marker, b);
  if (e == std::string_view::npos) {
    throw InputError("the document has no '" + std::string(begin_marker) + "' ... '" +
                     std::string(end_marker) + "' section");
  }
  return std::string(doc.substr(0, b + begin_marker.size())) + "\n" + std::string(generated) +
         std::string(doc.substr(e));
}

}  // namespace mtsflow::io::schema
