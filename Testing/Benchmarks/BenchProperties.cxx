// SPDX-License-Identifier: BSD-3-Clause
// What each property costs in the LIC stage: the teapot with point vectors at 800x800 (one
// single-threaded rank), the pass at its defaults and with one property changed at a time. Each
// repetition runs every variant once, in a rotated order; a variant's run is 2 frames to settle
// (noise textures, shaders), then `--frames` frames with glFinish() after every stage
// (MeasureStageTimes) whose median LIC-stage and frame times are kept. Prints a table (median over
// the repetitions, and the ratio to the defaults) and one JSON line.
//   psl_bench_properties [--reps 3] [--frames 5] [--size 800]
#include "PSLTestScenes.h"

#include "vtkOpenGLRenderWindow.h"
#include "vtkPSLFrameReport.h"

#include "psl_frame_settings.h"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <functional>
#include <string>
#include <vector>

namespace {
double Median(std::vector<double> v)
{
  std::sort(v.begin(), v.end());
  return v.empty() ? 0.0 : v[v.size() / 2];
}

struct Variant
{
  const char* Name;
  std::function<void(vtkParallelSurfaceLICPass*)> Apply;
};

// The pass's defaults (the settings the variants change).
void Defaults(vtkParallelSurfaceLICPass* p)
{
  const psl::FrameSettings d;
  p->SetEnhancedLIC(d.EnhancedLIC);
  p->SetAntiAlias(d.AntiAlias);
  p->SetEnhanceContrast(d.EnhanceContrast);
  p->SetColorMode(d.ColorMode);
  p->SetGenerateNoiseTexture(d.GenerateNoiseTexture);
  p->SetNoiseType(d.NoiseType);
  p->SetNoiseGrainSize(d.NoiseGrainSize);
  p->SetIntegrator(d.Integrator);
  p->SetKernel(d.Kernel);
  p->SetAnimationPhase(d.AnimationPhase);
  p->SetNumberOfSteps(d.NumberOfSteps);
  p->SetMaskThreshold(d.MaskThreshold);
  p->SetMaskIntensity(d.MaskIntensity);
}
}

int main(int argc, char* argv[])
{
  const int reps = std::stoi(psltest::Arg(argc, argv, "--reps", "3"));
  const int frames = std::stoi(psltest::Arg(argc, argv, "--frames", "5"));
  psltest::SceneOptions opt;
  opt.Width = opt.Height = std::stoi(psltest::Arg(argc, argv, "--size", "800"));
  psltest::Scene sc;
  psltest::MakeScene("teapot-points", opt, sc);
  sc.Pass->MeasureStageTimesOn();
  using P = vtkParallelSurfaceLICPass;
  const std::vector<Variant> variants = {
    { "defaults", [](P*) {} },
    { "EnhancedLIC off", [](P* p) { p->SetEnhancedLIC(false); } },
    { "AntiAlias 1", [](P* p) { p->SetAntiAlias(1); } },
    { "AntiAlias 3", [](P* p) { p->SetAntiAlias(3); } },
    { "EnhanceContrast LIC Only", [](P* p) { p->SetEnhanceContrast(P::ENHANCE_CONTRAST_LIC); } },
    { "EnhanceContrast LIC and Color",
      [](P* p) { p->SetEnhanceContrast(P::ENHANCE_CONTRAST_BOTH); } },
    { "ColorMode Multiply", [](P* p) { p->SetColorMode(P::MULTIPLY); } },
    { "GenerateNoiseTexture on (Gaussian, grain 2)",
      [](P* p) { p->SetGenerateNoiseTexture(true); } },
    { "NoiseType Perlin (grain 8)",
      [](P* p) {
        p->SetGenerateNoiseTexture(true);
        p->SetNoiseType(2);
        p->SetNoiseGrainSize(8);
      } },
    { "LICIntegrator Euler", [](P* p) { p->SetIntegrator(P::EULER); } },
    { "LICIntegrator RK4", [](P* p) { p->SetIntegrator(P::RK4); } },
    { "LICKernel Hann", [](P* p) { p->SetKernel(P::HANN); } },
    { "AnimateLIC (Kernel ANIMATED, the phase 0.1 further each frame)",
      [](P* p) { p->SetKernel(P::ANIMATED); } },
    { "OrientedLIC (Kernel ORIENTED: forward only, no second pass)",
      [](P* p) { p->SetKernel(P::ORIENTED); } },
    { "MaskThreshold 0.05, MaskIntensity 1",
      [](P* p) {
        p->SetMaskThreshold(0.05);
        p->SetMaskIntensity(1.0);
      } },
    { "NumberOfSteps 20", [](P* p) { p->SetNumberOfSteps(20); } },
    { "NumberOfSteps 80", [](P* p) { p->SetNumberOfSteps(80); } },
  };
  std::vector<std::vector<double>> lic(variants.size()), frame(variants.size());
  for (int r = 0; r < reps; ++r)
  {
    for (std::size_t i = 0; i < variants.size(); ++i)
    {
      const std::size_t v = (i + r) % variants.size();
      Defaults(sc.Pass);
      variants[v].Apply(sc.Pass);
      std::vector<double> l, f;
      for (int k = 0; k < frames + 2; ++k)
      {
        if (sc.Pass->GetKernel() == P::ANIMATED)
        {
          sc.Pass->SetAnimationPhase(0.1 * k); // an animation's frames
        }
        const auto t0 = std::chrono::steady_clock::now();
        sc.Window->Render();
        vtkOpenGLRenderWindow::SafeDownCast(sc.Window)->WaitForCompletion();
        const double t =
          std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        if (k >= 2)
        {
          l.push_back(sc.Pass->GetLastFrame()->GetStageTime("lic"));
          f.push_back(t);
        }
      }
      lic[v].push_back(Median(l));
      frame[v].push_back(Median(f));
    }
  }
  const double base = Median(lic[0]);
  std::printf("| property (teapot, %dx%d, 1 rank) | LIC stage (ms) | x defaults | frame (ms) |\n"
              "|---|---|---|---|\n",
    opt.Width, opt.Height);
  std::string json = "{\"size\": " + std::to_string(opt.Width) + ", \"variants\": [";
  for (std::size_t v = 0; v < variants.size(); ++v)
  {
    const double l = Median(lic[v]), f = Median(frame[v]);
    std::printf("| %s | %.1f | %.2f | %.1f |\n", variants[v].Name, 1e3 * l, l / base, 1e3 * f);
    char buf[256];
    std::snprintf(buf, sizeof(buf), "%s{\"variant\": \"%s\", \"lic_ms\": %.3f, \"frame_ms\": %.3f}",
      v ? ", " : "", variants[v].Name, 1e3 * l, 1e3 * f);
    json += buf;
  }
  json += "]}";
  std::printf("%s\n", json.c_str());
  return 0;
}
