#pragma once
// Pieces shared by the policy and run layouts: uniform axes stored as dimension scales, reads
// checked against the expected shape, and the timing profile.
#include <cstdint>
#include <string>
#include <variant>
#include <vector>

#include "mfswarm/core/axis.hpp"
#include "mfswarm/core/profile.hpp"
#include "mfswarm/io/h5.hpp"

namespace mfswarm::io {

// A scalar attribute of a layout: an integer, a number or a text. A layout given as a list of them
// is written by write_attributes and shown as it is by readers that need no file (Python's views).
struct Attribute {
  std::string name;
  std::variant<std::int64_t, double, std::string> value;
};
void write_attributes(const h5::Node& n, const std::vector<Attribute>& attributes);

// Stores the points of `axis` as a 1-D dimension scale `name` with attributes origin and step
// (so that the axis reads back exactly) and `units`.
h5::Dataset write_axis(const h5::Group& g, const std::string& name, const UniformAxis& axis,
                       const std::string& units, const std::string& description);

// Stores the indices first, first + 1, ..., first + n - 1 as a 1-D int64 dimension scale `name`
// (units "1") for an axis without coordinates: vector components, iterations, UAVs.
h5::Dataset write_index_axis(const h5::Group& g, const std::string& name, std::size_t n,
                             std::int64_t first, const std::string& description);

// The index axis `component` (0 = x, 1 = y) of `dims` vector components.
h5::Dataset write_component_axis(const h5::Group& g, int dims);

// Reads an axis written by write_axis (or any 1-D uniform float dataset of at least 2 points).
// Throws InputError when it is missing, not 1-D, too short, or not uniform.
UniformAxis read_axis(const h5::Group& g, const std::string& name);

// Reads dataset `name` and checks its shape is `shape`; InputError with both shapes otherwise.
std::vector<double> read_doubles(const h5::Group& g, const std::string& name,
                                 const std::vector<hsize_t>& shape);
std::vector<float> read_floats(const h5::Group& g, const std::string& name,
                               const std::vector<hsize_t>& shape);
std::vector<std::int64_t> read_ints(const h5::Group& g, const std::string& name,
                                    const std::vector<hsize_t>& shape);

// "(3, 5)".
std::string shape_string(const std::vector<hsize_t>& shape);

// Group `profile` below `g`: datasets phase (n, strings), seconds (n) [s], calls (n) [-], and one
// attribute per phase (its seconds) for quick reading.
void write_profile(const h5::Group& g, const Profile& profile, int compression);
// Reads it back; an absent `profile` group gives an empty profile.
Profile read_profile(const h5::Group& g);

}  // namespace mfswarm::io
