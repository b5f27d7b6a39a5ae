// SPDX-License-Identifier: BSD-3-Clause
// The demo: the Utah teapot rotating about its main axis inside Crawfis' tornado (a 128^3 vector
// volume sampled per fragment), rendered with the surface-LIC pass to PNG images, with a timing
// table (wall time per frame and per stage).
//
//   psl_demo --output DIR [--frames 12] [--width 800] [--height 800] [--volume 128]
#include "PSLTestScenes.h"

#include "vtkCamera.h"
#include "vtkOpenGLRenderWindow.h"
#include "vtkPSLFrameReport.h"

#include <chrono>
#include <cstdio>
#include <fstream>
#include <iostream>

using namespace psltest;

int main(int argc, char* argv[])
{
  const std::string out = Arg(argc, argv, "--output", ".");
  const int frames = std::stoi(Arg(argc, argv, "--frames", "12"));
  SceneOptions opt;
  opt.Width = std::stoi(Arg(argc, argv, "--width", "800"));
  opt.Height = std::stoi(Arg(argc, argv, "--height", "800"));
  opt.VolumeResolution = std::stoi(Arg(argc, argv, "--volume", "128"));
  opt.TeapotResolution = 12;
  Scene sc;
  MakeScene("teapot", opt, sc);
  sc.Pass->MeasureStageTimesOn();
  auto* ogl = vtkOpenGLRenderWindow::SafeDownCast(sc.Window);
  std::ofstream table(out + "/timings.txt");
  char line[256];
  std::snprintf(line, sizeof(line), "%-5s %-8s %10s %10s %10s %10s %10s\n", "frame", "angle",
    "frame_ms", "delegate", "project", "lic", "shade");
  std::cout << line;
  table << line;
  const double step = 360.0 / std::max(frames, 1);
  for (int k = 0; k < frames; ++k)
  {
    sc.Actor->SetOrientation(0, 0, k * step);
    const auto t0 = std::chrono::steady_clock::now();
    sc.Window->Render();
    ogl->WaitForCompletion();
    const double ms =
      1e3 * std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    char name[64];
    std::snprintf(name, sizeof(name), "/teapot_%02d.png", k);
    SavePNG(sc.Window, out + name);
    std::snprintf(line, sizeof(line), "%-5d %-8.1f %10.1f %10.1f %10.1f %10.1f %10.1f\n", k,
      k * step, ms, 1e3 * sc.Pass->GetLastFrame()->GetStageTime("delegate"),
      1e3 * sc.Pass->GetLastFrame()->GetStageTime("projection"),
      1e3 * sc.Pass->GetLastFrame()->GetStageTime("lic"),
      1e3 * sc.Pass->GetLastFrame()->GetStageTime("shade"));
    std::cout << line;
    table << line;
  }
  std::cout << "stage plan of the last frame:\n" << sc.Pass->GetLastFrame()->GetStagePlan();
  return 0;
}
