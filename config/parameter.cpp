#include "config/parameter.h"

#include <cmath>
#include <cstdio>
#include <limits>

#include "config/config_error.h"
#include "config/pipeline_config.h"
#include "config/printable_text.h"

namespace hsvsim::config {
namespace {

std::string numberText(double v) {
  return valueText(nlohmann::json(v));
}

// "a, b or c".
std::string listText(const std::vector<nlohmann::json>& choices) {
  std::string out;
  for (std::size_t i = 0; i < choices.size(); ++i) {
    if (i > 0) out += i + 1 == choices.size() ? " or " : ", ";
    out += valueText(choices[i]);
  }
  return out;
}

// The field, for reading: the accessor takes a mutable configuration only to name the field.
ParameterField fieldOf(const Parameter& p, const PipelineConfig& config) {
  return p.field(const_cast<PipelineConfig&>(config));
}

bool isPowerOfTwo(double v) {
  const auto u = static_cast<std::uint64_t>(v);
  return u != 0 && (u & (u - 1)) == 0;
}

}  // namespace

std::string valueText(const nlohmann::json& v) {
  if (v.is_string()) return v.get<std::string>();
  if (v.is_number_float()) {
    char text[32];
    std::snprintf(text, sizeof text, "%.15g", v.get<double>());
    return text;
  }
  return v.dump();
}

std::string Parameter::allowed() const {
  PipelineConfig scratch;
  const ParameterField f = field(scratch);
  if (std::holds_alternative<bool*>(f)) return {};
  if (!choices.empty()) return listText(choices);
  if (std::holds_alternative<double*>(f)) {
    return "in [" + numberText(min) + ", " + numberText(max) + (max_open ? ")" : "]");
  }
  std::string range = numberText(min) + ".." + numberText(max);
  switch (rule) {
    case NumberRule::PowerOfTwo:
      return "a power of two in " + range;
    case NumberRule::MultipleOf8:
      return "a multiple of 8 in " + range;
    case NumberRule::None:
      break;
  }
  return range;
}

std::string Parameter::expected() const {
  PipelineConfig scratch;
  const ParameterField f = field(scratch);
  if (std::holds_alternative<double*>(f)) return "a number";
  if (std::holds_alternative<bool*>(f)) return "true or false";
  if (std::holds_alternative<std::string*>(f) || std::holds_alternative<EnumField>(f)) {
    return "a string";
  }
  return "an unsigned integer";
}

std::optional<std::string> Parameter::read(const nlohmann::json& v, PipelineConfig& config) const {
  auto wrong = [&]() { throw ConfigError(key + ": expected " + expected()); };
  std::optional<std::string> not_allowed;
  std::visit(
      [&](auto&& target) {
        using F = std::decay_t<decltype(target)>;
        if constexpr (std::is_same_v<F, EnumField>) {
          if (!v.is_string()) wrong();
          for (std::size_t i = 0; i < choices.size(); ++i) {
            if (choices[i] == v) return target.set(i);
          }
          not_allowed = notAllowed(v);
        } else {
          using T = std::remove_pointer_t<F>;
          if constexpr (std::is_same_v<T, double>) {
            if (!v.is_number()) wrong();
            *target = v.get<double>();
          } else if constexpr (std::is_same_v<T, bool>) {
            if (!v.is_boolean()) wrong();
            *target = v.get<bool>();
          } else if constexpr (std::is_same_v<T, std::string>) {
            if (!v.is_string()) wrong();
            *target = v.get<std::string>();
          } else {
            if (!v.is_number_unsigned() || v.get<std::uint64_t>() > std::numeric_limits<T>::max()) {
              wrong();
            }
            *target = v.get<T>();
          }
        }
      },
      field(config));
  return not_allowed;
}

std::optional<std::string> Parameter::problem(const PipelineConfig& config) const {
  const nlohmann::json v = value(config);
  if (v.is_boolean()) return std::nullopt;
  bool ok = true;
  if (!choices.empty()) {
    ok = false;
    for (const nlohmann::json& c : choices) ok = ok || c == v;
  } else {
    const double x = v.get<double>();
    ok = x >= min && (max_open ? x < max : x <= max) &&
         (rule != NumberRule::PowerOfTwo || isPowerOfTwo(x)) &&
         (rule != NumberRule::MultipleOf8 || std::fmod(x, 8.0) == 0.0);
  }
  if (ok) return std::nullopt;
  return notAllowed(v);
}

std::string Parameter::notAllowed(const nlohmann::json& v) const {
  std::string message = key + ": must be " + allowed();
  if (v.is_string()) message += ", not '" + printableText(v.get<std::string>()) + "'";
  return message;
}

nlohmann::json Parameter::value(const PipelineConfig& config) const {
  return std::visit(
      [this](const auto& target) {
        if constexpr (std::is_same_v<std::decay_t<decltype(target)>, EnumField>) {
          return choices.at(target.get());
        } else {
          return nlohmann::json(*target);
        }
      },
      fieldOf(*this, config));
}

}  // namespace hsvsim::config
