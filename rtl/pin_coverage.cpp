#include "rtl/pin_coverage.h"

#include <string>
#include <vector>

namespace hsvsim::rtl {
namespace {

RtlPinCoverage makeRtlPinCoverage() {
  mem::CoverageModel& m = mem::coverage();
  const std::vector<std::string> encodings{"8bit", "1bit"};
  return RtlPinCoverage{
      m.point("rtl.psv_pool.lock", "each lock on psv_pool's pins: at once or after a wait",
              {"at_once", "after_waiting", "with_a_release_at_its_edge"}),
      m.point("rtl.psv_pool.hold",
              "each hold on psv_pool's pins by stage, and both stages asking for a common line "
              "at one edge",
              {"stage1_at_once", "stage1_after_waiting", "stage2_at_once", "stage2_after_waiting",
               "tie_won_by_stage2", "tie_while_stage2_waits"},
              {"tie_granted_to_both"}),
      m.cross("rtl.stage2_decide.path_x_encoding",
              "each decision on stage2_decide's pins, by path and Smin / Smax encoding",
              {"fs_skip", "from_psv_stencil", "lit", "z_culled", "per_pixel_boundary",
               "per_pixel_unclassified"},
              encodings),
      m.cross("rtl.stage2_decide.minmax_x_encoding",
              "each Smin / Smax on stage2_decide's pins: equal or spread, by encoding",
              {"equal", "spread"}, encodings),
      m.point("rtl.delay_stream.entry",
              "each entry delay_stream's writer reports done: a triangle by its vertices found "
              "in the history, a render state written or repeated, a frame begin",
              {"triangle_0_hits", "triangle_1_hit", "triangle_2_hits", "triangle_3_hits",
               "render_state", "repeated_render_state", "frame_begin"}),
      m.point(
          "rtl.delay_stream.channel",
          "edges of delay_stream's channels: waits, pieces at the ring's end, history resets",
          {"entry_waits_for_space", "write_beat_waits_for_memory", "write_piece_ends_at_ring_end",
           "read_waits_for_written_bytes", "read_piece_ends_at_ring_end", "reader_history_reset"},
          {"error_response"}),
  };
}

}  // namespace

const RtlPinCoverage& rtlPinCoverage() {
  static const RtlPinCoverage c = makeRtlPinCoverage();
  return c;
}

}  // namespace hsvsim::rtl
