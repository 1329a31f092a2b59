#include "report/frame_images.h"

#include <cstdio>

#include "report/figure1.h"
#include "report/image_writer.h"
#include "stimuli/output_file.h"

namespace hsvsim::report {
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
  stimuli::makeDirectories(dir);
  writePfm(dir + "/depth.pfm", frame.width, frame.height, depth.data());
  const golden::FrameResult* hierarchical = nullptr;
  for (const auto& r : results) {
    const std::string alg_dir = dir + "/" + std::string(golden::algorithmKey(r.options.algorithm));
    stimuli::makeDirectories(alg_dir);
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

}  // namespace hsvsim::report
