// Internal to tests/fuzz: runs a parse, treating the documented error for bad input
// (vigil::InputError, plus whatever `Also` lists) as the expected outcome; anything else
// propagates to the fuzzer or the regression test.
#pragma once

#include "common/input_error.hpp"

namespace vigil::fuzz {

template <typename F>
void expecting_input_errors(F&& parse) {
  try {
    parse();
  } catch (const InputError&) {
  }
}

template <typename Also, typename F>
void expecting_input_errors(F&& parse) {
  try {
    parse();
  } catch (const InputError&) {
  } catch (const Also&) {
  }
}

}  // namespace vigil::fuzz
