#pragma once
// Finding the x in [lo, hi] where a scalar function meets a target value, f(x) = target, on a log
// (or linear) scale: bracketing first, then Brent's method (inverse quadratic interpolation and
// secant steps, safeguarded by bisection). Used by `mfswarm tune` to find the gamma or w_c that
// meets a collision target; each evaluation there is a whole mean-field solve, so the search
// spends as few evaluations as it can.
//
// Bracketing: f(lo) and f(hi) first. When they straddle the target, [lo, hi] is the bracket.
// Otherwise the interior is scanned on an even grid of `scan_points_per_decade` points per decade
// (per unit on a linear scale), in increasing x, until two neighbours straddle it; a
// non-monotone f can still be bracketed that way. No straddling pair: the target is unreachable
// in the range, and the evaluated x whose f is closest to it is reported.
//
// Brent's method is written out here rather than taken from a library: Boost.Math's toms748 and
// GSL's brent would do, but neither is a dependency of mfswarm, and the search needs its own stop
// rule (|f - target| <= f_tolerance, the only one the caller can judge) and its history.
// The search is deterministic: the same f gives the same sequence of evaluations.
#include <functional>
#include <string>
#include <vector>

namespace mfswarm {

struct TargetSearchOptions {
  bool log_scale = true;           // search in u = ln x (lo > 0 required)
  double f_tolerance = 1e-4;       // accept x when |f(x) - target| <= f_tolerance
  double x_tolerance = 1e-10;      // stop when the bracket is this narrow in u (relative in x)
  int max_evaluations = 60;        // evaluations of f in all, bracketing included
  int scan_points_per_decade = 2;  // interior scan when f(lo), f(hi) do not straddle the target
};

struct TargetEvaluation {
  double x = 0.0;
  double f = 0.0;
  std::string phase;  // "bracket" (ends and interior scan) or "refine" (Brent)
};

enum class TargetStatus {
  found,        // |f(x) - target| <= f_tolerance
  unreachable,  // no x in [lo, hi] straddles the target: below a floor, above a ceiling
  jump,         // bracketed, but f jumps across the target inside a bracket narrower than
                // x_tolerance (a discontinuity); x is the closer side of the jump
  exhausted     // max_evaluations spent inside a bracket; x is the best so far
};
const char* to_string(TargetStatus s);

struct TargetSearch {
  TargetStatus status = TargetStatus::unreachable;
  double x = 0.0;  // found: the accepted x; otherwise the evaluated x with f closest to target
  double f = 0.0;  // f(x)
  double bracket_lo = 0.0, bracket_hi = 0.0;  // the last bracket (found, jump, exhausted)
  std::vector<TargetEvaluation> history;      // every evaluation, in order
};

// Throws std::invalid_argument for lo >= hi, lo <= 0 on a log scale, or a non-finite target, and
// std::domain_error when f returns a non-finite value (naming x).
TargetSearch find_target(const std::function<double(double)>& f, double lo, double hi,
                         double target, const TargetSearchOptions& options = {});

}  // namespace mfswarm
