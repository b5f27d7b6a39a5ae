// SPDX-License-Identifier: BSD-3-Clause
// Several renderers in one render window, each with its own surface-LIC pass: two side by side
// (viewports [0, 0.5] and [0.5, 1] of the width) and a 2x2 grid, the teapot and the slice scenes
// in a checkerboard. Each renderer's LIC must be drawn
// in its own viewport: every viewport of the window equals a separate render of the same scene in
// a window of the viewport's size (>= 99.9% of pixels within 1/255, no pixel above 16/255), and
// the image shows streaks there. `--output DIR` writes the windows' images.
#include "PSLTestScenes.h"

#include "vtkRenderWindow.h"
#include "vtkRendererCollection.h"

#include <algorithm>
#include <cmath>
#include <iostream>

using namespace psltest;

namespace {
constexpr int Size = 300; // each viewport's width and height in pixels

// A scene of the given name for one Size x Size viewport, moved out of its own window.
Scene SceneForViewport(const std::string& name)
{
  SceneOptions opt;
  opt.Width = opt.Height = Size;
  Scene sc;
  MakeScene(name, opt, sc);
  sc.Window->RemoveRenderer(sc.Renderer);
  return sc;
}

// A pixel of the surface, not of the background (whose colour is the reference's corner pixel).
bool Surface(const float* c, const float* background)
{
  return std::fabs(c[0] - background[0]) + std::fabs(c[1] - background[1]) +
           std::fabs(c[2] - background[2]) >
         0.02f;
}

struct Stats
{
  double Within1 = 0;  // fraction of the viewport's pixels within 1/255 of the reference
  int Max = 0;         // the largest difference, in 1/255
  double Contrast = 0; // mean |grey difference| of horizontal surface neighbours (streaks)
};

// The viewport at pixel column x0, row y0 of a window image (w wide) against the reference.
Stats CompareViewport(
  const std::vector<float>& win, int w, int x0, int y0, const std::vector<float>& ref)
{
  Stats s;
  int within = 0;
  double contrast = 0;
  long pairs = 0;
  for (int y = 0; y < Size; ++y)
  {
    for (int x = 0; x < Size; ++x)
    {
      const float* a = &win[3 * ((y0 + y) * w + x0 + x)];
      const float* b = &ref[3 * (y * Size + x)];
      int d = 0;
      for (int c = 0; c < 3; ++c)
      {
        d = std::max(d, static_cast<int>(std::lround(std::fabs(a[c] - b[c]) * 255)));
      }
      within += d <= 1;
      s.Max = std::max(s.Max, d);
      const float* l = a - 3;
      // over the surface: both neighbours differ from the reference's background corner
      if (x > 0 && Surface(a, &ref[0]) && Surface(l, &ref[0]))
      {
        contrast += std::fabs((a[0] + a[1] + a[2]) - (l[0] + l[1] + l[2])) / 3;
        ++pairs;
      }
    }
  }
  s.Within1 = static_cast<double>(within) / (Size * Size);
  s.Contrast = pairs ? contrast / pairs : 0.0;
  return s;
}

// One layout: `cols` x `rows` renderers, each in its own viewport, showing the scenes `names`
// in a checkerboard (a renderer drawing into another's viewport shows the other scene there).
int RunLayout(const std::string names[2], int cols, int rows, const std::vector<float> refs[2],
  const std::string& output)
{
  vtkNew<vtkRenderWindow> window;
  window->SetOffScreenRendering(1);
  window->SetMultiSamples(0);
  window->SetSize(cols * Size, rows * Size);
  std::vector<Scene> scenes;
  for (int j = 0; j < rows; ++j)
  {
    for (int i = 0; i < cols; ++i)
    {
      scenes.push_back(SceneForViewport(names[(i + j) % 2]));
      vtkRenderer* ren = scenes.back().Renderer;
      ren->SetViewport(static_cast<double>(i) / cols, static_cast<double>(j) / rows,
        static_cast<double>(i + 1) / cols, static_cast<double>(j + 1) / rows);
      window->AddRenderer(ren);
    }
  }
  window->Render();
  if (!output.empty())
  {
    SavePNG(
      window, output + "/viewports_" + std::to_string(cols) + "x" + std::to_string(rows) + ".png");
  }
  int w = 0, h = 0;
  const std::vector<float> img = ReadRGB(window, w, h);
  int failures = 0;
  for (int j = 0; j < rows; ++j)
  {
    for (int i = 0; i < cols; ++i)
    {
      const std::string& name = names[(i + j) % 2];
      const Stats s = CompareViewport(img, w, i * Size, j * Size, refs[(i + j) % 2]);
      const bool ok = s.Within1 >= 0.999 && s.Max <= 16 && s.Contrast > 0.02;
      std::cout << name << " " << cols << "x" << rows << " viewport (" << i << ", " << j
                << "): " << s.Within1 << " within 1/255 of a separate render, max " << s.Max
                << "/255, neighbour contrast " << s.Contrast << "\n";
      failures +=
        ReportCheck(name + " " + std::to_string(cols) + "x" + std::to_string(rows) + " viewport (" +
                      std::to_string(i) + ", " + std::to_string(j) + ") is the separate render",
          ok);
    }
  }
  for (Scene& sc : scenes)
  {
    window->RemoveRenderer(sc.Renderer);
  }
  return failures;
}
}

int main(int argc, char* argv[])
{
  const std::string output = Arg(argc, argv, "--output");
  const std::string names[2] = { "teapot", "slice" };
  std::vector<float> refs[2];
  std::vector<Scene> singles(2);
  for (int k = 0; k < 2; ++k)
  {
    SceneOptions opt;
    opt.Width = opt.Height = Size;
    MakeScene(names[k], opt, singles[k]);
    singles[k].Window->Render();
    int w = 0, h = 0;
    refs[k] = ReadRGB(singles[k].Window, w, h);
    if (w != Size || h != Size)
    {
      std::cerr << "FAIL: the reference window is " << w << "x" << h << "\n";
      return 1;
    }
  }
  int failures = RunLayout(names, 2, 1, refs, output);
  failures += RunLayout(names, 2, 2, refs, output);
  std::cout << (failures ? "RESULT: FAIL" : "RESULT: PASS") << "\n";
  return failures ? 1 : 0;
}
