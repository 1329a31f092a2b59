#pragma once
// results.csv of a sweep (docs/exploration.md): one row per point, algorithm and frame, with
// every axis value beside every statistic of the point's stats.json (report/stats_writer.h),
// each a column of its own name; a point that failed has one row with its status and error.

#include <filesystem>
#include <string>

#include "sweep/sweep_state.h"

namespace hsvsim::sweep {

// Each point's directory is <dir>/points/<id>; its stats.json is read twice, once for the
// header (the statistics of every point) and once for its rows. Throws SweepStateError
// naming the file when a point's state files are damaged, so that no results.csv is written
// without its rows.
std::string formatSweepResults(const std::filesystem::path& dir, const SweepIndex& index);

// columns.json beside results.csv: {"<column>": {"unit", "description"}} for each axis that
// is a configuration key (from the parameter table), frame_ns, and each statistic (from the
// points' stats.json), so that plots label their axes with units (scripts/plot_sweep.py).
std::string formatSweepColumns(const std::filesystem::path& dir, const SweepIndex& index);

}  // namespace hsvsim::sweep
