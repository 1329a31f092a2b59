#include "testbench/golden_command.h"

#include <cstdio>
#include <iostream>
#include <optional>
#include <stdexcept>

#include "golden/tile_grid.h"
#include "stimuli/stream_error.h"
#include "stimuli/stream_reader.h"
#include "stimuli/walkthrough.h"
#include "testbench/figure1.h"
#include "testbench/golden_run.h"
#include "testbench/image_writer.h"
#include "testbench/output_file.h"
#include "testbench/stats_writer.h"
#include "testbench/table_report.h"

namespace hsvsim::testbench {
namespace {

std::string frameDir(const std::string& out, std::uint32_t index) {
  char name[32];
  std::snprintf(name, sizeof name, "/frame_%04u", index);
  return out + name;
}

void writeFrameImages(const std::string& out, const golden::Frame& frame,
                      const golden::FrameContext& ctx,
                      const std::vector<golden::FrameResult>& results) {
  const std::string dir = frameDir(out, frame.index);
  makeDirectories(dir);
  writePfm(dir + "/depth.pfm", frame.width, frame.height, ctx.depth.data());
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
             composeFigure1(ctx.depth, *hierarchical));
  }
}

}  // namespace

bool parseFrameRange(const std::string& text, FrameRange& out) {
  const auto dots = text.find("..");
  auto parse = [](const std::string& s, std::uint32_t& v) {
    if (s.empty() || s.size() > 9 || s.find_first_not_of("0123456789") != std::string::npos) {
      return false;
    }
    v = static_cast<std::uint32_t>(std::stoul(s));
    return true;
  };
  bool ok;
  if (dots == std::string::npos) {
    ok = parse(text, out.first);
    out.last = out.first;
  } else {
    ok = parse(text.substr(0, dots), out.first) && parse(text.substr(dots + 2), out.last);
  }
  if (!ok || out.last < out.first) {
    std::cerr << "hsvsim: --frames '" << text << "' is not a range A..B with A <= B\n";
    return false;
  }
  return true;
}

int runGoldenCommand(const GoldenCommandOptions& o) {
  if (!golden::isSupportedTileSize(o.tile_size)) {
    std::cerr << "hsvsim: --tile-size " << o.tile_size << " is not one of 4, 8, 16, 32\n";
    return kExitUsage;
  }
  if (!(o.z_compression >= 0.0 && o.z_compression < 1.0)) {
    std::cerr << "hsvsim: --z-compression " << o.z_compression << " is outside [0, 1)\n";
    return kExitUsage;
  }
  // Without a stream or a scene: the built-in default scene.
  const std::string scene = o.scene.empty() ? std::string(kDefaultScene) : o.scene;
  const std::string source = o.stream.empty() ? "scene " + scene : o.stream;

  // The input is opened before the output directory is made, so that a bad
  // --scene or --stream leaves nothing behind.
  std::optional<stimuli::Walkthrough> walk;
  std::optional<stimuli::StreamReader> reader;
  FrameRange range{};
  try {
    if (o.stream.empty()) {
      walk.emplace(stimuli::resolveScene(scene));
      for (const std::string& w : walk->warnings()) std::cerr << "hsvsim: warning: " << w << "\n";
      range = FrameRange{0, walk->frameCount() - 1};
      if (o.has_frames) {
        if (o.frames.last >= walk->frameCount()) {
          std::cerr << "hsvsim: --frames " << o.frames.first << ".." << o.frames.last << ": scene "
                    << scene << " has frames 0.." << walk->frameCount() - 1 << "\n";
          return kExitUsage;
        }
        range = o.frames;
      }
    } else {
      reader.emplace(o.stream);
    }
  } catch (const stimuli::InputError& e) {
    std::cerr << "hsvsim: " << e.what() << "\n";
    return kExitUsage;
  }
  try {
    makeDirectories(o.out_dir);
  } catch (const std::exception& e) {
    std::cerr << "hsvsim: " << e.what() << "\n";
    return kExitOutput;
  }

  GoldenRunner runner(o.algorithms, o.tile_size, o.z_compression, source);
  const FrameSink sink = [&](const golden::Frame& f, const golden::FrameContext& ctx,
                             const std::vector<golden::FrameResult>& results) {
    if (o.images) writeFrameImages(o.out_dir, f, ctx, results);
  };
  try {
    if (walk) {
      for (std::uint32_t i = range.first; i <= range.last; ++i)
        runner.addFrame(walk->frame(i), sink);
    } else {
      golden::Frame f;
      while (reader->next(f)) runner.addFrame(f, sink);
    }
  } catch (const stimuli::InputError& e) {
    std::cerr << "hsvsim: " << e.what() << "\n";
    return kExitUsage;
  } catch (const std::runtime_error& e) {
    std::cerr << "hsvsim: " << e.what() << "\n";
    return kExitOutput;
  }
  if (runner.run().frame_indices.empty()) {
    std::cerr << "hsvsim: " << o.stream << ": the stream holds no frame\n";
    return kExitUsage;
  }

  const std::string report = formatTable1Report(runner.run());
  try {
    writeFileAtomically(o.out_dir + "/report.txt", report);
    writeFileAtomically(o.out_dir + "/report.csv", formatTable1Csv(runner.run()));
    writeFileAtomically(o.out_dir + "/stats.json", formatStatsJson(runner.run()));
  } catch (const std::runtime_error& e) {
    std::cerr << "hsvsim: " << e.what() << "\n";
    return kExitOutput;
  }
  std::cout << report;
  if (!runner.run().allMatch()) {
    for (const AlgorithmRun& a : runner.run().algorithms) {
      if (a.first_mismatch.empty()) continue;
      std::cerr << "hsvsim: " << golden::algorithmLabel(a.algorithm)
                << " differs from BF, first at " << a.first_mismatch << "\n";
    }
    return kExitMismatch;
  }
  return kExitOk;
}

}  // namespace hsvsim::testbench
