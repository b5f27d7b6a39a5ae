// SPDX-License-Identifier: BSD-3-Clause
// The projection stage's two ways of drawing the vectors, on the same surface, view and targets
// (vtkPSLProjectionStage::Project()):
//  - "own": the stage's own buffer objects and shader (DrawPath::Own: chunk culling to
//    the projected rows and, for bricks, to each brick; a frustum restricted to the rows), the
//    path it used before issue 13;
//  - "mapper": a vtkOpenGLPolyDataMapper per surface with shader replacements (DrawPath::Mapper,
//    the default except for bricks).
// The vectors are point vectors (--field points), sampled from the scene's vector volume
// (--field volume) or from `--bricks k` of the volume's 8 bricks (--field bricks: a rank's part of
// a bricked field). For the whole viewport and for a stripe of 1/8 of it plus 11-row zones: the
// median wall time with glFinish() of interleaved repetitions (alternating which goes first), and
// the largest difference between the two vector images (they must agree). Prints a table and one
// JSON line.
//   psl_bench_projection [--scene teapot-points|slice|teapot] [--field points|volume|bricks]
//                        [--bricks 1] [--volume 64] [--size 800] [--reps 21]
#include "PSLTestScenes.h"

#include "vtkFloatArray.h"
#include "vtkImageData.h"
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

// The first `count` of the volume's 8 bricks (a 2x2x2 split), uploaded and assigned their owned
// bounds as a bricked frame does.
std::vector<vtkSmartPointer<vtkImageData>> Bricks(vtkImageData* volume, int count,
  vtkPSLSurfaceGeometry* geometry, vtkOpenGLRenderWindow* ctx, const std::string& array)
{
  psl::Extent whole = psltest::ImageExtent(volume);
  const std::vector<psl::Extent> split = psl::SplitExtent(whole, 8);
  std::vector<vtkSmartPointer<vtkImageData>> held;
  std::vector<psl::BrickGrid> grids;
  for (std::size_t k = 0; k < split.size(); ++k)
  {
    const psl::Extent& e = split[k];
    held.push_back(psltest::ExtractBrick(volume, e));
    psl::BrickGrid g;
    g.E = e;
    volume->GetOrigin(g.Origin);
    volume->GetSpacing(g.Spacing);
    grids.push_back(g);
  }
  held.resize(static_cast<std::size_t>(std::max(1, std::min(count, 8))));
  std::vector<vtkImageData*> mine(held.begin(), held.end());
  geometry->UploadVolumes(mine, array, ctx);
  std::string error;
  if (!geometry->AssignBricks(mine, grids, 0, whole, error))
  {
    std::printf("bricks: %s\n", error.c_str());
    held.clear();
  }
  return held;
}

// One case: both paths `reps` times, interleaved; appends the table row and the JSON object.
void RunCase(const char* name, vtkPSLProjectionStage::Request r, vtkPSLProjectionStage* own,
  vtkPSLProjectionStage* byMapper, int reps, std::string& json)
{
  r.Path = vtkPSLProjectionStage::Request::DrawPath::Own;
  vtkPSLProjectionStage::Request m = r;
  m.Path = vtkPSLProjectionStage::Request::DrawPath::Mapper;
  std::vector<double> tOwn, tMapper;
  std::size_t triangles = 0, mapperTriangles = 0;
  int props = 0;
  std::string error;
  for (int k = 0; k < reps + 2; ++k)
  {
    // alternate the order (the first draw after a glFinish() may pay for the pipeline's start)
    double t[2] = { 0, 0 };
    for (int order = 0; order < 2; ++order)
    {
      const int which = (order + k) % 2;
      glFinish();
      const double t0 = Seconds();
      if (which == 0)
      {
        own->Project(r, triangles, props, error);
      }
      else
      {
        byMapper->Project(m, mapperTriangles, props, error);
      }
      glFinish();
      t[which] = Seconds() - t0;
    }
    if (k >= 2) // the first two build buffers and compile shaders
    {
      tOwn.push_back(t[0]);
      tMapper.push_back(t[1]);
    }
  }
  // the same vectors? (both stages' rows start at r.RowBegin)
  vtkNew<vtkFloatArray> ov, mv;
  own->ReadVectors(r.Width, r.RowEnd - r.RowBegin, ov);
  byMapper->ReadVectors(r.Width, r.RowEnd - r.RowBegin, mv);
  double maxDiff = 0;
  for (vtkIdType i = 0; i < mv->GetNumberOfValues(); ++i)
  {
    maxDiff = std::max(maxDiff, std::fabs(double(mv->GetValue(i)) - ov->GetValue(i)));
  }
  const double mo = 1e3 * Median(tOwn), mm = 1e3 * Median(tMapper);
  std::printf("| %s (%zu / %zu triangles drawn) | %.2f | %.2f | %.2f | %.2g |\n", name, triangles,
    mapperTriangles, mo, mm, mm / mo, maxDiff);
  char buf[320];
  std::snprintf(buf, sizeof(buf),
    "%s{\"case\": \"%s\", \"own_ms\": %.3f, \"mapper_ms\": %.3f, \"own_triangles\": %zu, "
    "\"mapper_triangles\": %zu, \"max_diff\": %.3g}",
    json.back() == '[' ? "" : ", ", name, mo, mm, triangles, mapperTriangles, maxDiff);
  json += buf;
}
}

int main(int argc, char* argv[])
{
  const std::string name = psltest::Arg(argc, argv, "--scene", "teapot-points");
  const std::string field = psltest::Arg(argc, argv, "--field", "points");
  const int bricks = std::stoi(psltest::Arg(argc, argv, "--bricks", "1"));
  const int size = std::stoi(psltest::Arg(argc, argv, "--size", "800"));
  const int reps = std::stoi(psltest::Arg(argc, argv, "--reps", "21"));
  psltest::SceneOptions opt;
  opt.Width = opt.Height = size;
  opt.VolumeResolution = std::stoi(psltest::Arg(argc, argv, "--volume", "64"));
  psltest::Scene scene;
  if (!psltest::MakeScene(name, opt, scene) ||
      (field != "points" && field != "volume" && field != "bricks"))
  {
    std::printf("unknown scene %s or field %s\n", name.c_str(), field.c_str());
    return 1;
  }
  scene.Window->Render(); // the pass's frame: the GL context, the camera and the lights
  auto* ctx = vtkOpenGLRenderWindow::SafeDownCast(scene.Window);
  ctx->MakeCurrent();
  const int w = size, h = size;
  const bool volumeMode = field != "points";
  vtkNew<vtkPSLSurfaceGeometry> geometry;
  vtkNew<vtkPSLProjectionStage> own, byMapper;
  std::string why;
  if (!own->Allocate(ctx, w, h, h) || !byMapper->Allocate(ctx, w, h, h) ||
      geometry->Classify(scene.Actor, volumeMode, "Velocity", why) !=
        vtkPSLSurfaceGeometry::Verdict::Lic)
  {
    std::printf("could not set up the projection stage: %s\n", why.c_str());
    return 1;
  }
  std::vector<vtkSmartPointer<vtkImageData>> held;
  std::vector<vtkActor*> actors{ scene.Actor };
  vtkPSLProjectionStage::Request r;
  r.Renderer = scene.Renderer;
  r.Actors = &actors;
  r.Geometry = geometry;
  r.VectorArray = "Velocity";
  r.VolumeMode = volumeMode;
  if (field == "volume")
  {
    geometry->UploadVolumes({ scene.Volume }, "", ctx);
    r.Volumes = 1;
  }
  else if (field == "bricks")
  {
    held = Bricks(scene.Volume, bricks, geometry, ctx, "");
    r.Volumes = held.size();
    r.BricksOnly = true;
  }
  r.Normalize = true;
  r.Width = w;
  r.Height = h;
  const int zone = 11, sb = 3 * h / 8, se = h / 2;
  std::printf("| %s, %s%s, %dx%d | own (ms) | mapper (ms) | mapper / own | max |diff| |\n"
              "|---|---|---|---|---|\n",
    name.c_str(), field.c_str(), field == "bricks" ? (" " + std::to_string(r.Volumes)).c_str() : "",
    w, h);
  std::string json = "{\"scene\": \"" + name + "\", \"field\": \"" + field +
                     "\", \"volumes\": " + std::to_string(r.Volumes) +
                     ", \"size\": " + std::to_string(size) + ", \"cases\": [";
  r.RowBegin = 0;
  r.RowEnd = h;
  RunCase("whole viewport", r, own, byMapper, reps, json);
  r.RowBegin = sb - zone;
  r.RowEnd = se + zone;
  RunCase("stripe 1/8 + zones", r, own, byMapper, reps, json);
  json += "]}";
  std::printf("%s\n", json.c_str());
  return 0;
}
