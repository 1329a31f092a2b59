#pragma once
// One seed of `hsvsim verify`: a constrained-random frame and the configuration settings
// it runs under, both fixed by the seed and the weights alone (docs/verification.md).

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "golden/frame.h"
#include "verify/verify_weights.h"

namespace hsvsim::verify {

struct VerifyCase {
  std::uint64_t seed = 0;
  golden::Frame frame;
  std::vector<std::string> settings;  // "key=value", applied before the user's --set
};

// The drawn settings as they will run, once the user's configuration goes with them: what
// is left of them, and the tile size and shared sample of the whole configuration.
struct FittedSettings {
  std::vector<std::string> settings;
  std::uint32_t tile_size = 8;
  bool shared_sample = false;
};
using SettingsFit = std::function<FittedSettings(std::vector<std::string> drawn)>;

// The drawn settings alone, over the defaults.
FittedSettings settingsAlone(std::vector<std::string> drawn);

// The settings are drawn first, then fitted; the frame's tile corners are the fitted tile
// size's. The 2x2 shared sample's shadow mask equals golden's only where golden's H gives
// BF's (closed volumes, docs/hardware.md): a case that runs with it holds no open or wrap
// volumes.
VerifyCase makeVerifyCase(std::uint64_t seed, const VerifyWeights& weights,
                          const SettingsFit& fit = settingsAlone);

}  // namespace hsvsim::verify
