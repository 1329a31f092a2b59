#include "modules/stage1.h"

#include <algorithm>
#include <cstring>

#include "golden/tile_classifier.h"
#include "golden/tile_traversal.h"
#include "tlm/transaction_trace.h"

namespace hsvsim::modules {

Stage1::Stage1(const sc_core::sc_module_name& name, const config::PipelineConfig& config,
               const FrameLayout& layout, bool depth_bounds, PsvBufferPool& pool,
               mem::ArmedFault fault)
    : Unit(name, config, config.stage1.outstanding),
      stream_port("stream_port", config.pipeline.timing),
      pool_port("pool_port", config.pipeline.timing),
      params_(config.stage1),
      layout_(layout),
      depth_bounds_(depth_bounds),
      shared_(layout.sharedSample()),
      groups_(layout.grid()),
      psv_line_(psvLineRegister(config.stage1.prefetch_lines)),
      pool_(pool),
      clear_bits_(layout.clearBlocks(), 0),
      cleared_block_(layout.psvBlockBytes(), 0),
      instrumentation_line_(
          config.psvLineBytes(),
          [this](bool, std::uint64_t address, std::uint8_t* data, std::uint32_t length) {
            memory_port.peek(address, data, length);
          }),
      touched_(layout.grid().tileCount(), 0),
      lost_boundary_(fault, kStage1LosesBoundary),
      tile_size_column_(tileSizeColumn(layout.grid().tileSize())) {
  // Every entry of a cleared block: stencil clear, not boundary, `first` set.
  for (std::size_t i = 1; i < cleared_block_.size(); i += kPsvEntryBytes) {
    cleared_block_[i] = layout_.clearedFlags();
  }
  attachLineInterlock(psv_line_, pool_, PsvBufferPool::kStage1, stageWaits());
  SC_HAS_PROCESS(Stage1);
  SC_THREAD(run);
}

void Stage1::run() {
  for (;;) {
    const Token t = receive(input);
    switch (t.kind) {
      case TokenKind::FrameBegin: {
        DelayStreamExtension x;
        bytes_.assign(DelayStreamRegisters::kWordBytes, 0);
        std::memcpy(bytes_.data(), &t.frame->frame->index, DelayStreamRegisters::kWordBytes);
        writeToStream(DelayStreamRegisters::kFrameBegin, bytes_, x);
        if (shared_) groups_.setDepth(t.frame->tile_depth);
        send(markers, t);
        break;
      }
      case TokenKind::VolumeBegin:
        beginVolume(t);
        break;
      case TokenKind::Triangle:
        classifyTriangle(t);
        break;
      case TokenKind::VolumeEnd:
        endVolume(t);
        break;
      default:
        send(markers, t);
        break;
    }
  }
}

std::uint32_t Stage1::writeToStream(std::uint64_t address, std::vector<std::uint8_t>& bytes,
                                    DelayStreamExtension& x) {
  ControlPort::Request r{true, address, bytes.data(), static_cast<std::uint32_t>(bytes.size())};
  r.attach(x);
  control(stream_port, r, UnitState::Stalled, "space in the delay stream");
  return x.length;
}

void Stage1::beginVolume(const Token& t) {
  std::uint32_t buffer = 0;
  control(pool_port, {false, PsvBufferPool::kLockRegister, &buffer, sizeof buffer},
          UnitState::Stalled, "a free PSV buffer");
  t.volume->psv_buffer = buffer;
  volume_ = static_cast<int>(t.volume->prepared.id);
  send(markers, t);
  // The controller writes the render state into the ring when it changes.
  bytes_.assign(DelayStreamRegisters::kWordBytes, 0);
  bytes_[0] = static_cast<std::uint8_t>(t.volume->prepared.method);
  DelayStreamExtension x;
  x.volume = t.volume.get();
  t.frame->counters.delay_stream_bytes_written +=
      writeToStream(DelayStreamRegisters::kRenderState, bytes_, x);
}

void Stage1::clearBlocksAndPlanLines(std::uint32_t buffer, std::uint64_t buffer_address,
                                     golden::Counters& c) {
  for (const PendingPair& pair : pending_) {
    const std::int32_t block = layout_.clearBlockOf(pair.tile);
    if (clear_bits_[block]) continue;
    clear_bits_[block] = 1;
    cleared_blocks_.push_back(block);
    ++c.psv_clears;
    unitCoverage().stage1_clear_block.sample(0);
    psv_line_.writePast(layout_.psvBlock(buffer, block), cleared_block_.data(),
                        layout_.psvBlockBytes());
  }
  psv_line_.startRun();
  for (const std::uint64_t key : order_) psv_line_.plan(buffer_address + (key >> 32));
}

void Stage1::classifyTriangle(const Token& t) {
  FrameWork& frame = *t.frame;
  VolumeWork& v = *t.volume;
  const golden::PreparedVolume& pv = v.prepared;
  DelayStreamExtension x;
  x.volume = t.volume.get();
  RingEntry& entry = x.entry;
  entry.triangle = t.triangle;
  const std::uint64_t buffer = layout_.psvBuffer(v.psv_buffer);
  LinePacedWork work(*this, params_.tiles_per_clock);
  std::uint64_t pairs = 0;
  for (std::uint32_t piece = pv.piece_begin[t.triangle]; piece < pv.piece_begin[t.triangle + 1];
       ++piece) {
    pairs += collectPairs(frame, pv, pv.triangles[piece]);
    clearBlocksAndPlanLines(v.psv_buffer, buffer, frame.counters);
    entry.visits.reserve(entry.visits.size() + pending_.size());
    work.startRun();
    for (const std::uint64_t key : order_) {
      const std::uint64_t address = buffer + (key >> 32);
      work.item(psv_line_.lineOf(address));
      classifyPair(frame, v, piece, pending_[key & 0xFFFFFFFFu], address, entry);
    }
  }
  psv_line_.flush();
  frame.counters.triangle_tiles_visited += pairs;
  pairs_ += pairs;
  work.finish(pairs);
  // The triangle's positions; the controller compresses them into the ring.
  const golden::ClipTriangle& source = v.source->triangles[t.triangle];
  bytes_.resize(sizeof source.v);
  std::memcpy(bytes_.data(), source.v.data(), sizeof source.v);
  activity_.addWork();
  frame.counters.delay_stream_bytes_written +=
      writeToStream(DelayStreamRegisters::kEntry, bytes_, x);
}

std::uint64_t Stage1::collectPairs(FrameWork& frame, const golden::PreparedVolume& pv,
                                   const golden::RasterTriangle& tri) {
  const float* zmin = frame.tile_depth.zmin.data();
  const float* zmax = frame.tile_depth.zmax.data();
  // The low-resolution rasterizer walks the triangle's tiles in the PSV layout's order, so
  // that the pairs of one PSV line follow each other: the traversal's tiles (row spans) are
  // collected, with their depth relation, and sorted by entry address.
  pending_.clear();
  order_.clear();
  std::uint64_t pairs = 0, rejected_early = 0;
  auto collect = [&](const golden::TouchedTile& touched) {
    const std::int32_t tile = touched.index;
    ++pairs;
    const bool rejected =
        depth_bounds_ && golden::outsideDepthBounds(pv.bounds, zmin[tile], zmax[tile]);
    if (depth_bounds_) unitCoverage().stage1_depth_bounds.sample(rejected ? 1 : 0);
    // With a shared sample, the group's first tile counts at the shared corner for all
    // four, whether or not its own pair is rejected by the depth bounds.
    if (rejected && !(shared_ && layout_.groupPosition(tile) == 0)) {
      ++rejected_early;
      return;
    }
    // Sorted below as keys: the entry's offset in its buffer, then the pair's index, which
    // is the tile order (the traversal runs row by row), for the tiles of a 2x2 group that
    // share an entry with the shared sample.
    order_.push_back(std::uint64_t{layout_.psvEntryOffset(tile)} << 32 | pending_.size());
    pending_.push_back(
        {tile, touched.rect, touched.coverage,
         rejected ? golden::DepthRelation::Straddles : touched.classify(zmin[tile], zmax[tile]),
         rejected});
  };
  if (shared_) {
    golden::forEachTouchedTile<golden::TileRect::GrownToGroupCorner>(frame.grid, tri, collect);
  } else {
    golden::forEachTouchedTile(frame.grid, tri, collect);
  }
  frame.counters.triangle_tiles_bounds_rejected += rejected_early;
  std::sort(order_.begin(), order_.end());
  return pairs;
}

void Stage1::classifyPair(FrameWork& frame, const VolumeWork& v, std::uint32_t piece,
                          const PendingPair& pair, std::uint64_t entry_address, RingEntry& entry) {
  const golden::PreparedVolume& pv = v.prepared;
  const golden::RasterTriangle& tri = pv.triangles[piece];
  golden::Counters& c = frame.counters;
  const std::int32_t tile = pair.tile;
  if (!pair.rejected && !touched_[tile]) {
    touched_[tile] = 1;
    touched_list_.push_back(tile);
  }
  std::uint8_t* e = psv_line_.entry(entry_address);
  const auto addSample = [&] {
    e[0] = static_cast<std::uint8_t>(e[0] + golden::sampleDelta(tri, pv.method));
  };
  bool changed = false, boundary = false, inside = false;
  if (shared_) {
    const std::int32_t group = groups_.groupOf(tile);
    const golden::SharedCorner corner = golden::testSharedCorner(tri, pv.method, groups_, group);
    if (corner.counted && layout_.groupPosition(tile) == 0) {
      addSample();
      changed = true;
    }
    boundary = golden::sharedSampleBoundary(tri, pair.rect, pv.method, pair.relation,
                                            groups_.complete(group), corner);
    inside = corner.covered;
    coverSharedSample(groups_.complete(group), corner);
  } else {
    const golden::Stage1Outcome outcome =
        golden::stage1Outcome(tri, pair.rect, pv.method, pair.relation);
    boundary = outcome == golden::Stage1Outcome::Boundary;
    inside = outcome == golden::Stage1Outcome::Sample;
    if (inside) {
      addSample();
      changed = true;
    }
  }
  if (pair.rejected) {
    // Only the shared corner's count reaches here (collectPairs): the pair itself is not
    // classified.
    ++c.triangle_tiles_bounds_rejected;
    if (changed) psv_line_.markChanged();
    return;
  }
  ++c.psv_reads;
  entry.visits.push_back({piece, tile, pair.coverage, pair.relation});
  const Stage1Case stage1_case =
      boundary ? kStage1Boundary
               : nonBoundaryCase(pair.relation == golden::countedRelation(pv.method), inside,
                                 tri.front_facing);
  coverCase(stage1_case, pv.method);
  const bool lost = boundary && lost_boundary_.fire();
  if (trace_ && trace_->tracesTile(tile)) {
    trace_->record(mem::TracePair{
        localTime().to_seconds() * 1e9, name(),
        lost ? std::string(stage1CaseName(stage1_case)) + " (lost: stage1-loses-boundary)"
             : std::string(stage1CaseName(stage1_case)),
        pv.id, entry.triangle});
  }
  if (lost) boundary = false;
  const std::uint8_t bit = layout_.boundaryBit(tile);
  if (boundary && !(e[1] & bit)) {
    e[1] = static_cast<std::uint8_t>(e[1] | bit);
    changed = true;
  }
  if (changed) {
    psv_line_.markChanged();
    ++c.psv_writes;
  }
}

void Stage1::coverCase(Stage1Case c, golden::StencilMethod method) const {
  const UnitCoverage& u = unitCoverage();
  u.stage1_case.sample(c);
  u.stage1_case_by_tile_size.sample(c, tile_size_column_);
  u.stage1_case_by_method.sample(c, method == golden::StencilMethod::ZFail ? 0 : 1);
}

void Stage1::coverSharedSample(bool complete, const golden::SharedCorner& corner) {
  mem::Coverpoint& c = unitCoverage().stage1_shared_sample;
  c.sample(complete ? 0 : 1);
  if (corner.covered) c.sample(corner.counted ? 2 : 3);
}

void Stage1::endVolume(const Token& t) {
  FrameWork& frame = *t.frame;
  golden::Counters& c = frame.counters;
  // The outcome of each touched tile, for the counters and Figure 1 (instrumentation,
  // read without time).
  for (std::int32_t tile : touched_list_) {
    const std::uint8_t* e =
        instrumentation_line_.entry(layout_.psvEntry(t.volume->psv_buffer, tile));
    switch (golden::recordVolumeTileClass(tile, (e[1] & layout_.boundaryBit(tile)) != 0, e[0], c,
                                          frame.result.tiles)) {
      case golden::VolumeTileClass::Boundary:
        ++tiles_boundary_;
        break;
      case golden::VolumeTileClass::Shadow:
        ++tiles_shadow_;
        break;
      case golden::VolumeTileClass::Lit:
        ++tiles_lit_;
        break;
    }
    touched_[tile] = 0;
  }
  touched_list_.clear();
  instrumentation_line_.flush();
  for (std::int32_t block : cleared_blocks_) clear_bits_[block] = 0;
  cleared_blocks_.clear();
  DelayStreamExtension x;
  x.volume = t.volume.get();
  bytes_.resize(sizeof t.volume->prepared.id);
  std::memcpy(bytes_.data(), &t.volume->prepared.id, bytes_.size());
  writeToStream(DelayStreamRegisters::kClassified, bytes_, x);
  volume_ = -1;
  send(markers, t);
}

std::vector<mem::Statistic> Stage1::statistics() const {
  std::vector<mem::Statistic> s = Unit::statistics();
  s.push_back({"pairs", "tiles", "(triangle, tile) pairs the low-resolution rasterizer visited",
               static_cast<double>(pairs_)});
  return s;
}

void Stage1::closeFrame() {
  Unit::closeFrame();
  pairs_ = 0;
}

}  // namespace hsvsim::modules
