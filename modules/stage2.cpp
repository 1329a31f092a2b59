#include "modules/stage2.h"

#include <algorithm>
#include <cstring>

#include "golden/brute_force_tiles.h"
#include "golden/stencil_op.h"
#include "golden/tile_classifier.h"
#include "golden/tile_stencil_range.h"
#include "golden/tile_traversal.h"
#include "modules/depth_snapshot.h"
#include "modules/twin_disagreement.h"
#include "modules/unit_coverage.h"
#include "tlm/transaction_trace.h"

namespace hsvsim::modules {

Stage2::Stage2(const sc_core::sc_module_name& name, const config::PipelineConfig& config,
               const FrameLayout& layout, golden::Algorithm algorithm, PsvBufferPool* pool,
               mem::ArmedFault fault, TileDecider* decider)
    : Unit(name, config, config.stage2.outstanding),
      params_(config.stage2),
      layout_(layout),
      algorithm_(algorithm),
      pool_(pool),
      own_decider_(config.stage2.smin_smax_bits),
      decider_(decider ? decider : &own_decider_),
      depth_tile_bytes_(compressedDepthTileBytes(layout.tilePixels(), config.z.compression)),
      depth_(static_cast<std::uint32_t>(layout.grid().width()),
             static_cast<std::uint32_t>(layout.grid().height())),
      stencil_(static_cast<std::uint32_t>(layout.grid().width()),
               static_cast<std::uint32_t>(layout.grid().height())),
      selection_(layout.grid().tilesX(), layout.grid().tilesY(), layout.grid().tileSize()),
      tile_bytes_(layout.tilePixels()),
      fetches_(
          layout, depth_tile_bytes_, config.stage2.prefetch_tiles,
          [this](mem::TrafficClass traffic, std::uint64_t address, void* data,
                 std::uint32_t length) { return startRead(traffic, address, data, length); },
          [this](const MemoryPort::Ticket& ticket) { finishRead(ticket); }),
      forced_(layout.grid().tileCount(), 0),
      psv_line_(psvLineRegister(config.stage2.prefetch_lines)),
      skipped_tile_(fault, kStage2SkipsTile),
      fs_too_often_(fault, kFullShadowTooOften),
      stale_min_max_(fault, kSminSmaxStale) {
  if (golden::isHierarchical(algorithm) != (pool != nullptr)) {
    SC_REPORT_ERROR(this->name(), "H and H+DB need the PSV pool, BF and DB do not");
  }
  if (pool) {
    stream_port = std::make_unique<ControlPort>("stream_port", config.pipeline.timing);
    pool_port = std::make_unique<ControlPort>("pool_port", config.pipeline.timing);
  }
  if (pool_) {
    attachLineInterlock(psv_line_, *pool_, PsvBufferPool::kStage2, stageWaits());
  }
  SC_HAS_PROCESS(Stage2);
  SC_THREAD(run);
}

Token Stage2::nextToken() {
  if (!pending_) return receive(input);
  Token t = *pending_;
  pending_.reset();
  return t;
}

void Stage2::run() {
  decider_->start();
  for (;;) {
    const Token t = nextToken();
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

bool Stage2::needsDepth(const FrameWork& frame, const golden::PreparedVolume& volume,
                        std::int32_t tile) const {
  if (params_.depth_reads != config::DepthReads::Undecided) return true;
  const golden::TileGrid& grid = layout_.grid();
  if (!selection_.depthDecided(tile % grid.tilesX(), tile / grid.tilesX())) return true;
  if (!golden::usesDepthBounds(algorithm_)) return false;
  const float zmin = frame.tile_depth.zmin[tile], zmax = frame.tile_depth.zmax[tile];
  return zmin < volume.bounds.zmin || zmax > volume.bounds.zmax;
}

void Stage2::rasterizeSelected(FrameWork& frame, const golden::RasterTriangle& t,
                               const golden::PreparedVolume& volume) {
  tiles_.clear();
  forEachSelectedTile([&](std::int32_t tile) {
    tiles_.push_back(tile);
    fetches_.plan(tile, needsDepth(frame, volume, tile));
  });
  rasterizeTiles(frame, t, volume, tiles_);
}

void Stage2::rasterizeTiles(FrameWork& frame, const golden::RasterTriangle& t,
                            const golden::PreparedVolume& volume,
                            const std::vector<std::int32_t>& tiles) {
  if (tiles.empty()) return;
  const golden::TileGrid& grid = layout_.grid();
  const std::uint32_t tile_pixels = layout_.tilePixels();
  staged_.resize(tiles.size() * tile_pixels);
  golden::Counters& c = frame.counters;
  const golden::DepthBounds* bounds =
      golden::usesDepthBounds(algorithm_) ? &volume.bounds : nullptr;
  std::uint64_t pixels = 0, cycles = 0;
  for (std::size_t i = 0; i < tiles.size(); ++i) {
    const std::int32_t tile = tiles[i];
    std::uint8_t* bytes = &staged_[i * tile_pixels];
    // The tile's stencil as read, or Stage 2's own copy when it wrote the tile since.
    const bool read = fetches_.take(tile, bytes);
    ++tiles_read_;
    forEachTileRow(grid, tile,
                   [&](std::int32_t x0, std::int32_t py, std::int32_t offset, std::int32_t count) {
                     std::uint8_t* row = stencil_.row(py) + x0;
                     if (read) {
                       std::memcpy(row, bytes + offset, static_cast<std::size_t>(count));
                     } else {
                       std::memcpy(bytes + offset, row, static_cast<std::size_t>(count));
                     }
                   });
    const std::uint64_t before = c.shadow_pixels_processed + c.shadow_pixels_bounds_rejected;
    golden::rasterizeStencil(t, grid.tileRect(tile % grid.tilesX(), tile / grid.tilesX()),
                             volume.method, depth_, bounds, stencil_, c);
    // The triangle's pixels cost ceil(pixels / pixels_per_clock) cycles in all, spent as
    // its tiles are worked on, while the next tiles' reads are on their way.
    pixels += c.shadow_pixels_processed + c.shadow_pixels_bounds_rejected - before;
    const std::uint64_t due = (pixels + params_.pixels_per_clock - 1) / params_.pixels_per_clock;
    spend(due - cycles);
    cycles = due;
  }
  // Write back the tiles whose stencil changed, updating Smin / Smax on the way.
  for (std::size_t i = 0; i < tiles.size(); ++i) {
    const std::int32_t tile = tiles[i];
    const std::uint8_t* staged = &staged_[i * tile_pixels];
    forEachTileRow(
        grid, tile, [&](std::int32_t x0, std::int32_t py, std::int32_t offset, std::int32_t count) {
          std::memcpy(&tile_bytes_[offset], stencil_.row(py) + x0, static_cast<std::size_t>(count));
        });
    if (std::memcmp(tile_bytes_.data(), staged, tile_pixels) != 0) {
      write(mem::TrafficClass::Stencil, layout_.stencilTile(tile), tile_bytes_.data(), tile_pixels);
      fetches_.written(tile);
      ++tiles_written_;
      if (golden::isHierarchical(algorithm_) && !stale_min_max_.fire()) updateMinMax(frame, tile);
    }
  }
}

void Stage2::updateMinMax(FrameWork& frame, std::int32_t tile) {
  const golden::TileGrid& grid = layout_.grid();
  const golden::StencilRange range =
      golden::tileStencilRange(stencil_, grid.tileRect(tile % grid.tilesX(), tile / grid.tilesX()));
  const MinMax m = encodeMinMax(range.lo(), range.hi(), [&] {
    return placeOf(frame, static_cast<std::uint32_t>(currentVolume()), tile) +
           ", after per-pixel work";
  });
  frame.hstencil.smin[tile] = m.smin;
  frame.hstencil.smax[tile] = m.smax;
  unitCoverage().stage2_smin_smax.sample(0, params_.smin_smax_bits == 1 ? 1 : 0);
}

void Stage2::assignUniform(FrameWork& frame, std::int32_t tile, const MinMax& encoded) {
  frame.hstencil.smin[tile] = encoded.smin;
  frame.hstencil.smax[tile] = encoded.smax;
  frame.hstencil.full_shadow[tile] = 1;
  unitCoverage().stage2_smin_smax.sample(1, params_.smin_smax_bits == 1 ? 1 : 0);
}

template <typename Where>
TileDecision Stage2::decide(const TileDecisionInputs& in, const Where& where) {
  if (!decider_->clocked()) return decider_->decide(in);
  const TileDecision d = computeInKernelTime([&] { return decider_->decide(in); });
  const TileDecision twin = decideTile(in, params_.smin_smax_bits);
  if (!(d == twin)) reportTwinDisagreement("stage2_decide", where(), describe(d), describe(twin));
  return d;
}

template <typename Where>
MinMax Stage2::encodeMinMax(std::uint8_t lo, std::uint8_t hi, const Where& where) {
  if (!decider_->clocked()) return decider_->minMax(lo, hi);
  const MinMax m = computeInKernelTime([&] { return decider_->minMax(lo, hi); });
  const MinMax twin = modules::encodeMinMax(lo, hi, params_.smin_smax_bits);
  if (!(m == twin)) {
    reportTwinDisagreement(
        "stage2_decide",
        where() + " (stencil " + std::to_string(lo) + ".." + std::to_string(hi) + ")", describe(m),
        describe(twin));
  }
  return m;
}

std::string Stage2::placeOf(const FrameWork& frame, std::uint32_t volume, std::int32_t tile) const {
  const std::uint32_t tiles_x = layout_.grid().tilesX();
  return "frame " + std::to_string(frame.frame->index) + ", volume " + std::to_string(volume) +
         ", tile " + std::to_string(tile) + " (" + std::to_string(tile % tiles_x) + ", " +
         std::to_string(tile / tiles_x) + ")";
}

void Stage2::planTriangle(const Token& t) {
  FrameWork& frame = *t.frame;
  const golden::PreparedVolume& pv = t.volume->prepared;
  const golden::DepthBounds* bounds = golden::usesDepthBounds(algorithm_) ? &pv.bounds : nullptr;
  PlannedTriangle planned{t, {}};
  for (std::uint32_t piece = pv.piece_begin[t.triangle]; piece < pv.piece_begin[t.triangle + 1];
       ++piece) {
    PlannedPiece p{piece, 0, {}};
    p.pairs = golden::selectBruteForceTiles(
        pv.triangles[piece], pv.method, frame.grid, frame.tile_depth,
        golden::tileLevelBounds(bounds, params_.depth_bounds_test), selection_, frame.counters);
    forEachSelectedTile([&](std::int32_t tile) {
      p.tiles.push_back(tile);
      fetches_.plan(tile, needsDepth(frame, pv, tile));
    });
    planned.pieces.push_back(std::move(p));
  }
  planned_.push_back(std::move(planned));
}

void Stage2::planAhead() {
  // The triangles already waiting in the input FIFO, while the fetch window has room: their
  // tiles' reads go out during the pixel work of the triangles before them.
  while (!pending_ && fetches_.queued() < params_.prefetch_tiles && input->num_available() > 0) {
    const Token t = input->read();
    if (t.kind == TokenKind::Triangle) {
      planTriangle(t);
    } else {
      pending_ = t;
    }
  }
}

void Stage2::rasterizeWithoutStage1(const Token& first) {
  planTriangle(first);
  while (!planned_.empty()) {
    planAhead();
    const PlannedTriangle t = std::move(planned_.front());
    planned_.pop_front();
    const golden::PreparedVolume& pv = t.token.volume->prepared;
    for (const PlannedPiece& p : t.pieces) {
      spendThroughput(p.pairs, params_.tiles_per_clock);
      pairs_ += p.pairs;
      traceTiles(pv, p.tiles, t.token.triangle);
      rasterizeTiles(*t.token.frame, pv.triangles[p.piece], pv, p.tiles);
    }
    activity_.addWork();
  }
}

bool Stage2::readEntry(VolumeWork& volume, DelayStreamExtension& x,
                       const std::string& waiting_for) {
  x = DelayStreamExtension{};
  x.volume = &volume;
  ring_bytes_.resize(DelayStreamRegisters::kTriangleBytes);
  ControlPort::Request r{false, DelayStreamRegisters::kEntry, ring_bytes_.data(),
                         static_cast<std::uint32_t>(ring_bytes_.size())};
  r.attach(x);
  // The delay stream is this stage's input for H and H+DB: waiting for it is idling.
  control(*stream_port, r, UnitState::Idle, waiting_for);
  ring_bytes_.resize(x.length);
  return !x.volume_end;
}

void Stage2::readVolumeFromDelayStream(const Token& begin) {
  FrameWork& frame = *begin.frame;
  VolumeWork& v = *begin.volume;
  // The controller answers with the volume's entries once Stage 1 has classified all of
  // them, or at once when the ring is full (Stage 1 waiting for space).
  const std::string waiting_for = "the delay stream (volume " + std::to_string(v.prepared.id) + ")";
  DelayStreamExtension x;
  for (bool first = true; readEntry(v, x, waiting_for); first = false) {
    if (first) {
      unitCoverage().overflow_by_algorithm.sample(
          x.classified ? 0 : 1, algorithm_ == golden::Algorithm::Hierarchical ? 0 : 1);
    }
    if (first && !x.classified) {
      ++volumes_overflowed_;
      ++frame.volumes_overflowed;
    }
    frame.counters.delay_stream_bytes_read += x.entry.bytes;
    if (x.entry.kind != RingEntryKind::Triangle) continue;
    if (!isSentTriangle(v, x.entry.triangle, ring_bytes_.data(), ring_bytes_.size())) {
      SC_REPORT_ERROR(name(),
                      ("triangle " + std::to_string(x.entry.triangle) + " of volume " +
                       std::to_string(v.prepared.id) + " came back from the delay stream different")
                          .c_str());
    }
    hierarchicalTriangle(frame, v, x.entry, x.classified);
    syncIfNeeded();
  }
}

void Stage2::hierarchicalTriangle(FrameWork& frame, VolumeWork& v, const RingEntry& entry,
                                  bool classified) {
  if (!classified) pairs_before_classification_ += entry.visits.size();
  // Visits come grouped by set-up triangle, in order.
  for (std::size_t begin = 0; begin < entry.visits.size();) {
    const std::uint32_t piece = entry.visits[begin].piece;
    std::size_t end = begin;
    while (end < entry.visits.size() && entry.visits[end].piece == piece) ++end;
    selection_.clear();
    examinePairs(frame, v, entry, begin, end, classified);
    rasterizeSelected(frame, v.prepared.triangles[piece], v.prepared);
    begin = end;
  }
  activity_.addWork();
}

void Stage2::examinePairs(FrameWork& frame, const VolumeWork& v, const RingEntry& entry,
                          std::size_t begin, std::size_t end, bool classified) {
  // The piece's visits are in PSV order (Stage 1's): their lines load ahead.
  psv_line_.startRun();
  for (std::size_t i = begin; i < end; ++i) {
    psv_line_.plan(layout_.psvEntry(v.psv_buffer, entry.visits[i].tile));
  }
  // A clocked decider's time is the pairs' time; otherwise tiles_per_clock pairs a cycle.
  const bool paced = !decider_->clocked();
  LinePacedWork work(*this, params_.tiles_per_clock);
  for (std::size_t i = begin; i < end; ++i) {
    const std::uint64_t address = layout_.psvEntry(v.psv_buffer, entry.visits[i].tile);
    if (paced) work.item(psv_line_.lineOf(address));
    examinePair(frame, v.prepared, entry.visits[i], psv_line_.entry(address), classified,
                entry.triangle);
  }
  // Written back before anything can wait, so that Stage 1 never sees a stale entry.
  psv_line_.flush();
  if (paced) work.finish(end - begin);
  pairs_ += end - begin;
}

void Stage2::examinePair(FrameWork& frame, const golden::PreparedVolume& pv, const PairVisit& visit,
                         std::uint8_t* e, bool classified, std::uint32_t triangle) {
  golden::Counters& c = frame.counters;
  golden::HierarchicalStencil& hs = frame.hstencil;
  const std::int32_t tile = visit.tile;
  ++c.psv_reads;
  TileDecisionInputs in;
  in.first = (e[1] & layout_.firstBit(tile)) != 0;
  in.boundary = (e[1] & layout_.boundaryBit(tile)) != 0;
  in.psv_stencil = e[0];
  in.full_shadow = hs.full_shadow[tile] != 0;
  in.smin = hs.smin[tile];
  in.classified = classified;
  in.forced = forced_[tile] != 0;
  in.method = pv.method;
  in.relation = visit.relation;
  in.fault_full_shadow = in.first && in.smin <= golden::kStencilClear && fs_too_often_.fire();
  in.fault_skip = skipped_tile_.firesNext();
  const TileDecision d = decide(
      in, [&] { return placeOf(frame, pv.id, tile) + ", triangle " + std::to_string(triangle); });
  if (d.clear_first) {
    e[1] = static_cast<std::uint8_t>(e[1] & ~layout_.firstBit(tile));
    psv_line_.markChanged();
    ++c.psv_writes;
    unitCoverage().stage2_first.sample(d.fs_set_at_first ? 0 : 1);
    if (d.fs_set_at_first) {
      ++c.tiles_fs_skipped;
      ++fs_skipped_;
    }
  }
  hs.full_shadow[tile] = d.full_shadow;
  if (d.force && !forced_[tile]) {
    forced_[tile] = 1;
    forced_list_.push_back(tile);
  }
  // A shadow tile's Smin / Smax from the PSV stencil also replace the partial per-pixel
  // results of a tile rasterized before the classification was complete.
  if (d.uniform) assignUniform(frame, tile, {d.uniform_value, d.uniform_value});
  if (d.path == kStage2ZCulled) ++c.triangle_tiles_zcull;
  pathTaken(d.path, pv, tile, triangle);
  if (d.path != kStage2PerPixelBoundary && d.path != kStage2PerPixelUnclassified) return;
  skipped_tile_.pass();
  if (!d.per_pixel) return;
  frame.result.tiles.per_pixel[tile] = 1;
  if (visit.coverage != golden::RectCoverage::None) {
    selection_.select(tile % frame.grid.tilesX(), tile / frame.grid.tilesX(), d.counted);
  }
}

void Stage2::pathTaken(Stage2Path path, const golden::PreparedVolume& pv, std::int32_t tile,
                       std::uint32_t triangle) {
  unitCoverage().stage2_path.sample(path);
  if (trace_ && trace_->tracesTile(tile)) {
    trace_->record(mem::TracePair{localTime().to_seconds() * 1e9, name(), stage2PathName(path),
                                  pv.id, triangle});
  }
}

void Stage2::traceTiles(const golden::PreparedVolume& pv, const std::vector<std::int32_t>& tiles,
                        std::uint32_t triangle) const {
  if (!trace_ || !trace_->armed()) return;
  mem::TransactionTrace& trace = *trace_;
  for (std::int32_t tile : tiles) {
    if (trace.tracesTile(tile)) {
      trace.record(
          mem::TracePair{localTime().to_seconds() * 1e9, name(), "per_pixel", pv.id, triangle});
    }
  }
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
      assignUniform(frame, tile, encodeMinMax(e[0], e[0], [&] {
                      return placeOf(frame, t.volume->prepared.id, tile) + ", at its ESV";
                    }));
    }
  }
  psv_line_.flush();
  forced_list_.clear();
  std::uint32_t buffer = t.volume->psv_buffer;
  control(*pool_port, {true, PsvBufferPool::kReleaseRegister, &buffer, sizeof buffer},
          UnitState::Stalled, "the PSV pool");
}

std::vector<mem::Statistic> Stage2::statistics() const {
  std::vector<mem::Statistic> s = Unit::statistics();
  s.push_back({"pairs", "tiles", "(triangle, tile) pairs examined", static_cast<double>(pairs_)});
  s.push_back({"stencil_tiles_read", "tiles", "stencil tiles read for per-pixel work",
               static_cast<double>(tiles_read_)});
  s.push_back({"stencil_tiles_written", "tiles", "stencil tiles written back (changed)",
               static_cast<double>(tiles_written_)});
  s.push_back({"tiles_forwarded", "tiles",
               "tiles read ahead, then written back before their use: taken from Stage 2's copy",
               static_cast<double>(fetches_.forwarded())});
  s.push_back({"volumes_overflowed", "count",
               "volumes started before Stage 1 finished them (delay stream full)",
               static_cast<double>(volumes_overflowed_)});
  s.push_back({"pairs_before_classification", "tiles",
               "pairs processed as boundary because their volume was not yet classified",
               static_cast<double>(pairs_before_classification_)});
  return s;
}

void Stage2::closeFrame() {
  Unit::closeFrame();
  pairs_ = tiles_read_ = tiles_written_ = 0;
  volumes_overflowed_ = pairs_before_classification_ = 0;
  fetches_.closeFrame();
}

}  // namespace hsvsim::modules
