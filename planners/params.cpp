#include "planners/params.hpp"

#include <cmath>
#include <sstream>

namespace vigil::planners {

namespace {

std::string number_text(double v) {
  std::ostringstream out;
  out.precision(12);
  out << v;
  return out.str();
}

}  // namespace

std::string type_name(const ParamSpec& spec) {
  const auto& d = spec.default_value;
  if (d.is_boolean()) return "bool";
  if (d.is_number_integer()) return "integer";
  if (d.is_number()) return "number";
  return "string";
}

std::string value_domain(const ParamSpec& spec) {
  if (!spec.choices.empty()) {
    std::string out = "one of ";
    for (std::size_t k = 0; k < spec.choices.size(); ++k)
      out += (k ? ", " : "") + std::string("\"") + spec.choices[k] + "\"";
    return out;
  }
  std::string out = type_name(spec);
  if (spec.min && spec.max)
    out += std::string(" in ") + (spec.min_exclusive ? "(" : "[") + number_text(*spec.min) + ", " +
           number_text(*spec.max) + "]";
  else if (spec.min)
    out += (spec.min_exclusive ? " > " : " >= ") + number_text(*spec.min);
  else if (spec.max)
    out += " <= " + number_text(*spec.max);
  return out;
}

void check_value(const ParamSpec& spec, const nlohmann::json& value) {
  bool ok = true;
  if (!spec.choices.empty()) {
    ok = value.is_string();
    if (ok) {
      ok = false;
      for (const auto& c : spec.choices) ok = ok || value.get<std::string>() == c;
    }
  } else if (value.is_number()) {
    const double v = value.get<double>();
    if (!std::isfinite(v)) ok = false;
    if (spec.min) ok = ok && (spec.min_exclusive ? v > *spec.min : v >= *spec.min);
    if (spec.max) ok = ok && v <= *spec.max;
  }
  if (!ok) throw ParamError("expected " + value_domain(spec) + ", got " + value.dump());
}

nlohmann::json defaults_of(const ParamSpecs& specs) {
  nlohmann::json out = nlohmann::json::object();
  for (const auto& s : specs) out[s.name] = s.default_value;
  return out;
}

}  // namespace vigil::planners
