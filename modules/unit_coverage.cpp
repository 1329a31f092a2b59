#include "modules/unit_coverage.h"

namespace hsvsim::modules {

namespace {

const std::vector<std::string> kStage1Cases{"boundary", "uncounted_side",
                                            "counted_inside_front_facing",
                                            "counted_inside_back_facing", "counted_outside"};
const std::vector<std::string> kStage2Paths{
    "fs_skip",  "from_psv_stencil",   "lit",
    "z_culled", "per_pixel_boundary", "per_pixel_unclassified"};

UnitCoverage makeUnitCoverage() {
  mem::CoverageModel& m = mem::coverage();
  const std::vector<std::string>& cases = kStage1Cases;
  return UnitCoverage{
      m.point("setup.triangle", "each shadow-volume triangle the setup unit clips",
              {"unclipped", "near_plane", "vertex_at_infinity", "split", "culled", "open_edge"}),
      m.point("stage1.case", "Appendix A's case of each (triangle, tile) pair Stage 1 classifies",
              cases),
      m.cross("stage1.case_x_tile_size", "the case, by tile size", cases, {"4", "8", "16", "32"}),
      m.cross("stage1.case_x_method", "the case, by stencil method", cases, {"zfail", "zpass"}),
      m.point("stage1.depth_bounds", "each pair of H+DB against the volume's depth bounds",
              {"inside", "rejected"}),
      m.point("stage1.clear_block", "PSV clear blocks cleared on their first touch in a volume",
              {"cleared"}),
      m.point("stage1.shared_sample",
              "each pair with the 2x2 shared sample: its group, and the triangle at the corner",
              {"complete_group", "incomplete_group", "corner_counted", "corner_not_counted"}),
      m.point("psv_pool", "each PSV buffer Stage 1 locks, at once or after a stall",
              {"lock_immediate", "lock_stalled"}, {"release_of_a_free_buffer"}),
      m.point("delay_stream.ring", "the delay-stream ring filling up",
              {"full_ring_wait", "volume_started_early"}),
      m.point("stage2.path", "Stage 2's path for each pair of H and H+DB", kStage2Paths),
      m.point("stage2.first", "each tile's first visit in a volume (its `first` bit)",
              {"fs_set", "fs_clear"}),
      m.cross("stage2.smin_smax", "Smin / Smax updates: after per-pixel work, or uniform",
              {"per_pixel", "uniform"}, {"8bit", "1bit"}),
      m.cross("stage2.volume_start_x_algorithm",
              "each volume Stage 2 starts: classified, or before (delay-stream overflow)",
              {"classified", "overflowed"}, {"h", "hdb"}),
  };
}

}  // namespace

const UnitCoverage& unitCoverage() {
  static const UnitCoverage c = makeUnitCoverage();
  return c;
}

const char* stage1CaseName(Stage1Case c) {
  return kStage1Cases[c].c_str();
}
const char* stage2PathName(Stage2Path p) {
  return kStage2Paths[p].c_str();
}

std::size_t tileSizeColumn(std::uint32_t tile_size) {
  std::size_t column = 0;
  for (std::uint32_t t = 4; t < tile_size && column < 3; t *= 2) ++column;
  return column;
}

}  // namespace hsvsim::modules
