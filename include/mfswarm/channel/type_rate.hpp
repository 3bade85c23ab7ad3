#pragma once
// Each user type's expected rate R-bar_k (config's TypePartition, docs/model.md section 6,
// "Types"): the user average over that type's users alone, the rate type k's UAVs expect.
//   one:     R-bar itself (UserAveragedRate);
//   hotspot: hotspot k's own average;
//   bins:    the users of every hotspot (or map cell) between the bin's edges along x, by a
//            quadrature of absolute user positions: on the line Gauss–Legendre over the piece;
//            in the plane a disc's piece in x = c + r sin t (its chord r cos t makes the
//            integrand smooth) times Gauss–Legendre along each chord, a Gaussian's piece in x times
//            its chord within the 4-std truncation; panels no wider than the height above the
//            users, as UserAveragedRate's; a map's cells cut at the edges, users uniform inside.
// E[R] of a link (or its orbit average under a loiter) comes from a table on d2d, linear.
#include <vector>

#include "mfswarm/channel/channel.hpp"

namespace mfswarm {

class TypeRates {
 public:
  explicit TypeRates(const Scenario& s);
  ~TypeRates();
  int count() const { return static_cast<int>(mass_.size()); }
  double mass(int k) const { return mass_[k]; }  // pi_k [-]
  // R-bar_k at a UAV position (y ignored on the line) [bit/s].
  double at(int k, double x, double y = 0.0) const;
  // `bins` only: type k's user nodes (positions [m], weights summing to 1 over the type).
  struct Node {
    double x = 0.0, y = 0.0, w = 0.0;
  };
  const std::vector<Node>& nodes(int k) const { return nodes_[k]; }
  // The layout's own average, shared by `one` and `hotspot` (the plane's solve takes its radial
  // parts directly).
  const UserAveragedRate& average() const { return rbar_; }

 private:
  double link(double d2d) const;  // E[R] (or the orbit average) from table_ [bit/s]
  UserTypes kind_;
  UserAveragedRate rbar_;
  std::vector<double> mass_;
  std::vector<std::vector<Node>> nodes_;  // bins: per type
  std::vector<double> table_;             // the link's rate on d2d = k step_ [bit/s]
  double step_ = 1.0;
  int dims_ = 1;
};

}  // namespace mfswarm
