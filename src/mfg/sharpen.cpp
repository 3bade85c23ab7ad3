#include "mfswarm/mfg/sharpen.hpp"

#include <cstddef>

namespace mfswarm {

Sharpening bspline_sharpening(int p, bool sixth) {
  return {p / 24.0, sixth ? p * (5.0 * p + 22.0) / 5760.0 : 0.0};
}

int sharpening_reach(Sharpening c) { return c.c4 != 0.0 ? 2 : c.c2 != 0.0 ? 1 : 0; }

namespace {

// One axis' operator on the (2 hx + 1) x (2 hy + 1) stencil w; axis 0 is x. Returns the grown
// stencil and its half-widths.
std::vector<double> along(const std::vector<double>& w, int& hx, int& hy, int axis, Sharpening c) {
  const int grow = sharpening_reach(c);
  if (grow == 0) return w;
  const int gx = hx + (axis == 0 ? grow : 0), gy = hy + (axis == 1 ? grow : 0);
  const int wy = 2 * hy + 1, oy = 2 * gy + 1;
  auto at = [&](int k, int l) {  // w at offset (k, l), zero outside the stencil
    if (k < -hx || k > hx || l < -hy || l > hy) return 0.0;
    return w[static_cast<size_t>(k + hx) * wy + (l + hy)];
  };
  std::vector<double> out(static_cast<size_t>(2 * gx + 1) * oy);
  for (int k = -gx; k <= gx; ++k)
    for (int l = -gy; l <= gy; ++l) {
      auto f = [&](int j) { return axis == 0 ? at(k + j, l) : at(k, l + j); };
      const double d2 = f(1) - 2.0 * f(0) + f(-1);
      const double d4 = f(2) - 4.0 * f(1) + 6.0 * f(0) - 4.0 * f(-1) + f(-2);
      out[static_cast<size_t>(k + gx) * oy + (l + gy)] = f(0) - c.c2 * d2 + c.c4 * d4;
    }
  hx = gx;
  hy = gy;
  return out;
}

}  // namespace

std::vector<double> sharpen_stencil(const std::vector<double>& w, int hx, int hy, Sharpening x,
                                    Sharpening y) {
  const std::vector<double> first = along(w, hx, hy, 0, x);
  return along(first, hx, hy, 1, y);
}

}  // namespace mfswarm
