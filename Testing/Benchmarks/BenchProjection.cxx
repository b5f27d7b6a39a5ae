// SPDX-License-Identifier: BSD-3-Clause
// The projection stage's two ways of drawing point vectors, on the same surface, view and
// targets (vtkPSLProjectionStage::Project()):
//  - "own": the stage's own buffer objects and shader (Request::OwnGeometry: chunk culling to
//    the projected rows, a frustum restricted to them), the path it used before issue 13;
//  - "mapper": a vtkOpenGLPolyDataMapper per surface with shader replacements (the default).
// For the whole viewport and for a stripe of 1/8 of it plus 11-row zones: the median wall time
// with glFinish() of interleaved repetitions (alternating which goes first), and the largest
// difference between the two vector images (they must agree). Prints a table and one JSON line.
//   psl_bench_projection [--scene teapot-points|slice] [--size 800] [--reps 21]
#include "PSLTestScenes.h"

#include "vtkFloatArray.h"
#include "vtkNew.h"
#include "vtkOpenGLRenderWindow.h"
#include "vtkPSLProjectionStage.h"
#include "vtkPSLSurfaceGeometry.h"
#include "vtk_glew.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

namespace {
double Seconds()
{
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

double Median(std::vector<double> v)
{
  std::sort(v.begin(), v.end());
  return v.empty() ? 0.0 : v[v.size() / 2];
}
}

int main(int argc, char* argv[])
{
  const std::string name = psltest::Arg(argc, argv, "--scene", "teapot-points");
  const int size = std::stoi(psltest::Arg(argc, argv, "--size", "800"));
  const int reps = std::stoi(psltest::Arg(argc, argv, "--reps", "21"));
  psltest::SceneOptions opt;
  opt.Width = opt.Height = size;
  psltest::Scene scene;
  if (!psltest::MakeScene(name, opt, scene))
  {
    std::printf("unknown scene %s\n", name.c_str());
    return 1;
  }
  scene.Window->Render(); // the pass's frame: the GL context, the camera and the lights
  auto* ctx = vtkOpenGLRenderWindow::SafeDownCast(scene.Window);
  ctx->MakeCurrent();
  const int w = size, h = size;
  vtkNew<vtkPSLSurfaceGeometry> geometry;
  vtkNew<vtkPSLProjectionStage> own;
  std::string why, error;
  if (!own->Allocate(ctx, w, h, h) || geometry->Classify(scene.Actor, false, "Velocity", why) !=
                                        vtkPSLSurfaceGeometry::Verdict::Lic)
  {
    std::printf("could not set up the projection stage: %s\n", why.c_str());
    return 1;
  }
  vtkNew<vtkPSLProjectionStage> byMapper;
  byMapper->Allocate(ctx, w, h, h);
  std::vector<vtkActor*> actors{ scene.Actor };
  struct Case
  {
    const char* Name;
    int Begin, End;
  };
  const int zone = 11, sb = 3 * h / 8, se = h / 2;
  const Case cases[] = { { "whole viewport", 0, h },
    { "stripe 1/8 + zones", sb - zone, se + zone } };
  std::printf("| scene %s %dx%d | own (ms) | mapper (ms) | mapper / own | max |diff| |\n"
              "|---|---|---|---|---|\n",
    name.c_str(), w, h);
  std::string json =
    "{\"scene\": \"" + name + "\", \"size\": " + std::to_string(size) + ", \"cases\": [";
  for (const Case& c : cases)
  {
    vtkPSLProjectionStage::Request r;
    r.Renderer = scene.Renderer;
    r.Actors = &actors;
    r.Geometry = geometry;
    r.VectorArray = "Velocity";
    r.Normalize = true;
    r.Width = w;
    r.Height = h;
    r.RowBegin = c.Begin;
    r.RowEnd = c.End;
    r.OwnGeometry = true;
    vtkPSLProjectionStage::Request m = r;
    m.OwnGeometry = false;
    std::vector<double> tOwn, tMapper;
    std::size_t triangles = 0;
    int props = 0;
    for (int k = 0; k < reps + 2; ++k)
    {
      // alternate the order (the first draw after a glFinish() may pay for the pipeline's start)
      double a = 0, b = 0;
      for (int order = 0; order < 2; ++order)
      {
        glFinish();
        const double t0 = Seconds();
        if ((order + k) % 2 == 0)
        {
          own->Project(r, triangles, props, error);
          glFinish();
          a = Seconds() - t0;
        }
        else
        {
          byMapper->Project(m, triangles, props, error);
          glFinish();
          b = Seconds() - t0;
        }
      }
      if (k >= 2) // the first two build buffers and compile shaders
      {
        tOwn.push_back(a);
        tMapper.push_back(b);
      }
    }
    // the same vectors? (own's rows start at c.Begin; covered where either is non-zero)
    vtkNew<vtkFloatArray> ov;
    own->ReadVectors(w, c.End - c.Begin, ov);
    vtkNew<vtkFloatArray> mv;
    byMapper->ReadVectors(w, c.End - c.Begin, mv);
    double maxDiff = 0;
    for (vtkIdType i = 0; i < mv->GetNumberOfValues(); ++i)
    {
      maxDiff = std::max(maxDiff, std::fabs(double(mv->GetValue(i)) - ov->GetValue(i)));
    }
    const double mo = 1e3 * Median(tOwn), mm = 1e3 * Median(tMapper);
    std::printf("| %s (%zu triangles) | %.2f | %.2f | %.2f | %.2g |\n", c.Name, triangles, mo, mm,
      mm / mo, maxDiff);
    char buf[256];
    std::snprintf(buf, sizeof(buf),
      "%s{\"case\": \"%s\", \"own_ms\": %.3f, \"mapper_ms\": %.3f, \"max_diff\": %.3g}",
      &c == cases ? "" : ", ", c.Name, mo, mm, maxDiff);
    json += buf;
  }
  json += "]}";
  std::printf("%s\n", json.c_str());
  return 0;
}
