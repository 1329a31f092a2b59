#pragma once
// Setup / clip: each shadow volume's clip-space triangles clipped, fan-triangulated and set
// up with the golden model's primitives (so that rasterization is identical), emitted as
// BSV, one token per input triangle, ESV. Open edges are found over the whole volume, as a
// driver would mark them (docs/hardware.md).

#include <systemc>

#include "modules/pipeline_tokens.h"
#include "modules/unit.h"

namespace hsvsim::modules {

class SetupUnit : public Unit {
 public:
  FifoIn<Token> input{"input"};
  FifoOut<Token> output{"output"};

  SetupUnit(const sc_core::sc_module_name& name, const config::PipelineConfig& config);
  std::vector<mem::Statistic> statistics() const override;
  void closeFrame() override;

 private:
  void run();
  // Samples the clipping coverage of input triangle `triangle` of the volume.
  static void cover(const golden::ClipTriangle& source, const golden::PreparedVolume& prepared,
                    std::uint32_t triangle, std::uint32_t pieces);

  const config::SetupParams params_;  // setup.* (docs/configuration.md)
  std::uint64_t triangles_in_ = 0, triangles_out_ = 0;
};

}  // namespace hsvsim::modules
