#include "modules/stage2.h"

#include <algorithm>
#include <cstring>

#include "golden/brute_force_tiles.h"
#include "golden/stencil_op.h"
#include "golden/tile_classifier.h"
#include "golden/tile_stencil_range.h"
#include "golden/tile_traversal.h"
#include "modules/depth_snapshot.h"

namespace hsvsim::hw {

Stage2::Stage2(const sc_core::sc_module_name& name, const PipelineConfig& config,
               const FrameLayout& layout, golden::Algorithm algorithm, PsvPool* pool,
               DelayStream* stream)
    : Unit(name, config, config.stage2_outstanding),
      layout_(layout),
      algorithm_(algorithm),
      pool_(pool),
      stream_(stream),
      depth_tile_bytes_(compressedDepthTileBytes(layout.tilePixels(), config.z_compression)),
      depth_(static_cast<std::uint32_t>(layout.grid().width()),
             static_cast<std::uint32_t>(layout.grid().height())),
      stencil_(static_cast<std::uint32_t>(layout.grid().width()),
               static_cast<std::uint32_t>(layout.grid().height())),
      selection_(layout.grid().tilesX(), layout.grid().tilesY(), layout.grid().tileSize()),
      tile_bytes_(layout.tilePixels()),
      forced_(layout.grid().tileCount(), 0),
      psv_line_(config.psvLineBytes(), [this](bool write, std::uint64_t address, std::uint8_t* data,
                                              std::uint32_t length) {
        transfer(write, mem::TrafficClass::Psv, address, data, length);
      }) {
  if (golden::isHierarchical(algorithm) != (pool && stream)) {
    SC_REPORT_ERROR(this->name(), "H and H+DB need the PSV pool and the delay stream, BF and DB "
                                  "neither");
  }
  if (pool_ && approximatelyTimed()) {
    attachLineInterlock(psv_line_, *pool_, PsvPool::kStage2,
                        [this](const sc_core::sc_event& e, const std::string& why, auto ready) {
                          stallUntil(e, why, ready);
                        });
  }
  SC_HAS_PROCESS(Stage2);
  SC_THREAD(run);
}

void Stage2::run() {
  for (;;) {
    const Token t = receive(input);
    switch (t.kind) {
      case TokenKind::FrameBegin:
        beginFrame();
        break;
      case TokenKind::VolumeBegin:
        volume_ = static_cast<int>(t.volume->prepared.id);
        if (golden::isHierarchical(algorithm_)) readVolumeFromDelayStream(t);
        break;
      case TokenKind::Triangle:
        rasterizeWithoutStage1(t);
        break;
      case TokenKind::VolumeEnd:
        endVolume(t);
        break;
      case TokenKind::FrameEnd:
        drainMemory();
        t.frame->times.shadow_end = localTime();
        activity_.addWork();
        send(output, t);
        break;
      case TokenKind::Volume:
        SC_REPORT_ERROR(name(), "a volume token that setup did not expand");
        break;
    }
  }
}

void Stage2::beginFrame() {
  // Fast stencil clear (no memory traffic, as the clear bits of real stencil buffers).
  clear_.assign(layout_.stencilBytes(), golden::kStencilClear);
  memory_port.poke(layout_.stencilRegion(), clear_.data(),
                   static_cast<std::uint32_t>(clear_.size()));
  readDepthBuffer(memory_port, layout_, depth_, depth_scratch_);
  decoder_.reset();
}

template <typename Fn>
void Stage2::forEachSelectedTile(Fn&& fn) const {
  const golden::TileGrid& grid = layout_.grid();
  for (std::int32_t ty : selection_.rows()) {
    for (std::int32_t tx = selection_.firstInRow(ty); tx <= selection_.lastInRow(ty); ++tx) {
      if (selection_.selected(tx, ty)) fn(grid.tileIndex(tx, ty));
    }
  }
}

void Stage2::rasterizeSelected(FrameWork& frame, const golden::RasterTriangle& t,
                               const golden::PreparedVolume& volume) {
  if (selection_.empty()) return;
  const golden::TileGrid& grid = layout_.grid();
  const std::uint32_t tile_pixels = layout_.tilePixels();
  // Stage the selected tiles: depth through the Z cache (at the compressed size), stencil
  // through the stencil cache, stage2.prefetch_tiles tiles ahead of the one being staged.
  selected_.clear();
  forEachSelectedTile([&](std::int32_t tile) { selected_.push_back(tile); });
  staged_.resize(selected_.size() * tile_pixels);
  depth_bytes_.resize(selected_.size() * depth_tile_bytes_);
  readAhead(
      selected_.size(), config_.stage2_prefetch_tiles,
      [&](std::size_t i, ItemReads& reads) {
        reads.add(startRead(mem::TrafficClass::Depth, layout_.depthTile(selected_[i]),
                            &depth_bytes_[i * depth_tile_bytes_], depth_tile_bytes_));
        reads.add(startRead(mem::TrafficClass::Stencil, layout_.stencilTile(selected_[i]),
                            &staged_[i * tile_pixels], tile_pixels));
      },
      [&](std::size_t i) {
        ++tiles_read_;
        const std::uint8_t* bytes = &staged_[i * tile_pixels];
        forEachTileRow(grid, selected_[i],
                       [&](std::int32_t x0, std::int32_t py, std::int32_t offset,
                           std::int32_t count) {
                         std::memcpy(stencil_.row(py) + x0, bytes + offset,
                                     static_cast<std::size_t>(count));
                       });
      });
  golden::Counters& c = frame.counters;
  const std::uint64_t before = c.shadow_pixels_processed + c.shadow_pixels_bounds_rejected;
  const bool bounds = golden::usesDepthBounds(algorithm_);
  golden::rasterizeStencil(t, selection_, volume.method, depth_, bounds ? &volume.bounds : nullptr,
                           stencil_, c);
  spendThroughput(c.shadow_pixels_processed + c.shadow_pixels_bounds_rejected - before,
                  config_.stage2_pixels_per_clock);
  // Write back the tiles whose stencil changed, updating Smin / Smax on the way.
  std::size_t at = 0;
  forEachSelectedTile([&](std::int32_t tile) {
    std::copy_n(&staged_[at], tile_pixels, tile_bytes_.begin());
    forEachTileRow(
        grid, tile, [&](std::int32_t x0, std::int32_t py, std::int32_t offset, std::int32_t count) {
          std::memcpy(&tile_bytes_[offset], stencil_.row(py) + x0, static_cast<std::size_t>(count));
        });
    if (std::memcmp(tile_bytes_.data(), &staged_[at], tile_pixels) != 0) {
      write(mem::TrafficClass::Stencil, layout_.stencilTile(tile), tile_bytes_.data(), tile_pixels);
      ++tiles_written_;
      if (golden::isHierarchical(algorithm_)) updateMinMax(frame, tile);
    }
    at += tile_pixels;
  });
}

void Stage2::updateMinMax(FrameWork& frame, std::int32_t tile) {
  const golden::TileGrid& grid = layout_.grid();
  const golden::StencilRange range =
      golden::tileStencilRange(stencil_, grid.tileRect(tile % grid.tilesX(), tile / grid.tilesX()));
  std::uint8_t lo = range.lo(), hi = range.hi();
  if (config_.smin_smax_bits == 1) {
    lo = lo != 0;
    hi = hi != 0;
  }
  frame.hstencil.smin[tile] = lo;
  frame.hstencil.smax[tile] = hi;
}

void Stage2::assignUniform(FrameWork& frame, std::int32_t tile, std::uint8_t stencil) {
  const std::uint8_t v = config_.smin_smax_bits == 1 ? (stencil != 0) : stencil;
  frame.hstencil.smin[tile] = frame.hstencil.smax[tile] = v;
  frame.hstencil.full_shadow[tile] = 1;
}

void Stage2::rasterizeWithoutStage1(const Token& t) {
  FrameWork& frame = *t.frame;
  const golden::PreparedVolume& pv = t.volume->prepared;
  const golden::DepthBounds* bounds = golden::usesDepthBounds(algorithm_) ? &pv.bounds : nullptr;
  for (std::uint32_t piece = pv.piece_begin[t.triangle]; piece < pv.piece_begin[t.triangle + 1];
       ++piece) {
    const golden::RasterTriangle& tri = pv.triangles[piece];
    const std::uint64_t pairs = golden::selectBruteForceTiles(
        tri, pv.method, frame.grid, frame.tile_depth, bounds, selection_, frame.counters);
    spendThroughput(pairs, config_.stage2_tiles_per_clock);
    pairs_ += pairs;
    rasterizeSelected(frame, tri, pv);
  }
  activity_.addWork();
}

void Stage2::readVolumeFromDelayStream(const Token& begin) {
  FrameWork& frame = *begin.frame;
  VolumeWork& v = *begin.volume;
  const auto& volume = begin.volume;
  // Normally the volume's triangles wait in the delay stream until Stage 1 has classified
  // all of them; a full stream (Stage 1 waiting for space) starts them early.
  if (!v.classified && !stream_->writerWaiting()) {
    sync();
    activity_.block(UnitState::Idle,
                    "the classification of volume " + std::to_string(v.prepared.id));
    while (!v.classified && !stream_->writerWaiting()) wait(stream_->changed());
    activity_.resume();
  }
  if (!v.classified) {
    ++volumes_overflowed_;
    ++frame.volumes_overflowed;
  }
  RingEntry entry;
  for (;;) {
    if (stream_->empty()) {
      if (v.classified) break;
      sync();
      activity_.block(UnitState::Idle,
                      "delay-stream data of volume " + std::to_string(v.prepared.id));
      while (stream_->empty() && !v.classified) wait(stream_->changed());
      activity_.resume();
      continue;
    }
    if (stream_->front().volume != volume) break;
    syncForMemory();
    const bool classified = v.classified;
    waitForMemoryUntil(stream_->pop(entry, ring_bytes_, localOffset()));
    frame.counters.delay_stream_bytes_read += ring_bytes_.size();
    if (entry.state_change) continue;
    std::size_t consumed = 0;
    const auto decoded = decoder_.decodeTriangle(ring_bytes_.data(), ring_bytes_.size(), consumed);
    const golden::ClipTriangle& sent = v.source->triangles[entry.triangle];
    // Bit for bit, signed zeros and NaN payloads included: that is what the stream keeps.
    const bool same = decoded && consumed == ring_bytes_.size() &&
                      // NOLINTNEXTLINE(bugprone-suspicious-memory-comparison)
                      std::memcmp(decoded->v.data(), sent.v.data(), sizeof sent.v) == 0;
    if (!same) {
      SC_REPORT_ERROR(name(),
                      ("triangle " + std::to_string(entry.triangle) + " of volume " +
                       std::to_string(v.prepared.id) + " came back from the delay stream different")
                          .c_str());
    }
    hierarchicalTriangle(frame, v, entry, classified);
    syncIfNeeded();
  }
}

void Stage2::hierarchicalTriangle(FrameWork& frame, VolumeWork& v, const RingEntry& entry,
                                  bool classified) {
  const golden::PreparedVolume& pv = v.prepared;
  golden::Counters& c = frame.counters;
  golden::HierarchicalStencil& hs = frame.hstencil;
  const std::int32_t tiles_x = frame.grid.tilesX();
  if (!classified) pairs_before_classification_ += entry.visits.size();
  // Visits come grouped by set-up triangle, in order.
  for (std::size_t begin = 0; begin < entry.visits.size();) {
    const std::uint32_t piece = entry.visits[begin].piece;
    selection_.clear();
    std::size_t end = begin;
    for (; end < entry.visits.size() && entry.visits[end].piece == piece; ++end) {
      const PairVisit& visit = entry.visits[end];
      const std::int32_t tile = visit.tile;
      std::uint8_t* e = psv_line_.entry(layout_.psvEntry(v.psv_buffer, tile));
      ++c.psv_reads;
      if (e[1] & layout_.firstBit(tile)) {
        e[1] = static_cast<std::uint8_t>(e[1] & ~layout_.firstBit(tile));
        psv_line_.markChanged();
        ++c.psv_writes;
        hs.full_shadow[tile] = hs.smin[tile] > golden::kStencilClear;
        if (hs.full_shadow[tile]) {
          ++c.tiles_fs_skipped;
          ++fs_skipped_;
        }
      }
      if (hs.full_shadow[tile]) continue;
      const bool boundary = (e[1] & layout_.boundaryBit(tile)) != 0;
      if (!classified) {
        // Every tile is a boundary tile until the classification is complete.
        if (!forced_[tile]) {
          forced_[tile] = 1;
          forced_list_.push_back(tile);
        }
      } else if (!boundary && e[0] != golden::kStencilClear) {
        // Fully in shadow: Smin / Smax from the PSV stencil, no per-pixel work. This also
        // replaces the partial per-pixel results of a tile rasterized before the
        // classification was complete.
        assignUniform(frame, tile, e[0]);
        continue;
      } else if (!boundary && !forced_[tile]) {
        continue;  // fully lit
      }
      // Per pixel: a boundary tile, or a tile rasterized before the classification ended
      // (whose remaining triangles must then be rasterized too).
      if (golden::zCulled(pv.method, visit.relation)) {
        ++c.triangle_tiles_zcull;
        continue;
      }
      frame.result.tiles.per_pixel[tile] = 1;
      if (visit.coverage != golden::RectCoverage::None) {
        selection_.select(tile % tiles_x, tile / tiles_x);
      }
    }
    // Written back before anything can wait, so that Stage 1 never sees a stale entry.
    psv_line_.flush();
    spendThroughput(end - begin, config_.stage2_tiles_per_clock);
    pairs_ += end - begin;
    rasterizeSelected(frame, pv.triangles[piece], pv);
    begin = end;
  }
  activity_.addWork();
}

void Stage2::endVolume(const Token& t) {
  volume_ = -1;
  if (!golden::isHierarchical(algorithm_)) return;
  // A tile rasterized per pixel before the classification was complete, and not visited
  // since, still holds the per-pixel result; if it is fully in shadow, Smin / Smax come from
  // the PSV stencil as for every other shadow tile (Section 4.3.1).
  FrameWork& frame = *t.frame;
  for (std::int32_t tile : forced_list_) {
    forced_[tile] = 0;
    if (frame.hstencil.full_shadow[tile]) continue;
    const std::uint8_t* e = psv_line_.entry(layout_.psvEntry(t.volume->psv_buffer, tile));
    if (!(e[1] & layout_.boundaryBit(tile)) && e[0] != golden::kStencilClear) {
      assignUniform(frame, tile, e[0]);
    }
  }
  psv_line_.flush();
  forced_list_.clear();
  sync();
  pool_->release(t.volume->psv_buffer);
}

std::vector<mem::Statistic> Stage2::statistics() const {
  std::vector<mem::Statistic> s = Unit::statistics();
  s.push_back({"pairs", "tiles", "(triangle, tile) pairs examined", static_cast<double>(pairs_)});
  s.push_back({"stencil_tiles_read", "tiles", "stencil tiles read for per-pixel work",
               static_cast<double>(tiles_read_)});
  s.push_back({"stencil_tiles_written", "tiles", "stencil tiles written back (changed)",
               static_cast<double>(tiles_written_)});
  s.push_back({"volumes_overflowed", "count",
               "volumes started before Stage 1 finished them (delay stream full)",
               static_cast<double>(volumes_overflowed_)});
  s.push_back({"pairs_before_classification", "tiles",
               "pairs processed as boundary because their volume was not yet classified",
               static_cast<double>(pairs_before_classification_)});
  return s;
}

}  // namespace hsvsim::hw
