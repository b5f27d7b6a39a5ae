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
#include <map>
#include <string>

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

/**
 * Wall and process CPU seconds per stage of a frame. Start() and Stop(stage) bracket a stage;
 * time spent inside it that is not its own (a collective it waits in) is taken out with
 * Exclude(). (A caller that measures GPU work brackets it with glFinish.)
 */
class StageClock
{
public:
  std::map<std::string, double> Wall; ///< wall seconds per stage
  std::map<std::string, double> Cpu;  ///< process CPU seconds per stage

  void Clear()
  {
    this->Wall.clear();
    this->Cpu.clear();
  }
  void Start()
  {
    this->ExcludedWall = this->ExcludedCpu = 0;
    this->StartWall = WallSeconds();
    this->StartCpu = CpuSeconds();
  }
  void Exclude(double wall, double cpu)
  {
    this->ExcludedWall += wall;
    this->ExcludedCpu += cpu;
  }
  void Stop(const std::string& stage)
  {
    this->Wall[stage] += WallSeconds() - this->StartWall - this->ExcludedWall;
    this->Cpu[stage] += CpuSeconds() - this->StartCpu - this->ExcludedCpu;
  }
  void Add(const std::string& stage, double wall, double cpu)
  {
    this->Wall[stage] += wall;
    this->Cpu[stage] += cpu;
  }

private:
  double StartWall = 0, StartCpu = 0, ExcludedWall = 0, ExcludedCpu = 0;
};
}

#endif
