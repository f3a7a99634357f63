// Parsing JSON input (guard and solution files, sweep configs, records) so that every problem
// nlohmann reports, a syntax error or a number such as 1e400 that overflows a double, is an
// InputError naming the file and line (exit 1), never nlohmann's exception (exit 3).
#pragma once

#include <algorithm>
#include <nlohmann/json.hpp>
#include <string>

#include "common/input_error.hpp"

namespace vigil {

inline nlohmann::json parse_json_input(const std::string& text, const std::string& source) {
  auto line_at = [&](std::size_t byte) {
    const auto upto = std::min(byte, text.size());
    return 1 + static_cast<int>(std::count(text.begin(), text.begin() + static_cast<std::ptrdiff_t>(upto), '\n'));
  };
  try {
    return nlohmann::json::parse(text);
  } catch (const nlohmann::json::parse_error& e) {
    throw InputError(source, line_at(e.byte), "invalid JSON: " + std::string(e.what()));
  } catch (const nlohmann::json::exception& e) {
    // e.g. out_of_range.406 "number overflow parsing '1e400'": point at the token's first line.
    const std::string what = e.what();
    int line = 0;
    const auto open = what.find('\''), close = what.rfind('\'');
    if (open != std::string::npos && close > open + 1) {
      const auto at = text.find(what.substr(open + 1, close - open - 1));
      if (at != std::string::npos) line = line_at(at);
    }
    const auto bracket = what.find("] ");
    throw InputError(source, line,
                     "invalid JSON: " + (bracket == std::string::npos ? what : what.substr(bracket + 2)) +
                         " (numbers must fit a double)");
  }
}

}  // namespace vigil
