#include "modules/setup_unit.h"

#include <algorithm>

#include "golden/triangle_setup.h"
#include "modules/unit_coverage.h"

namespace hsvsim::modules {

SetupUnit::SetupUnit(const sc_core::sc_module_name& name, const config::PipelineConfig& config)
    : Unit(name, config, /*outstanding=*/1),  // setup moves no data through memory
      params_(config.setup) {
  SC_HAS_PROCESS(SetupUnit);
  SC_THREAD(run);
}

void SetupUnit::run() {
  for (;;) {
    Token t = receive(input);
    if (t.kind == TokenKind::FrameBegin) {
      t.frame->counters.sv_volumes = t.frame->frame->volumes.size();
    }
    if (t.kind != TokenKind::Volume) {
      send(output, t);
      continue;
    }
    FrameWork& frame = *t.frame;
    VolumeWork& v = *t.volume;
    const golden::TriangleSetup setup(frame.frame->width, frame.frame->height);
    v.prepared = golden::prepareVolume(*v.source, setup);
    frame.counters.sv_triangles += v.prepared.input_triangles;
    frame.counters.sv_triangles_setup += v.prepared.triangles.size();
    send(output, Token{TokenKind::VolumeBegin, t.frame, t.volume, 0});
    for (std::uint32_t i = 0; i < v.prepared.input_triangles; ++i) {
      const std::uint32_t pieces = v.prepared.piece_begin[i + 1] - v.prepared.piece_begin[i];
      cover(v.source->triangles[i], v.prepared, i, pieces);
      spend(std::uint64_t{params_.cycles_per_triangle} * std::max<std::uint32_t>(1, pieces));
      send(output, Token{TokenKind::Triangle, t.frame, t.volume, i});
      triangles_out_ += pieces;
    }
    triangles_in_ += v.prepared.input_triangles;
    activity_.addWork();
    send(output, Token{TokenKind::VolumeEnd, t.frame, t.volume, 0});
  }
}

void SetupUnit::cover(const golden::ClipTriangle& source, const golden::PreparedVolume& prepared,
                      std::uint32_t triangle, std::uint32_t pieces) {
  mem::Coverpoint& c = unitCoverage().setup;
  const auto any = [&](auto&& p) { return std::any_of(source.v.begin(), source.v.end(), p); };
  const bool near = any([](const glm::vec4& v) { return v.z < -v.w; });
  const bool infinity = any([](const glm::vec4& v) { return v.w == 0.0f; });
  if (near) c.sample(kSetupNearPlane);
  if (infinity) c.sample(kSetupAtInfinity);
  if (pieces == 0) c.sample(kSetupCulled);
  if (pieces > 1) c.sample(kSetupSplit);
  if (pieces == 1 && !near && !infinity) c.sample(kSetupUnclipped);
  for (std::uint32_t p = prepared.piece_begin[triangle]; p < prepared.piece_begin[triangle + 1];
       ++p) {
    if (prepared.triangles[p].has_open_edge) {
      c.sample(kSetupOpenEdge);
      break;
    }
  }
}

std::vector<mem::Statistic> SetupUnit::statistics() const {
  std::vector<mem::Statistic> s = Unit::statistics();
  s.push_back({"triangles_in", "count", "shadow-volume triangles received",
               static_cast<double>(triangles_in_)});
  s.push_back({"triangles_out", "count", "set-up triangles after clipping",
               static_cast<double>(triangles_out_)});
  return s;
}

void SetupUnit::closeFrame() {
  Unit::closeFrame();
  triangles_in_ = triangles_out_ = 0;
}

}  // namespace hsvsim::modules
