#pragma once
// Wall-clock seconds for the time splits the solvers report (docs/performance.md).
#include <chrono>

#include "core/types.hpp"

namespace seakeep {

using Clock = std::chrono::steady_clock;

inline real seconds_since(Clock::time_point start) {
  return std::chrono::duration<real>(Clock::now() - start).count();
}

}  // namespace seakeep
