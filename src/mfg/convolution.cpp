#include "mfswarm/mfg/convolution.hpp"

#include <cmath>

#include "mfswarm/core/units.hpp"
#include "mfswarm/mfg/sharpen.hpp"

namespace mfswarm {
namespace {

// Cell integrals from a primitive F: w_k = F(k dx + dx/2) - F(k dx - dx/2).
template <class Primitive>
std::vector<double> from_primitive(int n, double dx, Primitive prim) {
  std::vector<double> w(2 * n - 1);
  for (int k = 0; k < n; ++k) {
    const double v = prim((k + 0.5) * dx) - prim((k - 0.5) * dx);
    w[n - 1 + k] = v;
    w[n - 1 - k] = v;
  }
  return w;
}

// 5-point Gauss-Legendre on [-1, 1].
constexpr double kGaussX[5] = {-0.9061798459386640, -0.5384693101056831, 0.0, 0.5384693101056831,
                               0.9061798459386640};
constexpr double kGaussW[5] = {0.2369268850561891, 0.4786286704993665, 0.5688888888888889,
                               0.4786286704993665, 0.2369268850561891};

}  // namespace

std::vector<double> quadrature_weights(int n, double dx, const std::function<double(double)>& f) {
  // 5-point Gauss-Legendre on 16 sub-intervals near the peak, on 2 sub-intervals elsewhere.
  std::vector<double> w(2 * n - 1);
  for (int k = 0; k < n; ++k) {
    const int sub = k <= 4 ? 16 : 2;
    const double h = dx / sub;
    double sum = 0.0;
    for (int s = 0; s < sub; ++s) {
      const double c = (k - 0.5) * dx + (s + 0.5) * h;
      for (int q = 0; q < 5; ++q) sum += 0.5 * h * kGaussW[q] * f(c + 0.5 * h * kGaussX[q]);
    }
    w[n - 1 + k] = sum;
    w[n - 1 - k] = sum;
  }
  return w;
}

std::vector<double> quadrature_weights(int nx, int ny, double dx, double dy,
                                       const std::function<double(double)>& f) {
  // The same rule per axis (16 sub-intervals within 4 cells of the peak on both axes, else 2);
  // the kernel is even in each axis, so one quadrant is computed and mirrored.
  const int wy = 2 * ny - 1;
  std::vector<double> w(static_cast<size_t>(2 * nx - 1) * wy);
  std::vector<double> px, py;  // quadrature points and weights along each axis of one cell
  std::vector<double> wx, wyv;
  auto rule = [](int k, double h0, int sub, std::vector<double>& pts, std::vector<double>& wts) {
    pts.clear();
    wts.clear();
    const double h = h0 / sub;
    for (int s = 0; s < sub; ++s) {
      const double c = (k - 0.5) * h0 + (s + 0.5) * h;
      for (int q = 0; q < 5; ++q) {
        pts.push_back(c + 0.5 * h * kGaussX[q]);
        wts.push_back(0.5 * h * kGaussW[q]);
      }
    }
  };
  for (int k = 0; k < nx; ++k)
    for (int l = 0; l < ny; ++l) {
      const int sub = (k <= 4 && l <= 4) ? 16 : 2;
      rule(k, dx, sub, px, wx);
      rule(l, dy, sub, py, wyv);
      double sum = 0.0;
      for (size_t a = 0; a < px.size(); ++a) {
        double inner = 0.0;
        for (size_t b = 0; b < py.size(); ++b) inner += wyv[b] * f(std::hypot(px[a], py[b]));
        sum += wx[a] * inner;
      }
      for (int sx : {-1, 1})
        for (int sy : {-1, 1})
          w[static_cast<size_t>(nx - 1 + sx * k) * wy + (ny - 1 + sy * l)] = sum;
    }
  return w;
}

std::vector<double> interaction_weights(int n, double dx, double gamma, double beta) {
  if (beta == 0.5) {
    // int (1/gamma + d^2)^(-1/2) dd = asinh(d sqrt(gamma))
    const double sg = std::sqrt(gamma);
    return from_primitive(n, dx, [sg](double d) { return std::asinh(d * sg); });
  }
  const double eps = 1.0 / gamma;
  return quadrature_weights(n, dx, [eps, beta](double d) { return std::pow(eps + d * d, -beta); });
}

std::vector<double> gaussian_weights(int n, double dx, double width) {
  // int exp(-d^2 / (2 w^2)) dd = w sqrt(pi/2) erf(d / (w sqrt 2))
  const double c = width * std::sqrt(0.5 * kPi);
  const double s = 1.0 / (width * std::sqrt(2.0));
  return from_primitive(n, dx, [c, s](double d) { return c * std::erf(d * s); });
}

std::vector<double> interaction_weights(int nx, int ny, double dx, double dy, double gamma,
                                        double beta) {
  const double eps = 1.0 / gamma;
  if (beta == 0.5)
    return quadrature_weights(nx, ny, dx, dy,
                              [eps](double d) { return 1.0 / std::sqrt(eps + d * d); });
  return quadrature_weights(nx, ny, dx, dy,
                            [eps, beta](double d) { return std::pow(eps + d * d, -beta); });
}

std::vector<double> gaussian_weights(int nx, int ny, double dx, double dy, double width) {
  // exp(-|z|^2 / (2 w^2)) is the product of the axes' Gaussians: its cell integrals are products.
  const std::vector<double> gx = gaussian_weights(nx, dx, width),
                            gy = gaussian_weights(ny, dy, width);
  std::vector<double> w(gx.size() * gy.size());
  for (size_t k = 0; k < gx.size(); ++k)
    for (size_t l = 0; l < gy.size(); ++l) w[k * gy.size() + l] = gx[k] * gy[l];
  return w;
}

namespace {

// Node values from cell averages: the cell average and the cell integral are a box each, a
// B-spline of order 2 per axis: W - (1/12) delta^2 W (mfg/sharpen.hpp).
const Sharpening kNodeSharpening = bspline_sharpening(2, false);

// The centred (2 kx + 1) x (2 ky + 1) stencil w cut to offsets |k| <= cx, |l| <= cy.
std::vector<double> cut(const std::vector<double>& w, int kx, int ky, int cx, int cy) {
  std::vector<double> out(static_cast<size_t>(2 * cx + 1) * (2 * cy + 1));
  for (int k = -cx; k <= cx; ++k)
    for (int l = -cy; l <= cy; ++l)
      out[static_cast<size_t>(k + cx) * (2 * cy + 1) + (l + cy)] =
          w[static_cast<size_t>(k + kx) * (2 * ky + 1) + (l + ky)];
  return out;
}

}  // namespace

std::vector<double> collision_kernel_weights(int n, double dx, double width) {
  // Offsets to n (one beyond the grid's n - 1), so that the second difference at n - 1 is exact.
  const std::vector<double> w = gaussian_weights(n + 1, dx, width);
  return cut(sharpen_stencil(w, n, 0, kNodeSharpening), n + 1, 0, n - 1, 0);
}

std::vector<double> collision_kernel_weights(int nx, int ny, double dx, double dy, double width) {
  const std::vector<double> w = gaussian_weights(nx + 1, ny + 1, dx, dy, width);
  return cut(sharpen_stencil(w, nx, ny, kNodeSharpening, kNodeSharpening), nx + 1, ny + 1, nx - 1,
             ny - 1);
}

void direct_convolution(const std::vector<double>& w, const double* in, double* out, int nx,
                        int ny) {
  const int wy = 2 * ny - 1;
  for (int i = 0; i < nx; ++i)
    for (int j = 0; j < ny; ++j) {
      double sum = 0.0;
      for (int a = 0; a < nx; ++a)
        for (int b = 0; b < ny; ++b)
          sum += w[static_cast<size_t>(i - a + nx - 1) * wy + (j - b + ny - 1)] * in[a * ny + b];
      out[i * ny + j] = sum;
    }
}

}  // namespace mfswarm
