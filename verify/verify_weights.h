#pragma once
// The weights of `hsvsim verify`'s constrained-random generator (docs/verification.md): the
// frame's corner cases (stimuli/random_frame.h) and the configurations each seed runs
// under. Every weight has a name for `--weight name=value` and a line in `--list-weights`.

#include <string>
#include <vector>

#include "stimuli/random_frame.h"

namespace hsvsim::verify {

// Chances per seed, each in [0, 1], of a configuration away from the defaults.
struct ConfigWeights {
  double tile_size = 0.6;           // a tile size other than 8 (4, 16 or 32)
  double at = 0.5;                  // approximately timed instead of loosely timed
  double tiny_delay_stream = 0.15;  // a delay-stream ring of 64..512 bytes: overflows
  double few_psv_buffers = 0.15;    // 1..3 PSV buffers: the pool runs dry
  double tiny_caches = 0.15;        // caches of one to four lines: misses and evictions
  double one_bit_smin_smax = 0.1;   // the 1-bit Smin / Smax encoding
  double shared_sample = 0.1;       // 2x2 tiles share a sample point
  double clear_block = 0.2;         // a clear block other than 32 pixels
  double narrow_units = 0.1;        // one request in flight per unit, nothing read ahead
  double wide_units = 0.1;          // units that take several tiles a clock
  double dram_preset = 0.2;         // gddr3 or gddr6 instead of ddr-2004
  double fcfs = 0.1;                // the FCFS DRAM scheduler instead of FR-FCFS
};

struct VerifyWeights {
  stimuli::RandomFrameWeights stimulus;
  ConfigWeights configuration;
  double large_frame = 0.05;  // a frame of up to 512x512 pixels instead of up to 160x160
};

struct WeightField {
  std::string name;
  bool chance;  // in [0, 1]; otherwise a relative weight >= 0
  std::string description;
  double& (*value)(VerifyWeights&);
};

// Every weight, in the order `--list-weights` prints them.
const std::vector<WeightField>& weightFields();

// Applies "name=value"; throws std::invalid_argument naming the weight when the name is
// unknown or the value is not a number in range.
void setWeight(VerifyWeights& weights, const std::string& assignment);

// The table of every weight with its value in `weights`, its range and its meaning.
std::string formatWeights(VerifyWeights weights);

// Throws std::invalid_argument naming --weight unless every frame the weights can draw has a
// volume shape to pick: some shape above 0, and one besides open and wrap while shared-sample
// frames (which leave those two out) can be drawn.
void checkWeights(const VerifyWeights& weights);

}  // namespace hsvsim::verify
