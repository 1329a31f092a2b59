// Links a pipeline test to run loosely timed (tests/CMakeLists.txt, hsvsim_add_pipeline_test).

#include "support/pipeline_check.h"

const char* hsvsim::test::testTimingMode() {
  return "lt";
}
