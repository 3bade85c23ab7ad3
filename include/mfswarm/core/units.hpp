#pragma once
// Unit conversions used across layers. Every quantity in mfswarm is SI unless its name says
// otherwise (e.g. *_db, *_dbm, *_ghz).
#include <cmath>

namespace mfswarm {

inline constexpr double kPi = 3.14159265358979323846;

inline double db_to_linear(double db) { return std::pow(10.0, db / 10.0); }
inline double linear_to_db(double x) { return 10.0 * std::log10(x); }
// dBm -> W: 0 dBm = 1 mW.
inline double dbm_to_watt(double dbm) { return 1e-3 * db_to_linear(dbm); }

}  // namespace mfswarm
