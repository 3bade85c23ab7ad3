#include "mfswarm/core/profile.hpp"

#include <cstring>

namespace mfswarm {

void Profile::add(const char* name, double seconds, long calls) {
  for (PhaseTime& p : phases_) {
    if (std::strcmp(p.name.c_str(), name) == 0) {
      p.seconds += seconds;
      p.calls += calls;
      return;
    }
  }
  phases_.push_back({name, seconds, calls});
}

void Profile::merge(const Profile& other) {
  for (const PhaseTime& p : other.phases_) add(p.name.c_str(), p.seconds, p.calls);
}

double Profile::seconds(const char* name) const {
  for (const PhaseTime& p : phases_)
    if (p.name == name) return p.seconds;
  return 0.0;
}

}  // namespace mfswarm
