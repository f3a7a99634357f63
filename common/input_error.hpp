// The one error type for bad input (map files, TSPLIB files, guard files, configs, CLI values).
// Its message always reads "SOURCE:LINE: problem" (or "SOURCE: problem" when no line applies),
// so that every front end can print it unchanged and exit non-zero.
#pragma once

#include <stdexcept>
#include <string>

namespace vigil {

class InputError : public std::runtime_error {
 public:
  InputError(std::string source, int line, std::string problem)
      : std::runtime_error(format(source, line, problem)),
        source_(std::move(source)),
        line_(line),
        problem_(std::move(problem)) {}

  const std::string& source() const { return source_; }
  int line() const { return line_; }  // 0 when the problem has no line (e.g. file not found)
  const std::string& problem() const { return problem_; }

 private:
  static std::string format(const std::string& source, int line, const std::string& problem) {
    return line > 0 ? source + ":" + std::to_string(line) + ": " + problem : source + ": " + problem;
  }
  std::string source_;
  int line_;
  std::string problem_;
};

}  // namespace vigil
