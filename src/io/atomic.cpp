// Atomic writes: temporary file in the same folder, flush, close, fsync, rename.
#include "mfswarm/io/atomic.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>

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
  } catch (...) {
    std::error_code ec;
    fs::remove(tmp, ec);
    throw;
  }
}

}  // namespace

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

void append_group_atomically(const std::string& path, const std::string& group_name,
                             const std::function<void(h5::Group&)>& writer,
                             const std::function<void(h5::File&)>& init_new_file) {
  std::error_code ec;
  const bool existing = fs::exists(path, ec);
  // Refuse an unreadable previous file before copying it, naming the file the user gave.
  if (existing) h5::File::open_read(path).close();
  through_temporary(path, [&](const std::string& tmp) {
    if (existing) {
      std::error_code copy_error;
      fs::copy_file(path, tmp, fs::copy_options::overwrite_existing, copy_error);
      if (copy_error)
        throw h5::WriteError("cannot copy '" + path + "' to '" + tmp +
                             "': " + copy_error.message());
    }
    h5::File file = existing ? h5::File::open_write(tmp) : h5::File::create(tmp);
    if (!existing && init_new_file) init_new_file(file);
    {
      if (file.has(group_name)) file.remove(group_name);  // an earlier version of the group
      h5::Group group = file.create_group(group_name);
      writer(group);
      group.set_int("complete", 1);  // last: a group without it was never finished
    }
    file.close();
  });
}

std::vector<std::string> list_complete_groups(const std::string& path, const std::string& parent) {
  std::vector<std::string> names;
  std::error_code ec;
  if (!fs::exists(path, ec)) return names;
  const h5::File file = h5::File::open_read(path);
  const bool root = parent.empty() || parent == "/";
  if (!root && !file.has_group(parent)) return names;
  auto collect = [&](const h5::Group& g) {
    for (const std::string& child : g.children()) {
      if (!g.has_group(child)) continue;
      const h5::Group c = g.open_group(child);
      if (c.has_attribute("complete") && c.attribute_kind("complete") == h5::Kind::integer &&
          c.get_int("complete") == 1)
        names.push_back(child);
    }
  };
  if (root)
    collect(file);
  else
    collect(file.open_group(parent));
  return names;
}

}  // namespace mfswarm::io
