#pragma once
// One seed of `hsvsim verify`: a constrained-random frame and the configuration settings
// it runs under, both fixed by the seed and the weights alone (docs/verification.md).

#include <cstdint>
#include <string>
#include <vector>

#include "golden/frame.h"
#include "testbench/verify_weights.h"

namespace hsvsim::testbench {

struct VerifyCase {
  std::uint64_t seed = 0;
  golden::Frame frame;
  std::vector<std::string> settings;  // "key=value", applied before the user's --set
};

VerifyCase makeVerifyCase(std::uint64_t seed, const VerifyWeights& weights);

}  // namespace hsvsim::testbench
