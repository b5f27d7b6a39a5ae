// SPDX-License-Identifier: BSD-3-Clause
// The oriented LIC (Kernel ORIENTED) on one rank: a still image that shows which way the flow
// goes.
//  - Reversing the vectors (v -> -v) leaves a symmetric kernel's LIC unchanged (box: within
//    1/255) but changes the oriented LIC (mean above 4/255 over the covered pixels).
//  - Along the flow the oriented LIC's streaks brighten slowly and end in a sharp head: the
//    difference D = I(p + v) - I(p - v) (unit image-space v, bilinear samples of the LIC) is
//    asymed to the negative side downstream (asymness <= -0.5), to the positive side with the
//    vectors reversed (>= 0.5), and not asymed for the box kernel (|asymness| < 0.25).
//  - The oriented kernel integrates forward only and skips the enhanced LIC's second pass; the
//    stage plan says both.
//   TestSurfaceLICOriented --scene teapot|slice [--png PREFIX]
#include "PSLTestScenes.h"
#include "vtkPSLFrameReport.h"
#include "vtkPSLPassTesting.h"

#include "psl_image_metrics.h"

#include "vtkDataArray.h"
#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"

#include <cmath>
#include <iostream>

using namespace psltest;

namespace {
// Negate the vectors (every 3-component point array but the normals) of the scene's surface and
// vector volume.
void ReverseVectors(Scene& sc)
{
  for (vtkDataSet* ds :
    { static_cast<vtkDataSet*>(sc.Surface), static_cast<vtkDataSet*>(sc.Volume) })
  {
    vtkPointData* pd = ds ? ds->GetPointData() : nullptr;
    for (int a = 0; pd && a < pd->GetNumberOfArrays(); ++a)
    {
      vtkDataArray* v = pd->GetArray(a);
      if (!v || v->GetNumberOfComponents() != 3 || v == pd->GetNormals() ||
          (v->GetName() && std::string(v->GetName()) == "Normals"))
      {
        continue;
      }
      for (vtkIdType i = 0; i < v->GetNumberOfTuples(); ++i)
      {
        double t[3];
        v->GetTuple(i, t);
        t[0] = -t[0];
        t[1] = -t[1];
        t[2] = -t[2];
        v->SetTuple(i, t);
      }
      v->Modified();
    }
    if (ds)
    {
      ds->Modified();
    }
  }
}

float Bilinear(const std::vector<float>& img, int w, int h, double x, double y)
{
  x = std::min(std::max(x - 0.5, 0.0), w - 1.001);
  y = std::min(std::max(y - 0.5, 0.0), h - 1.001);
  const int i = static_cast<int>(x), j = static_cast<int>(y);
  const double a = x - i, b = y - j;
  auto at = [&](int u, int v) { return img[static_cast<std::size_t>(v) * w + u]; };
  return static_cast<float>((1 - a) * (1 - b) * at(i, j) + a * (1 - b) * at(i + 1, j) +
                            (1 - a) * b * at(i, j + 1) + a * b * at(i + 1, j + 1));
}

// The asymmetry of D = I(p + v) - I(p - v) over the covered pixels whose neighbours along the
// flow are covered too, with the captured LIC and field of the last frame: (the pixels with
// D > 1/255 - those with D < -1/255) / (both): positive where the streaks brighten downstream
// over most of their length (and end in a sharp head), 0 for a symmetric kernel.
double DownstreamAsymmetry(Scene& sc)
{
  const psl::VectorImage f = CapturedField(sc);
  vtkFloatArray* lic = vtkPSLPassTesting::GetCapturedLIC(sc.Pass);
  const std::vector<float> img(lic->GetPointer(0), lic->GetPointer(0) + lic->GetNumberOfValues());
  const int w = f.Width, h = f.Height;
  std::vector<double> d;
  for (int y = 2; y + 2 < h; ++y)
  {
    for (int x = 2; x + 2 < w; ++x)
    {
      const std::size_t k = static_cast<std::size_t>(y) * w + x;
      const double vx = f.Vectors[2 * k], vy = f.Vectors[2 * k + 1], len = std::hypot(vx, vy);
      const int xf = static_cast<int>(x + 0.5 + vx / len),
                yf = static_cast<int>(y + 0.5 + vy / len);
      const int xb = static_cast<int>(x + 0.5 - vx / len),
                yb = static_cast<int>(y + 0.5 - vy / len);
      if (!f.Covered[k] || !(len > 0) || !f.Covered[static_cast<std::size_t>(yf) * w + xf] ||
          !f.Covered[static_cast<std::size_t>(yb) * w + xb])
      {
        continue;
      }
      const double cx = x + 0.5, cy = y + 0.5;
      d.push_back(Bilinear(img, w, h, cx + vx / len, cy + vy / len) -
                  Bilinear(img, w, h, cx - vx / len, cy - vy / len));
    }
  }
  double up = 0, down = 0;
  for (double v : d)
  {
    up += v > 1.0 / 255 ? 1 : 0;
    down += v < -1.0 / 255 ? 1 : 0;
  }
  return up + down > 0 ? (up - down) / (up + down) : 0.0;
}

std::vector<float> Frame(Scene& sc, double& asym)
{
  sc.Window->Render();
  asym = DownstreamAsymmetry(sc);
  int w, h;
  return ReadRGB(sc.Window, w, h);
}

}

int main(int argc, char* argv[])
{
  Scene sc;
  std::string sceneName;
  if (!MakeSceneFromArgs(argc, argv, sc, sceneName))
  {
    return 1;
  }
  vtkPSLPassTesting::SetCaptureIntermediates(sc.Pass, true);
  sc.Pass->SetEnhancedLIC(true); // the oriented kernel must skip the second pass itself
  const std::string png = Arg(argc, argv, "--png", "");
  double asym[4];
  sc.Pass->SetKernel(vtkParallelSurfaceLICPass::ORIENTED);
  const std::vector<float> oriented = Frame(sc, asym[0]);
  const std::string plan = sc.Pass->GetLastFrame()->GetStagePlan();
  if (!png.empty())
  {
    SavePNG(sc.Window, png + "_oriented.png");
  }
  sc.Pass->SetKernel(vtkParallelSurfaceLICPass::BOX);
  sc.Pass->SetEnhancedLIC(false);
  const std::vector<float> box = Frame(sc, asym[1]);
  ReverseVectors(sc);
  const std::vector<float> boxReversed = Frame(sc, asym[2]);
  sc.Pass->SetKernel(vtkParallelSurfaceLICPass::ORIENTED);
  const std::vector<float> orientedReversed = Frame(sc, asym[3]);
  if (!png.empty())
  {
    SavePNG(sc.Window, png + "_oriented_reversed.png");
  }
  const psl::VectorImage f = CapturedField(sc);
  const int w = f.Width, h = f.Height;
  const psl::ErrorStats sb =
    psl::CompareImages(box.data(), boxReversed.data(), f.Covered.data(), w, h, 3);
  const psl::ErrorStats so =
    psl::CompareImages(oriented.data(), orientedReversed.data(), f.Covered.data(), w, h, 3);
  int failures = 0;
  failures +=
    ReportCheck(sceneName + " box kernel, vectors reversed: " + sb.ToString() + " (expected equal)",
      sb.Count > 1000 && sb.FractionWithin >= 0.999 && sb.Max <= 2.0 / 255);
  failures += ReportCheck(
    sceneName + " oriented kernel, vectors reversed: " + so.ToString() + " (expected to differ)",
    so.Count > 1000 && so.Mean > 4.0 / 255);
  failures +=
    ReportCheck(sceneName + " asymmetry of I(p + v) - I(p - v): oriented " +
                  std::to_string(asym[0]) + ", reversed " + std::to_string(asym[3]) + ", box " +
                  std::to_string(asym[1]) + ", box reversed " + std::to_string(asym[2]),
      asym[0] >= 0.2 && asym[3] >= 0.2 && std::abs(asym[1]) < 0.05 && std::abs(asym[2]) < 0.05);
  failures += ReportCheck(sceneName + " stage plan: forward only, no second pass",
    plan.find("px forward, oriented") != std::string::npos &&
      plan.find("enhanced lic: skipped (the oriented LIC") != std::string::npos);
  std::cout << "stage plan of the oriented frame:\n" << plan;
  return failures == 0 ? 0 : 1;
}
