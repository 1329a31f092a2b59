#pragma once
// The golden model's ideal access counts for one frame of one algorithm. Each field is
// defined in docs/accounting.md; forEachCounter lists them with unit and description so
// that reports and stats.json are written from one table.

#include <cstdint>
#include <string>
#include <vector>

namespace hsvsim::golden {

struct Counters {
  // Input
  std::uint64_t occluder_triangles = 0;
  std::uint64_t sv_volumes = 0;
  std::uint64_t sv_triangles = 0;
  std::uint64_t sv_triangles_setup = 0;
  // Shadow pass, per pixel
  std::uint64_t shadow_pixels_processed = 0;
  std::uint64_t shadow_z_reads = 0;
  std::uint64_t shadow_stencil_reads = 0;
  std::uint64_t shadow_stencil_writes = 0;
  std::uint64_t shadow_pixels_bounds_rejected = 0;
  // Shadow pass, per (triangle, tile) pair
  std::uint64_t triangle_tiles_visited = 0;
  std::uint64_t triangle_tiles_zcull = 0;
  std::uint64_t triangle_tiles_bounds_rejected = 0;
  // Hierarchical: per (volume, tile) pair classified in Stage 1
  std::uint64_t tiles_boundary = 0;
  std::uint64_t tiles_lit = 0;
  std::uint64_t tiles_shadow = 0;
  std::uint64_t tiles_fs_skipped = 0;
  std::uint64_t psv_reads = 0;
  std::uint64_t psv_writes = 0;
  std::uint64_t psv_clears = 0;
  std::uint64_t delay_stream_bytes_written = 0;
  std::uint64_t delay_stream_bytes_read = 0;
  // Lighting pass
  std::uint64_t lighting_pixels = 0;
  std::uint64_t lighting_stencil_reads = 0;
  std::uint64_t lighting_tiles_uniform = 0;
  // Result
  std::uint64_t shadowed_pixels = 0;

  Counters& operator+=(const Counters& o);
};

enum class CounterUnit : std::uint8_t { Count, Pixels, Accesses, Bytes, Tiles };
const char* unitName(CounterUnit u);

// Every counter's name, in forEachCounter's order.
std::vector<std::string> counterNames();

template <typename C, typename Fn>
void forEachCounter(C& c, Fn&& fn) {
  fn("occluder_triangles", CounterUnit::Count, "occluder triangles in the stream",
     c.occluder_triangles);
  fn("sv_volumes", CounterUnit::Count, "shadow volumes in the stream", c.sv_volumes);
  fn("sv_triangles", CounterUnit::Count, "shadow-volume triangles in the stream", c.sv_triangles);
  fn("sv_triangles_setup", CounterUnit::Count,
     "shadow-volume triangles after clipping and fan triangulation", c.sv_triangles_setup);
  fn("shadow_pixels_processed", CounterUnit::Pixels,
     "pixels given a per-pixel depth test and stencil operation in the shadow pass",
     c.shadow_pixels_processed);
  fn("shadow_z_reads", CounterUnit::Accesses, "per-pixel depth reads in the shadow pass",
     c.shadow_z_reads);
  fn("shadow_stencil_reads", CounterUnit::Accesses, "per-pixel stencil reads in the shadow pass",
     c.shadow_stencil_reads);
  fn("shadow_stencil_writes", CounterUnit::Accesses,
     "per-pixel stencil writes in the shadow pass (operation other than KEEP)",
     c.shadow_stencil_writes);
  fn("shadow_pixels_bounds_rejected", CounterUnit::Pixels,
     "covered pixels whose stored depth lies outside the volume's depth bounds",
     c.shadow_pixels_bounds_rejected);
  fn("triangle_tiles_visited", CounterUnit::Tiles,
     "(triangle, tile) pairs the tile traversal visited", c.triangle_tiles_visited);
  fn("triangle_tiles_zcull", CounterUnit::Tiles,
     "(triangle, tile) pairs rejected by the zmin/zmax test", c.triangle_tiles_zcull);
  fn("triangle_tiles_bounds_rejected", CounterUnit::Tiles,
     "(triangle, tile) pairs rejected by the depth-bounds test", c.triangle_tiles_bounds_rejected);
  fn("tiles_boundary", CounterUnit::Tiles, "(volume, tile) pairs Stage 1 classified boundary",
     c.tiles_boundary);
  fn("tiles_lit", CounterUnit::Tiles, "(volume, tile) pairs Stage 1 classified fully lit",
     c.tiles_lit);
  fn("tiles_shadow", CounterUnit::Tiles, "(volume, tile) pairs Stage 1 classified fully in shadow",
     c.tiles_shadow);
  fn("tiles_fs_skipped", CounterUnit::Tiles,
     "(volume, tile) pairs Stage 2 skipped because the FS bit was set", c.tiles_fs_skipped);
  fn("psv_reads", CounterUnit::Accesses, "PSV-buffer entry reads (Stage 1 and Stage 2)",
     c.psv_reads);
  fn("psv_writes", CounterUnit::Accesses, "PSV-buffer entry writes (Stage 1 and Stage 2)",
     c.psv_writes);
  fn("psv_clears", CounterUnit::Count, "PSV clear blocks cleared on first touch", c.psv_clears);
  fn("delay_stream_bytes_written", CounterUnit::Bytes,
     "bytes Stage 1 wrote to the delay stream (compressed positions)",
     c.delay_stream_bytes_written);
  fn("delay_stream_bytes_read", CounterUnit::Bytes, "bytes Stage 2 read from the delay stream",
     c.delay_stream_bytes_read);
  fn("lighting_pixels", CounterUnit::Pixels, "pixels covered by geometry in the lighting pass",
     c.lighting_pixels);
  fn("lighting_stencil_reads", CounterUnit::Accesses,
     "per-pixel stencil reads in the lighting pass", c.lighting_stencil_reads);
  fn("lighting_tiles_uniform", CounterUnit::Tiles,
     "tiles whose shadow term the lighting pass took from Smin/Smax alone",
     c.lighting_tiles_uniform);
  fn("shadowed_pixels", CounterUnit::Pixels, "pixels in shadow in the final mask",
     c.shadowed_pixels);
}

}  // namespace hsvsim::golden
