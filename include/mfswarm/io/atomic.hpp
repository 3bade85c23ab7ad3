#pragma once
// Atomic HDF5 writes: a reader sees either the previous file or the complete new one, never a
// partial file. The data go to `<path>.tmp.<pid>` in the same folder, which is flushed, closed,
// fsync'ed and renamed over `<path>`. On any failure (an exception from the writer, an HDF5 write
// error such as a full disk, a failed rename) the temporary is removed, `<path>` is left as it
// was, and the exception propagates.
#include <functional>
#include <string>
#include <vector>

#include "mfswarm/io/h5.hpp"

namespace mfswarm::io {

// The temporary file name used for `path`: "<path>.tmp.<pid>".
std::string temporary_path(const std::string& path);

// Creates a new file at `path` whose content `writer` produces (into the root group).
void write_file_atomically(const std::string& path, const std::function<void(h5::File&)>& writer);

// Adds (or replaces) group `group_name` (may be nested, e.g. "points/0003") in the file at `path`:
// the existing file is copied to the temporary (or, when there is none, a new file is started and
// `init_new_file` writes its root), `writer` fills the group, the attribute `complete = 1` is
// written on the group last, and the temporary is renamed over `path`.
void append_group_atomically(const std::string& path, const std::string& group_name,
                             const std::function<void(h5::Group&)>& writer,
                             const std::function<void(h5::File&)>& init_new_file = {});

// Names of the groups directly below `parent` in the file at `path` that carry `complete = 1`,
// in name order. Empty when the file or `parent` does not exist. A file that exists but is not
// readable throws InputError.
std::vector<std::string> list_complete_groups(const std::string& path, const std::string& parent);

}  // namespace mfswarm::io
