#include "testbench/output_file.h"

#include <filesystem>
#include <stdexcept>
#include <system_error>

#include "stimuli/output_file.h"

namespace hsvsim::testbench {

void writeFileAtomically(const std::string& path, std::string_view bytes) {
  stimuli::OutputFile out(path);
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

}  // namespace hsvsim::testbench
