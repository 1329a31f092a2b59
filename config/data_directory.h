#pragma once
// Where hsvsim's data are (docs/cli.md, "Installing"): the named configurations (configs/),
// the built-in scenes with their models (scenes/), the sweep specifications (sweeps/) and the
// GTKWave views (waves/). Looked up at run time, never through the checkout the binary was
// built in: $HSVSIM_DATA when set; else <prefix>/share/hsvsim beside the executable's
// directory (an installed hsvsim in <prefix>/bin, or a test or benchmark in a build tree's
// subdirectory); else share/hsvsim in the executable's own directory (the build tree, where
// CMake links it to the sources).

#include <filesystem>

namespace hsvsim::config {

// The variable that names the data directory.
inline constexpr const char* kDataDirectoryVariable = "HSVSIM_DATA";

// The data directory, looked up once. Throws config::InputError naming $HSVSIM_DATA when it
// is set but holds no data, or every place looked in when none does.
const std::filesystem::path& dataDirectory();

}  // namespace hsvsim::config
