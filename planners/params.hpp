// Planner parameters declared once: name, type (the JSON type of the default), default, bounds,
// allowed values and a one-line doc. Resolution (registry), config validation (experiments/sweep),
// the `vigil place --help` list and configs/SCHEMA.md's parameter table all read this declaration.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "common/parameter_error.hpp"

namespace vigil::planners {

// A wrong or unknown parameter (name, type or value); front ends report it as a usage error, a
// config as an error at the parameter's JSON path.
struct ParamError : ParameterError {
  explicit ParamError(const std::string& problem) : ParameterError("", problem) {}
};

struct ParamSpec {
  // Every member has a default, so a declaration names only what it sets (designated initializers).
  std::string name{};
  nlohmann::json default_value{};  // bool, integer, number or string: the parameter's type
  std::optional<double> min{};     // numbers: lower bound (inclusive unless min_exclusive)
  bool min_exclusive = false;
  std::optional<double> max{};     // numbers: upper bound (inclusive)
  std::vector<std::string> choices{};  // strings: the allowed values (empty: any)
  std::string doc{};               // one line, in the paper's vocabulary, citing its section
};

using ParamSpecs = std::vector<ParamSpec>;

// "integer", "number", "bool" or "string".
std::string type_name(const ParamSpec& spec);
// The type and range as one phrase: "integer >= 1", "number in (0, 1]", "one of "a", "b"".
std::string value_domain(const ParamSpec& spec);
// Throws ParamError("expected DOMAIN, got VALUE") unless `value` (already of the spec's type)
// lies in the declared bounds and choices.
void check_value(const ParamSpec& spec, const nlohmann::json& value);
// Every name with its default.
nlohmann::json defaults_of(const ParamSpecs& specs);

}  // namespace vigil::planners
