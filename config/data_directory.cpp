#include "config/data_directory.h"

#include <cstdlib>
#include <string>
#include <vector>

#include "config/input_error.h"

namespace hsvsim::config {
namespace {

namespace fs = std::filesystem;

// A data directory holds at least the named configurations and the scenes.
bool holdsData(const fs::path& dir) {
  std::error_code error;
  return fs::is_directory(dir / "configs", error) && fs::is_directory(dir / "scenes", error);
}

fs::path lookUp() {
  if (const char* named = std::getenv(kDataDirectoryVariable); named != nullptr && *named != 0) {
    fs::path dir = fs::absolute(named);
    if (!holdsData(dir)) {
      throw InputError(std::string(kDataDirectoryVariable) + "=" + named +
                       ": not a data directory of hsvsim (it holds no configs/ and scenes/)");
    }
    return dir;
  }
  std::error_code error;
  const fs::path exe = fs::read_symlink("/proc/self/exe", error);
  const std::vector<fs::path> candidates{exe.parent_path().parent_path() / "share" / "hsvsim",
                                         exe.parent_path() / "share" / "hsvsim"};
  std::string looked;
  for (const fs::path& dir : candidates) {
    if (holdsData(dir)) return fs::canonical(dir, error);
    looked += (looked.empty() ? "" : ", ") + dir.string();
  }
  throw InputError("hsvsim's data (configurations, scenes) are not in " + looked + "; set " +
                   kDataDirectoryVariable + " to the directory that holds them");
}

}  // namespace

const fs::path& dataDirectory() {
  static const fs::path dir = lookUp();
  return dir;
}

}  // namespace hsvsim::config
