// Links a pipeline test to run approximately timed (tests/CMakeLists.txt,
// hsvsim_add_pipeline_test).

#include "support/pipeline_check.h"

const char* hsvsim::test::testTimingMode() {
  return "at";
}
