// SPDX-License-Identifier: BSD-3-Clause
// Frame-time benchmark of the surface-LIC pass (one process, one configuration), used by
// scripts/bench builtin together with ParaView's built-in Surface LIC (builtin_surface_lic.py).
//
//   psl_bench --scene teapot-points --width 800 --height 800 --volume 128 --steps 40
//             --step-size 0.25 --integrator rk4 --frames 5 --warmup 1 --json out.json
//             [--write-vtp teapot.vtp] [--png last.png] [--enhanced 0|1] [--contrast 0|1]
//             [--dolly F]  (F < 1: camera farther away, fewer covered pixels)
//             [--stage-frames N]  (synchronised frames for the stage times, median; 1)
//
// Each timed frame moves the camera azimuth by +-0.01 degrees (alternating) so that every frame
// is a full recomputation for either implementation, then renders and waits for completion.
// Prints one JSON object (frame times in seconds, median, the median stage times of the
// synchronised frames).
#include "PSLTestScenes.h"

#include "vtkCamera.h"
#include "vtkFloatArray.h"
#include "vtkOpenGLRenderWindow.h"
#include "vtkPSLFrameReport.h"
#include "vtkPSLPassTesting.h"
#include "vtkXMLPolyDataWriter.h"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <ctime>
#include <fstream>
#include <iostream>
#include <map>
#include <sstream>
#include <vector>

using namespace psltest;

namespace {
double CpuSeconds()
{
  timespec ts;
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
  return ts.tv_sec + 1e-9 * ts.tv_nsec;
}

double Median(std::vector<double> v)
{
  if (v.empty())
  {
    return 0;
  }
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

// the pass's stages in the JSON
const char* const Stages[] = { "delegate", "noise", "projection", "colors", "lic", "shade" };

// `warmup` untimed and `frames` timed frames, each a full recomputation (the camera moves by
// +-0.01 degrees) waited for: wall and process CPU seconds of the timed ones
void TimeFrames(
  Scene& sc, int warmup, int frames, std::vector<double>& wall, std::vector<double>& cpu)
{
  auto* ogl = vtkOpenGLRenderWindow::SafeDownCast(sc.Window);
  for (int k = 0; k < warmup + frames; ++k)
  {
    sc.Renderer->GetActiveCamera()->Azimuth(k % 2 ? -0.01 : 0.01);
    const double c0 = CpuSeconds();
    const auto t0 = std::chrono::steady_clock::now();
    sc.Window->Render();
    ogl->WaitForCompletion();
    const auto t1 = std::chrono::steady_clock::now();
    const double c1 = CpuSeconds();
    if (k >= warmup)
    {
      wall.push_back(std::chrono::duration<double>(t1 - t0).count());
      cpu.push_back(c1 - c0);
    }
  }
}

// Stage times of `n` more frames, synchronised (each stage bracketed by glFinish), per stage;
// the last frame also captures the depth: returns its covered pixels.
std::size_t MeasureStages(Scene& sc, int n, std::map<std::string, std::vector<double>>& times)
{
  sc.Pass->MeasureStageTimesOn();
  for (int k = 0; k < n; ++k)
  {
    vtkPSLPassTesting::SetCaptureIntermediates(sc.Pass, k == n - 1);
    sc.Renderer->GetActiveCamera()->Azimuth(k % 2 ? -0.01 : 0.01);
    sc.Window->Render();
    for (const char* st : Stages)
    {
      times[st].push_back(sc.Pass->GetLastFrame()->GetStageTime(st));
    }
  }
  std::size_t covered = 0;
  vtkFloatArray* depth = vtkPSLPassTesting::GetCapturedDepth(sc.Pass);
  for (vtkIdType k = 0; k < depth->GetNumberOfValues(); ++k)
  {
    covered += depth->GetValue(k) < 1.0f ? 1 : 0;
  }
  return covered;
}
}

int main(int argc, char* argv[])
{
  SceneOptions opt;
  opt.Width = std::stoi(Arg(argc, argv, "--width", "800"));
  opt.Height = std::stoi(Arg(argc, argv, "--height", "800"));
  opt.VolumeResolution = std::stoi(Arg(argc, argv, "--volume", "128"));
  opt.TeapotResolution = std::stoi(Arg(argc, argv, "--teapot-resolution", "10"));
  const std::string sceneName = Arg(argc, argv, "--scene", "teapot-points");
  const int frames = std::stoi(Arg(argc, argv, "--frames", "5"));
  const int warmup = std::stoi(Arg(argc, argv, "--warmup", "1"));
  const std::string integ = Arg(argc, argv, "--integrator", "rk4");
  Scene sc;
  if (!MakeScene(sceneName, opt, sc))
  {
    std::cerr << "unknown scene " << sceneName << "\n";
    return 1;
  }
  const std::string vtp = Arg(argc, argv, "--write-vtp");
  if (!vtp.empty())
  {
    vtkNew<vtkXMLPolyDataWriter> writer;
    writer->SetFileName(vtp.c_str());
    writer->SetInputData(sc.Surface);
    writer->SetDataModeToBinary();
    writer->Write();
    vtkCamera* cam = sc.Renderer->GetActiveCamera();
    double* p = cam->GetPosition();
    double* f = cam->GetFocalPoint();
    double* u = cam->GetViewUp();
    std::cout << "camera " << p[0] << "," << p[1] << "," << p[2] << "," << f[0] << "," << f[1]
              << "," << f[2] << "," << u[0] << "," << u[1] << "," << u[2] << ","
              << cam->GetViewAngle() << "\n";
    if (HasFlag(argc, argv, "--write-only"))
    {
      return 0;
    }
  }
  sc.Pass->SetNumberOfSteps(std::stoi(Arg(argc, argv, "--steps", "40")));
  sc.Pass->SetStepSize(std::stod(Arg(argc, argv, "--step-size", "0.25")));
  sc.Pass->SetIntegrator(integ == "euler" ? vtkParallelSurfaceLICPass::EULER
                         : integ == "rk2" ? vtkParallelSurfaceLICPass::RK2
                                          : vtkParallelSurfaceLICPass::RK4);
  sc.Pass->SetEnhancedLIC(Arg(argc, argv, "--enhanced", "0") == "1");
  sc.Pass->SetEnhanceContrast(Arg(argc, argv, "--contrast", "0") == "1");
  sc.Renderer->SetBackground(0, 0, 0);
  // --dolly F < 1 moves the camera away: fewer covered pixels, same viewport (background cost)
  sc.Renderer->GetActiveCamera()->Dolly(std::stod(Arg(argc, argv, "--dolly", "1")));
  sc.Renderer->ResetCameraClippingRange();
  // --stripe ob,oe,pb,pe: render only that sort-first stripe (for profiling the stripe path)
  const std::string stripe = Arg(argc, argv, "--stripe");
  if (!stripe.empty())
  {
    int r[4] = { 0, 0, 0, 0 };
    std::sscanf(stripe.c_str(), "%d,%d,%d,%d", &r[0], &r[1], &r[2], &r[3]);
    vtkPSLPassTesting::SetStripe(sc.Pass, r[0], r[1], r[2], r[3]);
  }
  std::vector<double> wall, cpu;
  TimeFrames(sc, warmup, frames, wall, cpu);
  const int stageFrames = std::max(1, std::stoi(Arg(argc, argv, "--stage-frames", "1")));
  std::map<std::string, std::vector<double>> stageTimes;
  const std::size_t covered = MeasureStages(sc, stageFrames, stageTimes);
  const std::string png = Arg(argc, argv, "--png");
  if (!png.empty())
  {
    SavePNG(sc.Window, png);
  }
  std::ostringstream js;
  js << "{\"implementation\": \"psl\", \"scene\": \"" << sceneName << "\", \"width\": " << opt.Width
     << ", \"height\": " << opt.Height << ", \"volume\": " << opt.VolumeResolution
     << ", \"steps\": " << sc.Pass->GetNumberOfSteps()
     << ", \"step_size\": " << sc.Pass->GetStepSize() << ", \"integrator\": \"" << integ
     << "\", \"frame_times_s\": [";
  for (std::size_t i = 0; i < wall.size(); ++i)
  {
    js << (i ? ", " : "") << wall[i];
  }
  js << "], \"cpu_times_s\": [";
  for (std::size_t i = 0; i < cpu.size(); ++i)
  {
    js << (i ? ", " : "") << cpu[i];
  }
  js << "], \"median_s\": " << Median(wall) << ", \"median_cpu_s\": " << Median(cpu)
     << ", \"covered_px\": " << covered << ", \"lic_us_per_covered_px\": "
     << (covered ? 1e6 * Median(stageTimes["lic"]) / covered : 0.0)
     << ", \"stage_frames\": " << stageFrames << ", \"stages_s\": {";
  const char* sep = "";
  for (const char* st : Stages)
  {
    js << sep << "\"" << st << "\": " << Median(stageTimes[st]);
    sep = ", ";
  }
  js << "}}";
  std::cout << js.str() << "\n";
  const std::string json = Arg(argc, argv, "--json");
  if (!json.empty())
  {
    std::ofstream(json) << js.str() << "\n";
  }
  return 0;
}
