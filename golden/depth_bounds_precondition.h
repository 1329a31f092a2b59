#pragma once
// DB's precondition (docs/golden.md, "Preconditions of DB and FS"), checked per volume: the
// depth-bounds test is exact only for a volume that is closed after clipping (Z-fail
// volumes; Z-pass ones are uncapped by design and must stay clear of the near plane) and
// whose triangles lie inside its declared bounds. A stream that breaks it makes DB and H+DB
// differ from BF without any fault in either; this says which volume breaks it and how, so
// that a broken stream can be told from a broken model.

#include <cstdint>
#include <optional>
#include <string>

#include "golden/frame.h"

namespace hsvsim::golden {

// Why `volume` breaks DB's precondition in a width x height viewport, naming the volume and
// the first triangle at fault; nothing when it keeps it (or declares no bounds).
std::optional<std::string> depthBoundsViolation(const ShadowVolume& volume, std::uint32_t width,
                                                std::uint32_t height);

// The first volume of `frame` that breaks the precondition, as above.
std::optional<std::string> firstDepthBoundsViolation(const Frame& frame);

}  // namespace hsvsim::golden
