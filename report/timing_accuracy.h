#pragma once
// What the report says under "Simulated time per frame": which timing mode made the times
// and how far that mode is known to lie from the reference for time, approximately timed
// with the fr-fcfs scheduler. The loosely-timed figures are measured on the Table-1 set
// (five walkthroughs at 1280x1024, frames 0..1, four algorithms) in docs/results.md,
// "Loosely against approximately timed"; they are re-measured whenever the model changes.

#include <string>

#include "config/pipeline_config.h"

namespace hsvsim::report {

// One or more lines, without the first line's indent or the last line's end.
std::string timingAccuracyNote(const config::PipelineConfig& config);

}  // namespace hsvsim::report
