// SPDX-License-Identifier: BSD-3-Clause
// Image regression test: renders a scene with the surface-LIC pass (default settings) and compares
// the image with a baseline PNG through VTK's vtkImageDifference (thresholded error <= 10, VTK's
// default regression threshold). `--update-baseline` writes the baseline instead.
#include "PSLTestScenes.h"
#include "vtkPSLFrameReport.h"

#include <cmath>
#include <iostream>

using namespace psltest;

int main(int argc, char* argv[])
{
  const std::string sceneName = Arg(argc, argv, "--scene", "teapot");
  const std::string baseline = Arg(argc, argv, "--baseline");
  const std::string output = Arg(argc, argv, "--output", sceneName + ".png");
  SceneOptions opt;
  Scene sc;
  if (!MakeScene(sceneName, opt, sc))
  {
    std::cerr << "unknown scene " << sceneName << "\n";
    return 1;
  }
  if (HasFlag(argc, argv, "--plain"))
  {
    sc.Pass->RemoveAllLICProps(); // for comparison: the same scene without LIC
  }
  sc.Window->Render();
  SavePNG(sc.Window, output);
  std::cout << "wrote " << output << "\nstage plan:\n" << sc.Pass->GetLastFrame()->GetStagePlan();
  if (HasFlag(argc, argv, "--update-baseline"))
  {
    return SavePNG(sc.Window, baseline) ? 0 : 1;
  }
  // The LIC must actually be there: covered pixels vary (streaks), not a flat surface colour.
  int w, h;
  const std::vector<float> rgb = ReadRGB(sc.Window, w, h);
  double sum = 0, sum2 = 0;
  std::size_t n = 0;
  const float bg[3] = { 0.1f, 0.1f, 0.15f };
  for (int k = 0; k < w * h; ++k)
  {
    const float* c = &rgb[3 * k];
    if (std::fabs(c[0] - bg[0]) + std::fabs(c[1] - bg[1]) + std::fabs(c[2] - bg[2]) < 0.02f)
    {
      continue;
    }
    const double l = (c[0] + c[1] + c[2]) / 3;
    sum += l;
    sum2 += l * l;
    ++n;
  }
  const double mean = n ? sum / n : 0;
  const double sd = n ? std::sqrt(std::max(0.0, sum2 / n - mean * mean)) : 0;
  std::cout << "surface pixels " << n << ", luminance mean " << mean << " sd " << sd << "\n";
  if (n < static_cast<std::size_t>(w * h / 20) || sd < 0.05)
  {
    std::cerr << "FAIL: no LIC texture on the surface\n";
    return 1;
  }
  const double err = CompareWithBaseline(sc.Window, baseline);
  if (err < 0 || err > 10.0)
  {
    std::cerr << "FAIL: image differs from the baseline " << baseline << " (see " << output
              << ")\n";
    return 1;
  }
  return 0;
}
