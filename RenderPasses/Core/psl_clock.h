// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file psl_clock.h
 * @brief Wall-clock and process CPU time, for stage timings.
 *
 * CpuSeconds() is the CPU time of the whole process (all its threads): with llvmpipe the
 * rasteriser runs in worker threads of the rank's process, so the process clock (bracketed by
 * glFinish) is the rank's own GPU-stage work even when ranks share cores.
 */
#ifndef psl_clock_h
#define psl_clock_h

#include <chrono>
#include <ctime>

namespace psl {
inline double WallSeconds()
{
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

inline double CpuSeconds()
{
  timespec ts;
  if (clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts) != 0)
  {
    return 0.0;
  }
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}
}

#endif
