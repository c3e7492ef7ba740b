// SPDX-License-Identifier: Apache-2.0
#include "ghpf/io/atomic_file.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <sstream>
#include <string>
#include <system_error>

#include "io_error.hpp"

namespace ghpf::io {
namespace {

namespace fs = std::filesystem;

// A name beside the target that no other writer in this or another process picks: the process id
// and a per-process counter. Hidden (leading dot) so a crash leaves no file that looks like output.
fs::path temporary_path_for(const fs::path& path) {
  static std::atomic<unsigned long> counter{0};
  // Appended piece by piece: GCC 12's -Wrestrict misfires on "." + std::string temporaries.
  std::string name(".");
  name += path.filename().string();
  name += ".tmp-";
  name += std::to_string(::getpid());
  name += '-';
  name += std::to_string(counter.fetch_add(1));
  return path.parent_path() / name;
}

void remove_quietly(const fs::path& path) {
  std::error_code ignored;
  fs::remove(path, ignored);
}

// Pushes the temporary's bytes to the disk before the rename, so a power cut cannot leave a
// renamed but empty file. fsync works on a read-only descriptor on POSIX systems.
bool sync_to_disk(const fs::path& path) {
  const int fd = ::open(path.c_str(), O_RDONLY);
  if (fd < 0) return false;
  const bool ok = ::fsync(fd) == 0;
  return (::close(fd) == 0) && ok;
}

}  // namespace

void write_file_atomically(const fs::path& path, const std::function<void(std::ostream&)>& write) {
  if (path.filename().empty()) {
    detail::fail(ErrorCode::kIo, path, "cannot write: the path names no file");
  }
  const fs::path temporary = temporary_path_for(path);
  std::ofstream out(temporary, std::ios::binary | std::ios::trunc);
  if (!out) {
    const int err = errno;
    const fs::path dir = path.parent_path().empty() ? fs::path(".") : path.parent_path();
    detail::fail(ErrorCode::kIo, path,
                 "cannot create a temporary file in '" + dir.string() + "': " + std::strerror(err));
  }
  try {
    write(out);
    out.flush();
  } catch (...) {
    out.close();
    remove_quietly(temporary);
    throw;
  }
  const bool written = static_cast<bool>(out);
  out.close();
  if (!written || out.fail()) {
    remove_quietly(temporary);
    detail::fail(ErrorCode::kIo, path, "write failed (disk full or I/O error)");
  }
  if (!sync_to_disk(temporary)) {
    const int err = errno;
    remove_quietly(temporary);
    detail::fail(ErrorCode::kIo, path, std::string("cannot flush to disk: ") + std::strerror(err));
  }
  std::error_code ec;
  fs::rename(temporary, path, ec);
  if (ec) {
    remove_quietly(temporary);
    detail::fail(ErrorCode::kIo, path, "cannot replace the file: " + ec.message());
  }
}

void write_file_atomically(const fs::path& path, std::string_view bytes) {
  write_file_atomically(path, [bytes](std::ostream& out) {
    out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  });
}

std::string read_file(const fs::path& path) {
  // O_NONBLOCK: opening a FIFO must not wait for a writer; it is refused below anyway.
  const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC | O_NONBLOCK);
  if (fd < 0) {
    const int err = errno;
    detail::fail(ErrorCode::kIo, path, std::string("cannot open: ") + std::strerror(err));
  }
  struct Closer {
    int fd;
    ~Closer() { ::close(fd); }
  } closer{fd};
  struct stat st {};
  if (::fstat(fd, &st) != 0) {
    const int err = errno;
    detail::fail(ErrorCode::kIo, path, std::string("cannot stat: ") + std::strerror(err));
  }
  // A device (/dev/zero), pipe or socket has no size to bound the read by: it could go on for
  // ever. Every reader here needs the whole file, so only regular files are taken.
  detail::require_regular(path, st.st_mode);
  const auto size = static_cast<std::uint64_t>(st.st_size);
  detail::check_file_fits(path, size);
  std::string bytes(static_cast<std::size_t>(size), '\0');
  std::size_t have = 0;
  while (have < bytes.size()) {
    const ssize_t n = ::read(fd, bytes.data() + have, bytes.size() - have);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) {
      const int err = errno;
      detail::fail(ErrorCode::kIo, path, std::string("read failed: ") + std::strerror(err));
    }
    if (n == 0) break;  // the file shrank while we read it: take what is there
    have += static_cast<std::size_t>(n);
  }
  bytes.resize(have);
  return bytes;
}

}  // namespace ghpf::io
