#include "testbench/frame_source.h"

#include <iostream>

#include "config/input_error.h"

namespace hsvsim::testbench {
namespace {

// An unsigned decimal of 1 to max_digits digits, nothing else.
bool parseDecimal(const std::string& s, std::size_t max_digits, std::uint32_t& v) {
  if (s.empty() || s.size() > max_digits ||
      s.find_first_not_of("0123456789") != std::string::npos) {
    return false;
  }
  v = static_cast<std::uint32_t>(std::stoul(s));
  return true;
}

}  // namespace

std::optional<FrameRange> readFrameRange(const std::string& text) {
  FrameRange r;
  const auto dots = text.find("..");
  bool ok;
  if (dots == std::string::npos) {
    ok = parseDecimal(text, 9, r.first);
    r.last = r.first;
  } else {
    ok = parseDecimal(text.substr(0, dots), 9, r.first) &&
         parseDecimal(text.substr(dots + 2), 9, r.last);
  }
  if (!ok || r.last < r.first) return std::nullopt;
  return r;
}

std::optional<std::pair<std::uint32_t, std::uint32_t>> readResolution(const std::string& text) {
  const auto x = text.find('x');
  auto parse = [](const std::string& s, std::uint32_t& v) {
    return parseDecimal(s, 5, v) && v >= 1 && v <= golden::kMaxFrameDimension;
  };
  std::uint32_t w = 0, h = 0;
  if (x == std::string::npos || !parse(text.substr(0, x), w) || !parse(text.substr(x + 1), h)) {
    return std::nullopt;
  }
  return std::make_pair(w, h);
}

bool parseFrameRange(const std::string& text, FrameRange& out) {
  const auto r = readFrameRange(text);
  if (!r) {
    std::cerr << "hsvsim: --frames '" << text << "' is not a range A..B with A <= B\n";
    return false;
  }
  out = *r;
  return true;
}

bool parseResolution(const std::string& text, InputOptions& options) {
  const auto r = readResolution(text);
  if (!r) {
    std::cerr << "hsvsim: --resolution '" << text << "' is not WxH with each in 1..16384\n";
    options.width = options.height = 0;
    return false;
  }
  options.width = r->first;
  options.height = r->second;
  return true;
}

FrameSource::FrameSource(const InputOptions& o) {
  if (!o.stream.empty()) {
    description_ = o.stream;
    reader_.emplace(o.stream);
    return;
  }
  const std::string scene = o.scene.empty() ? std::string(kDefaultScene) : o.scene;
  description_ = "scene " + scene;
  stimuli::SceneDescription description = stimuli::resolveScene(scene);
  if (o.width > 0) {
    description.width = o.width;
    description.height = o.height;
  }
  if (o.volume_order) description.order.volumes = *o.volume_order;
  if (o.triangle_order) description.order.triangles = *o.triangle_order;
  walk_.emplace(std::move(description));
  for (const std::string& w : walk_->warnings()) std::cerr << "hsvsim: warning: " << w << "\n";
  next_index_ = 0;
  last_index_ = walk_->frameCount() - 1;
  if (o.has_frames) {
    if (o.frames.last >= walk_->frameCount()) {
      throw config::InputError("--frames " + std::to_string(o.frames.first) + ".." +
                               std::to_string(o.frames.last) + ": scene " + scene +
                               " has frames 0.." + std::to_string(walk_->frameCount() - 1));
    }
    next_index_ = o.frames.first;
    last_index_ = o.frames.last;
  }
  first_index_ = next_index_;
}

std::optional<std::uint32_t> FrameSource::frameCount() const {
  if (reader_) return std::nullopt;
  return last_index_ - first_index_ + 1;
}

bool FrameSource::next(golden::Frame& frame) {
  if (reader_) return reader_->next(frame);
  if (next_index_ > last_index_) return false;
  frame = walk_->frame(next_index_++);
  return true;
}

}  // namespace hsvsim::testbench
