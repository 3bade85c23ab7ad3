// The floor's attributes (io/floor_attributes.hpp): energy_floor_move and its units are written
// only where the movement-aware floor was computed, and read back; a file without them reads 0.
#include <gtest/gtest.h>

#include "mfswarm/io/floor_attributes.hpp"
#include "mfswarm/io/h5.hpp"

namespace mfswarm {
namespace {

bool has(const std::vector<io::Attribute>& a, const std::string& name) {
  for (const io::Attribute& x : a)
    if (x.name == name) return true;
  return false;
}

}  // namespace

TEST(FloorAttributes, TheMovementAwareFloorOnlyWhereComputed) {
  EnergyFloor f;
  f.rate_best = 3.4e6;
  f.energy_floor = 5.83e-8;
  f.hover_floor = f.energy_floor;
  EXPECT_EQ(io::energy_floor_attributes(f).size(), 4u);  // as before: bit for bit
  EXPECT_FALSE(has(io::energy_floor_attributes(f), "energy_floor_move"));
  f.energy_floor_move = 5.84e-8;
  const std::vector<io::Attribute> a = io::energy_floor_attributes(f);
  EXPECT_TRUE(has(a, "energy_floor_move"));
  EXPECT_TRUE(has(a, "energy_floor_move_units"));
  h5::File file = h5::File::create_in_memory("floor.h5");
  io::write_energy_floor(file, f);
  EXPECT_EQ(file.get_string("energy_floor_move_units"), "J/bit");
  EXPECT_DOUBLE_EQ(io::read_energy_floor(file).energy_floor_move, 5.84e-8);
  h5::File old = h5::File::create_in_memory("old.h5");
  f.energy_floor_move = 0.0;
  io::write_energy_floor(old, f);
  EXPECT_EQ(io::read_energy_floor(old).energy_floor_move, 0.0);
}

}  // namespace mfswarm
