#include "app/common_options.h"

#include <algorithm>
#include <iostream>

#include "modules/fault_catalog.h"

namespace hsvsim::app {

bool parseAlgorithms(const std::vector<std::string>& keys, std::vector<golden::Algorithm>& out) {
  out.clear();
  for (const std::string& k : keys) {
    if (k == "all") {
      for (const auto a : golden::kAllAlgorithms) {
        if (std::find(out.begin(), out.end(), a) == out.end()) out.push_back(a);
      }
      continue;
    }
    const auto a = golden::parseAlgorithm(k);
    if (!a) {
      std::cerr << "hsvsim: --algorithm '" << k << "' is not one of bf, db, h, hdb, all\n";
      return false;
    }
    if (std::find(out.begin(), out.end(), *a) == out.end()) out.push_back(*a);
  }
  return true;
}

InputArguments::InputArguments(CLI::App& cmd, testbench::InputOptions& input) : input_(input) {
  cmd.add_option("--stream", input.stream, "Stream file (.hsvs or .hsvb)");
  cmd.add_option("--scene", input.scene, "Scene file or built-in scene name (default: knights)");
  frames_option_ = cmd.add_option("--frames", frames_, "Frames A..B of the scene");
  resolution_option_ = cmd.add_option(
      "--resolution", resolution_, "The scene at WxH pixels instead of its own (e.g. 2048x1536)");
  volume_order_option_ =
      cmd.add_option("--volume-order", volume_order_,
                     "The scene's volumes in this order: as_built, front_to_back, back_to_front, "
                     "largest_first or random");
  triangle_order_option_ = cmd.add_option(
      "--triangle-order", triangle_order_,
      "The triangles of each volume in this order: as_built, silhouette_loop or morton");
}

bool InputArguments::apply() {
  if (!input_.scene.empty() && !input_.stream.empty()) {
    std::cerr << "hsvsim: --scene and --stream exclude each other\n";
    return false;
  }
  // An option given with an empty value is checked like any other value, and refused.
  for (const CLI::Option* option :
       {frames_option_, resolution_option_, volume_order_option_, triangle_order_option_}) {
    if (option->count() > 0 && !input_.stream.empty()) {
      std::cerr << "hsvsim: " << option->get_name() << " applies to scenes, not to --stream\n";
      return false;
    }
  }
  if (frames_option_->count() > 0) {
    if (!testbench::parseFrameRange(frames_, input_.frames)) return false;
    input_.has_frames = true;
  }
  if (resolution_option_->count() > 0 && !testbench::parseResolution(resolution_, input_)) {
    return false;
  }
  if (volume_order_option_->count() > 0) {
    input_.volume_order = stimuli::parseVolumeOrder(volume_order_);
    if (!input_.volume_order) {
      std::cerr << "hsvsim: --volume-order " << volume_order_ << ": expected "
                << stimuli::kVolumeOrderNames << "\n";
      return false;
    }
  }
  if (triangle_order_option_->count() > 0) {
    input_.triangle_order = stimuli::parseTriangleOrder(triangle_order_);
    if (!input_.triangle_order) {
      std::cerr << "hsvsim: --triangle-order " << triangle_order_ << ": expected "
                << stimuli::kTriangleOrderNames << "\n";
      return false;
    }
  }
  return true;
}

void addInjectOption(CLI::App& cmd, std::string& inject) {
  cmd.add_option(
      "--inject", inject,
      "Arm a deliberate model bug (docs/verification.md) or RTL mutation (docs/rtl.md): " +
          modules::faultNames());
}

void addTraceOptions(CLI::App& cmd, report::TlmSessionOptions& o) {
  cmd.add_option("--trace-tile", o.trace_tile,
                 "Trace every transaction and pair behind tile X,Y (CSV)");
  cmd.add_option("--trace-address", o.trace_address,
                 "Trace every transaction touching bytes A..B (decimal or 0x hex)");
  cmd.add_option("--trace-csv", o.trace_csv, "Where the trace goes (run: <out>/trace.csv)");
}

}  // namespace hsvsim::app
