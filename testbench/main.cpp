// The hsvsim command line (docs/cli.md).

#include <algorithm>
#include <cstdlib>
#include <iostream>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>
#include <systemc>

#include "golden/algorithm.h"
#include "stimuli/gltf_model.h"
#include "stimuli/scene_description.h"
#include "stimuli/stream_writer.h"
#include "stimuli/walkthrough.h"
#include "testbench/config_command.h"
#include "testbench/golden_command.h"
#include "testbench/run_command.h"

namespace {

using hsvsim::testbench::kExitOk;
using hsvsim::testbench::kExitOutput;
using hsvsim::testbench::kExitUsage;

// Accepts bf, db, h, hdb or all, possibly repeated or comma-separated; each algorithm once,
// in the order first named.
bool parseAlgorithms(const std::vector<std::string>& keys,
                     std::vector<hsvsim::golden::Algorithm>& out) {
  out.clear();
  for (const std::string& k : keys) {
    if (k == "all") {
      for (const auto a : hsvsim::golden::kAllAlgorithms) {
        if (std::find(out.begin(), out.end(), a) == out.end()) out.push_back(a);
      }
      continue;
    }
    const auto a = hsvsim::golden::parseAlgorithm(k);
    if (!a) {
      std::cerr << "hsvsim: --algorithm '" << k << "' is not one of bf, db, h, hdb, all\n";
      return false;
    }
    if (std::find(out.begin(), out.end(), *a) == out.end()) out.push_back(*a);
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

// --scene, --stream and --frames together; false with a message otherwise.
bool checkInput(hsvsim::testbench::InputOptions& input, const std::string& frames) {
  if (!input.scene.empty() && !input.stream.empty()) {
    std::cerr << "hsvsim: --scene and --stream exclude each other\n";
    return false;
  }
  if (frames.empty()) return true;
  if (!input.stream.empty()) {
    std::cerr << "hsvsim: --frames applies to scenes, not to --stream\n";
    return false;
  }
  if (!hsvsim::testbench::parseFrameRange(frames, input.frames)) return false;
  input.has_frames = true;
  return true;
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

  hsvsim::testbench::RunCommandOptions run;
  std::vector<std::string> run_algorithm_keys{"all"};
  std::string run_frames;
  bool run_no_images = false;
  CLI::App* run_cmd = app.add_subcommand(
      "run", "Run a scene or a stream through the TLM model, checked against the golden model");
  run_cmd->add_option("--stream", run.input.stream, "Stream file (.hsvs or .hsvb)");
  run_cmd->add_option("--scene", run.input.scene,
                      "Scene file or built-in scene name (default: knights)");
  run_cmd->add_option("--frames", run_frames, "Frames A..B of the scene");
  std::string run_resolution;
  run_cmd->add_option("--resolution", run_resolution,
                      "The scene at WxH pixels instead of its own (e.g. 2048x1536)");
  run_cmd->add_option("--config", run.config_file, "Configuration file (JSON)");
  run_cmd->add_option("--set", run.settings, "Override a configuration key: key=value");
  run_cmd->add_option("--algorithm", run_algorithm_keys, "bf, db, h, hdb or all")->delimiter(',');
  run_cmd->add_option("--out", run.out_dir, "Output directory");
  run_cmd->add_flag("--no-images", run_no_images, "Write no images");
  run_cmd
      ->add_option("--images-frame", run.images_frame,
                   "Frame whose images are written (default: the middle one)")
      ->each([&](const std::string&) { run.has_images_frame = true; });
  run_cmd->add_flag("--quiet", run.quiet, "No progress on stderr");
  run_cmd->add_option("--vcd", run.vcd, "Write waveforms of the pipelines to this VCD file");
  run_cmd->add_option("--vcd-window", run.vcd_window,
                      "Bound the VCD to simulated times T0..T1 (e.g. 0..2ms)");
  std::string vcd_frames;
  run_cmd->add_option("--vcd-frames", vcd_frames, "Bound the VCD to frames A..B");
  run_cmd->add_option("--vcd-sample", run.vcd_sample,
                      "Sampling period of the VCD's values (default 10us)");

  hsvsim::testbench::RunCommandOptions check;
  check.check_only = true;
  std::vector<std::string> check_algorithm_keys{"all"};
  CLI::App* check_cmd =
      app.add_subcommand("check", "TLM model vs golden model; exit code 0 only when bit-exact");
  check_cmd->add_option("--stream", check.input.stream, "Stream file (.hsvs or .hsvb)")->required();
  check_cmd->add_option("--config", check.config_file, "Configuration file (JSON)");
  check_cmd->add_option("--set", check.settings, "Override a configuration key: key=value");
  check_cmd->add_option("--algorithm", check_algorithm_keys, "bf, db, h, hdb or all")
      ->delimiter(',');

  hsvsim::testbench::ConfigCommandOptions config;
  CLI::App* config_cmd = app.add_subcommand(
      "config", "Print the resolved configuration (--dump) or the parameter table (--list)");
  config_cmd->add_flag("--dump", config.dump, "The complete resolved configuration as JSON");
  config_cmd->add_flag("--list", config.list,
                       "Every parameter: key, default, unit, allowed values, description");
  config_cmd->add_flag("--markdown", config.markdown, "With --list: as a Markdown table");
  config_cmd->add_option("--config", config.config_file, "Configuration file (JSON)");
  config_cmd->add_option("--set", config.settings, "Override a configuration key: key=value");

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
  if (*config_cmd) return hsvsim::testbench::runConfigCommand(config);
  if (*golden_cmd) {
    if (!parseAlgorithms(algorithm_keys, golden.algorithms)) return kExitUsage;
    golden.images = !no_images;
    if (!checkInput(golden.input, golden_frames)) return kExitUsage;
    return hsvsim::testbench::runGoldenCommand(golden);
  }
  if (*check_cmd) {
    if (!parseAlgorithms(check_algorithm_keys, check.algorithms)) return kExitUsage;
    return hsvsim::testbench::runTlmCommand(check);
  }
  // `run`, and with no subcommand the default scene through every algorithm, with the
  // waves of its first frame.
  if (!*run_cmd) {
    run.vcd = "waves/hsvsim.vcd";
    run.has_vcd_frames = true;
    run.vcd_frames = {0, 0};
  }
  if (!vcd_frames.empty()) {
    if (!hsvsim::testbench::parseFrameRange(vcd_frames, run.vcd_frames)) return kExitUsage;
    run.has_vcd_frames = true;
  }
  if (!parseAlgorithms(run_algorithm_keys, run.algorithms)) return kExitUsage;
  run.images = !run_no_images;
  if (!checkInput(run.input, run_frames)) return kExitUsage;
  if (!run_resolution.empty()) {
    if (!run.input.stream.empty()) {
      std::cerr << "hsvsim: --resolution applies to scenes, not to --stream\n";
      return kExitUsage;
    }
    if (!hsvsim::testbench::parseResolution(run_resolution, run.input)) return kExitUsage;
  }
  return hsvsim::testbench::runTlmCommand(run);
}

}  // namespace

// stdout carries the report: SystemC must not print its banner there. Set before
// SystemC's main() runs.
const bool kSystemCQuiet = setenv("SYSTEMC_DISABLE_COPYRIGHT_MESSAGE", "1", 0) == 0;

// SystemC's own main() calls sc_main.
int sc_main(int argc, char** argv) {
  // Every expected failure is reported where it happens; this catches the unexpected.
  try {
    return runCommandLine(argc, argv);
  } catch (const std::exception& e) {
    std::cerr << "hsvsim: internal error: " << e.what() << "\n";
    return kExitOutput;
  }
}
