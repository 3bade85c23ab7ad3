// Typed reading of one YAML value: numbers, integers, booleans and enumerator names, each checked
// against its field's type, with messages that name the value and what is allowed.
#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstdlib>

#include "internal.hpp"

namespace mfswarm::config_detail {
namespace {

std::string quote(const std::string& s) { return "'" + s + "'"; }

// What the value is, for "expected X, got Y".
std::string describe(const YamlValue& v) {
  switch (v.kind) {
    case YamlValue::Kind::null:
      return "nothing (null)";
    case YamlValue::Kind::map:
      return "a map";
    case YamlValue::Kind::sequence:
      return "a sequence";
    case YamlValue::Kind::scalar:
      return v.quoted ? "the quoted string " + quote(v.text) : quote(v.text);
  }
  return quote(v.text);
}

std::string lower(std::string s) {
  for (char& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

// YAML's spellings of infinity and not-a-number (core schema).
bool yaml_non_finite(const std::string& text) {
  const std::string t = lower(text);
  return t == ".inf" || t == "+.inf" || t == "-.inf" || t == ".nan";
}

Parsed fail(std::string message) { return {false, 0.0, std::move(message)}; }

// A decimal number: optional sign, digits, '.', exponent. The whole text must be consumed.
Parsed parse_real(const Field& f, const YamlValue& v) {
  const std::string expected = "expected a number [" + std::string(f.unit) + "], got ";
  if (v.kind != YamlValue::Kind::scalar || v.quoted) return fail(expected + describe(v));
  if (yaml_non_finite(v.text)) return fail("value " + v.text + " is not a finite number");
  std::string_view t = v.text;
  if (!t.empty() && t.front() == '+') t.remove_prefix(1);
  double x = 0.0;
  const auto r = std::from_chars(t.data(), t.data() + t.size(), x);
  if (r.ptr != t.data() + t.size() || t.empty() ||
      (r.ec != std::errc() && r.ec != std::errc::result_out_of_range))
    return fail(expected + describe(v));
  if (r.ec == std::errc::result_out_of_range) {
    // from_chars leaves x alone when out of range; strtod tells overflow (inf) from underflow.
    const double y = std::strtod(std::string(t).c_str(), nullptr);
    if (std::isfinite(y)) return fail("value " + v.text + " underflows a double");
    return fail("value " + v.text + " is not a finite number");
  }
  if (!std::isfinite(x)) return fail("value " + v.text + " is not a finite number");
  return {true, x, {}};
}

// An integer: optional sign and decimal digits only; "2.0" and "1e3" are not integers.
Parsed parse_integral(const Field& f, const YamlValue& v) {
  const std::string expected = "expected an integer, got ";
  if (v.kind != YamlValue::Kind::scalar || v.quoted) return fail(expected + describe(v));
  std::string_view t = v.text;
  if (!t.empty() && t.front() == '+') t.remove_prefix(1);
  const bool digits = !t.empty() && std::all_of(t.begin() + (t.front() == '-' ? 1 : 0), t.end(),
                                                [](char c) { return c >= '0' && c <= '9'; });
  if (!digits || t == "-") return fail(expected + describe(v));
  std::int64_t n = 0;
  const auto r = std::from_chars(t.data(), t.data() + t.size(), n);
  // Beyond 64 bits it is out of every field's range: report it with the field's range.
  const double x =
      r.ec == std::errc() ? static_cast<double>(n) : (t.front() == '-' ? -1e300 : 1e300);
  if (!f.range.contains(x)) return fail(range_message(f, v.text));
  return {true, x, {}};
}

// true/false in the YAML 1.2 core schema's spellings.
Parsed parse_bool(const YamlValue& v) {
  if (v.kind == YamlValue::Kind::scalar && !v.quoted) {
    const std::string t = v.text;
    if (t == "true" || t == "True" || t == "TRUE") return {true, 1.0, {}};
    if (t == "false" || t == "False" || t == "FALSE") return {true, 0.0, {}};
  }
  return fail("expected true or false, got " + describe(v));
}

// An enumerator by its exact name; a near miss gets a suggestion.
Parsed parse_enum(const Field& f, const YamlValue& v) {
  std::string names;
  for (std::string_view n : f.names) names += (names.empty() ? "" : ", ") + std::string(n);
  if (v.kind == YamlValue::Kind::scalar) {
    for (std::size_t i = 0; i < f.names.size(); ++i)
      if (f.names[i] == v.text) return {true, static_cast<double>(i), {}};
    std::string best;
    std::size_t best_d = 3;  // suggest only within two edits
    for (std::string_view n : f.names) {
      const std::size_t d = edit_distance(lower(v.text), n);
      if (d < best_d) best_d = d, best = n;
    }
    if (!best.empty())
      return fail("expected one of " + names + "; got " + quote(v.text) + "; did you mean " + best +
                  "?");
  }
  return fail("expected one of " + names + "; got " + describe(v));
}

}  // namespace

YamlValue yaml_value(const YAML::Node& node) {
  YamlValue v;
  if (node.IsMap())
    v.kind = YamlValue::Kind::map;
  else if (node.IsSequence())
    v.kind = YamlValue::Kind::sequence;
  else if (node.IsScalar()) {
    v.kind = YamlValue::Kind::scalar;
    v.text = node.Scalar();
    // yaml-cpp tags quoted and block scalars "!" and plain ones "?"; !!str also makes a string.
    v.quoted = node.Tag() == "!" || node.Tag() == "tag:yaml.org,2002:str";
  }
  return v;
}

std::string range_message(const Field& f, const std::string& value) {
  std::string m = "value " + value + " is out of range; allowed: " + f.range.str(f.is_integral());
  if (f.unit != "-") m += " [" + std::string(f.unit) + "]";
  return m;
}

Parsed parse_value(const Field& f, const YamlValue& v) {
  switch (f.type) {
    case FieldType::real:
      return parse_real(f, v);
    case FieldType::integer:
    case FieldType::uint32:
      return parse_integral(f, v);
    case FieldType::boolean:
      return parse_bool(v);
    case FieldType::enumeration:
      return parse_enum(f, v);
  }
  return fail("unsupported field type");
}

}  // namespace mfswarm::config_detail
