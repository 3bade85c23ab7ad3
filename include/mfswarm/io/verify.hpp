#pragma once
// `mfswarm info --verify FILE`: reads every dataset and attribute of a file, as stored, and says
// whether each is whole. A dataset written with checksums (h5.hpp: HDF5's Fletcher-32 per chunk,
// or the `fletcher32` attribute of a string dataset) is read chunk by chunk, so that every chunk's
// checksum is checked with one chunk in memory; the object headers, attribute and link storage of
// the HDF5 1.10 format carry checksums of their own, checked as each object and attribute is
// opened and read. A file written before mfswarm stored checksums is read the same way, but a
// change of its bytes cannot be told from its data: its datasets are reported as unchecked.
// External links (a sweep index's points) are not followed; each point is a file of its own.
#include <cstdint>
#include <string>
#include <vector>

namespace mfswarm::io {

struct DatasetCheck {
  enum class State {
    whole,      // read, and every checksum matched
    unchecked,  // read, but written without a checksum (by an older mfswarm)
    empty,      // no data to check
    damaged     // a checksum did not match, or the data could not be read
  };
  std::string path;  // in the file, e.g. "/velocity"
  State state = State::whole;
  std::string problem;      // for damaged: why (HDF5's message)
  std::uint64_t bytes = 0;  // bytes of data read (as in memory, uncompressed)
};

struct FileCheck {
  std::string file;
  std::vector<DatasetCheck> datasets;  // every dataset reached, in name order, depth first
  // Damage outside the datasets' data: an object, a group's links or an attribute that cannot be
  // read ("/solver attribute 'status': ..."), each with its reason.
  std::vector<std::string> problems;
  int count(DatasetCheck::State s) const;
  bool whole() const { return problems.empty() && count(DatasetCheck::State::damaged) == 0; }
};

// Opens `path` read-only (InputError when it cannot be opened at all: not HDF5, truncated, a
// damaged superblock) and checks every object reached through hard links from the root.
FileCheck verify_file(const std::string& path);

}  // namespace mfswarm::io
