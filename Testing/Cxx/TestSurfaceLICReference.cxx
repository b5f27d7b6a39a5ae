// SPDX-License-Identifier: BSD-3-Clause
// GPU LIC stage against the CPU reference (psl::ReferenceLIC, double precision): the reference runs
// the same integrator, kernel and noise on the image-space vector field read back from the
// projection stage. Over covered pixels: mean |GPU - CPU| <= 0.5/255 and 99.9th percentile <=
// 4/255, for Euler, RK2 and RK4 (box kernel), RK4 with the Hann kernel and RK4 with enhanced LIC,
// the animated kernel at two phases (one taken modulo 1), alone and under the enhanced LIC, and
// the oriented kernel over its droplets (EnhancedLIC on: not run) and over generated noise.
#include "PSLTestScenes.h"

#include "psl_contrast.h"
#include "psl_frame_settings.h"
#include "psl_image_metrics.h"
#include "psl_lic_reference.h"
#include "psl_noise.h"

#include "vtkFloatArray.h"
#include "vtkPSLFrameReport.h"
#include "vtkPSLPassTesting.h"

#include <cmath>
#include <iostream>

using namespace psltest;

// Interactive renders (UseLICForLOD) of the scene; the number of failed checks.
int CheckInteractive(psltest::Scene& sc, const std::string& sceneName)
{
  int failures = 0;
  // Interactive renders (UseLICForLOD, as the built-in's): off, the LIC prop is drawn as the plain
  // surface (the image of the same prop drawn without the LIC pass's LIC) and no LIC stage runs;
  // on, the still frame's LIC.
  {
    int w = 0, h = 0;
    sc.Window->Render();
    const std::vector<float> still = psltest::ReadRGB(sc.Window, w, h);
    sc.Pass->InteractiveRenderOn();
    sc.Window->Render();
    const std::vector<float> interactive = psltest::ReadRGB(sc.Window, w, h);
    const std::string plan = sc.Pass->GetLastFrame()->GetStagePlan();
    sc.Pass->UseLICForLODOn();
    sc.Window->Render();
    const std::vector<float> withLIC = psltest::ReadRGB(sc.Window, w, h);
    sc.Pass->UseLICForLODOff();
    sc.Pass->InteractiveRenderOff();
    sc.Pass->RemoveLICProp(sc.Actor);
    sc.Window->Render();
    const std::vector<float> plain = psltest::ReadRGB(sc.Window, w, h);
    sc.Pass->AddLICProp(sc.Actor);
    auto maxDiff = [](const std::vector<float>& a, const std::vector<float>& b) {
      double m = a.size() == b.size() ? 0.0 : 1e9;
      for (std::size_t k = 0; k < a.size() && k < b.size(); ++k)
      {
        m = std::max(m, std::abs(static_cast<double>(a[k]) - b[k]));
      }
      return m;
    };
    const bool ok = maxDiff(interactive, plain) <= 1.0 / 255 &&
                    maxDiff(interactive, still) > 16.0 / 255 &&
                    maxDiff(withLIC, still) <= 1.0 / 255 &&
                    plan.find("interactive render with UseLICForLOD off") != std::string::npos &&
                    plan.find("lic: ran") == std::string::npos;
    std::cout << sceneName << " interactive render: UseLICForLOD off draws the plain surface (max "
              << 255 * maxDiff(interactive, plain) << "/255 from it, "
              << 255 * maxDiff(interactive, still) << "/255 from the LIC), on the LIC (max "
              << 255 * maxDiff(withLIC, still) << "/255 from the still frame)"
              << (ok ? "  PASS" : "  FAIL") << "\n";
    failures += ok ? 0 : 1;
  }
  return failures;
}

struct Case
{
  const char* Name;
  int Integrator;
  int Kernel;
  bool Enhanced;
  int AntiAlias;
  int NoiseType = -1; ///< generated noise (-1: the white noise)
  double Phase = 0.0; ///< the animated kernel's phase
};
const Case Cases[] = {
  { "Euler", vtkParallelSurfaceLICPass::EULER, vtkParallelSurfaceLICPass::BOX, false, 0 },
  { "RK2", vtkParallelSurfaceLICPass::RK2, vtkParallelSurfaceLICPass::BOX, false, 0 },
  { "RK4", vtkParallelSurfaceLICPass::RK4, vtkParallelSurfaceLICPass::BOX, false, 0 },
  { "RK4-Hann", vtkParallelSurfaceLICPass::RK4, vtkParallelSurfaceLICPass::HANN, false, 0 },
  { "RK4-enhanced", vtkParallelSurfaceLICPass::RK4, vtkParallelSurfaceLICPass::BOX, true, 0 },
  { "RK2-antialias-3", vtkParallelSurfaceLICPass::RK2, vtkParallelSurfaceLICPass::BOX, false, 3 },
  { "RK2-enhanced-antialias-2", vtkParallelSurfaceLICPass::RK2, vtkParallelSurfaceLICPass::BOX,
    true, 2 },
  { "RK2-generated-uniform-noise", vtkParallelSurfaceLICPass::RK2, vtkParallelSurfaceLICPass::BOX,
    false, 0, 0 },
  { "RK2-generated-gaussian-noise", vtkParallelSurfaceLICPass::RK2, vtkParallelSurfaceLICPass::BOX,
    false, 0, 1 },
  { "RK2-generated-perlin-noise", vtkParallelSurfaceLICPass::RK2, vtkParallelSurfaceLICPass::BOX,
    false, 0, 2 },
  { "RK2-animated-phase-0.37", vtkParallelSurfaceLICPass::RK2, vtkParallelSurfaceLICPass::ANIMATED,
    false, 0, -1, 0.37 },
  { "RK2-enhanced-animated-phase-2.81", vtkParallelSurfaceLICPass::RK2,
    vtkParallelSurfaceLICPass::ANIMATED, true, 0, -1, 2.81 },
  // (EnhancedLIC on: the oriented kernel skips the second pass; over its droplets)
  { "RK2-oriented-droplets", vtkParallelSurfaceLICPass::RK2, vtkParallelSurfaceLICPass::ORIENTED,
    true, 0 },
  { "RK4-oriented-generated-uniform-noise", vtkParallelSurfaceLICPass::RK4,
    vtkParallelSurfaceLICPass::ORIENTED, false, 0, 0 },
};

// The case's noise settings on the pass; the generated noise's parameters.
psl::NoiseParams SetNoise(Scene& sc, const Case& c)
{
  // generated noise: every control away from its default (grains of 3 px repeating every 96,
  // 16 levels over [0.1, 0.9], 70% impulse probability on a 0.3 background)
  psl::NoiseParams np;
  const bool generated = c.NoiseType >= 0;
  np.Type = generated ? c.NoiseType : np.Type;
  if (generated)
  {
    np.TextureSize = 96;
    np.GrainSize = c.NoiseType == 2 ? 8 : 3;
    if (c.NoiseType != 2) // (Perlin does not use them)
    {
      np.Min = 0.1;
      np.Max = 0.9;
      np.Levels = 16;
      np.ImpulseProbability = 0.7;
      np.ImpulseBackground = 0.3;
    }
  }
  np.Seed = static_cast<unsigned int>(sc.Pass->GetNoiseGeneratorSeed());
  sc.Pass->SetGenerateNoiseTexture(c.NoiseType >= 0);
  sc.Pass->SetNoiseType(np.Type);
  sc.Pass->SetNoiseTextureSize(np.TextureSize);
  sc.Pass->SetNoiseGrainSize(np.GrainSize);
  sc.Pass->SetMinNoiseValue(np.Min);
  sc.Pass->SetMaxNoiseValue(np.Max);
  sc.Pass->SetNumberOfNoiseLevels(np.Levels);
  sc.Pass->SetImpulseNoiseProbability(np.ImpulseProbability);
  sc.Pass->SetImpulseNoiseBackgroundValue(np.ImpulseBackground);
  return np;
}

// The noise the pass convolved for the case: generated, the oriented kernel's droplets, or white.
std::vector<float> ReferenceNoise(
  Scene& sc, const Case& c, const psl::NoiseParams& np, int w, int h)
{
  std::vector<float> noise;
  if (c.NoiseType >= 0 || c.Kernel == vtkParallelSurfaceLICPass::ORIENTED)
  {
    std::string changed;
    const psl::NoiseParams used =
      c.NoiseType >= 0
        ? np
        : psl::DropletNoise(static_cast<unsigned int>(sc.Pass->GetNoiseGeneratorSeed()));
    psl::FillGeneratedNoise(noise, 0, 0, w, h, psl::SanitizeNoise(used, w, h, changed));
  }
  else
  {
    std::vector<std::uint8_t> noiseBytes;
    psl::FillNoise(
      noiseBytes, 0, 0, w, h, static_cast<unsigned int>(sc.Pass->GetNoiseGeneratorSeed()));
    noise = psl::NoiseToFloat(noiseBytes);
  }
  return noise;
}

// One case against the CPU reference: mean <= 0.5/255 and 99.9th percentile <= 4/255 over the
// covered pixels; the number of failed checks.
int CheckCase(Scene& sc, const Case& c, const std::string& sceneName)
{
  const double meanBound = 0.5 / 255.0, p999Bound = 4.0 / 255.0;
  sc.Pass->SetIntegrator(c.Integrator);
  sc.Pass->SetKernel(c.Kernel);
  sc.Pass->SetAnimationPhase(c.Phase);
  sc.Pass->SetEnhancedLIC(c.Enhanced);
  sc.Pass->SetAntiAlias(c.AntiAlias);
  const psl::NoiseParams np = SetNoise(sc, c);
  sc.Window->Render();
  int size[2];
  vtkPSLPassTesting::GetCapturedSize(sc.Pass, size);
  const int w = size[0], h = size[1];
  psl::VectorImage field;
  field.Width = w;
  field.Height = h;
  vtkFloatArray* vec = vtkPSLPassTesting::GetCapturedVectors(sc.Pass);
  vtkFloatArray* depth = vtkPSLPassTesting::GetCapturedDepth(sc.Pass);
  vtkFloatArray* lic = vtkPSLPassTesting::GetCapturedLIC(sc.Pass);
  field.Vectors.assign(vec->GetPointer(0), vec->GetPointer(0) + 2 * w * h);
  field.Covered.resize(static_cast<std::size_t>(w) * h);
  std::size_t covered = 0;
  for (std::size_t k = 0; k < field.Covered.size(); ++k)
  {
    field.Covered[k] = depth->GetValue(k) < 1.0f ? 1 : 0;
    covered += field.Covered[k];
  }
  const std::vector<float> noise = ReferenceNoise(sc, c, np, w, h);
  const bool oriented = c.Kernel == vtkParallelSurfaceLICPass::ORIENTED;
  psl::LICParams p;
  p.Steps = sc.Pass->GetNumberOfSteps();
  p.StepSize = sc.Pass->GetStepSize();
  p.Method = static_cast<psl::Integrator>(c.Integrator);
  p.Weights = static_cast<psl::Kernel>(c.Kernel);
  p.Phase = c.Phase;
  std::vector<float> ref;
  if (c.Enhanced && !oriented)
  {
    psl::FrameSettings f; // the pass's stretch rules (psl_frame_settings.h)
    f.EnhanceContrast = sc.Pass->GetEnhanceContrast();
    f.RobustContrast = sc.Pass->GetRobustContrast();
    psl::ReferenceEnhancedLIC(
      field, noise.data(), p, ref, psl::StretchesFirstPass(f), psl::ContrastTail(f));
  }
  else
  {
    psl::ReferenceLIC(field, noise.data(), p, ref);
  }
  psl::AntiAlias(ref, w, h, c.AntiAlias);
  bool finite = true;
  for (vtkIdType k = 0; k < lic->GetNumberOfValues(); ++k)
  {
    finite = finite && std::isfinite(lic->GetValue(k));
  }
  const psl::ErrorStats st =
    psl::CompareImages(lic->GetPointer(0), ref.data(), field.Covered.data(), w, h);
  const bool pass = finite && covered > 1000 && st.Mean <= meanBound && st.P999 <= p999Bound;
  std::cout << sceneName << " " << c.Name << ": covered " << covered << " px, " << st.ToString()
            << (pass ? "  PASS" : "  FAIL") << "\n";
  return pass ? 0 : 1;
}

// The contrast stretch (EnhanceContrast LIC Only with the built-in's factors) against its CPU
// specification psl::StretchCovered on the GPU's own LIC values: the same bounds within 1/255.
int CheckContrast(Scene& sc, const std::string& sceneName)
{
  sc.Pass->SetEnhancedLIC(false);
  sc.Pass->SetAntiAlias(0);
  sc.Pass->SetKernel(vtkParallelSurfaceLICPass::BOX);
  sc.Pass->SetAnimationPhase(0.0);
  sc.Pass->SetGenerateNoiseTexture(false);
  sc.Pass->SetNoiseType(1); // the defaults (otherwise: "no effect" warnings)
  sc.Pass->SetNoiseTextureSize(128);
  sc.Pass->SetNoiseGrainSize(2);
  sc.Pass->SetEnhanceContrast(vtkParallelSurfaceLICPass::ENHANCE_CONTRAST_LIC);
  sc.Pass->SetLowLICContrastEnhancementFactor(0.1);
  sc.Pass->SetHighLICContrastEnhancementFactor(0.05);
  sc.Window->Render();
  vtkFloatArray* lic = vtkPSLPassTesting::GetCapturedLIC(sc.Pass);
  vtkFloatArray* depth = vtkPSLPassTesting::GetCapturedDepth(sc.Pass);
  std::vector<float> values(lic->GetPointer(0), lic->GetPointer(0) + lic->GetNumberOfValues());
  for (std::size_t k = 0; k < values.size(); ++k)
  {
    values[k] = depth->GetValue(k) < 1.0f ? values[k] : -1.0f;
  }
  psl::FrameSettings f;
  f.RobustContrast = sc.Pass->GetRobustContrast();
  const psl::ContrastBounds b =
    psl::StretchCovered(values, 0.1, 0.05, nullptr, psl::ContrastTail(f));
  double range[2];
  sc.Pass->GetLastFrame()->GetContrastRange(range);
  const bool pass = b.Valid && std::abs(range[0] - b.Lo) <= 1.0 / 255 &&
                    std::abs(range[1] - b.Hi) <= 1.0 / 255 && b.Hi - b.Lo > 0.1;
  std::cout << sceneName << " contrast (factors 0.1, 0.05): GPU bounds " << range[0] << " .. "
            << range[1] << ", CPU " << b.Lo << " .. " << b.Hi << (pass ? "  PASS" : "  FAIL")
            << "\n";
  return pass ? 0 : 1;
}

int main(int argc, char* argv[])
{
  const std::string sceneName = Arg(argc, argv, "--scene", "teapot");
  SceneOptions opt;
  opt.Width = std::stoi(Arg(argc, argv, "--width", "400"));
  opt.Height = std::stoi(Arg(argc, argv, "--height", "360"));
  Scene sc;
  if (!MakeScene(sceneName, opt, sc))
  {
    std::cerr << "unknown scene " << sceneName << "\n";
    return 1;
  }
  int failures = 0;
  vtkPSLPassTesting::SetCaptureIntermediates(sc.Pass, true);
  sc.Pass->SetNumberOfSteps(40);
  sc.Pass->SetStepSize(0.25);
  for (const Case& c : Cases)
  {
    failures += CheckCase(sc, c, sceneName);
  }
  failures += CheckContrast(sc, sceneName);
  failures += CheckInteractive(sc, sceneName);
  std::cout << "stage plan of the last frame:\n" << sc.Pass->GetLastFrame()->GetStagePlan();
  return failures == 0 ? 0 : 1;
}
