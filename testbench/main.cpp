// The hsvsim command line (DESIGN 4.1, docs/cli.md).

#include <iostream>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "golden/algorithm.h"
#include "stimuli/procedural_stream.h"
#include "stimuli/stream_writer.h"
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

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"hsvsim: hierarchical shadow volume hardware model (Aila & Akenine-Moller 2004)"};
  app.require_subcommand(0, 1);

  hsvsim::testbench::GoldenCommandOptions golden;
  std::vector<std::string> algorithm_keys{"all"};
  bool no_images = false;
  CLI::App* golden_cmd = app.add_subcommand("golden", "Run a stream through the golden model");
  golden_cmd->add_option("--stream", golden.stream,
                         "Stream file (.hsvs or .hsvb); default: built-in");
  golden_cmd->add_option("--algorithm", algorithm_keys, "bf, db, h, hdb or all")->delimiter(',');
  golden_cmd->add_option("--tile-size", golden.tile_size, "Tile size in pixels: 4, 8, 16 or 32");
  golden_cmd->add_option("--z-compression", golden.z_compression,
                         "Fraction of Z traffic saved by compression");
  golden_cmd->add_option("--out", golden.out_dir, "Output directory");
  golden_cmd->add_flag("--no-images", no_images, "Write no per-frame images");

  std::string stimuli_out;
  CLI::App* stimuli_cmd =
      app.add_subcommand("stimuli", "Write the built-in default stream to a file");
  stimuli_cmd->add_option("-o,--output", stimuli_out, "Output stream (.hsvs text, .hsvb binary)")
      ->required();

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);
    return code == 0 ? kExitOk : kExitUsage;
  }

  if (*stimuli_cmd) {
    try {
      hsvsim::stimuli::writeStream(stimuli_out, hsvsim::stimuli::makeDefaultStream());
    } catch (const std::exception& e) {
      std::cerr << "hsvsim: " << e.what() << "\n";
      return kExitOutput;
    }
    return kExitOk;
  }
  if (*golden_cmd) {
    if (!parseAlgorithms(algorithm_keys, golden.algorithms))
      return kExitUsage;
    golden.images = !no_images;
  }
  // With no subcommand: the default stream through every algorithm.
  return hsvsim::testbench::runGoldenCommand(golden);
}
