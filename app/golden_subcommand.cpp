#include "app/golden_subcommand.h"

#include "report/exit_code.h"

namespace hsvsim::app {

using report::kExitUsage;

GoldenSubcommand::GoldenSubcommand(CLI::App& app)
    : cmd_(app.add_subcommand("golden", "Run a stream or a scene through the golden model")),
      input_(*cmd_, o_.input) {
  cmd_->add_option("--algorithm", algorithms_, "bf, db, h, hdb or all")->delimiter(',');
  cmd_->add_option("--tile-size", o_.tile_size, "Tile size in pixels: 4, 8, 16 or 32");
  cmd_->add_option("--z-compression", o_.z_compression,
                   "Fraction of Z traffic saved by compression");
  cmd_->add_option("--depth-bounds-test", o_.depth_bounds_test,
                   "DB's depth-bounds test: tile or pixel (stage2.depth_bounds_test)");
  cmd_->add_option("--out", o_.out_dir, "Output directory");
  cmd_->add_flag(
      "--force", o_.force,
      "Replace the results of another command in --out (docs/cli.md, \"Output directories\")");
  cmd_->add_flag("--no-images", no_images_, "Write no per-frame images");
  cmd_->add_flag("--quiet", o_.quiet, "No progress on stderr");
}

int GoldenSubcommand::execute() {
  if (!parseAlgorithms(algorithms_, o_.algorithms)) return kExitUsage;
  o_.images = !no_images_;
  if (!input_.apply()) return kExitUsage;
  return report::runGoldenSession(o_);
}

}  // namespace hsvsim::app
