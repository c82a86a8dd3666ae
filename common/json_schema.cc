#include "common/json_schema.h"

#include <cmath>
#include <set>
#include <stdexcept>
#include <utility>

#include "common/number_format.h"

namespace roadtest::common {
namespace {

using nlohmann::json;

// Specification keywords outside the subset: a schema using one is refused.
const std::set<std::string>& Refused() {
  static const std::set<std::string> k = {"pattern",
                                          "patternProperties",
                                          "if",
                                          "then",
                                          "else",
                                          "dependentRequired",
                                          "dependentSchemas",
                                          "dependencies",
                                          "prefixItems",
                                          "contains",
                                          "minContains",
                                          "maxContains",
                                          "uniqueItems",
                                          "multipleOf",
                                          "propertyNames",
                                          "minProperties",
                                          "maxProperties",
                                          "unevaluatedItems",
                                          "unevaluatedProperties",
                                          "$dynamicRef",
                                          "$dynamicAnchor",
                                          "$recursiveRef",
                                          "$recursiveAnchor",
                                          "additionalItems"};
  return k;
}

// Guards a schema whose $refs loop without descending into the document.
constexpr int kMaxRefDepth = 256;

std::string Shown(const json& v) {
  std::string s = v.dump();
  if (s.size() > 80) s = s.substr(0, 77) + "...";
  return s;
}

bool IsType(const json& v, const std::string& t) {
  if (t == "object") return v.is_object();
  if (t == "array") return v.is_array();
  if (t == "string") return v.is_string();
  if (t == "boolean") return v.is_boolean();
  if (t == "null") return v.is_null();
  if (t == "number") return v.is_number();
  if (t == "integer") {
    if (v.is_number_integer()) return true;
    if (!v.is_number_float()) return false;
    const double d = v.get<double>();
    return std::isfinite(d) && std::floor(d) == d;
  }
  return false;
}

std::string Member(const std::string& path, const std::string& key) {
  bool plain = !key.empty();
  for (char c : key)
    if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '_')) plain = false;
  return plain ? path + "." + key : path + "[" + json(key).dump() + "]";
}

}  // namespace

JsonSchema::JsonSchema(json schema) : root_(std::move(schema)) { Audit(root_, "#"); }

void JsonSchema::Audit(const json& s, const std::string& where) const {
  if (s.is_boolean()) return;
  if (!s.is_object())
    throw std::invalid_argument("JSON Schema: " + where + " = " + Shown(s) +
                                " must be an object or a boolean");
  for (const auto& [k, v] : s.items()) {
    if (Refused().count(k))
      throw std::invalid_argument("JSON Schema: " + where + " uses \"" + k +
                                  "\", which this validator does not implement");
    if (k == "$ref") {
      if (!v.is_string())
        throw std::invalid_argument("JSON Schema: " + where + "/$ref must be a string");
      (void)Resolve(v.get<std::string>());
    } else if (k == "properties" || k == "$defs" || k == "definitions") {
      if (!v.is_object())
        throw std::invalid_argument("JSON Schema: " + where + "/" + k + " must be an object");
      for (const auto& [name, sub] : v.items()) Audit(sub, where + "/" + k + "/" + name);
    } else if (k == "anyOf" || k == "allOf" || k == "oneOf") {
      if (!v.is_array() || v.empty())
        throw std::invalid_argument("JSON Schema: " + where + "/" + k +
                                    " must be a non-empty list of schemas");
      for (std::size_t i = 0; i < v.size(); ++i)
        Audit(v[i], where + "/" + k + "/" + std::to_string(i));
    } else if (k == "items" || k == "not" || (k == "additionalProperties" && !v.is_boolean())) {
      Audit(v, where + "/" + k);
    } else if (k == "type") {
      const json types = v.is_array() ? v : json::array({v});
      for (const json& t : types)
        if (!t.is_string() || !std::set<std::string>{"object", "array", "string", "boolean", "null",
                                                     "number", "integer"}
                                   .count(t.get<std::string>()))
          throw std::invalid_argument("JSON Schema: " + where + "/type = " + Shown(v) +
                                      " names an unknown type");
    } else if (k == "enum" || k == "required") {
      if (!v.is_array())
        throw std::invalid_argument("JSON Schema: " + where + "/" + k + " must be a list");
    } else if (k == "minimum" || k == "maximum" || k == "exclusiveMinimum" ||
               k == "exclusiveMaximum" || k == "minLength" || k == "maxLength" || k == "minItems" ||
               k == "maxItems") {
      if (!v.is_number())
        throw std::invalid_argument("JSON Schema: " + where + "/" + k + " must be a number");
    }
    // Anything else is an annotation or not a JSON Schema keyword: ignored.
  }
}

const json& JsonSchema::Resolve(const std::string& ref) const {
  for (const char* prefix : {"#/$defs/", "#/definitions/"}) {
    const std::string p = prefix;
    if (ref.rfind(p, 0) == 0) {
      const std::string section = p.substr(2, p.size() - 3);
      const std::string name = ref.substr(p.size());
      auto sec = root_.find(section);
      if (sec != root_.end() && sec->is_object()) {
        auto it = sec->find(name);
        if (it != sec->end()) return *it;
      }
      throw std::invalid_argument("JSON Schema: $ref \"" + ref + "\" does not resolve");
    }
  }
  if (ref == "#") return root_;
  throw std::invalid_argument("JSON Schema: $ref \"" + ref +
                              "\" is not a local #/$defs/ or #/definitions/ reference");
}

std::optional<SchemaViolation> JsonSchema::Validate(const json& doc) const {
  return Check(root_, doc, "$", 0);
}

std::optional<SchemaViolation> JsonSchema::Check(const json& s, const json& v,
                                                 const std::string& path, int depth) const {
  if (s.is_boolean()) {
    if (s.get<bool>()) return std::nullopt;
    return SchemaViolation{path, "is not allowed here (value " + Shown(v) + ")"};
  }
  auto fail = [&](std::string msg) { return SchemaViolation{path, std::move(msg)}; };
  if (auto r = s.find("$ref"); r != s.end()) {
    if (depth >= kMaxRefDepth)
      return fail("the schema's $ref chain is deeper than " + std::to_string(kMaxRefDepth));
    if (auto e = Check(Resolve(r->get<std::string>()), v, path, depth + 1)) return e;
  }
  if (auto e = CheckScalar(s, v, path)) return e;
  if (v.is_object())
    if (auto e = CheckObject(s, v, path, depth)) return e;
  if (v.is_array())
    if (auto e = CheckArray(s, v, path, depth)) return e;
  return CheckCombinators(s, v, path, depth);
}

// type, enum, const, the numeric bounds and the string lengths.
std::optional<SchemaViolation> JsonSchema::CheckScalar(const json& s, const json& v,
                                                       const std::string& path) const {
  auto fail = [&](std::string msg) { return SchemaViolation{path, std::move(msg)}; };
  if (auto t = s.find("type"); t != s.end()) {
    const json types = t->is_array() ? *t : json::array({*t});
    bool ok = false;
    for (const json& name : types) ok = ok || IsType(v, name.get<std::string>());
    if (!ok) {
      std::string want;
      for (const json& name : types) want += (want.empty() ? "" : " or ") + name.get<std::string>();
      return fail("= " + Shown(v) + " must be of type " + want);
    }
  }
  if (auto e = s.find("enum"); e != s.end()) {
    bool ok = false;
    for (const json& x : *e) ok = ok || x == v;
    if (!ok) {
      std::string list;
      for (std::size_t i = 0; i < e->size() && i < 8; ++i) list += (i ? ", " : "") + (*e)[i].dump();
      if (e->size() > 8) list += ", ... (" + std::to_string(e->size()) + " values)";
      return fail("= " + Shown(v) + " must be one of " + list);
    }
  }
  if (auto c = s.find("const"); c != s.end() && *c != v)
    return fail("= " + Shown(v) + " must be " + c->dump());
  if (v.is_number()) {
    const double d = v.get<double>();
    const struct {
      const char* key;
      const char* op;
      bool (*ok)(double, double);
    } bounds[] = {{"minimum", ">=", [](double x, double b) { return x >= b; }},
                  {"maximum", "<=", [](double x, double b) { return x <= b; }},
                  {"exclusiveMinimum", ">", [](double x, double b) { return x > b; }},
                  {"exclusiveMaximum", "<", [](double x, double b) { return x < b; }}};
    for (const auto& b : bounds)
      if (auto it = s.find(b.key); it != s.end() && !b.ok(d, it->get<double>()))
        return fail("= " + Shown(v) + " must be " + b.op + " " + FormatNumber(it->get<double>()));
  }
  if (v.is_string()) {
    // Length in Unicode code points, as the specification counts it.
    std::size_t n = 0;
    for (unsigned char ch : v.get_ref<const std::string&>()) n += (ch & 0xC0) != 0x80;
    if (auto it = s.find("minLength"); it != s.end() && static_cast<double>(n) < it->get<double>())
      return fail("= " + Shown(v) + " must have at least " + FormatNumber(it->get<double>()) +
                  " characters");
    if (auto it = s.find("maxLength"); it != s.end() && static_cast<double>(n) > it->get<double>())
      return fail("= " + Shown(v) + " must have at most " + FormatNumber(it->get<double>()) +
                  " characters");
  }
  return std::nullopt;
}

// required, properties and additionalProperties.
std::optional<SchemaViolation> JsonSchema::CheckObject(const json& s, const json& v,
                                                       const std::string& path, int depth) const {
  auto fail = [&](std::string msg) { return SchemaViolation{path, std::move(msg)}; };
  if (auto req = s.find("required"); req != s.end())
    for (const json& k : *req)
      if (k.is_string() && !v.contains(k.get<std::string>()))
        return fail("is missing the required key \"" + k.get<std::string>() + "\"");
  const json* props = nullptr;
  if (auto p = s.find("properties"); p != s.end()) props = &*p;
  const auto extra = s.find("additionalProperties");
  for (const auto& [k, sub] : v.items()) {
    const std::string at = Member(path, k);
    if (props && props->contains(k)) {
      if (auto e = Check((*props)[k], sub, at, depth)) return e;
    } else if (extra != s.end()) {
      if (extra->is_boolean() && !extra->get<bool>())
        return SchemaViolation{at, "is not an allowed key (value " + Shown(sub) + ")"};
      if (auto e = Check(*extra, sub, at, depth)) return e;
    }
  }
  return std::nullopt;
}

// minItems, maxItems and items.
std::optional<SchemaViolation> JsonSchema::CheckArray(const json& s, const json& v,
                                                      const std::string& path, int depth) const {
  auto fail = [&](std::string msg) { return SchemaViolation{path, std::move(msg)}; };
  if (auto it = s.find("minItems");
      it != s.end() && static_cast<double>(v.size()) < it->get<double>())
    return fail("has " + std::to_string(v.size()) + " items; it must have at least " +
                FormatNumber(it->get<double>()));
  if (auto it = s.find("maxItems");
      it != s.end() && static_cast<double>(v.size()) > it->get<double>())
    return fail("has " + std::to_string(v.size()) + " items; it must have at most " +
                FormatNumber(it->get<double>()));
  if (auto it = s.find("items"); it != s.end())
    for (std::size_t i = 0; i < v.size(); ++i)
      if (auto e = Check(*it, v[i], path + "[" + std::to_string(i) + "]", depth)) return e;
  return std::nullopt;
}

// allOf, anyOf, oneOf and not.
std::optional<SchemaViolation> JsonSchema::CheckCombinators(const json& s, const json& v,
                                                            const std::string& path,
                                                            int depth) const {
  auto fail = [&](std::string msg) { return SchemaViolation{path, std::move(msg)}; };
  if (auto all = s.find("allOf"); all != s.end())
    for (const json& sub : *all)
      if (auto e = Check(sub, v, path, depth)) return e;
  if (auto any = s.find("anyOf"); any != s.end()) {
    std::optional<SchemaViolation> first;
    bool ok = false;
    for (const json& sub : *any) {
      auto e = Check(sub, v, path, depth);
      if (!e) {
        ok = true;
        break;
      }
      if (!first) first = e;
    }
    if (!ok)
      return fail("= " + Shown(v) + " matches none of the " + std::to_string(any->size()) +
                  " allowed forms (the first: " + first->path + " " + first->message + ")");
  }
  if (auto one = s.find("oneOf"); one != s.end()) {
    std::size_t matches = 0;
    for (const json& sub : *one) matches += !Check(sub, v, path, depth);
    if (matches != 1)
      return fail("= " + Shown(v) + " matches " + std::to_string(matches) + " of the " +
                  std::to_string(one->size()) + " forms; it must match exactly one");
  }
  if (auto no = s.find("not"); no != s.end() && !Check(*no, v, path, depth))
    return fail("= " + Shown(v) + " must not match the schema under \"not\"");
  return std::nullopt;
}

}  // namespace roadtest::common
