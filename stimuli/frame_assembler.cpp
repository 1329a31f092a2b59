#include "stimuli/frame_assembler.h"

#include <cmath>

#include "stimuli/stream_error.h"

namespace hsvsim::stimuli {
namespace {

[[noreturn]] void fail(const std::string& where, const std::string& what) {
  throw StreamError(where + ": " + what);
}

golden::ClipTriangle triangleOf(const StreamRecord& r) {
  golden::ClipTriangle t;
  for (int v = 0; v < 3; ++v) {
    t.v[v] = {r.floats[4 * v], r.floats[4 * v + 1], r.floats[4 * v + 2], r.floats[4 * v + 3]};
  }
  return t;
}

void checkCoordinates(const StreamRecord& r, int count, const std::string& where) {
  for (int i = 0; i < count; ++i) {
    if (!std::isfinite(r.floats[i])) fail(where, "value is NaN or infinite");
    if (!isStorableCoordinate(r.floats[i])) fail(where, "coordinate magnitude above 1e18");
  }
}

const char* recordName(RecordKind k) {
  switch (k) {
    case RecordKind::Frame:
      return "frame";
    case RecordKind::Camera:
      return "camera";
    case RecordKind::Light:
      return "light";
    case RecordKind::Occluder:
      return "occluder";
    case RecordKind::BeginVolume:
      return "bsv";
    case RecordKind::VolumeTriangle:
      return "sv";
    case RecordKind::EndVolume:
      return "esv";
    case RecordKind::EndFrame:
      return "end_frame";
  }
  return "?";
}

}  // namespace

std::optional<golden::Frame> FrameAssembler::add(const StreamRecord& r, const std::string& where) {
  const std::string name = recordName(r.kind);
  if (state_ == State::BetweenFrames && r.kind != RecordKind::Frame) {
    fail(where, "'" + name + "' outside a frame (expected 'frame')");
  }
  if (state_ == State::InVolume && r.kind != RecordKind::VolumeTriangle &&
      r.kind != RecordKind::EndVolume) {
    fail(where,
         "'" + name + "' inside the volume opened at " + volume_where_ +
             (r.kind == RecordKind::BeginVolume ? " (volumes do not nest)" : " (missing 'esv')"));
  }
  switch (r.kind) {
    case RecordKind::Frame: {
      if (state_ != State::BetweenFrames) {
        fail(where,
             "'frame' inside the frame opened at " + frame_where_ + " (missing 'end_frame')");
      }
      const std::uint64_t w = r.ints[1], h = r.ints[2];
      if (w == 0 || h == 0 || w > golden::kMaxFrameDimension || h > golden::kMaxFrameDimension) {
        fail(where, "frame size " + std::to_string(w) + "x" + std::to_string(h) + " outside 1.." +
                        std::to_string(golden::kMaxFrameDimension));
      }
      if (r.ints[0] > UINT32_MAX) fail(where, "frame index above 2^32-1");
      frame_ = golden::Frame{};
      frame_.index = static_cast<std::uint32_t>(r.ints[0]);
      frame_.width = static_cast<std::uint32_t>(w);
      frame_.height = static_cast<std::uint32_t>(h);
      has_camera_ = has_light_ = false;
      frame_where_ = where;
      state_ = State::InFrame;
      return std::nullopt;
    }
    case RecordKind::Camera:
      if (has_camera_) fail(where, "second 'camera' in the frame");
      if (!frame_.volumes.empty()) fail(where, "'camera' after the first 'bsv'");
      checkCoordinates(r, 16, where);
      for (int i = 0; i < 16; ++i) frame_.view_projection[i / 4][i % 4] = r.floats[i];
      has_camera_ = true;
      return std::nullopt;
    case RecordKind::Light:
      if (has_light_) fail(where, "second 'light' in the frame");
      if (!frame_.volumes.empty()) fail(where, "'light' after the first 'bsv'");
      checkCoordinates(r, 4, where);
      frame_.light = {r.floats[0], r.floats[1], r.floats[2], r.floats[3]};
      has_light_ = true;
      return std::nullopt;
    case RecordKind::Occluder:
      if (!frame_.volumes.empty()) fail(where, "'occluder' after the first 'bsv'");
      checkCoordinates(r, 12, where);
      frame_.occluders.push_back(triangleOf(r));
      return std::nullopt;
    case RecordKind::BeginVolume: {
      if (r.ints[0] > UINT32_MAX) fail(where, "volume id above 2^32-1");
      golden::ShadowVolume v;
      v.id = static_cast<std::uint32_t>(r.ints[0]);
      v.method = r.method;
      if (r.has_bounds) {
        checkCoordinates(r, 2, where);
        if (!(r.floats[0] <= r.floats[1])) fail(where, "depth bounds with zmin > zmax");
        v.bounds = golden::DepthBounds{r.floats[0], r.floats[1]};
      }
      frame_.volumes.push_back(std::move(v));
      volume_where_ = where;
      state_ = State::InVolume;
      return std::nullopt;
    }
    case RecordKind::VolumeTriangle:
      if (state_ != State::InVolume) fail(where, "'sv' outside 'bsv' ... 'esv'");
      checkCoordinates(r, 12, where);
      frame_.volumes.back().triangles.push_back(triangleOf(r));
      return std::nullopt;
    case RecordKind::EndVolume:
      if (state_ != State::InVolume) fail(where, "'esv' without 'bsv'");
      state_ = State::InFrame;
      return std::nullopt;
    case RecordKind::EndFrame:
      state_ = State::BetweenFrames;
      return std::move(frame_);
  }
  fail(where, "unknown record");
}

void FrameAssembler::finish(const std::string& where) const {
  if (state_ == State::InVolume) {
    fail(where, "end of input inside the volume opened at " + volume_where_ + " (missing 'esv')");
  }
  if (state_ == State::InFrame) {
    fail(where,
         "end of input inside the frame opened at " + frame_where_ + " (missing 'end_frame')");
  }
}

}  // namespace hsvsim::stimuli
