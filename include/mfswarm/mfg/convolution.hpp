#pragma once
// Nonlocal terms on the line and in the plane: out_i = sum_j w_(i-j) in_j for an even kernel
// sampled as cell integrals, w_k = int over cell k of f(x_i - y) dy (so that a cell-average density
// m gives S_i = int m(y) f(x_i - y) dy exactly for piecewise-constant m). The kernel is never
// truncated: the FFT is zero-padded to L >= 2n - 1 points per axis, so the circular product is the
// linear one. FFTW plans and buffers are made once per object and reused; an object is not
// thread-safe (a solve gives each thread its own).
//
// Plane layout: fields are row-major over (x, y), cell (i, j) at i * ny + j; a kernel has
// (2 nx - 1) x (2 ny - 1) weights, offset (k, l) at (k + nx - 1) * (2 ny - 1) + (l + ny - 1). With
// ny = 1 both are the line's layout.
#include <functional>
#include <vector>

#include "mfswarm/core/fft_convolution.hpp"

namespace mfswarm {

// Cell integrals w_k, k = -(n-1) .. n-1 (2n - 1 values, offset k at index k + n - 1), of the
// interaction 1/K(d) = (1/gamma + d^2)^-beta for cells of width dx [m]. beta = 1/2 uses the
// primitive asinh(d sqrt(gamma)); other beta use composite Gauss-Legendre quadrature.
std::vector<double> interaction_weights(int n, double dx, double gamma, double beta);

// Cell integrals of the smoothed collision indicator phi(d) = exp(-d^2 / (2 width^2)) [-].
std::vector<double> gaussian_weights(int n, double dx, double width);

// The `collision` coupling's kernel: the cell integrals of phi above, one offset wider, sharpened
// by W' = (I - delta_x^2 / 12)(I - delta_y^2 / 12) W (mfg/sharpen.hpp) and cut back to 2n - 1 per
// axis, so that sum_j w_(i-j) m_j over cell averages m is int m(y) phi(z_i - y) dy at the cell
// centre z_i to O(dx^4) (the cell integrals alone give the piecewise-constant density's value,
// O(dx^2)). A few outer weights are small and negative; the kernel stays positive semidefinite
// (docs/model.md section 10).
std::vector<double> collision_kernel_weights(int n, double dx, double width);
std::vector<double> collision_kernel_weights(int nx, int ny, double dx, double dy, double width);

// Cell integrals of any even function f by quadrature (the reference for the closed forms).
std::vector<double> quadrature_weights(int n, double dx, const std::function<double(double)>& f);

// Plane: cell integrals over the dx x dy cells of f(|z|) (tensor Gauss-Legendre, finer near the
// peak), for 1/K and, separably, for the Gaussian phi.
std::vector<double> quadrature_weights(int nx, int ny, double dx, double dy,
                                       const std::function<double(double)>& f);
std::vector<double> interaction_weights(int nx, int ny, double dx, double dy, double gamma,
                                        double beta);
std::vector<double> gaussian_weights(int nx, int ny, double dx, double dy, double width);

// O(n^2) direct sum, the twin of FftConvolution (ny = 1: the line).
void direct_convolution(const std::vector<double>& weights, const double* in, double* out, int nx,
                        int ny = 1);

}  // namespace mfswarm
