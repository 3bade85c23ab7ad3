#pragma once
// The one table of every Scenario field: YAML key path, type, unit, allowed range, description and
// accessors. Loading, `--set` overrides, range validation, the canonical dump and the comparison of
// two scenarios all walk this table; there is no second list of keys.
#include <cstdint>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "mfswarm/config/scenario.hpp"

namespace mfswarm {

enum class FieldType { real, integer, uint32, boolean, enumeration };

// Allowed values lo <(=) v <(=) hi; an infinite bound means no bound on that side.
struct Range {
  double lo = 0.0;
  double hi = 0.0;
  bool lo_open = false;  // lo itself is not allowed
  bool hi_open = false;  // hi itself is not allowed
  bool contains(double v) const;
  // "(0, 0.5]", "> 0", ">= 0", "any finite number"; integers as "1..2", ">= 1".
  std::string str(bool integer) const;
};

struct Field {
  std::string_view key;                     // YAML path "section.name", e.g. "mfg.gamma"
  FieldType type;                           //
  std::string_view unit;                    // e.g. "m", "1/m^2"; "-" is dimensionless
  std::string_view description;             // one line, for the dump's comments
  Range range;                              // real, integer, uint32: the allowed values
  std::span<const std::string_view> names;  // enumeration: YAML spelling of each enumerator
  // The value as a double. Exact for every type: int, uint32, bool (0 or 1) and the enumerator's
  // index all fit in a double's 53-bit mantissa.
  double (*get)(const Scenario&);
  void (*set)(Scenario&, double);  // the value must be representable in the member's type

  std::string_view section() const;  // "mfg"
  std::string_view name() const;     // "gamma"
  bool is_integral() const { return type == FieldType::integer || type == FieldType::uint32; }
};

// Every field, sections in the canonical order of the dump.
std::span<const Field> scenario_fields();

// The field with this key path, or nullptr.
const Field* find_field(std::string_view key);

// The section names in canonical order: geometry, users, initial, wind, channel, costs, time,
// mfg, sim, output.
std::vector<std::string_view> scenario_sections();

// Canonical YAML text of a field's value: doubles in the shortest form that reads back to the
// same bits (always with a '.', so YAML 1.1 readers also see a float), integers in decimal,
// booleans as true/false, enumerators by name.
std::string format_value(const Field& f, double v);

// Shortest decimal text that reads back to exactly v (for messages).
std::string shortest(double v);

// Keys whose values differ between a and b; doubles compared bit for bit. Empty: a == b. The
// user layout (users.hotspots, users.map) is not a field: "users.layout" when it differs.
std::vector<std::string> differing_keys(const Scenario& a, const Scenario& b);

}  // namespace mfswarm
