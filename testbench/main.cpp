// The hsvsim command line (DESIGN 4.1, docs/cli.md).

#include <iostream>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "golden/algorithm.h"
#include "stimuli/gltf_model.h"
#include "stimuli/scene_description.h"
#include "stimuli/stream_writer.h"
#include "stimuli/walkthrough.h"
#include "testbench/golden_command.h"

namespace {

using hsvsim::testbench::kExitOk;
using hsvsim::testbench::kExitOutput;
using hsvsim::testbench::kExitUsage;

// Accepts bf, db, h, hdb or all, possibly repeated or comma-separated.
bool parseAlgorithms(const std::vector<std::string>& keys,
                     std::vector<hsvsim::golden::Algorithm>& out) {
  out.clear();
  for (const std::string& k : keys) {
    if (k == "all") {
      out.assign(hsvsim::golden::kAllAlgorithms.begin(), hsvsim::golden::kAllAlgorithms.end());
      continue;
    }
    const auto a = hsvsim::golden::parseAlgorithm(k);
    if (!a) {
      std::cerr << "hsvsim: --algorithm '" << k << "' is not one of bf, db, h, hdb, all\n";
      return false;
    }
    out.push_back(*a);
  }
  return true;
}

// `hsvsim stimuli`: a scene's frames (the default scene's without --scene) to a stream file.
int writeStimuli(const std::string& scene_arg, const std::string& frames, const std::string& out) {
  const std::string scene = scene_arg.empty() ? hsvsim::testbench::kDefaultScene : scene_arg;
  try {
    const hsvsim::stimuli::Walkthrough walk(hsvsim::stimuli::resolveScene(scene));
    for (const std::string& w : walk.warnings()) std::cerr << "hsvsim: warning: " << w << "\n";
    hsvsim::testbench::FrameRange range{0, walk.frameCount() - 1};
    if (!frames.empty()) {
      if (!hsvsim::testbench::parseFrameRange(frames, range)) return kExitUsage;
      if (range.last >= walk.frameCount()) {
        std::cerr << "hsvsim: --frames " << frames << ": scene " << scene << " has frames 0.."
                  << walk.frameCount() - 1 << "\n";
        return kExitUsage;
      }
    }
    // Only now, with every argument checked, is the output opened.
    hsvsim::stimuli::StreamWriter writer(out, hsvsim::stimuli::encodingForPath(out));
    // One line per frame on stdout: what the stream holds.
    for (std::uint32_t i = range.first; i <= range.last; ++i) {
      const hsvsim::golden::Frame f = walk.frame(i);
      std::size_t sv = 0, zfail = 0;
      for (const auto& v : f.volumes) {
        sv += v.triangles.size();
        zfail += v.method == hsvsim::golden::StencilMethod::ZFail ? 1 : 0;
      }
      std::cout << "frame " << i << ": " << f.occluders.size() << " occluder triangles, " << sv
                << " shadow-volume triangles in " << f.volumes.size() << " volumes (" << zfail
                << " Z-fail, " << f.volumes.size() - zfail << " Z-pass)\n";
      writer.write(f);
    }
    writer.commit();
  } catch (const hsvsim::stimuli::InputError& e) {
    std::cerr << "hsvsim: " << e.what() << "\n";
    return kExitUsage;
  } catch (const std::exception& e) {
    std::cerr << "hsvsim: " << e.what() << "\n";
    return kExitOutput;
  }
  return kExitOk;
}

int runCommandLine(int argc, char** argv) {
  CLI::App app{"hsvsim: hierarchical shadow volume hardware model (Aila & Akenine-Moller 2004)"};
  app.require_subcommand(0, 1);

  hsvsim::testbench::GoldenCommandOptions golden;
  std::vector<std::string> algorithm_keys{"all"};
  std::string golden_frames;
  bool no_images = false;
  CLI::App* golden_cmd =
      app.add_subcommand("golden", "Run a stream or a scene through the golden model");
  golden_cmd->add_option("--stream", golden.input.stream, "Stream file (.hsvs or .hsvb)");
  golden_cmd->add_option("--scene", golden.input.scene,
                         "Scene file or built-in scene name (default: knights)");
  golden_cmd->add_option("--frames", golden_frames, "Frames A..B of the scene");
  golden_cmd->add_option("--algorithm", algorithm_keys, "bf, db, h, hdb or all")->delimiter(',');
  golden_cmd->add_option("--tile-size", golden.tile_size, "Tile size in pixels: 4, 8, 16 or 32");
  golden_cmd->add_option("--z-compression", golden.z_compression,
                         "Fraction of Z traffic saved by compression");
  golden_cmd->add_option("--out", golden.out_dir, "Output directory");
  golden_cmd->add_flag("--no-images", no_images, "Write no per-frame images");

  std::string stimuli_out, stimuli_scene, stimuli_frames;
  CLI::App* stimuli_cmd = app.add_subcommand("stimuli", "Write a scene's frames as a stream file");
  stimuli_cmd->add_option("-o,--output", stimuli_out, "Output stream (.hsvs text, .hsvb binary)")
      ->required();
  stimuli_cmd->add_option("--scene", stimuli_scene,
                          "Scene file or built-in scene name (default: knights)");
  stimuli_cmd->add_option("--frames", stimuli_frames, "Frames A..B of the scene");

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);
    return code == 0 ? kExitOk : kExitUsage;
  }

  if (*stimuli_cmd) return writeStimuli(stimuli_scene, stimuli_frames, stimuli_out);
  if (*golden_cmd) {
    if (!parseAlgorithms(algorithm_keys, golden.algorithms)) return kExitUsage;
    golden.images = !no_images;
    if (!golden.input.scene.empty() && !golden.input.stream.empty()) {
      std::cerr << "hsvsim: --scene and --stream exclude each other\n";
      return kExitUsage;
    }
    if (!golden_frames.empty()) {
      if (!golden.input.stream.empty()) {
        std::cerr << "hsvsim: --frames applies to scenes, not to --stream\n";
        return kExitUsage;
      }
      if (!hsvsim::testbench::parseFrameRange(golden_frames, golden.input.frames)) {
        return kExitUsage;
      }
      golden.input.has_frames = true;
    }
  }
  // With no subcommand: the default scene through every algorithm.
  return hsvsim::testbench::runGoldenCommand(golden);
}

}  // namespace

int main(int argc, char** argv) {
  // Every expected failure is reported where it happens; this catches the unexpected.
  try {
    return runCommandLine(argc, argv);
  } catch (const std::exception& e) {
    std::cerr << "hsvsim: internal error: " << e.what() << "\n";
    return kExitOutput;
  }
}
