// The one clock of the timing statistics (stats' timing_s, tour phases, the solver's time limit):
// steady, so that a wall-clock adjustment never makes a phase negative.
#pragma once

#include <chrono>

namespace vigil {

using Clock = std::chrono::steady_clock;

// Seconds elapsed since `start`.
inline double seconds_since(Clock::time_point start) {
  return std::chrono::duration<double>(Clock::now() - start).count();
}

}  // namespace vigil
