#pragma once
// The high-order correction of a sum over cell averages (docs/model.md section 10). A cell average
// is its smooth density convolved with the cell (a box), and weights integrated over cells add
// more boxes: the sum sees every density through a B-spline of the cells of some order p per axis
// (Fourier symbol sinc^p(xi dx / 2)), which errs by O(dx^2). Multiplying the weight stencil's
// symbol by the leading terms of sinc^-p in sigma = sin^2(xi dx / 2),
//   sinc^-p = 1 + (p / 6) sigma + (p (5 p + 22) / 360) sigma^2 + O(sigma^3), written with delta^2
// (symbol -4 sigma) as I - c2 delta^2 + c4 delta^4, removes it to O(dx^4) (c2 only) or O(dx^6).
// The factor is >= 1 at every frequency, so a positive semidefinite kernel stays so.
#include <vector>

namespace mfswarm {

// The operator I - c2 delta^2 + c4 delta^4 along one axis.
struct Sharpening {
  double c2 = 0.0, c4 = 0.0;
};

// How far it grows a stencil along its axis: 2 with c4, 1 with c2 only, else 0.
int sharpening_reach(Sharpening c);

// The sharpening that undoes a B-spline of order p: c2 = p / 24, and with `sixth` (O(dx^6))
// c4 = p (5 p + 22) / 5760 as well.
Sharpening bspline_sharpening(int p, bool sixth);

// w: a centred (2 hx + 1) x (2 hy + 1) stencil, row-major, offset (k, l) at (k + hx)(2 hy + 1) +
// (l + hy) (hy = 0 and y = {} on the line). Returns the stencil with x's operator applied along
// x and y's along y (their product), grown by one offset per axis for c2, two for c4 (the values
// beyond w taken as zero).
std::vector<double> sharpen_stencil(const std::vector<double>& w, int hx, int hy, Sharpening x,
                                    Sharpening y = {});

}  // namespace mfswarm
