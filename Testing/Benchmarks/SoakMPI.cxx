// SPDX-License-Identifier: BSD-3-Clause
// Soak run: the rotating teapot of the stripes benchmark (128^3 tornado volume, a non-LIC sphere,
// pixel counting) for many frames on N MPI ranks. Every frame every rank records its resident
// memory (VmRSS), whether the frame reported an error (GetLastError()) and the OpenGL error flags
// after the frame (glGetError, whatever raised them). The verdict: resident memory growth after
// the warm-up below 5% on every rank, no frame error, no OpenGL error.
//
//   mpirun -np 2 psl_soak --frames 1000 --warmup 100 --width 800 --height 800 --json out.json
//
// Writes one JSON document (per rank: RSS every 10 frames, errors) and prints a table; exits 1 on
// every rank when the verdict fails.
#include "PSLTestScenes.h"

#include "vtkMPIController.h"
#include "vtkPSLFrameReport.h"
#include "vtk_glew.h"

#include <algorithm>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <sstream>
#include <unistd.h>

using namespace psltest;

namespace {
double ResidentMB()
{
  long pages = 0, resident = 0;
  if (FILE* f = std::fopen("/proc/self/statm", "r"))
  {
    if (std::fscanf(f, "%ld %ld", &pages, &resident) != 2)
    {
      resident = 0;
    }
    std::fclose(f);
  }
  return resident * static_cast<double>(sysconf(_SC_PAGESIZE)) / (1024.0 * 1024.0);
}

// What the soak's frames left: resident memory after each frame, the frames that reported an
// error, the OpenGL errors, and the first of either.
struct FrameLog
{
  std::vector<double> RSS;
  int FrameErrors = 0, GLErrors = 0;
  std::string FirstError;
};

FrameLog RunFrames(Scene& sc, int frames, double degrees)
{
  FrameLog log;
  for (int f = 0; f < frames; ++f)
  {
    sc.Actor->RotateZ(degrees);
    sc.Window->Render();
    sc.Window->WaitForCompletion();
    for (GLenum e = glGetError(); e != GL_NO_ERROR; e = glGetError())
    {
      ++log.GLErrors;
      if (log.FirstError.empty())
      {
        log.FirstError = "OpenGL error " + std::to_string(e) + " after frame " + std::to_string(f);
      }
    }
    const std::string error = sc.Pass->GetLastFrame()->GetError();
    if (!error.empty())
    {
      ++log.FrameErrors;
      if (log.FirstError.empty())
      {
        log.FirstError = "frame " + std::to_string(f) + ": " + error;
      }
    }
    log.RSS.push_back(ResidentMB());
  }
  return log;
}
}

int main(int argc, char* argv[])
{
  vtkNew<vtkMPIController> ctrl;
  ctrl->Initialize(&argc, &argv);
  vtkMultiProcessController::SetGlobalController(ctrl);
  const int rank = ctrl->GetLocalProcessId();
  const int n = ctrl->GetNumberOfProcesses();
  int verdict = 1;
  {
    SceneOptions opt;
    opt.Width = std::stoi(Arg(argc, argv, "--width", "800"));
    opt.Height = std::stoi(Arg(argc, argv, "--height", "800"));
    opt.VolumeResolution = std::stoi(Arg(argc, argv, "--volume", "128"));
    const int frames = std::stoi(Arg(argc, argv, "--frames", "1000"));
    const int warmup = std::min(frames - 1, std::stoi(Arg(argc, argv, "--warmup", "100")));
    const double degrees = std::stod(Arg(argc, argv, "--degrees", "10"));
    const std::string jsonPath = Arg(argc, argv, "--json", "");
    Scene sc;
    MakeScene("teapot", opt, sc);
    const FrameLog log = RunFrames(sc, frames, degrees);
    const std::vector<double>& rss = log.RSS;
    const int frameErrors = log.FrameErrors, glErrors = log.GLErrors;
    const std::string& firstError = log.FirstError;
    const double base = rss[warmup];
    const double last = rss.back();
    const double peak = *std::max_element(rss.begin() + warmup, rss.end());
    const double growth = (last - base) / base;
    const double peakGrowth = (peak - base) / base;
    const bool ok = peakGrowth < 0.05 && frameErrors == 0 && glErrors == 0;

    // every rank's numbers to the root
    std::ostringstream mine;
    mine << "{\"rank\": " << rank << ", \"rss_warm_mb\": " << base << ", \"rss_last_mb\": " << last
         << ", \"rss_peak_after_warmup_mb\": " << peak << ", \"growth\": " << growth
         << ", \"peak_growth\": " << peakGrowth << ", \"frame_errors\": " << frameErrors
         << ", \"gl_errors\": " << glErrors << ", \"first_error\": \"" << firstError
         << "\", \"rss_every_10_frames_mb\": [";
    for (std::size_t k = 0; k < rss.size(); k += 10)
    {
      mine << (k ? ", " : "") << rss[k];
    }
    mine << "]}";
    char row[512];
    std::snprintf(row, sizeof(row),
      "| %d | %.1f | %.1f | %.1f | %+.2f%% (peak %+.2f%%) | %d | %d | %s |", rank, base, last, peak,
      100 * growth, 100 * peakGrowth, frameErrors, glErrors, firstError.c_str());
    const std::string text = std::string(row) + '\n' + mine.str();
    std::vector<char> buf(1 << 16, 0);
    std::copy_n(text.begin(), std::min(text.size(), buf.size() - 1), buf.begin());
    std::vector<char> all(rank == 0 ? buf.size() * n : 1);
    ctrl->Gather(buf.data(), all.data(), static_cast<vtkIdType>(buf.size()), 0);
    int mineOk = ok ? 1 : 0;
    ctrl->AllReduce(&mineOk, &verdict, 1, vtkCommunicator::MIN_OP);
    if (rank == 0)
    {
      std::ostringstream js, table;
      js << "{\"ranks\": " << n << ", \"frames\": " << frames << ", \"warmup\": " << warmup
         << ", \"width\": " << opt.Width << ", \"height\": " << opt.Height
         << ", \"verdict\": " << (verdict ? "true" : "false") << ", \"per_rank\": [";
      table
        << "| rank | RSS after " << warmup << " frames (MB) | after " << frames
        << " (MB) | peak after warm-up (MB) | growth | frame errors | GL errors | first error |\n"
        << "|---|---|---|---|---|---|---|---|\n";
      for (int r = 0; r < n; ++r)
      {
        const std::string one(all.data() + r * buf.size());
        const std::size_t nl = one.find('\n');
        table << one.substr(0, nl) << "\n";
        js << (r ? ", " : "") << one.substr(nl + 1);
      }
      js << "]}\n";
      if (!jsonPath.empty())
      {
        std::ofstream(jsonPath) << js.str();
      }
      std::cout << table.str() << "verdict: " << (verdict ? "PASS" : "FAIL")
                << " (resident memory growth after the warm-up < 5% on every rank, no frame or "
                   "OpenGL error)"
                << std::endl;
    }
  }
  ctrl->Finalize();
  return verdict ? 0 : 1;
}
