#include "testbench/frame_images.h"

#include <cstdio>

#include "testbench/figure1.h"
#include "testbench/image_writer.h"
#include "testbench/output_file.h"

namespace hsvsim::testbench {
namespace {

std::string frameDir(const std::string& out, std::uint32_t index) {
  char name[32];
  std::snprintf(name, sizeof name, "/frame_%04u", index);
  return out + name;
}

}  // namespace

void writeFrameImages(const std::string& out, const golden::Frame& frame,
                      const golden::DepthBuffer& depth,
                      const std::vector<golden::FrameResult>& results) {
  const std::string dir = frameDir(out, frame.index);
  makeDirectories(dir);
  writePfm(dir + "/depth.pfm", frame.width, frame.height, depth.data());
  const golden::FrameResult* hierarchical = nullptr;
  for (const auto& r : results) {
    const std::string alg_dir = dir + "/" + std::string(golden::algorithmKey(r.options.algorithm));
    makeDirectories(alg_dir);
    writePgm(alg_dir + "/stencil.pgm", r.width, r.height, r.stencil.value);
    std::vector<std::uint8_t> mask(r.shadow_mask.size());
    for (std::size_t i = 0; i < mask.size(); ++i) mask[i] = r.shadow_mask[i] ? 255 : 0;
    writePgm(alg_dir + "/shadow.pgm", r.width, r.height, mask);
    if (!hierarchical && golden::isHierarchical(r.options.algorithm)) hierarchical = &r;
  }
  if (hierarchical) {
    writePng(dir + "/figure1.png", 4 * frame.width, frame.height,
             composeFigure1(depth, *hierarchical));
  }
}

}  // namespace hsvsim::testbench
