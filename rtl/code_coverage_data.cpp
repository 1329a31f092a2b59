#include "rtl/code_coverage_data.h"

#include <stdlib.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include <systemc>

#include "verilated.h"
#include "verilated_cov.h"

namespace hsvsim::rtl {

void restartCodeCoverage() {
  sc_core::wait(sc_core::SC_ZERO_TIME);
  Verilated::threadContextp()->coveragep()->zero();
}

std::string codeCoverageData() {
  // Verilator writes only to a named file: one in a scratch directory of this process's
  // own (mkdtemp), removed once read.
  std::string dir =
      (std::filesystem::temp_directory_path() / "hsvsim-rtl-coverage-XXXXXX").string();
  if (::mkdtemp(dir.data()) == nullptr) {
    throw std::runtime_error("no scratch directory for Verilator's coverage data in " +
                             std::filesystem::temp_directory_path().string());
  }
  const std::filesystem::path file = std::filesystem::path(dir) / "coverage.dat";
  // Per instance, so that each point keeps the hierarchy that names its block;
  // report/rtl_code_coverage.h makes one point a module of them, as Verilator counts.
  VerilatedCovContext* coverage = Verilated::threadContextp()->coveragep();
  coverage->forcePerInstance(true);
  coverage->write(file.c_str());
  std::ifstream in(file, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  const bool read = in.good() || in.eof();
  std::error_code ignored;
  std::filesystem::remove_all(dir, ignored);
  if (!read || text.str().empty()) {
    throw std::runtime_error("Verilator's coverage data could not be written to " + file.string());
  }
  return text.str();
}

}  // namespace hsvsim::rtl
