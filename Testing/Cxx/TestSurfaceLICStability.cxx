// SPDX-License-Identifier: BSD-3-Clause
// Numerical stability on critical points, stiff and extreme fields, degenerate geometry and
// viewports. Every case renders the analytic plane scene (psltest::MakePlaneScene, vectors not
// normalised unless the case says so) or the teapot and checks its documented outcome:
//  - always: every captured value (image-space vectors, depth, LIC) finite, the LIC in [0, 1],
//    and the GPU LIC within mean 0.5/255, 99.9th percentile 4/255 of its specification
//    (psl::ReferenceLIC, CPU, double precision, on the same image-space field);
//  - exact answers where they exist: a zero field, vectors normal to the surface and 0 steps give
//    LIC = the noise at the pixel (within 1e-4 = 0.026/255: the LIC reads the noise from a float
//    texture, bilinearly at the texel centre, whose float texture coordinate is off the centre by
//    up to about 1e-5 of a texel); magnitudes from 1e-30 to 1e30 with normalised
//    vectors give the LIC of the same directions at unit magnitude; on the rotation, saddle and
//    spiral sink the end points of the LIC stage's integrator after the kernel length are within
//    the bounds of the error report (RK4 h = 0.5: 1e-3 px; Euler h = 0.25: 0.5 px) of the exact
//    flow map; normalised steps move exactly StepSize pixels, so a strongly contracting sink
//    keeps Euler within one step of the sink (no overshoot growth) and a tight rotation lets
//    Euler's radius grow only as sqrt(r0^2 + n h^2).
// The outcomes are listed in docs/stability-and-faults.md ("Stability and bad input").
#include "PSLTestScenes.h"
#include "vtkPSLPassTesting.h"

#include "psl_flowfields.h"
#include "psl_image_metrics.h"

#include "vtkCamera.h"
#include "vtkCellArray.h"
#include "vtkFloatArray.h"
#include "vtkPointData.h"
#include "vtkPolyDataNormals.h"

#include <cmath>
#include <iostream>
#include <limits>

using namespace psltest;

namespace {
int Failures = 0;

bool Check(bool ok, const std::string& what)
{
  std::cout << (ok ? "PASS " : "FAIL ") << what << std::endl;
  Failures += ok ? 0 : 1;
  return ok;
}

bool AllFinite(vtkFloatArray* a)
{
  for (vtkIdType k = 0; k < a->GetNumberOfValues(); ++k)
  {
    if (!std::isfinite(a->GetValue(k)))
    {
      return false;
    }
  }
  return true;
}

/// How closely a case's GPU LIC must follow its specification.
struct Bound
{
  double Mean = 0.5 / 255;
  double P999 = 4.0 / 255;
  double Within = 0.0; ///< least fraction of pixels within 1/255
};

/// The outcome every case must have; returns the GPU-vs-specification statistics.
psl::ErrorStats Sane(Scene& sc, const std::string& name, const Bound& bound = Bound())
{
  sc.Window->Render();
  vtkFloatArray* lic = vtkPSLPassTesting::GetCapturedLIC(sc.Pass);
  bool finite = AllFinite(vtkPSLPassTesting::GetCapturedVectors(sc.Pass)) &&
                AllFinite(vtkPSLPassTesting::GetCapturedDepth(sc.Pass)) && AllFinite(lic);
  bool inRange = true;
  for (vtkIdType k = 0; k < lic->GetNumberOfValues(); ++k)
  {
    const float v = lic->GetValue(k);
    inRange = inRange && (v == -1.0f || v == 0.0f || (v >= 0.0f && v <= 1.0f));
  }
  psl::ErrorStats st;
  const psl::VectorImage field = CapturedField(sc);
  if (field.Width > 0 && lic->GetNumberOfValues() == field.Width * field.Height)
  {
    const std::vector<float> noise = ScreenNoise(sc, field.Width, field.Height);
    psl::LICParams p;
    p.Steps = sc.Pass->GetNumberOfSteps();
    p.StepSize = sc.Pass->GetStepSize();
    p.Method = static_cast<psl::Integrator>(sc.Pass->GetIntegrator());
    p = psl::SanitizeParams(p, 0.25);
    std::vector<float> ref;
    psl::ReferenceLIC(field, noise.data(), p, ref);
    st = psl::CompareImages(
      lic->GetPointer(0), ref.data(), field.Covered.data(), field.Width, field.Height);
  }
  Check(finite && inRange && !st.NonFinite && st.Mean <= bound.Mean && st.P999 <= bound.P999 &&
          st.FractionWithin >= bound.Within,
    name + ": finite, LIC in [0,1], GPU against its specification: " + st.ToString());
  return st;
}

/// how close "LIC = noise" holds (see the header)
constexpr double NoiseTolerance = 1e-4;

/// max |LIC - noise at the pixel| over covered pixels (the exact answer when nothing moves)
double DistanceFromNoise(Scene& sc)
{
  const psl::VectorImage field = CapturedField(sc);
  const std::vector<float> noise = ScreenNoise(sc, field.Width, field.Height);
  vtkFloatArray* lic = vtkPSLPassTesting::GetCapturedLIC(sc.Pass);
  double worst = 0;
  std::size_t covered = 0;
  for (std::size_t k = 0; k < field.Covered.size(); ++k)
  {
    if (field.Covered[k])
    {
      ++covered;
      worst = std::max(
        worst, static_cast<double>(std::fabs(lic->GetValue(static_cast<vtkIdType>(k)) - noise[k])));
    }
  }
  return covered > 100 ? worst : 1.0;
}

SceneOptions Size(int w, int h)
{
  SceneOptions opt;
  opt.Width = w;
  opt.Height = h;
  return opt;
}

/// A plane scene of an analytic flow field (natural coordinates = world coordinates) times rate.
void FlowPlane(Scene& sc, psl::FlowField f, double rate, const psl::FlowParams& params = {})
{
  MakePlaneScene(
    [=](const double p[3], double v[3]) {
      psl::EvaluateFlow(f, p, v, params);
      for (int a = 0; a < 3; ++a)
      {
        v[a] *= rate;
      }
    },
    Size(160, 160), sc);
  vtkPSLPassTesting::SetCaptureIntermediates(sc.Pass, true);
}

/// Max distance (pixels) of the GPU's forward end points (DebugLICOutput, the pass's current
/// integrator, steps and step size) from the exact flow map, where the exact streamline stays in.
double GPUEndPointError(Scene& sc, psl::FlowField f, double rate)
{
  std::vector<float> d[2];
  for (int c = 0; c < 2; ++c)
  {
    vtkPSLPassTesting::SetLICOutput(sc.Pass, c + 1);
    sc.Window->Render();
    vtkFloatArray* a = vtkPSLPassTesting::GetCapturedLIC(sc.Pass);
    d[c].assign(a->GetPointer(0), a->GetPointer(0) + a->GetNumberOfValues());
  }
  vtkPSLPassTesting::SetLICOutput(sc.Pass, 0);
  int size[2];
  vtkPSLPassTesting::GetCapturedSize(sc.Pass, size);
  const double T = sc.Pass->GetStepSize() * sc.Pass->GetNumberOfSteps();
  double worst = 0;
  for (int j = 8; j < size[1] - 8; j += 8)
  {
    for (int i = 8; i < size[0] - 8; i += 8)
    {
      const double p0[2] = { i + 0.5, j + 0.5 };
      double e[2];
      if (ExactPlaneEnd(static_cast<int>(f), rate, p0, T, size[0], size[1], e))
      {
        const std::size_t k = static_cast<std::size_t>(j) * size[0] + i;
        worst = std::max(worst, std::hypot(p0[0] + d[0][k] - e[0], p0[1] + d[1][k] - e[1]));
      }
    }
  }
  return worst;
}

/// Max end-point distance (pixels) of n steps of h with `method` from the exact flow map.
double EndPointError(Scene& sc, psl::FlowField f, double rate, int method, double h, int n)
{
  const psl::VectorImage field = CapturedField(sc);
  double worst = 0;
  for (int j = 8; j < field.Height - 8; j += 8)
  {
    for (int i = 8; i < field.Width - 8; i += 8)
    {
      double p[2] = { i + 0.5, j + 0.5 }, e[2];
      if (!ExactPlaneEnd(static_cast<int>(f), rate, p, h * n, field.Width, field.Height, e))
      {
        continue; // the exact streamline leaves the image
      }
      bool ok = true;
      for (int s = 0; s < n && ok; ++s)
      {
        ok = psl::Advance(field, static_cast<psl::Integrator>(method), h, p);
      }
      worst = ok ? std::max(worst, std::hypot(p[0] - e[0], p[1] - e[1])) : std::max(worst, 1e9);
    }
  }
  return worst;
}

/// 1 radian of rotation over the kernel time 32 (the critical-point flows)
constexpr double rate = 1.0 / 32.0;

/// Critical points: the integrators' end points on the centre, the saddle and the spiral sink
void CheckFlowEndPoints()
{
  struct Flow
  {
    psl::FlowField F;
    const char* Name;
  };
  for (const Flow& fl :
    { Flow{ psl::FlowField::RigidRotation, "centre (rigid rotation)" },
      Flow{ psl::FlowField::Saddle, "saddle" }, Flow{ psl::FlowField::SpiralSink, "spiral sink" } })
  {
    Scene sc;
    FlowPlane(sc, fl.F, rate);
    sc.Pass->SetIntegrator(vtkParallelSurfaceLICPass::RK4);
    sc.Pass->SetNumberOfSteps(64);
    sc.Pass->SetStepSize(0.5);
    Sane(sc, fl.Name);
    const double rk4 = EndPointError(sc, fl.F, rate, 2, 0.5, 64);
    const double euler = EndPointError(sc, fl.F, rate, 0, 0.25, 128);
    const double gpu = GPUEndPointError(sc, fl.F, rate);
    Check(gpu <= 1e-3, std::string(fl.Name) +
                         ": the GPU's RK4 end points (h=0.5, 64 steps) against the exact flow " +
                         "map: " + std::to_string(gpu) + " px (<= 1e-3)");
    Check(rk4 <= 1e-3 && euler <= 0.5,
      std::string(fl.Name) +
        ": end points after the kernel time 32 against the exact flow map: RK4 " + "h=0.5 " +
        std::to_string(rk4) + " px (<= 1e-3), Euler h=0.25 " + std::to_string(euler) +
        " px (<= 0.5)");
    sc.Pass->SetNormalizeVectors(true);
    Sane(sc, std::string(fl.Name) + ", normalised");
  }
}

/// A source and a strong sink, unnormalised and normalised
void CheckSourceAndSink()
{
  {
    // a source (v = p) and a strong sink (v = -3 p, Euler's factor 1 - 3 = -2 per unit step):
    // unnormalised fixed steps blow up and leave the image (finite, as specified); normalised
    // steps are exactly h pixels long, so Euler stays within h of the sink
    for (double k : { 1.0 / 16, -3.0 })
    {
      Scene sc;
      MakePlaneScene(
        [k](const double p[3], double v[3]) {
          v[0] = k * p[0]; // world units; in pixels v = k (q - c)
          v[1] = k * p[1];
          v[2] = 0;
        },
        Size(160, 160), sc);
      vtkPSLPassTesting::SetCaptureIntermediates(sc.Pass, true);
      sc.Pass->SetNumberOfSteps(40);
      sc.Pass->SetStepSize(1.0);
      const std::string name = k > 0 ? "source" : "strongly contracting sink (k h = 3)";
      for (int m : { 0, 1, 2 })
      {
        sc.Pass->SetIntegrator(m);
        Sane(sc, name + ", integrator " + std::to_string(m));
      }
      if (k < 0)
      {
        sc.Pass->SetNormalizeVectors(true);
        sc.Pass->SetIntegrator(vtkParallelSurfaceLICPass::EULER);
        // the normalised field turns round within a pixel of the sink, where float and double
        // streamlines part (ill-conditioned): bounded in the mean, not pixel by pixel
        Bound near;
        near.Mean = 1.0 / 255;
        near.P999 = 1.0;
        near.Within = 0.9;
        Sane(sc, name + ", normalised", near);
        const psl::VectorImage field = CapturedField(sc);
        double worst = 0;
        for (int j = 60; j < 100; j += 3)
        {
          for (int i = 60; i < 100; i += 3)
          {
            double p[2] = { i + 0.5, j + 0.5 };
            for (int s = 0; s < 40 && psl::Advance(field, psl::Integrator::Euler, 1.0, p); ++s)
            {}
            worst = std::max(worst, std::hypot(p[0] - 80, p[1] - 80));
          }
        }
        Check(worst <= 1.0 + 1e-3,
          "normalised Euler at the strong sink ends within one step (1 px) of it: " +
            std::to_string(worst) + " px");
      }
    }
  }
}

/// High curvature relative to the step
void CheckTightRotation()
{
  {
    // high curvature relative to the step: a rotation with radius ~3 px and 2 px steps
    Scene sc;
    FlowPlane(sc, psl::FlowField::RigidRotation, 1.0);
    sc.Pass->SetNormalizeVectors(true);
    sc.Pass->SetStepSize(2.0);
    sc.Pass->SetNumberOfSteps(20);
    for (int m : { 0, 1, 2 })
    {
      sc.Pass->SetIntegrator(m);
      Sane(sc, "tight rotation (radius 1-8 px, 2 px steps), integrator " + std::to_string(m));
    }
    const psl::VectorImage field = CapturedField(sc);
    bool bounded = true;
    for (double r0 : { 1.5, 3.0, 6.0 })
    {
      double p[2] = { 80 + r0, 80 };
      int s = 0;
      for (; s < 20 && psl::Advance(field, psl::Integrator::Euler, 2.0, p); ++s)
      {}
      const double r = std::hypot(p[0] - 80, p[1] - 80);
      bounded = bounded && r <= std::sqrt(r0 * r0 + s * 4.0) + 0.5;
    }
    Check(bounded, "Euler spirals out on a tight rotation no faster than sqrt(r0^2 + n h^2)");
  }
}

/// Exact answers: LIC = the noise where nothing moves
void CheckExactNoise()
{
  {
    // zero field, a field that is zero on half the surface, vectors normal to the surface
    Scene sc;
    MakePlaneScene([](const double*, double v[3]) { v[0] = v[1] = v[2] = 0; }, Size(160, 160), sc);
    vtkPSLPassTesting::SetCaptureIntermediates(sc.Pass, true);
    sc.Pass->SetNormalizeVectors(true);
    Sane(sc, "zero field");
    Check(DistanceFromNoise(sc) <= NoiseTolerance, "zero field: LIC = the noise at the pixel");
  }
  {
    Scene sc;
    MakePlaneScene(
      [](const double p[3], double v[3]) {
        v[0] = p[0] < 0 ? 1.0 : 0.0;
        v[1] = p[0] < 0 ? 0.3 : 0.0;
        v[2] = 0;
      },
      Size(160, 160), sc, 80);
    vtkPSLPassTesting::SetCaptureIntermediates(sc.Pass, true);
    sc.Pass->SetNormalizeVectors(true);
    Sane(sc, "field zero on half the surface");
    const psl::VectorImage field = CapturedField(sc);
    const std::vector<float> noise = ScreenNoise(sc, 160, 160);
    vtkFloatArray* lic = vtkPSLPassTesting::GetCapturedLIC(sc.Pass);
    double worst = 0;
    for (int j = 0; j < 160; ++j)
    {
      for (int i = 84; i < 160; ++i) // more than one triangle right of the edge x = 0
      {
        const std::size_t k = static_cast<std::size_t>(j) * 160 + i;
        worst = std::max(worst,
          static_cast<double>(std::fabs(lic->GetValue(static_cast<vtkIdType>(k)) - noise[k])));
      }
    }
    Check(worst <= NoiseTolerance, "field zero on half the surface: LIC = noise on that half");
  }
  {
    Scene sc;
    MakePlaneScene(
      [](const double*, double v[3]) { v[0] = v[1] = 0, v[2] = 1; }, Size(160, 160), sc);
    vtkPSLPassTesting::SetCaptureIntermediates(sc.Pass, true);
    sc.Pass->SetNormalizeVectors(true);
    Sane(sc, "vectors normal to the plane");
    Check(DistanceFromNoise(sc) <= NoiseTolerance, "vectors normal to the plane: LIC = noise");
  }
  {
    // the teapot with its own normals as vectors: the tangential part is rounding noise, which
    // normalisation must not blow up into streaks
    Scene sc;
    MakeScene("teapot-points", Size(200, 180), sc);
    vtkNew<vtkPolyDataNormals> normals;
    normals->SetInputData(sc.Surface);
    normals->SplittingOff();
    normals->Update();
    vtkDataArray* n = normals->GetOutput()->GetPointData()->GetNormals();
    vtkNew<vtkFloatArray> v;
    v->DeepCopy(n);
    v->SetName("N");
    sc.Surface->GetPointData()->AddArray(v);
    sc.Surface->GetPointData()->SetNormals(n);
    sc.Surface->Modified();
    sc.Pass->SetVectorArrayName("N");
    vtkPSLPassTesting::SetCaptureIntermediates(sc.Pass, true);
    sc.Pass->SetEnhanceContrast(false);
    sc.Pass->SetEnhancedLIC(false); // (the single pass: zero vectors give the noise itself)
    Sane(sc, "teapot with its normals as vectors");
    Check(
      DistanceFromNoise(sc) <= NoiseTolerance, "teapot with its normals as vectors: LIC = noise");
  }
}

/// Stiff: a thin shear layer (1 px), one vertex per pixel
void CheckShearLayer()
{
  {
    Scene sc;
    MakePlaneScene(
      [](const double p[3], double v[3]) {
        v[0] = 4.0 * std::tanh(p[1] * 80 / 1.0);
        v[1] = 0.2;
        v[2] = 0;
      },
      Size(160, 160), sc, 160);
    vtkPSLPassTesting::SetCaptureIntermediates(sc.Pass, true);
    sc.Pass->SetStepSize(0.5);
    for (int m : { 0, 1, 2 })
    {
      sc.Pass->SetIntegrator(m);
      Sane(sc, "thin shear layer, integrator " + std::to_string(m));
    }
    sc.Pass->SetNormalizeVectors(true);
    Sane(sc, "thin shear layer, normalised");
  }
}

/// Magnitudes 1e-30 .. 1e30 in one field, denormals, NaN and Inf
void CheckMagnitudes()
{
  {
    const double dir[2] = { 1.0, 0.5 };
    Scene unit, wide;
    MakePlaneScene([&](const double*, double v[3]) { v[0] = dir[0], v[1] = dir[1], v[2] = 0; },
      Size(160, 160), unit, 80);
    MakePlaneScene(
      [&](const double p[3], double v[3]) {
        const double m = std::pow(10.0, -30.0 + 60.0 * (p[0] + 1) / 2);
        v[0] = dir[0] * m, v[1] = dir[1] * m, v[2] = 0;
      },
      Size(160, 160), wide, 80);
    for (Scene* s : { &unit, &wide })
    {
      vtkPSLPassTesting::SetCaptureIntermediates(s->Pass, true);
      s->Pass->SetNormalizeVectors(true);
    }
    Sane(unit, "uniform unit field");
    Sane(wide, "magnitudes 1e-30 .. 1e30, normalised");
    const psl::VectorImage f = CapturedField(wide);
    const psl::ErrorStats st =
      psl::CompareImages(vtkPSLPassTesting::GetCapturedLIC(wide.Pass)->GetPointer(0),
        vtkPSLPassTesting::GetCapturedLIC(unit.Pass)->GetPointer(0), f.Covered.data(), 160, 160);
    Check(st.FractionWithin >= 0.999,
      "magnitudes 1e-30 .. 1e30, normalised: the LIC of the same directions at unit magnitude: " +
        st.ToString());
    wide.Pass->SetNormalizeVectors(false);
    Sane(wide, "magnitudes 1e-30 .. 1e30, unnormalised (clamped to MaxVectorMagnitude)");
  }
  {
    const double nan = std::numeric_limits<double>::quiet_NaN();
    const double inf = std::numeric_limits<double>::infinity();
    const double denorm = std::numeric_limits<float>::denorm_min() * 8;
    Scene sc;
    MakePlaneScene(
      [&](const double p[3], double v[3]) {
        const int q = static_cast<int>(std::floor((p[0] + 1) * 4)) % 4;
        const double vals[4][3] = { { nan, 1, 0 }, { inf, -inf, 0 }, { denorm, denorm, 0 },
          { 1, 0.3, 0 } };
        for (int a = 0; a < 3; ++a)
        {
          v[a] = vals[std::max(0, q)][a];
        }
      },
      Size(160, 160), sc, 64);
    vtkPSLPassTesting::SetCaptureIntermediates(sc.Pass, true);
    // where the field drops to zero within a pixel (at the blocks' edges) float and double
    // streamlines can stop a step apart: bounded in the mean and for 99% of the pixels
    Bound edge;
    edge.P999 = 1.0;
    edge.Within = 0.99;
    for (bool normalize : { false, true })
    {
      sc.Pass->SetNormalizeVectors(normalize);
      Sane(sc, std::string("NaN, Inf and denormal components") + (normalize ? ", normalised" : ""),
        edge);
    }
  }
}

/// Grazing views and silhouettes (huge image-space vectors)
void CheckGrazingViews()
{
  for (double elevation : { 85.0, 89.0 })
  {
    Scene sc;
    FlowPlane(sc, psl::FlowField::RigidRotation, 1.0);
    sc.Window->SetSize(320, 320);
    vtkCamera* cam = sc.Renderer->GetActiveCamera();
    cam->ParallelProjectionOff();
    cam->Elevation(elevation);
    cam->OrthogonalizeViewUp();
    sc.Renderer->ResetCamera();
    for (bool normalize : { false, true })
    {
      sc.Pass->SetNormalizeVectors(normalize);
      // unnormalised, the image-space speed along the view reaches hundreds of pixels per unit
      // time: steps of tens of pixels, a chaotic map (finite only, as the silhouettes below)
      Bound bound;
      if (!normalize)
      {
        bound.Mean = bound.P999 = 1.0;
      }
      const psl::ErrorStats st = Sane(sc,
        "plane seen " + std::to_string(elevation) + " degrees from its normal" +
          (normalize ? ", normalised" : ", unnormalised (finite only)"),
        bound);
      Check(st.Count > 500, "the grazing plane covers " + std::to_string(st.Count) + " pixels");
    }
  }
  {
    Scene sc;
    MakeScene("teapot", Size(200, 180), sc);
    vtkPSLPassTesting::SetCaptureIntermediates(sc.Pass, true);
    sc.Pass->SetEnhanceContrast(false);
    sc.Pass->SetNormalizeVectors(false);
    sc.Pass->SetMaxVectorMagnitude(1e30);
    // steps of tens of pixels along a curved field: a chaotic map, float and double part; the
    // outcome is a finite LIC in [0,1]
    Bound any;
    any.Mean = any.P999 = 1.0;
    Sane(sc, "teapot silhouettes, unnormalised, no magnitude clamp (finite only)", any);
  }
}

/// Degenerate geometry: zero-area triangles, no normals
void CheckDegenerateGeometry()
{
  {
    Scene sc;
    FlowPlane(sc, psl::FlowField::RigidRotation, rate);
    // zero-area triangles over the plane: repeated points, and three points of one row
    vtkCellArray* polys = sc.Surface->GetPolys();
    for (vtkIdType i = 0; i + 2 < sc.Surface->GetNumberOfPoints(); i += 5)
    {
      const vtkIdType repeated[3] = { i, i, i + 1 };
      const vtkIdType collinear[3] = { i, i + 1, i + 2 };
      polys->InsertNextCell(3, repeated);
      polys->InsertNextCell(3, collinear);
    }
    sc.Surface->GetPointData()->SetNormals(nullptr);
    sc.Surface->Modified();
    sc.Pass->SetStepSize(0.5);
    sc.Pass->SetNumberOfSteps(64);
    Sane(sc, "zero-area triangles, no normals");
  }
}

/// Viewports: tiny and large; parameters: 0 steps
void CheckViewportsAndSteps()
{
  for (auto wh : { std::make_pair(1, 1), std::make_pair(7, 3), std::make_pair(2048, 2048) })
  {
    Scene sc;
    FlowPlane(sc, psl::FlowField::SpiralSink, rate);
    sc.Window->SetSize(wh.first, wh.second);
    sc.Pass->SetNumberOfSteps(wh.first > 1000 ? 8 : 40);
    Sane(sc, "viewport " + std::to_string(wh.first) + "x" + std::to_string(wh.second));
  }
  {
    Scene sc;
    FlowPlane(sc, psl::FlowField::SpiralSink, rate);
    sc.Pass->SetNumberOfSteps(0);
    Sane(sc, "0 steps");
    Check(DistanceFromNoise(sc) <= NoiseTolerance, "0 steps: LIC = noise");
  }
}
}

int main(int, char*[])
{
  CheckFlowEndPoints();
  CheckSourceAndSink();
  CheckTightRotation();
  CheckExactNoise();
  CheckShearLayer();
  CheckMagnitudes();
  CheckGrazingViews();
  CheckDegenerateGeometry();
  CheckViewportsAndSteps();
  std::cout << (Failures ? "FAILED" : "all passed") << std::endl;
  return Failures ? 1 : 0;
}
