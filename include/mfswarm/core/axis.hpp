#pragma once
// A uniform grid axis: size points at origin + i * step, i = 0 .. size-1.
// Cell-centred space axes have origin = lo + step / 2; time axes have origin = 0.
namespace mfswarm {

struct UniformAxis {
  double origin = 0.0;  // first point [axis unit]
  double step = 1.0;    // spacing [axis unit], > 0
  int size = 0;         // number of points

  double at(int i) const { return origin + step * i; }
  double front() const { return origin; }
  double back() const { return origin + step * (size - 1); }
  // Cell-centred axis of n cells covering [lo, hi].
  static UniformAxis cells(double lo, double hi, int n) {
    const double h = (hi - lo) / n;
    return {lo + 0.5 * h, h, n};
  }
  // Node axis of n points from lo to hi inclusive (n >= 2).
  static UniformAxis nodes(double lo, double hi, int n) { return {lo, (hi - lo) / (n - 1), n}; }
};

}  // namespace mfswarm
