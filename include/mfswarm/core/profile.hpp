#pragma once
// Timing profile of named phases (MuJoCo's TM_START/TM_END, Box2D's b2Profile).
// A phase is looked up by name in a short list; this happens once per phase per step, never per
// UAV.
#include <chrono>
#include <string>
#include <utility>
#include <vector>

namespace mfswarm {

struct PhaseTime {
  std::string name;
  double seconds = 0.0;  // accumulated wall time [s]
  long calls = 0;        // how many times the phase ran
};

class Profile {
 public:
  void add(const char* name, double seconds, long calls = 1);
  void merge(const Profile& other);        // adds other's times phase by phase
  double seconds(const char* name) const;  // 0 for an unknown phase
  const std::vector<PhaseTime>& phases() const { return phases_; }

 private:
  std::vector<PhaseTime> phases_;  // in first-seen order
};

// Adds the wall time of its scope to a phase of a Profile.
class ScopedPhase {
 public:
  ScopedPhase(Profile& profile, const char* name)
      : profile_(profile), name_(name), start_(std::chrono::steady_clock::now()) {}
  ~ScopedPhase() {
    const auto end = std::chrono::steady_clock::now();
    profile_.add(name_, std::chrono::duration<double>(end - start_).count());
  }
  ScopedPhase(const ScopedPhase&) = delete;
  ScopedPhase& operator=(const ScopedPhase&) = delete;

 private:
  Profile& profile_;
  const char* name_;
  std::chrono::steady_clock::time_point start_;
};

}  // namespace mfswarm
