#include "verify/verify_weights.h"

#include <cmath>
#include <cstdio>
#include <stdexcept>

namespace hsvsim::verify {

// The field's name is its path in VerifyWeights, so the two cannot drift apart.
#define HSVSIM_WEIGHT(path, chance, text)                                    \
  WeightField {                                                              \
#path, chance, text, [](VerifyWeights & w) -> double& { return w.path; } \
  }

const std::vector<WeightField>& weightFields() {
  static const std::vector<WeightField> fields{
      HSVSIM_WEIGHT(stimulus.many_volumes, true, "16..40 volumes instead of 1..8"),
      HSVSIM_WEIGHT(stimulus.background, true, "a screen-filling occluder behind the others"),
      HSVSIM_WEIGHT(stimulus.prism, false, "volume shape: a window-space prism"),
      HSVSIM_WEIGHT(stimulus.infinite, false, "volume shape: swept to infinity (w = 0 vertices)"),
      HSVSIM_WEIGHT(stimulus.near_crossing, false, "volume shape: crossing the near plane"),
      HSVSIM_WEIGHT(stimulus.tiny, false, "volume shape: within a pixel or two"),
      HSVSIM_WEIGHT(stimulus.huge, false, "volume shape: larger than the screen"),
      HSVSIM_WEIGHT(stimulus.degenerate, false, "volume shape: a base of zero area"),
      HSVSIM_WEIGHT(stimulus.edge_aligned, false, "volume shape: edges along tile borders"),
      HSVSIM_WEIGHT(stimulus.open, false, "volume shape: a prism with faces missing"),
      HSVSIM_WEIGHT(stimulus.wrap, false,
                    "volume shape: 256..280 coincident faces (stencil wraps)"),
      HSVSIM_WEIGHT(stimulus.zpass, true, "Z-pass, of the volumes clear of the near plane"),
      HSVSIM_WEIGHT(stimulus.no_bounds, true, "a volume without depth bounds"),
      HSVSIM_WEIGHT(stimulus.aligned, true, "a vertex on a pixel centre or tile corner"),
      HSVSIM_WEIGHT(large_frame, true, "a frame of up to 512x512 instead of 160x160"),
      HSVSIM_WEIGHT(configuration.tile_size, true, "frame.tile_size 4, 16 or 32 instead of 8"),
      HSVSIM_WEIGHT(configuration.at, true, "pipeline.timing=at"),
      HSVSIM_WEIGHT(configuration.tiny_delay_stream, true, "a delay stream of 64..512 bytes"),
      HSVSIM_WEIGHT(configuration.few_psv_buffers, true, "1..3 PSV buffers"),
      HSVSIM_WEIGHT(configuration.tiny_caches, true, "caches of one to four lines"),
      HSVSIM_WEIGHT(configuration.one_bit_smin_smax, true, "stage2.smin_smax_bits=1"),
      HSVSIM_WEIGHT(configuration.shared_sample, true, "stage1.shared_sample=true"),
      HSVSIM_WEIGHT(configuration.clear_block, true, "stage1.clear_block_pixels other than 32"),
      HSVSIM_WEIGHT(configuration.narrow_units, true, "one request in flight, nothing read ahead"),
      HSVSIM_WEIGHT(configuration.wide_units, true, "several tiles and pixels a clock per unit"),
      HSVSIM_WEIGHT(configuration.dram_preset, true, "dram.preset gddr3 or gddr6"),
      HSVSIM_WEIGHT(configuration.fcfs, true, "dram.scheduler=fcfs"),
  };
  return fields;
}

#undef HSVSIM_WEIGHT

void setWeight(VerifyWeights& weights, const std::string& assignment) {
  const auto eq = assignment.find('=');
  const std::string name = assignment.substr(0, eq);
  for (const WeightField& f : weightFields()) {
    if (f.name != name) continue;
    if (eq == std::string::npos)
      throw std::invalid_argument("--weight " + name + ": expected name=value");
    const std::string text = assignment.substr(eq + 1);
    std::size_t used = 0;
    double v = 0;
    try {
      v = std::stod(text, &used);
    } catch (const std::exception&) {
      used = 0;
    }
    const bool in_range = std::isfinite(v) && v >= 0 && (!f.chance || v <= 1);
    if (used == 0 || used != text.size() || !in_range) {
      throw std::invalid_argument("--weight " + name + "=" + text + ": expected a number " +
                                  (f.chance ? "in [0, 1]" : ">= 0"));
    }
    f.value(weights) = v;
    return;
  }
  throw std::invalid_argument("--weight " + name +
                              ": no such weight (hsvsim verify --list-weights)");
}

void checkWeights(const VerifyWeights& weights) {
  const stimuli::RandomFrameWeights& w = weights.stimulus;
  const double closed =
      w.prism + w.infinite + w.near_crossing + w.tiny + w.huge + w.degenerate + w.edge_aligned;
  if (!(closed + w.open + w.wrap > 0)) {
    throw std::invalid_argument(
        "--weight: every volume shape weight (stimulus.prism .. stimulus.wrap) is 0; give one "
        "a weight above 0");
  }
  if (!(closed > 0) && weights.configuration.shared_sample > 0) {
    throw std::invalid_argument(
        "--weight: only stimulus.open and stimulus.wrap have weight, and shared-sample frames "
        "(configuration.shared_sample) leave both out; give another shape a weight above 0 or "
        "set configuration.shared_sample=0");
  }
}

std::string formatWeights(VerifyWeights weights) {
  std::string out;
  char line[256];
  std::snprintf(line, sizeof line, "%-26s %-8s %-8s %s\n", "weight", "value", "range", "meaning");
  out += line;
  for (const WeightField& f : weightFields()) {
    std::snprintf(line, sizeof line, "%-26s %-8g %-8s %s\n", f.name.c_str(), f.value(weights),
                  f.chance ? "0..1" : ">= 0", f.description.c_str());
    out += line;
  }
  return out;
}

}  // namespace hsvsim::verify
