#pragma once
// Every configuration parameter of hsvsim, declared once (docs/configuration.md is made
// from this table and checked against it by a test).

#include <optional>
#include <string>
#include <vector>

#include "config/parameter.h"

namespace hsvsim::config {

// In the order of docs/configuration.md: units, dram.*, cache.*, memory_map.*.
const std::vector<Parameter>& parameterTable();

// The parameter named `key`, or null.
const Parameter* findParameter(const std::string& key);

// Where a key that has moved lives now ("stage1.tile_size" -> "frame.tile_size").
std::optional<std::string> movedParameter(const std::string& key);

// The table with every parameter's default as aligned text (`hsvsim config --list`), or as
// the Markdown table of docs/configuration.md.
std::string formatParameterTable(bool markdown);

}  // namespace hsvsim::config
