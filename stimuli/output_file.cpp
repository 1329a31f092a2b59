#include "stimuli/output_file.h"

#include <sys/stat.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <stdexcept>
#include <system_error>

namespace hsvsim::stimuli {
namespace {

std::string reason() {
  return std::string(" (") + std::strerror(errno) + ")";
}

}  // namespace

bool isSpecialOutputPath(const std::string& path) {
  struct stat st {};
  if (::lstat(path.c_str(), &st) != 0) return false;
  return !S_ISREG(st.st_mode);
}

OutputFile::OutputFile(std::string path) : path_(std::move(path)) {
  struct stat st {};
  if (::stat(path_.c_str(), &st) == 0 && S_ISDIR(st.st_mode)) {
    throw std::runtime_error(path_ + ": is a directory");
  }
  if (!isSpecialOutputPath(path_)) partial_ = path_ + ".partial";
  const std::string& target = partial_.empty() ? path_ : partial_;
  file_ = std::fopen(target.c_str(), "wb");
  if (!file_) throw std::runtime_error(path_ + ": cannot open for writing" + reason());
}

OutputFile::~OutputFile() {
  if (file_) std::fclose(file_);
  if (!committed_ && !partial_.empty()) std::remove(partial_.c_str());
}

void OutputFile::write(const void* data, std::size_t bytes) {
  if (bytes > 0 && std::fwrite(data, 1, bytes, file_) != bytes) {
    throw std::runtime_error(path_ + ": write failed" + reason());
  }
}

void OutputFile::commit() {
  // The reason of the first step that fails: a full disk shows at the flush.
  const bool flushed = std::fflush(file_) == 0 && !std::ferror(file_);
  const std::string flush_reason = flushed ? std::string() : reason();
  const bool closed = std::fclose(file_) == 0;
  file_ = nullptr;
  if (!flushed) throw std::runtime_error(path_ + ": write failed" + flush_reason);
  if (!closed) throw std::runtime_error(path_ + ": write failed" + reason());
  if (!partial_.empty() && std::rename(partial_.c_str(), path_.c_str()) != 0) {
    throw std::runtime_error(path_ + ": cannot move the output into place" + reason());
  }
  committed_ = true;
}

void writeFileAtomically(const std::string& path, std::string_view bytes) {
  OutputFile out(path);
  out.write(bytes.data(), bytes.size());
  out.commit();
}

void makeDirectories(const std::string& path) {
  std::error_code ec;
  std::filesystem::create_directories(path, ec);
  if (ec || !std::filesystem::is_directory(path, ec)) {
    throw std::runtime_error(path + ": cannot create directory" +
                             (ec ? " (" + ec.message() + ")" : std::string()));
  }
}

}  // namespace hsvsim::stimuli
