// A visibility range d as documents and command lines spell it: a positive number of metres, or
// "inf" for the paper's unlimited range (Sect. 5, d = inf). One writer and one reader for every
// document (solutions, sweep configs, run records, the external protocol) and one text form.
#pragma once

#include <charconv>
#include <cmath>
#include <limits>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <string_view>

namespace vigil {

// The number, or the string "inf" (JSON has no infinity).
inline nlohmann::json range_to_json(double range) {
  return std::isinf(range) ? nlohmann::json("inf") : nlohmann::json(range);
}

// A positive finite number or "inf"; nullopt for anything else (0, negative, NaN cannot reach
// here, other strings, other types), so that each caller names its file, line or JSON path.
inline std::optional<double> range_from_json(const nlohmann::json& value) {
  if (value.is_string()) {
    if (value.get<std::string>() == "inf") return std::numeric_limits<double>::infinity();
    return std::nullopt;
  }
  if (!value.is_number()) return std::nullopt;
  const double d = value.get<double>();
  if (!std::isfinite(d) || !(d > 0)) return std::nullopt;
  return d;
}

// "inf" or the shortest text that reads back to the same double ("4", "1.5"): job ids, JSON
// keys, file names.
inline std::string range_to_text(double range) {
  if (std::isinf(range)) return "inf";
  char buffer[64];
  const auto res = std::to_chars(buffer, buffer + sizeof buffer, range);
  return std::string(buffer, res.ptr);
}

// The whole of `text` as "inf" or a positive finite number; nullopt otherwise.
inline std::optional<double> range_from_text(std::string_view text) {
  if (text == "inf") return std::numeric_limits<double>::infinity();
  double value = 0;
  const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (ec != std::errc() || end != text.data() + text.size() || !std::isfinite(value) || !(value > 0))
    return std::nullopt;
  return value;
}

}  // namespace vigil
