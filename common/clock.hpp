// The one clock of the timing statistics (stats' timing_s, tour phases, the solver's time limit):
// steady, so that a wall-clock adjustment never makes a phase negative.
#pragma once

#include <chrono>
#include <ctime>

namespace vigil {

using Clock = std::chrono::steady_clock;

// Seconds elapsed since `start`.
inline double seconds_since(Clock::time_point start) {
  return std::chrono::duration<double>(Clock::now() - start).count();
}

// CPU seconds this process has used so far (all threads), as Concorde's linkern counts its -t
// budget: a budget in these does not shrink when other processes load the machine.
inline double process_cpu_seconds() { return static_cast<double>(std::clock()) / CLOCKS_PER_SEC; }

}  // namespace vigil
