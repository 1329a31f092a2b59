#pragma once
// The rows of the paper's Table 1, derived from the golden model's ideal counters with the
// byte sizes of docs/accounting.md.

#include "golden/counters.h"

namespace hsvsim::golden {

struct AccessSizes {
  double stencil_bytes = 1.0;    // 8-bit stencil
  double depth_bytes = 4.0;      // 32-bit depth
  double z_compression = 0.5;    // fraction of Z traffic lossless compression saves
  double psv_entry_bytes = 2.0;  // 8-bit stencil + boundary + first, padded
};

struct Table1Row {
  double stencil_shadow_bytes = 0;
  double z_shadow_bytes = 0;
  double stencil_lighting_bytes = 0;
  double psv_bytes = 0;
  double delay_stream_bytes = 0;
  double total_bytes = 0;  // external memory: all of the above but the on-chip PSV accesses
  double pixels_processed = 0;
};

inline Table1Row table1Row(const Counters& c, const AccessSizes& s = {}) {
  Table1Row r;
  r.stencil_shadow_bytes =
      static_cast<double>(c.shadow_stencil_reads + c.shadow_stencil_writes) * s.stencil_bytes;
  r.z_shadow_bytes =
      static_cast<double>(c.shadow_z_reads) * s.depth_bytes * (1.0 - s.z_compression);
  r.stencil_lighting_bytes = static_cast<double>(c.lighting_stencil_reads) * s.stencil_bytes;
  r.psv_bytes = static_cast<double>(c.psv_reads + c.psv_writes) * s.psv_entry_bytes;
  r.delay_stream_bytes =
      static_cast<double>(c.delay_stream_bytes_written + c.delay_stream_bytes_read);
  r.total_bytes =
      r.stencil_shadow_bytes + r.z_shadow_bytes + r.stencil_lighting_bytes + r.delay_stream_bytes;
  r.pixels_processed = static_cast<double>(c.shadow_pixels_processed);
  return r;
}

}  // namespace hsvsim::golden
