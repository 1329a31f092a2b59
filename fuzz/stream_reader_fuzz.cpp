// Fuzz target: the stream reader, text (.hsvs) and binary (.hsvb) alike (it dispatches on
// the first bytes). Every input either yields frames or a StreamError; anything else (a
// crash, a sanitizer report, another exception, a hang, an allocation past the limit) is a
// finding.

#include <cstdint>

#include "fuzz/fuzz_input_file.h"
#include "stimuli/stream_error.h"
#include "stimuli/stream_reader.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string path = hsvsim::fuzz::writeFuzzInput(data, size, ".hsvs");
  try {
    hsvsim::stimuli::StreamReader reader(path);
    hsvsim::golden::Frame frame;
    while (reader.next(frame)) {
    }
  } catch (const hsvsim::stimuli::StreamError&) {
  }
  return 0;
}
