// The FCL engine: one sphere of radius d_s / 2 per UAV in a DynamicAABBTree broadphase manager that
// lives across steps. FCL reports broadphase candidates (pairs whose boxes overlap); our callback
// applies the exact centre-distance test and never stops early, so every pair is counted (FCL's
// default callback stops at the first contact).
//
// Touching spheres: FCL's AABB overlap test is inclusive, and rounding of centre +- r can make a
// box one ulp short. The spheres are therefore inflated by a relative 1e-9, so every pair closer
// than d_s is a candidate, and the strict test d^2 < d_s^2 decides, exactly as the other engines.
#include <fcl/fcl.h>

#include <cstdint>
#include <cstring>
#include <memory>
#include <vector>

#include "collisions_internal.hpp"

namespace mfswarm::detail {
namespace {

// Relative inflation of the broadphase spheres (see above) [-].
constexpr double kInflate = 1e-9;

struct CallbackData {
  const double* x = nullptr;
  const double* y = nullptr;
  bool plane = false;
  double ds2 = 0.0;
  std::uint8_t* flags = nullptr;
  CollisionCount* count = nullptr;
};

int index_of(const fcl::CollisionObjectd* o) {
  return static_cast<int>(reinterpret_cast<std::intptr_t>(o->getUserData()));
}

// Called by the manager for every candidate pair; returning false keeps the traversal going.
bool count_pair(fcl::CollisionObjectd* a, fcl::CollisionObjectd* b, void* raw) {
  auto& d = *static_cast<CallbackData*>(raw);
  const int i = index_of(a), j = index_of(b);
  const double dx = d.x[j] - d.x[i], dy = d.plane ? d.y[j] - d.y[i] : 0.0;
  if (collides(dx, dy, d.ds2)) add_pair(*d.count, d.flags, i, j, dx * dx + dy * dy);
  return false;
}

class FclCounter final : public CollisionCounter {
 public:
  FclCounter(const CollisionDomain& d, int n) : d_(d), n_(n) {
    // One shared sphere geometry: all UAVs have the same radius.
    sphere_ = std::make_shared<fcl::Sphered>(0.5 * d.safety_distance * (1.0 + kInflate));
    objects_.reserve(static_cast<std::size_t>(n));
    ptrs_.reserve(static_cast<std::size_t>(n));
    for (int i = 0; i < n; ++i) {
      objects_.push_back(std::make_unique<fcl::CollisionObjectd>(sphere_));
      objects_.back()->setUserData(reinterpret_cast<void*>(static_cast<std::intptr_t>(i)));
      ptrs_.push_back(objects_.back().get());
    }
  }
  const char* name() const override { return "fcl"; }

  CollisionCount count(const double* x, const double* y, std::uint8_t* flags) override {
    const bool plane = d_.dims == 2;
    // Move the objects, refresh their boxes, then refit the tree once.
    for (int i = 0; i < n_; ++i) {
      objects_[i]->setTranslation(fcl::Vector3d(x[i], plane ? y[i] : 0.0, d_.altitude));
      objects_[i]->computeAABB();
    }
    // The tree is built on the first layout (a tree built on arbitrary start positions would keep a
    // meaningless topology under refits); later calls only refit and rebalance.
    if (!registered_) {
      manager_.registerObjects(ptrs_);
      manager_.setup();
      registered_ = true;
    } else {
      manager_.update();
    }
    std::memset(flags, 0, static_cast<std::size_t>(n_));
    CollisionCount c;
    CallbackData data{x, y, plane, d_.safety_distance * d_.safety_distance, flags, &c};
    manager_.collide(&data, count_pair);
    finish(c, flags, n_);
    return c;
  }

 private:
  CollisionDomain d_;
  int n_;
  std::shared_ptr<fcl::Sphered> sphere_;
  std::vector<std::unique_ptr<fcl::CollisionObjectd>> objects_;  // one per UAV (N)
  std::vector<fcl::CollisionObjectd*> ptrs_;                     // (N)
  fcl::DynamicAABBTreeCollisionManagerd manager_;
  bool registered_ = false;
};

}  // namespace

std::unique_ptr<CollisionCounter> make_fcl_counter(const CollisionDomain& domain, int n) {
  return std::make_unique<FclCounter>(domain, n);
}

}  // namespace mfswarm::detail
