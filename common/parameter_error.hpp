// The error for a parameter value outside its documented bounds (a NaN, a length too small or too
// large for the map, a negative seed). Its message reads "OPTION: problem", naming the command-line
// option; front ends report it as a bad command line (exit 2), sweeps record it as a failed job.
#pragma once

#include <stdexcept>
#include <string>

namespace vigil {

class ParameterError : public std::invalid_argument {
 public:
  ParameterError(const std::string& option, const std::string& problem)
      : std::invalid_argument(option.empty() ? problem : option + ": " + problem), option_(option) {}
  const std::string& option() const { return option_; }

 private:
  std::string option_;
};

}  // namespace vigil
