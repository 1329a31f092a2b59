#pragma once
// A configuration parameter, declared once (config/parameter_table.cpp): its key, unit,
// allowed values and one-line description, and the field of a PipelineConfig it sets. The
// reader and its checks, their messages, --set, `hsvsim config --dump` and `--list` and the
// reference table of docs/configuration.md all come from these declarations. The default
// is the field's value in a default PipelineConfig.

#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <variant>
#include <vector>

#include <nlohmann/json.hpp>

namespace hsvsim::config {

struct PipelineConfig;

// An enumeration's field, a mode parsed once where the table reads it: its value is the
// position of its name among the parameter's choices, which name the enumerators in order.
struct EnumField {
  std::function<std::size_t()> get;
  std::function<void(std::size_t)> set;
};

template <typename Enum>
EnumField enumField(Enum& field) {
  return {[&field] { return static_cast<std::size_t>(field); },
          [&field](std::size_t i) { field = static_cast<Enum>(i); }};
}

// Where a parameter's value lives; the alternative gives its JSON type (an enumeration's is a
// string).
using ParameterField =
    std::variant<std::uint32_t*, std::uint64_t*, double*, bool*, std::string*, EnumField>;

// A rule on a number beyond its range.
enum class NumberRule { None, PowerOfTwo, MultipleOf8 };

struct Parameter {
  std::string key;  // "pipeline.clock_mhz"
  std::string unit;
  std::string description;
  std::function<ParameterField(PipelineConfig&)> field;
  // Numbers: the range, closed unless max_open; then the rule.
  double min = 0.0, max = 0.0;
  bool max_open = false;
  NumberRule rule = NumberRule::None;
  // Numbers or strings: the only values allowed, in the order given to users (empty: any in
  // the range).
  std::vector<nlohmann::json> choices;

  // What the value must be, as the end of "key: must be ..." ("1..64", "in [1, 1e9]",
  // "4, 8, 16 or 32", "a power of two in 4..4096"); empty for booleans.
  std::string allowed() const;
  // The JSON type expected, as the end of "key: expected ..." ("an unsigned integer").
  std::string expected() const;

  // Sets the field from `value`; throws ConfigError "key: expected ..." when its type is
  // wrong. A value of the right type that is not allowed is reported with the other
  // problems: the range by problem(), on the resolved configuration, and an enumeration's
  // unknown name (which its field cannot hold) as the problem returned here.
  std::optional<std::string> read(const nlohmann::json& value, PipelineConfig& config) const;
  // "key: must be ..." when the field's value is not allowed.
  std::optional<std::string> problem(const PipelineConfig& config) const;
  // The field's value as JSON.
  nlohmann::json value(const PipelineConfig& config) const;
  // "key: must be ..., not 'value'".
  std::string notAllowed(const nlohmann::json& value) const;
};

// A value as users write it: 412, 0.5, 1000000000, true, ddr-2004.
std::string valueText(const nlohmann::json& value);

}  // namespace hsvsim::config
