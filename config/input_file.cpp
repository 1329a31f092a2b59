#include "config/input_file.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <memory>

#include "config/input_error.h"

namespace hsvsim::config {
namespace {

struct FileCloser {
  void operator()(std::FILE* f) const { std::fclose(f); }
};

// What kind of thing `path` names, for a message: empty for a regular file.
std::string nonRegularKind(const struct stat& st) {
  if (S_ISREG(st.st_mode)) return {};
  if (S_ISDIR(st.st_mode)) return "is a directory";
  if (S_ISCHR(st.st_mode) || S_ISBLK(st.st_mode)) return "is a device, not a regular file";
  if (S_ISFIFO(st.st_mode)) return "is a pipe, not a regular file";
  return "is not a regular file";
}

// The open file, checked to be regular; its size through `size`.
std::unique_ptr<std::FILE, FileCloser> openRegular(const std::string& path, std::uint64_t& size) {
  // Opened first and checked through the descriptor, so the file checked is the one read;
  // without blocking, so that a FIFO with no writer is refused rather than waited on.
  const int fd = ::open(path.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC);
  if (fd < 0) throw InputError(path + ": cannot open for reading (" + std::strerror(errno) + ")");
  struct stat st {};
  if (::fstat(fd, &st) != 0) {
    const int error = errno;
    ::close(fd);
    throw InputError(path + ": cannot be examined (" + std::strerror(error) + ")");
  }
  if (const std::string kind = nonRegularKind(st); !kind.empty()) {
    ::close(fd);
    throw InputError(path + ": " + kind);
  }
  std::unique_ptr<std::FILE, FileCloser> f(::fdopen(fd, "rb"));
  if (!f) {
    ::close(fd);
    throw InputError(path + ": cannot open for reading");
  }
  size = static_cast<std::uint64_t>(st.st_size);
  return f;
}

}  // namespace

std::string readInputFile(const std::string& path, std::uint64_t max_bytes) {
  std::uint64_t size = 0;
  const auto f = openRegular(path, size);
  if (size > max_bytes) {
    throw InputError(path + ": " + std::to_string(size) + " bytes, above the limit of " +
                     std::to_string(max_bytes));
  }
  std::string bytes(static_cast<std::size_t>(size), '\0');
  if (size > 0 && std::fread(bytes.data(), 1, bytes.size(), f.get()) != bytes.size()) {
    throw InputError(path + ": read failed");
  }
  return bytes;
}

void requireRegularFile(const std::string& path) {
  std::uint64_t size = 0;
  openRegular(path, size);
}

}  // namespace hsvsim::config
