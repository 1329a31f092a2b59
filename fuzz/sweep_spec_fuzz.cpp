// Fuzz target: sweep specifications, from JSON text to the expanded points, with every key of
// `set` and the axes checked against the parameter table as `hsvsim sweep` checks them. Every
// input either expands or gives a SweepSpecError naming the spec.

#include <cstdint>

#include "config/pipeline_config.h"
#include "fuzz/fuzz_input_file.h"
#include "sweep/sweep_spec.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string path = hsvsim::fuzz::writeFuzzInput(data, size, ".json");
  try {
    hsvsim::sweep::loadSweepSpec(path, hsvsim::config::checkParameterValue);
  } catch (const hsvsim::sweep::SweepSpecError&) {
  }
  return 0;
}
