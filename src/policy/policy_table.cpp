#include "mfswarm/policy/policy_table.hpp"

#include <cmath>

#include "mfswarm/core/thread_team.hpp"

namespace mfswarm {

const char* to_string(SolveStatus s) {
  switch (s) {
    case SolveStatus::converged:
      return "converged";
    case SolveStatus::not_converged:
      return "not_converged";
    case SolveStatus::diverged:
      return "diverged";
  }
  return "unknown";
}

PolicyTable velocity_only(PolicyTable table) {
  for (auto* f : {&table.grad_psi, &table.flock_q, &table.flock_s, &table.density, &table.value,
                  &table.expected_rate, &table.collision_fraction})
    *f = std::vector<double>{};
  table.config_yaml.clear();
  return table;
}

double resident_bytes(const PolicyTable& t) {
  double values = 0.0;
  for (const auto* f : {&t.velocity, &t.grad_psi, &t.flock_q, &t.flock_s, &t.density, &t.value,
                        &t.expected_rate, &t.collision_fraction})
    values += static_cast<double>(f->size());
  return values * sizeof(double);
}

std::vector<std::string> check(const PolicyTable& t, int threads) {
  std::vector<std::string> bad;
  if (t.dims != 1 && t.dims != 2) {
    bad.push_back("dims must be 1 or 2, got " + std::to_string(t.dims));
    return bad;
  }
  auto axis_ok = [&](const UniformAxis& a, const char* name) {
    if (a.size < 2 || !(a.step > 0.0) || !std::isfinite(a.origin))
      bad.push_back(std::string(name) + " axis needs at least 2 points and a positive step");
  };
  axis_ok(t.time, "time");
  axis_ok(t.space[0], "x");
  if (t.dims == 2) axis_ok(t.space[1], "y");
  if (!bad.empty()) return bad;

  const size_t nt = static_cast<size_t>(t.time.size);
  const size_t nc = static_cast<size_t>(t.cells());
  auto field = [&](const std::vector<double>& f, size_t n, const char* name) {
    if (f.size() != n) {
      bad.push_back(std::string(name) + " has " + std::to_string(f.size()) + " values, expected " +
                    std::to_string(n));
      return;
    }
    if (!parallel_all_of(f.data(), f.size(), threads, [](double x) { return std::isfinite(x); }))
      bad.push_back(std::string(name) + " holds a non-finite value");
  };
  const size_t d = static_cast<size_t>(t.dims);
  field(t.velocity, nt * nc * d, "velocity");
  if (t.fields == PolicyFields::all) {
    field(t.grad_psi, nt * nc * d, "grad_psi");
    field(t.flock_q, nt * nc * d, "flock_q");
    field(t.flock_s, nt * nc, "flock_s");
    field(t.density, nt * nc, "density");
    field(t.value, nt * nc, "value");
  }
  field(t.expected_rate, nc, "expected_rate");
  field(t.collision_fraction, nt, "collision_fraction");
  for (double r : t.expected_rate)
    if (!(r > 0.0)) {
      bad.push_back("expected_rate must be positive");
      break;
    }
  if (!(t.rate_unit > 0.0)) bad.push_back("rate_unit must be positive");
  return bad;
}

}  // namespace mfswarm
