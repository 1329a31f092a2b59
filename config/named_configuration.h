#pragma once
// Configurations users select by name (`--config paper-2004`): the files of configs/,
// named by their file name, as built-in scenes are (stimuli/walkthrough.h).

#include <string>
#include <vector>

namespace hsvsim::config {

// The names of the configurations in configs/, sorted.
std::vector<std::string> builtInConfigurationNames();

// `file_or_name` when it is a file or a path (with a '/': its loader reports what is wrong
// with it); otherwise, when it names a configuration of configs/, that file's path. Throws
// ConfigError listing the names otherwise.
std::string configurationFilePath(const std::string& file_or_name);

}  // namespace hsvsim::config
