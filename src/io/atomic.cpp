// Atomic writes: temporary file in the same folder, flush, close, fsync, rename.
#include "mfswarm/io/atomic.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>

#include "mfswarm/core/error.hpp"

namespace mfswarm::io {
namespace fs = std::filesystem;
namespace {

// fsync of a file (must succeed) or of a folder (best effort: some file systems refuse it).
void sync_path(const std::string& p, bool folder) {
  const int fd = open(p.c_str(), folder ? (O_RDONLY | O_DIRECTORY) : O_RDONLY);
  if (fd < 0) {
    if (folder) return;
    throw h5::WriteError("cannot reopen '" + p + "' to sync it: " + std::strerror(errno));
  }
  const int rc = fsync(fd);
  const int err = errno;
  close(fd);
  if (rc != 0 && !folder)
    throw h5::WriteError("cannot sync '" + p + "' to disk: " + std::strerror(err));
}

// Runs `body(tmp)`, which leaves a complete closed file at tmp, then moves it over `path`.
// Any failure removes tmp and rethrows; `path` is only ever replaced by rename(2).
template <class Body>
void through_temporary(const std::string& path, const Body& body) {
  const std::string tmp = temporary_path(path);
  try {
    body(tmp);
    sync_path(tmp, false);
    if (std::rename(tmp.c_str(), path.c_str()) != 0)
      throw h5::WriteError("cannot rename '" + tmp + "' to '" + path +
                           "': " + std::strerror(errno));
    fs::path folder = fs::path(path).parent_path();
    sync_path(folder.empty() ? "." : folder.string(), true);
  } catch (const h5::WriteError& e) {
    std::error_code ec;
    fs::remove(tmp, ec);
    // The temporary is gone: a write failure names the file the user asked for.
    const std::string prefix = "cannot write '" + tmp + "'";
    std::string text = e.what();
    if (text.compare(0, prefix.size(), prefix) != 0) throw;
    throw h5::WriteError("cannot write '" + path + "'" + text.substr(prefix.size()));
  } catch (...) {
    std::error_code ec;
    fs::remove(tmp, ec);
    throw;
  }
}

}  // namespace

void check_writable(const std::string& path, const std::string& key) {
  fs::path dir = fs::path(path).parent_path();
  if (dir.empty()) dir = ".";
  std::error_code ec;
  if (!fs::is_directory(dir, ec))
    throw FileError(key,
                    "folder '" + dir.string() + "' of '" + path +
                        "' does not exist; create it or choose another path",
                    {}, ENOENT);
  if (access(dir.c_str(), W_OK) != 0)
    throw FileError(key, "folder '" + dir.string() + "' is not writable; choose a writable path",
                    {}, EACCES);
  if (fs::is_directory(path, ec))
    throw FileError(key, "'" + path + "' is a folder; give a file name", {}, EISDIR);
}

std::string temporary_path(const std::string& path) {
  return path + ".tmp." + std::to_string(getpid());
}

void write_file_atomically(const std::string& path, const std::function<void(h5::File&)>& writer) {
  through_temporary(path, [&](const std::string& tmp) {
    h5::File file = h5::File::create(tmp);
    writer(file);
    file.close();
  });
}

std::string file_image(const std::string& name, const std::function<void(h5::File&)>& writer) {
  h5::File file = h5::File::create_in_memory(name);
  writer(file);
  return file.image();
}

void copy_file_atomically(const std::string& source, const std::string& path,
                          const std::function<void(h5::File&)>& edit) {
  through_temporary(path, [&](const std::string& tmp) {
    std::error_code ec;
    fs::copy_file(source, tmp, fs::copy_options::overwrite_existing, ec);
    if (ec) throw h5::WriteError("cannot copy '" + source + "' to '" + tmp + "': " + ec.message());
    h5::File file = h5::File::open_write(tmp);
    edit(file);
    file.close();
  });
}

}  // namespace mfswarm::io
