#pragma once
// Atomic HDF5 writes: a reader sees either the previous file or the complete new one, never a
// partial file. The data go to `<path>.tmp.<pid>` in the same folder, which is flushed, closed,
// fsync'ed and renamed over `<path>`. On any failure (an exception from the writer, an HDF5 write
// error such as a full disk, a failed rename) the temporary is removed, `<path>` is left as it
// was, and the exception propagates.
#include <functional>
#include <string>

#include "mfswarm/io/h5.hpp"

namespace mfswarm::io {

// Fails with FileError on `key` (e.g. "-o") before any work when `path`'s folder is missing or
// not writable, or `path` is a folder.
void check_writable(const std::string& path, const std::string& key);

// The temporary file name used for `path`: "<path>.tmp.<pid>".
std::string temporary_path(const std::string& path);

// Creates a new file at `path` whose content `writer` produces (into the root group).
void write_file_atomically(const std::string& path, const std::function<void(h5::File&)>& writer);

// The bytes of the file whose content `writer` produces, built in memory without touching the
// disk (h5::File::create_in_memory): what write_file_atomically would put at a path, for readers
// that take bytes (the Python module's xarray views). `name` names it in messages.
std::string file_image(const std::string& name, const std::function<void(h5::File&)>& writer);

// Puts at `path` a copy of the file `source` changed by `edit` (opened for writing).
void copy_file_atomically(const std::string& source, const std::string& path,
                          const std::function<void(h5::File&)>& edit);

}  // namespace mfswarm::io
