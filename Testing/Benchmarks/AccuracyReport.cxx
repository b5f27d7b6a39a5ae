// SPDX-License-Identifier: BSD-3-Clause
// The error-against-run-time report (one process; the MPI parts are psl_bench_stripes runs, see
// scripts/report). Writes one JSON document; Testing/Benchmarks/accuracy_report.py makes the
// tables and plots.
//
//   psl_accuracy_report --json out.json [--parts integration,scene,decomposition,modes]
//                       [--size 256]
//                       [--reps 3]
//
// integration: analytic linear fields with exact flow maps (rigid rotation, saddle, spiral sink,
//   psl_flowfields.h) on a plane that a parallel camera maps exactly onto the viewport
//   (psltest::MakePlaneScene), vectors not normalised, so the LIC stage integrates dp/dt = A (p -
//   c) in pixels, with the rate chosen so that the kernel's time T = 32 turns a rotation by 1
//   radian. For Euler, RK2 and RK4 and step sizes h = 4 .. 1/16 (NumberOfSteps = T / h):
//   - end-point error in pixels after the kernel length, both directions, of the integrator the LIC
//     stage runs (psl::Advance, the CPU specification of the shader's step, on the field the
//     projection stage produced), against the exact flow map, over a grid of start pixels whose
//     exact streamline stays inside the image;
//   - image error of the GPU LIC against a converged reference (CPU, double precision, RK4,
//     1000 steps of T / 1000);
//   - the GPU LIC stage's time (median of `reps` frames after one warm-up).
// scene: the same for the teapot in the tornado volume (normalised vectors, kernel length 10 px,
//   as the defaults 40 x 0.25), image error against RK4 with 1000 steps of 0.01 px.
// decomposition: the teapot (and the slice) rendered in 4 sort-first stripes in one process (what
//   each rank renders, see TestSurfaceLICStripes) with buffer-zone scales 0 .. 1.5, with the
//   enhanced LIC off and on (its first-pass stretch from the histograms of all stripes, as the
//   ranks share them): difference of the assembled image from the one-rank image and the extra
//   rows projected.
// modes: the animated, oriented and progressive (interactive) LIC against the still frame (the
//   pass's defaults) and their LIC stage's time (ModesPart).
#include "PSLTestScenes.h"
#include "vtkPSLFrameReport.h"
#include "vtkPSLParallelSettings.h"
#include "vtkPSLPassTesting.h"

#include "psl_flowfields.h"
#include "psl_image_metrics.h"
#include "psl_lic_reference.h"
#include "psl_noise.h"
#include "psl_stripes.h"

#include "vtkCamera.h"
#include "vtkFloatArray.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <functional>
#include <iostream>
#include <map>
#include <memory>
#include <sstream>

using namespace psltest;

namespace {
const char* MethodName(int m)
{
  return m == 0 ? "Euler" : (m == 1 ? "RK2" : "RK4");
}

std::string Num(double v)
{
  if (!std::isfinite(v))
  {
    return "null";
  }
  std::ostringstream os;
  os.precision(6);
  os << v;
  return os.str();
}

double Median(std::vector<double> v)
{
  std::sort(v.begin(), v.end());
  return v.empty() ? 0.0 : v[v.size() / 2];
}

/// Render `reps` timed frames after one warm-up; returns the median LIC-stage time (s).
double TimedRender(Scene& sc, int reps)
{
  sc.Window->Render();
  std::vector<double> t;
  for (int r = 0; r < reps; ++r)
  {
    sc.Window->Render();
    t.push_back(sc.Pass->GetLastFrame()->GetStageTime("lic"));
  }
  return Median(t);
}

/// The converged reference: CPU, double precision, RK4, 1000 steps over the kernel length.
std::vector<float> Converged(
  const psl::VectorImage& field, const std::vector<float>& noise, double length)
{
  psl::LICParams rp;
  rp.Steps = 1000;
  rp.StepSize = length / 1000;
  rp.Method = psl::Integrator::RK4;
  std::vector<float> ref;
  psl::ReferenceLIC(field, noise.data(), rp, ref);
  return ref;
}

std::string StatsJSON(const psl::ErrorStats& st)
{
  std::ostringstream os;
  os << "{\"mean\": " << Num(st.Mean * 255) << ", \"p999\": " << Num(st.P999 * 255)
     << ", \"max\": " << Num(st.Max * 255) << ", \"within_1\": " << Num(st.FractionWithin)
     << ", \"worst_band\": " << Num(st.WorstBandMean * 255) << ", \"pixels\": " << st.Count << "}";
  return os.str();
}

struct EndPointStats
{
  double Mean = 0, P99 = 0, Max = 0;
  std::size_t Count = 0, Stopped = 0;
};

EndPointStats Summarise(std::vector<double>& err, std::size_t stopped)
{
  EndPointStats st;
  st.Count = err.size();
  st.Stopped = stopped;
  if (!err.empty())
  {
    double sum = 0;
    for (double e : err)
    {
      sum += e;
      st.Max = std::max(st.Max, e);
    }
    st.Mean = sum / err.size();
    st.P99 = psl::Percentile(err, 99.0);
  }
  return st;
}

/**
 * End-point errors after n steps of h against the exact flow map, over a grid of start pixels
 * whose exact streamline stays inside the image: `gpu` of the GPU's forward end points (the
 * displacements dx, dy the LIC stage wrote with DebugLICOutput 1 and 2), `spec` of both
 * directions of the specification's integrator (psl::Advance, double precision) on the same
 * image-space field.
 */
void EndPoints(const psl::VectorImage& field, psl::FlowField ff, double rate, int method, double h,
  int n, const std::vector<float>& dx, const std::vector<float>& dy, EndPointStats& gpu,
  EndPointStats& spec)
{
  const int w = field.Width;
  const double T = h * n;
  std::vector<double> errGPU, errSpec;
  std::size_t stoppedGPU = 0, stoppedSpec = 0;
  for (int j = 4; j < field.Height - 4; j += 4)
  {
    for (int i = 4; i < w - 4; i += 4)
    {
      const double p0[2] = { i + 0.5, j + 0.5 };
      double ends[2][2]; // backward, forward
      if (!ExactPlaneEnd(static_cast<int>(ff), rate, p0, -T, w, field.Height, ends[0]) ||
          !ExactPlaneEnd(static_cast<int>(ff), rate, p0, T, w, field.Height, ends[1]))
      {
        continue;
      }
      const std::size_t pix = static_cast<std::size_t>(j) * w + i;
      if (pix < dx.size() && pix < dy.size() && std::isfinite(dx[pix]) && std::isfinite(dy[pix]))
      {
        errGPU.push_back(std::hypot(p0[0] + dx[pix] - ends[1][0], p0[1] + dy[pix] - ends[1][1]));
      }
      else
      {
        ++stoppedGPU;
      }
      for (int dir = 0; dir < 2; ++dir)
      {
        double p[2] = { p0[0], p0[1] };
        bool ok = true;
        for (int s = 0; s < n && ok; ++s)
        {
          ok = psl::Advance(field, static_cast<psl::Integrator>(method), dir ? h : -h, p);
        }
        if (!ok)
        {
          ++stoppedSpec;
          continue;
        }
        errSpec.push_back(std::hypot(p[0] - ends[dir][0], p[1] - ends[dir][1]));
      }
    }
  }
  gpu = Summarise(errGPU, stoppedGPU);
  spec = Summarise(errSpec, stoppedSpec);
}

std::string EndPointJSON(const EndPointStats& ep)
{
  std::ostringstream os;
  os << "{\"mean\": " << Num(ep.Mean) << ", \"p99\": " << Num(ep.P99)
     << ", \"max\": " << Num(ep.Max) << ", \"count\": " << ep.Count
     << ", \"stopped\": " << ep.Stopped << "}";
  return os.str();
}

/// The LIC stage's output for DebugLICOutput `mode` (re-rendered, not timed).
std::vector<float> DebugOutput(Scene& sc, int mode)
{
  vtkPSLPassTesting::SetLICOutput(sc.Pass, mode);
  sc.Window->Render();
  vtkPSLPassTesting::SetLICOutput(sc.Pass, 0);
  vtkFloatArray* a = vtkPSLPassTesting::GetCapturedLIC(sc.Pass);
  return std::vector<float>(a->GetPointer(0), a->GetPointer(0) + a->GetNumberOfValues());
}

void IntegrationPart(std::ostream& js, int size, int reps)
{
  const double T = 32.0, rate = 1.0 / 32.0;
  const double steps[] = { 4, 2, 1, 0.5, 0.25, 0.125, 0.0625 };
  js << "\"integration\": {\"size\": " << size << ", \"kernel_time\": " << T
     << ", \"rate\": " << rate << ", \"fields\": [";
  const psl::FlowField fields[] = { psl::FlowField::RigidRotation, psl::FlowField::Saddle,
    psl::FlowField::SpiralSink };
  bool firstField = true;
  for (psl::FlowField ff : fields)
  {
    SceneOptions opt;
    opt.Width = opt.Height = size;
    Scene sc;
    MakePlaneScene(
      [ff, rate](const double p[3], double v[3]) {
        psl::EvaluateFlow(ff, p, v);
        for (int a = 0; a < 3; ++a)
        {
          v[a] *= rate;
        }
      },
      opt, sc);
    vtkPSLPassTesting::SetCaptureIntermediates(sc.Pass, true);
    sc.Pass->MeasureStageTimesOn();
    sc.Pass->SetNumberOfSteps(8);
    sc.Pass->SetStepSize(4);
    sc.Window->Render();
    const psl::VectorImage field = CapturedField(sc);
    // the projection stage's field against the analytic one (pixels per unit time)
    double fieldErr = 0;
    const double half = 0.5 * size;
    for (int j = 0; j < size; ++j)
    {
      for (int i = 0; i < size; ++i)
      {
        const double q[3] = { (i + 0.5) / half - 1, (j + 0.5) / half - 1, 0 };
        double v[3];
        psl::EvaluateFlow(ff, q, v);
        const std::size_t k = static_cast<std::size_t>(j) * size + i;
        fieldErr = std::max(fieldErr, std::hypot(field.Vectors[2 * k] - v[0] * rate * half,
                                        field.Vectors[2 * k + 1] - v[1] * rate * half));
      }
    }
    const std::vector<float> noise = ScreenNoise(sc, size, size);
    const std::vector<float> ref = Converged(field, noise, T);
    js << (firstField ? "" : ", ") << "{\"field\": \"" << psl::FlowFieldName(ff)
       << "\", \"max_field_error_px\": " << Num(fieldErr) << ", \"runs\": [";
    firstField = false;
    bool first = true;
    for (int m = 0; m < 3; ++m)
    {
      for (double h : steps)
      {
        const int n = static_cast<int>(std::lround(T / h));
        sc.Pass->SetIntegrator(m);
        sc.Pass->SetStepSize(h);
        sc.Pass->SetNumberOfSteps(n);
        const double t = TimedRender(sc, reps);
        vtkFloatArray* lic = vtkPSLPassTesting::GetCapturedLIC(sc.Pass);
        const psl::ErrorStats st =
          psl::CompareImages(lic->GetPointer(0), ref.data(), field.Covered.data(), size, size);
        const std::vector<float> dx = DebugOutput(sc, 1), dy = DebugOutput(sc, 2);
        EndPointStats ep, spec;
        EndPoints(field, ff, rate, m, h, n, dx, dy, ep, spec);
        js << (first ? "" : ", ") << "{\"method\": \"" << MethodName(m) << "\", \"step\": " << h
           << ", \"steps\": " << n << ", \"lic_ms\": " << Num(t * 1e3)
           << ", \"endpoint\": " << EndPointJSON(ep)
           << ", \"endpoint_spec\": " << EndPointJSON(spec) << ", \"image\": " << StatsJSON(st)
           << "}";
        first = false;
        std::cerr << psl::FlowFieldName(ff) << " " << MethodName(m) << " h=" << h << " n=" << n
                  << ": lic " << t * 1e3 << " ms, GPU end-point mean " << ep.Mean << " px (max "
                  << ep.Max << ", " << ep.Count << " ends; specification " << spec.Mean
                  << "), image mean " << st.Mean * 255 << "/255, p99.9 " << st.P999 * 255
                  << "/255\n";
      }
    }
    js << "]}";
  }
  js << "]}";
}

void ScenePart(std::ostream& js, int reps)
{
  SceneOptions opt;
  opt.Width = opt.Height = 400;
  Scene sc;
  MakeScene("teapot", opt, sc);
  vtkPSLPassTesting::SetCaptureIntermediates(sc.Pass, true);
  sc.Pass->MeasureStageTimesOn();
  sc.Pass->SetEnhanceContrast(false);
  sc.Window->Render();
  const psl::VectorImage field = CapturedField(sc);
  const std::vector<float> noise = ScreenNoise(sc, field.Width, field.Height);
  const double L = 10.0;
  const std::vector<float> ref = Converged(field, noise, L);
  js << "\"scene\": {\"name\": \"teapot in the tornado volume\", \"size\": 400, "
        "\"kernel_length_px\": "
     << L << ", \"runs\": [";
  bool first = true;
  for (int m = 0; m < 3; ++m)
  {
    for (double h : { 2.0, 1.0, 0.5, 0.25, 0.125 })
    {
      const int n = static_cast<int>(std::lround(L / h));
      sc.Pass->SetIntegrator(m);
      sc.Pass->SetStepSize(h);
      sc.Pass->SetNumberOfSteps(n);
      const double t = TimedRender(sc, reps);
      vtkFloatArray* lic = vtkPSLPassTesting::GetCapturedLIC(sc.Pass);
      const psl::ErrorStats st = psl::CompareImages(
        lic->GetPointer(0), ref.data(), field.Covered.data(), field.Width, field.Height);
      js << (first ? "" : ", ") << "{\"method\": \"" << MethodName(m) << "\", \"step\": " << h
         << ", \"steps\": " << n << ", \"lic_ms\": " << Num(t * 1e3)
         << ", \"image\": " << StatsJSON(st) << "}";
      first = false;
      std::cerr << "teapot " << MethodName(m) << " h=" << h << ": lic " << t * 1e3
                << " ms, image mean " << st.Mean * 255 << "/255, p99.9 " << st.P999 * 255
                << "/255\n";
    }
  }
  js << "]}";
}

// The contrast histograms summed as over the ranks, for stripes rendered one after another in one
// process. Sweep k renders every stripe with the global counts of reductions 0 .. k-1 known and
// keeps each stripe's counts of reduction k (a later reduction depends on the earlier ones'
// results: the enhanced LIC's first-pass stretch changes the second pass). Once a sweep makes no
// reduction beyond the known ones, its stripes are what the ranks of a parallel frame render.
class ModelledReduction
{
public:
  void StartFrame(int stripe)
  {
    this->Stripe = stripe;
    this->Call = 0;
  }
  void Reduce(unsigned long long* counts, int n)
  {
    const std::size_t k = this->Call++;
    this->Calls = std::max(this->Calls, this->Call);
    if (k < this->Known.size())
    {
      std::copy(this->Known[k].begin(), this->Known[k].end(), counts);
    }
    else if (k == this->Known.size())
    {
      this->Pending[this->Stripe].assign(counts, counts + n);
    }
  }
  /// Whether another sweep is needed (the global counts of one more reduction are now known).
  bool EndSweep()
  {
    if (this->Calls <= this->Known.size())
    {
      return false;
    }
    std::vector<unsigned long long> sum;
    for (const auto& p : this->Pending)
    {
      sum.resize(std::max(sum.size(), p.second.size()), 0);
      for (std::size_t i = 0; i < p.second.size(); ++i)
      {
        sum[i] += p.second[i];
      }
    }
    this->Known.push_back(sum);
    this->Pending.clear();
    return true;
  }

private:
  std::vector<std::vector<unsigned long long>> Known;
  std::map<int, std::vector<unsigned long long>> Pending;
  int Stripe = 0;
  std::size_t Call = 0, Calls = 0;
};

// The image of `ranks` static sort-first stripes with `zone` rows of buffer zone, rendered one
// after another and assembled; the rows projected over all stripes and the sum of the stripes'
// median projection times.
std::vector<float> RenderStripes(
  Scene& sc, int ranks, int zone, int reps, int& projected, double& projTime)
{
  const int w = sc.Window->GetSize()[0], h = sc.Window->GetSize()[1];
  const std::vector<int> b = psl::StaticBoundaries(h, ranks);
  auto reduction = std::make_shared<ModelledReduction>();
  vtkPSLPassTesting::SetHistogramReduction(
    sc.Pass, [reduction](unsigned long long* c, int n) { reduction->Reduce(c, n); });
  std::vector<float> assembled;
  do
  {
    assembled.assign(3 * static_cast<std::size_t>(w) * h, 0.0f);
    projected = 0;
    projTime = 0;
    for (int r = 0; r < ranks; ++r)
    {
      const psl::RowRange own = psl::StripeRows(b, r);
      const psl::RowRange proj = psl::ProjectedRows(b, r, zone);
      projected += proj.Size();
      vtkPSLPassTesting::SetStripe(sc.Pass, own.Begin, own.End, proj.Begin, proj.End);
      std::vector<double> t;
      for (int k = 0; k < reps; ++k)
      {
        reduction->StartFrame(r);
        sc.Window->Render();
        t.push_back(sc.Pass->GetLastFrame()->GetStageTime("projection"));
      }
      projTime += Median(t);
      int w2, h2;
      const std::vector<float> img = ReadRGB(sc.Window, w2, h2);
      std::copy(img.begin() + 3 * static_cast<std::size_t>(own.Begin) * w,
        img.begin() + 3 * static_cast<std::size_t>(own.End) * w,
        assembled.begin() + 3 * static_cast<std::size_t>(own.Begin) * w);
    }
  } while (reduction->EndSweep());
  vtkPSLPassTesting::SetHistogramReduction(sc.Pass, nullptr);
  vtkPSLPassTesting::ClearStripe(sc.Pass);
  return assembled;
}

// One scene's decomposition error against the buffer-zone scale.
void DecompositionScene(std::ostream& js, const char* name, bool enhanced, int reps)
{
  SceneOptions opt;
  opt.Width = opt.Height = 400;
  Scene sc;
  MakeScene(name, opt, sc);
  sc.Pass->SetEnhancedLIC(enhanced);
  vtkPSLPassTesting::SetCaptureIntermediates(sc.Pass, true);
  sc.Pass->MeasureStageTimesOn();
  sc.Window->Render();
  sc.Window->Render();
  int w, h;
  const std::vector<float> full = ReadRGB(sc.Window, w, h);
  const double projFull = sc.Pass->GetLastFrame()->GetStageTime("projection");
  std::vector<std::uint8_t> mask(static_cast<std::size_t>(w) * h);
  vtkFloatArray* depth = vtkPSLPassTesting::GetCapturedDepth(sc.Pass);
  for (std::size_t k = 0; k < mask.size(); ++k)
  {
    mask[k] = depth->GetValue(static_cast<vtkIdType>(k)) < 1.0f ? 1 : 0;
  }
  js << "{\"scene\": \"" << name << "\", \"enhanced\": " << (enhanced ? "true" : "false")
     << ", \"height\": " << h << ", \"projection_ms_one_rank\": " << Num(projFull * 1e3)
     << ", \"runs\": [";
  bool first = true;
  const int ranks = 4;
  for (double scale : { 0.0, 0.25, 0.5, 1.0, 1.5 })
  {
    // the pass's zone for the whole LIC pipeline (both enhanced passes), rounded up to
    // llvmpipe's 2-row blocks as the compositer does; the pass's margins follow the scale too
    sc.Pass->GetParallelSettings()->SetBufferZoneScale(scale);
    const int zone = psl::AlignUp(psl::LICPipelineMargins(sc.Pass->GetNumberOfSteps(),
                                    sc.Pass->GetStepSize(), 1.0, scale, enhanced, 0)
                                    .Zone,
      2);
    int projected = 0;
    double projTime = 0;
    const std::vector<float> assembled = RenderStripes(sc, ranks, zone, reps, projected, projTime);
    const psl::ErrorStats st =
      psl::CompareImages(assembled.data(), full.data(), mask.data(), w, h, 3);
    js << (first ? "" : ", ") << "{\"scale\": " << scale << ", \"zone_rows\": " << zone
       << ", \"rows_projected\": " << projected << ", \"extra_rows\": " << projected - h
       << ", \"projection_ms_sum\": " << Num(projTime * 1e3) << ", \"image\": " << StatsJSON(st)
       << "}";
    first = false;
    std::cerr << name << (enhanced ? " (enhanced)" : "") << " zone scale " << scale << " (" << zone
              << " rows): extra rows " << projected - h << ", " << st.ToString() << "\n";
  }
  js << "]}";
}

// A frame of the scene with the pass as `apply` leaves it (after the defaults): its RGB image and
// its LIC stage's median time over `reps` frames.
struct ModeFrame
{
  std::vector<float> RGB;
  double LICSeconds = 0;
};
ModeFrame RenderMode(
  Scene& sc, int reps, const std::function<void(vtkParallelSurfaceLICPass*)>& apply)
{
  vtkParallelSurfaceLICPass* p = sc.Pass;
  // the pass's defaults (the test scenes turn the enhanced LIC off)
  p->SetEnhancedLIC(true);
  p->SetKernel(vtkParallelSurfaceLICPass::BOX);
  p->SetAnimationPhase(0.0);
  p->SetNumberOfSteps(40);
  p->SetStepSize(0.25);
  p->SetAntiAlias(0);
  apply(p);
  ModeFrame f;
  std::vector<double> t;
  sc.Window->Render();
  for (int k = 0; k < reps; ++k)
  {
    sc.Window->Render();
    t.push_back(p->GetLastFrame()->GetStageTime("lic"));
  }
  f.LICSeconds = Median(t);
  int w, h;
  f.RGB = ReadRGB(sc.Window, w, h);
  return f;
}

// The modes beyond the still LIC against the still frame (the defaults): the animated LIC at a
// phase, the oriented LIC, and the progressive interactive frame's qualities (psl_progressive.h:
// a fraction of the steps, each longer, one pass), also against the still single-pass LIC, and
// the same fractions keeping the enhanced LIC's second pass (a quality the budget could buy).
void ModesPart(std::ostream& js, int reps)
{
  js << "\"modes\": {\"scenes\": [";
  bool firstScene = true;
  for (const char* name : { "teapot", "slice" })
  {
    SceneOptions opt;
    opt.Width = opt.Height = 400;
    Scene sc;
    MakeScene(name, opt, sc);
    sc.Pass->MeasureStageTimesOn();
    vtkPSLPassTesting::SetCaptureIntermediates(sc.Pass, true);
    using P = vtkParallelSurfaceLICPass;
    const ModeFrame still = RenderMode(sc, reps, [](P*) {});
    const psl::VectorImage field = CapturedField(sc);
    const ModeFrame single = RenderMode(sc, reps, [](P* p) { p->SetEnhancedLIC(false); });
    const int w = field.Width, h = field.Height;
    js << (firstScene ? "" : ", ") << "{\"scene\": \"" << name
       << "\", \"still_lic_ms\": " << Num(still.LICSeconds * 1e3)
       << ", \"single_pass_lic_ms\": " << Num(single.LICSeconds * 1e3) << ", \"runs\": [";
    firstScene = false;
    bool first = true;
    auto add = [&](const std::string& mode, double fraction, const ModeFrame& f, bool vsSingle) {
      const psl::ErrorStats st =
        psl::CompareImages(f.RGB.data(), still.RGB.data(), field.Covered.data(), w, h, 3);
      const psl::ErrorStats ss =
        psl::CompareImages(f.RGB.data(), single.RGB.data(), field.Covered.data(), w, h, 3);
      js << (first ? "" : ", ") << "{\"mode\": \"" << mode << "\", \"fraction\": " << fraction
         << ", \"lic_ms\": " << Num(f.LICSeconds * 1e3) << ", \"vs_still\": " << StatsJSON(st)
         << ", \"vs_single_pass\": " << (vsSingle ? StatsJSON(ss) : std::string("null")) << "}";
      first = false;
      std::cerr << name << " " << mode << " " << fraction << ": LIC " << f.LICSeconds * 1e3
                << " ms (still " << still.LICSeconds * 1e3 << "), against the still frame "
                << st.ToString() << "\n";
    };
    add("animated (phase 0.37)", 1.0,
      RenderMode(sc, reps,
        [](P* p) {
          p->SetKernel(P::ANIMATED);
          p->SetAnimationPhase(0.37);
        }),
      false);
    add("oriented", 1.0, RenderMode(sc, reps, [](P* p) { p->SetKernel(P::ORIENTED); }), false);
    for (double q : { 0.1, 0.2, 0.3, 0.5, 0.75, 1.0 })
    {
      const int steps = std::max(1, static_cast<int>(std::lround(40 * q)));
      const double step = 0.25 * 40 / steps;
      auto progressive = [&](bool enhanced) {
        return RenderMode(sc, reps, [&](P* p) {
          p->SetNumberOfSteps(steps);
          p->SetStepSize(step);
          p->SetEnhancedLIC(enhanced);
        });
      };
      add("progressive", q, progressive(false), true);
      add("progressive, enhanced kept", q, progressive(true), false);
    }
    js << "]}";
  }
  js << "]}";
}

void DecompositionPart(std::ostream& js, int reps)
{
  // EnhanceContrast at its default, off
  js << "\"decomposition\": {\"stripes\": 4, \"scenes\": [";
  bool first = true;
  for (bool enhanced : { false, true })
  {
    for (const char* name : { "teapot", "slice" })
    {
      js << (first ? "" : ", ");
      first = false;
      DecompositionScene(js, name, enhanced, reps);
    }
  }
  js << "]}";
}
}

int main(int argc, char* argv[])
{
  const std::string parts = Arg(argc, argv, "--parts", "integration,scene,decomposition,modes");
  const int size = std::stoi(Arg(argc, argv, "--size", "256"));
  const int reps = std::max(1, std::stoi(Arg(argc, argv, "--reps", "3")));
  const std::string path = Arg(argc, argv, "--json", "accuracy.json");
  std::ostringstream js;
  js << "{";
  bool first = true;
  auto sep = [&]() {
    js << (first ? "" : ", ");
    first = false;
  };
  if (parts.find("integration") != std::string::npos)
  {
    sep();
    IntegrationPart(js, size, reps);
  }
  if (parts.find("scene") != std::string::npos)
  {
    sep();
    ScenePart(js, reps);
  }
  if (parts.find("decomposition") != std::string::npos)
  {
    sep();
    DecompositionPart(js, reps);
  }
  if (parts.find("modes") != std::string::npos)
  {
    sep();
    ModesPart(js, reps);
  }
  js << "}\n";
  std::ofstream f(path);
  f << js.str();
  std::cerr << "wrote " << path << "\n";
  return f.good() ? 0 : 1;
}
