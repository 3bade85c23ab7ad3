// Text of values and ranges, and the field-by-field comparison of two scenarios.
#include <bit>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <sstream>

#include "internal.hpp"
#include "mfswarm/config/fields.hpp"

namespace mfswarm {

bool Range::contains(double v) const {
  if (!std::isfinite(v)) return false;
  const bool lo_ok = lo_open ? v > lo : v >= lo;
  const bool hi_ok = hi_open ? v < hi : v <= hi;
  return lo_ok && hi_ok;
}

std::string Range::str(bool integer) const {
  const bool has_lo = std::isfinite(lo), has_hi = std::isfinite(hi);
  std::ostringstream os;  // a stream, not string +=: GCC 12 warns falsely (-Wrestrict) on those
  if (!has_lo && !has_hi)
    os << "any finite number";
  else if (!has_hi)
    os << (lo_open ? "> " : ">= ") << shortest(lo);
  else if (!has_lo)
    os << (hi_open ? "< " : "<= ") << shortest(hi);
  else if (integer)
    os << shortest(lo) << ".." << shortest(hi);
  else
    os << (lo_open ? "(" : "[") << shortest(lo) << ", " << shortest(hi) << (hi_open ? ")" : "]");
  return os.str();
}

namespace {
// Shortest text that reads back to the same bits (std::to_chars without a precision), in the
// shorter of fixed and scientific notation, or in %g style.
std::string round_trip(double v) {
  char buf[64];
  const auto r = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, r.ptr);
}
std::string round_trip_general(double v) {
  char buf[64];
  const auto r = std::to_chars(buf, buf + sizeof buf, v, std::chars_format::general);
  return std::string(buf, r.ptr);
}
}  // namespace

std::string shortest(double v) {
  // Whole numbers as integers (1000000, not 1e+06); others in %g style (0.0001, 1e-12).
  if (std::isfinite(v) && v == std::trunc(v) && std::abs(v) < 1e15)
    return std::to_string(static_cast<std::int64_t>(v));
  return round_trip_general(v);
}

std::string format_value(const Field& f, double v) {
  switch (f.type) {
    case FieldType::real: {
      // Shortest round-trip text; add ".0" when it has no '.', so YAML 1.1 readers (PyYAML) also
      // read a float: 300 -> 300.0, 2e+07 -> 2.0e+07.
      std::string s = round_trip(v);
      if (s.find_first_of(".ni") != std::string::npos) return s;  // has a dot, or inf/nan
      const std::size_t e = s.find('e');
      if (e == std::string::npos) return s + ".0";
      return s.insert(e, ".0");
    }
    case FieldType::integer:
    case FieldType::uint32:
      return std::to_string(static_cast<std::int64_t>(v));
    case FieldType::boolean:
    case FieldType::enumeration: {
      const auto i = static_cast<std::size_t>(v);
      return i < f.names.size() ? std::string(f.names[i]) : shortest(v);
    }
  }
  return shortest(v);
}

std::vector<std::string> differing_keys(const Scenario& a, const Scenario& b) {
  std::vector<std::string> out;
  for (const Field& f : scenario_fields())
    if (std::bit_cast<std::uint64_t>(f.get(a)) != std::bit_cast<std::uint64_t>(f.get(b)))
      out.emplace_back(f.key);
  if (!config_detail::same_layout(a.users, b.users)) out.emplace_back("users.layout");
  return out;
}

}  // namespace mfswarm
