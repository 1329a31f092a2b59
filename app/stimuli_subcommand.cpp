#include "app/stimuli_subcommand.h"

#include <iostream>

#include "config/input_error.h"
#include "report/exit_code.h"
#include "stimuli/stream_writer.h"
#include "stimuli/walkthrough.h"
#include "testbench/frame_source.h"

namespace hsvsim::app {

StimuliSubcommand::StimuliSubcommand(CLI::App& app)
    : cmd_(app.add_subcommand("stimuli", "Write a scene's frames as a stream file")) {
  cmd_->add_option("-o,--output", out_, "Output stream (.hsvs text, .hsvb binary)")->required();
  cmd_->add_option("--scene", scene_, "Scene file or built-in scene name (default: knights)");
  cmd_->add_option("--frames", frames_, "Frames A..B of the scene");
}

int StimuliSubcommand::execute() {
  const std::string scene = scene_.empty() ? testbench::kDefaultScene : scene_;
  try {
    const stimuli::Walkthrough walk(stimuli::resolveScene(scene));
    for (const std::string& w : walk.warnings()) std::cerr << "hsvsim: warning: " << w << "\n";
    testbench::FrameRange range{0, walk.frameCount() - 1};
    if (!frames_.empty()) {
      if (!testbench::parseFrameRange(frames_, range)) return report::kExitUsage;
      if (range.last >= walk.frameCount()) {
        std::cerr << "hsvsim: --frames " << frames_ << ": scene " << scene << " has frames 0.."
                  << walk.frameCount() - 1 << "\n";
        return report::kExitUsage;
      }
    }
    // Only now, with every argument checked, is the output opened.
    stimuli::StreamWriter writer(out_, stimuli::encodingForPath(out_));
    for (std::uint32_t i = range.first; i <= range.last; ++i) {
      const golden::Frame f = walk.frame(i);
      std::cout << "frame " << i << ": " << stimuli::describeFrame(f) << "\n";
      writer.write(f);
    }
    writer.commit();
  } catch (const config::InputError& e) {
    std::cerr << "hsvsim: " << e.what() << "\n";
    return report::kExitUsage;
  } catch (const std::exception& e) {
    std::cerr << "hsvsim: " << e.what() << "\n";
    return report::kExitOutput;
  }
  return report::kExitOk;
}

}  // namespace hsvsim::app
