// SPDX-License-Identifier: BSD-3-Clause
// The LIC stage on its own (no pass, no geometry): the projected field of an analytic rotation
// inside a disk is uploaded through the projection stage (FieldMode::FromField's path), the LIC
// stage convolves it, and the result is compared with the CPU reference psl::ReferenceLIC on the
// same field and noise:
//  - the whole viewport, Euler / RK2 / RK4 with the box kernel and RK4 with Hann: mean error at
//    most 0.5/255 and 99.9th percentile at most 4/255 over the covered pixels (the bounds of
//    psl.reference);
//  - a stripe (own rows 40..72 of 128, projected with 16-row buffer zones): its rows against the
//    whole-viewport GPU result, at least 99.9% of covered pixels within 1/255 (the buffer zones
//    and the noise offset make a stripe's LIC that of the whole image);
//  - a stripe with no buffer zone (projected rows = own rows): streamlines leaving the stripe
//    stop, so the rows near its borders must differ from the whole image (the check can fail);
//  - the shade stage on that LIC and per-pixel colours, into its stripe target, blend and
//    multiply, with a contrast stretch: every covered pixel equals the shading formula on the CPU
//    (psl_shade_fs.glsl) within 1/255 plus rounding, uncovered pixels are not shaded.
#include "vtkFloatArray.h"
#include "vtkNew.h"
#include "vtkOpenGLRenderWindow.h"
#include "vtkPSLLICStage.h"
#include "vtkPSLProjectionStage.h"
#include "vtkPSLShadeStage.h"

#include "psl_contrast.h"
#include "psl_mask.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkTextureObject.h"

#include "psl_field.h"
#include "psl_image_metrics.h"
#include "psl_lic_reference.h"
#include "psl_noise.h"
#include "psl_stage_plan.h"

#include <algorithm>
#include <cmath>
#include <iostream>
#include <string>

namespace {
const int W = 160, H = 128;
const unsigned int Seed = 7;

// the analytic field: unit rotation about the centre inside a disk, zero (uncovered) outside
void Field(psl::VectorImage& f, std::vector<float>& depth)
{
  f.Width = W;
  f.Height = H;
  f.Vectors.assign(2 * W * H, 0.0f);
  f.Covered.assign(W * H, 0);
  depth.assign(W * H, 1.0f);
  for (int y = 0; y < H; ++y)
  {
    for (int x = 0; x < W; ++x)
    {
      const double dx = x + 0.5 - 0.5 * W, dy = y + 0.5 - 0.5 * H;
      const double r = std::sqrt(dx * dx + dy * dy);
      const int i = y * W + x;
      if (r < 0.45 * H && r > 1.0)
      {
        f.Vectors[2 * i] = static_cast<float>(-dy / r);
        f.Vectors[2 * i + 1] = static_cast<float>(dx / r);
        f.Covered[i] = 1;
        depth[i] = 0.5f;
      }
    }
  }
}

// The LIC stage on rows proj (own rows own), read back: proj.End - proj.Begin rows.
struct ShadeCheck
{
  int ColorMode = 0;
  double Intensity = 0.8;
  double Bias = 0.0;
  bool MaskSome = false;         // every third pixel masked, drawn in MaskColor by MaskIntensity
  psl::ContrastBounds Lightness; // the colour contrast's bounds (applied when Valid)
  psl::MaskParams Mask;
  float Stretch[2] = { 0.0f, 1.0f };
  std::vector<unsigned char> RGBA; // out: the shaded stripe
  std::vector<float> Depth;        // out: its depth
};

// The LIC stage's whole run with its stretches (RunStage's `contrast`): the request and the result.
struct ContrastCheck
{
  vtkPSLLICStage::ContrastRequest Request;
  vtkPSLLICStage::Result Result;
};

std::vector<float> RunStage(vtkOpenGLRenderWindow* ctx, const psl::VectorImage& f,
  const std::vector<float>& depth, int pb, int pe, int ob, int oe, int integrator, int kernel,
  ShadeCheck* shade = nullptr, ContrastCheck* contrast = nullptr)
{
  const int fh = pe - pb;
  vtkNew<vtkPSLProjectionStage> proj;
  vtkNew<vtkPSLLICStage> lic;
  std::vector<float> out;
  if (!proj->Allocate(ctx, W, fh, H) ||
      !lic->Allocate(ctx, W, proj->GetCapacity(), proj->GetDepthTexture()))
  {
    std::cout << "could not allocate the stages' targets\n";
    return out;
  }
  psl::ProjectedField field;
  field.Resize(static_cast<std::size_t>(W) * fh);
  for (std::size_t k = 0, o = static_cast<std::size_t>(pb) * W; k < field.Depth.size(); ++k)
  {
    field.Vectors[2 * k] = f.Vectors[2 * (o + k)];
    field.Vectors[2 * k + 1] = f.Vectors[2 * (o + k) + 1];
    field.Depth[k] = depth[o + k];
    const std::size_t x = (o + k) % W, y = (o + k) / W;
    field.Colors[4 * k] = static_cast<unsigned char>((7 * x) % 256);
    field.Colors[4 * k + 1] = static_cast<unsigned char>((5 * y) % 256);
    field.Colors[4 * k + 2] = 128;
    // (the projection's mask flag: alpha 0 masks; ShadeCheck::MaskSome masks every third pixel)
    field.Colors[4 * k + 3] = shade && shade->MaskSome && (x + y) % 3 == 0 ? 0 : 255;
  }
  proj->UploadField(field, W, fh);
  lic->UpdateNoise(W, H, Seed, nullptr);
  vtkPSLLICStage::Request r;
  r.Vectors = proj->GetVectorTexture();
  r.Width = W;
  r.Height = H;
  r.RowBegin = pb;
  r.RowEnd = pe;
  r.OwnBegin = ob;
  r.OwnEnd = oe;
  r.Integrator = integrator;
  r.Kernel = kernel;
  r.Steps = 20;
  r.StepSize = 0.5;
  psl::StagePlan plan;
  if (contrast ? !lic->Run(r, contrast->Request, contrast->Result, plan)
               : !lic->Convolve(r, false, r.Steps, 0))
  {
    std::cout << "the LIC shader did not compile\n";
    return out;
  }
  vtkNew<vtkFloatArray> values;
  lic->ReadAll(W, fh, values);
  out.assign(values->GetPointer(0), values->GetPointer(0) + values->GetNumberOfValues());
  vtkNew<vtkPSLShadeStage> shader;
  if (shade && shader->Allocate(ctx, W, proj->GetCapacity(), proj->GetDepthTexture()))
  {
    psl::ShadeRequest q;
    q.LIC = lic->GetLICTexture();
    q.Colors = proj->GetColorTexture();
    q.Depth = proj->GetDepthTexture();
    q.Width = W;
    q.RowBegin = pb;
    q.RowEnd = pe;
    q.OwnBegin = ob;
    q.OwnEnd = oe;
    q.Covered[2] = W;
    q.Covered[3] = fh;
    q.ToStripeTarget = true;
    q.ColorMode = shade->ColorMode;
    q.Intensity = shade->Intensity;
    q.Bias = shade->Bias;
    q.MaskIntensity = shade->Mask.Intensity;
    std::copy(shade->Mask.Color, shade->Mask.Color + 3, q.MaskColor);
    q.Stretch[0] = shade->Stretch[0];
    q.Stretch[1] = shade->Stretch[1];
    q.StretchLightness = shade->Lightness.Valid;
    vtkPSLLICStage::StretchOf(shade->Lightness, q.LightStretch);
    shade->RGBA.assign(static_cast<std::size_t>(4) * W * fh, 0);
    shade->Depth.assign(static_cast<std::size_t>(W) * fh, 1.0f);
    if (shader->Shade(q))
    {
      shader->ReadStripe(W, 0, fh, shade->RGBA.data(), shade->Depth.data());
    }
    shader->ReleaseGraphicsResources(ctx, false);
  }
  proj->ReleaseGraphicsResources(ctx, false);
  lic->ReleaseGraphicsResources(ctx, false);
  return out;
}
// The shade stage on the whole viewport's LIC against psl::ShadeColor, psl::MaskedColor and
// psl::StretchLightness: blend, multiply with and without MapModeBias, masked pixels, the colour
// contrast, the CIELAB lightness, with a LIC stretch; failures.
int CheckShadeStage(
  vtkOpenGLRenderWindow* ctx, const psl::VectorImage& f, const std::vector<float>& depth)
{
  int failures = 0;
  for (int mode : { 0, 1, 2, 3, 4, 5 })
  {
    ShadeCheck sc;
    sc.ColorMode = mode == 1 || mode == 2 ? 1 : mode == 5 ? 2 : 0;
    sc.Bias = mode == 2 ? -0.2 : 0.0;
    sc.MaskSome = mode == 3;
    sc.Lightness.Valid = mode == 4; // the colour contrast (HSL lightness stretched to 0.2..0.7)
    sc.Lightness.Lo = 0.2;
    sc.Lightness.Hi = 0.7;
    sc.Mask.Intensity = 0.7;
    sc.Mask.Color[0] = 1.0;
    sc.Mask.Color[1] = 0.2;
    sc.Mask.Color[2] = 0.0;
    sc.Intensity = 0.6;
    sc.Stretch[0] = 0.2f;
    sc.Stretch[1] = 1.0f / 0.6f;
    const std::vector<float> lic = RunStage(ctx, f, depth, 0, H, 0, H, 1, 0, &sc);
    std::size_t checked = 0, bad = 0;
    double worst = 0;
    for (int i = 0; i < W * H && lic.size() == static_cast<std::size_t>(W) * H; ++i)
    {
      if (!f.Covered[i])
      {
        bad += sc.Depth[i] < 1.0f ? 1 : 0; // an uncovered pixel must not be shaded
        continue;
      }
      const float L = std::min(1.0f, std::max(0.0f, (lic[i] - sc.Stretch[0]) * sc.Stretch[1]));
      float o[3] = { ((7 * (i % W)) % 256) / 255.0f, ((5 * (i / W)) % 256) / 255.0f, 128 / 255.0f };
      const int x = i % W, y = i / W;
      if (sc.MaskSome && (x + y) % 3 == 0)
      {
        psl::MaskedColor(o, sc.Mask);
      }
      else
      {
        psl::ShadeColor(
          o, L, sc.ColorMode, static_cast<float>(sc.Intensity), static_cast<float>(sc.Bias));
        psl::StretchLightness(o, sc.Lightness);
      }
      for (int ch = 0; ch < 3; ++ch)
      {
        const double e = std::abs(sc.RGBA[4 * i + ch] / 255.0 - o[ch]);
        worst = std::max(worst, e);
        bad += e > 1.01 / 255 ? 1 : 0;
      }
      ++checked;
    }
    const bool ok = checked > 5000 && bad == 0;
    std::cout << "shade stage alone, "
              << (mode == 0    ? "blend"
                   : mode == 1 ? "multiply"
                   : mode == 2 ? "multiply, MapModeBias -0.2"
                   : mode == 3 ? "blend, a third masked (MaskIntensity 0.7)"
                   : mode == 4 ? "blend, colour contrast (lightness 0.2..0.7 stretched)"
                               : "lightness (CIELAB)")
              << ", intensity 0.6, stretch 0.2..0.8: " << checked << " covered pixels, worst "
              << 255 * worst << "/255, " << bad << " wrong" << (ok ? "  PASS" : "  FAIL") << "\n";
    failures += ok ? 0 : 1;
  }
  return failures;
}
}

// The LIC stretch leaves masked pixels out (as the built-in's): the pixels with the brightest 30%
// of the LIC masked, the stage's robust range against psl::StretchCovered with the same mask, and
// far from the range without the mask (so that a stage ignoring the mask fails).
int CheckMaskedContrast(
  vtkOpenGLRenderWindow* ctx, const psl::VectorImage& f, const std::vector<float>& depth)
{
  std::vector<float> values = RunStage(ctx, f, depth, 0, H, 0, H, 1, 0);
  std::vector<float> covered;
  for (float v : values)
  {
    if (v >= 0)
    {
      covered.push_back(v);
    }
  }
  if (values.size() != f.Covered.size() || covered.size() < 1000)
  {
    std::cout << "masked LIC contrast: the LIC stage produced no image  FAIL\n";
    return 1;
  }
  std::nth_element(covered.begin(), covered.begin() + covered.size() * 7 / 10, covered.end());
  const float cut = covered[covered.size() * 7 / 10];
  std::vector<unsigned char> rgba(4 * values.size(), 255);
  for (std::size_t k = 0; k < values.size(); ++k)
  {
    rgba[4 * k + 3] = values[k] > cut ? 0 : 255;
  }
  ContrastCheck c;
  c.Request.Mode = 1; // LIC Only, the full robust range
  c.Request.StretchLIC = true;
  c.Request.Reduce = [](unsigned long long*, int, psl::HaloRows*) {};
  c.Request.Colors = [&rgba]() { return rgba.data(); };
  RunStage(ctx, f, depth, 0, H, 0, H, 1, 0, nullptr, &c);
  std::vector<float> unmasked = values;
  const psl::ContrastBounds cpu = psl::StretchCovered(values, 0.0, 0.0, rgba.data());
  const psl::ContrastBounds all = psl::StretchCovered(unmasked, 0.0, 0.0);
  const psl::ContrastBounds& gpu = c.Result.LICStretch;
  const bool ok = gpu.Valid && cpu.Valid && std::abs(gpu.Lo - cpu.Lo) <= 1.0 / 255 &&
                  std::abs(gpu.Hi - cpu.Hi) <= 1.0 / 255 && all.Hi - cpu.Hi > 8.0 / 255;
  std::cout << "LIC stage's contrast with the brightest 30% masked: GPU " << gpu.Lo << " .. "
            << gpu.Hi << ", CPU " << cpu.Lo << " .. " << cpu.Hi << " (unmasked " << all.Lo << " .. "
            << all.Hi << ")" << (ok ? "  PASS" : "  FAIL") << "\n";
  return ok ? 0 : 1;
}

int main()
{
  vtkNew<vtkRenderWindow> win;
  vtkNew<vtkRenderer> ren;
  win->AddRenderer(ren);
  win->SetSize(64, 64);
  win->Render();
  auto* ctx = vtkOpenGLRenderWindow::SafeDownCast(win);
  if (!ctx)
  {
    std::cout << "no OpenGL render window\n";
    return 1;
  }
  ctx->MakeCurrent();
  psl::VectorImage f;
  std::vector<float> depth;
  Field(f, depth);
  std::vector<std::uint8_t> bytes;
  psl::FillNoise(bytes, 0, 0, W, H, Seed);
  const std::vector<float> noise = psl::NoiseToFloat(bytes);
  int failures = 0;
  struct Case
  {
    const char* Name;
    int Integrator, Kernel;
  };
  std::vector<float> whole;
  for (const Case& c :
    { Case{ "Euler", 0, 0 }, Case{ "RK2", 1, 0 }, Case{ "RK4", 2, 0 }, Case{ "RK4-Hann", 2, 1 } })
  {
    const std::vector<float> gpu = RunStage(ctx, f, depth, 0, H, 0, H, c.Integrator, c.Kernel);
    psl::LICParams p;
    p.Steps = 20;
    p.StepSize = 0.5;
    p.Method = static_cast<psl::Integrator>(c.Integrator);
    p.Weights = static_cast<psl::Kernel>(c.Kernel);
    std::vector<float> ref;
    psl::ReferenceLIC(f, noise.data(), p, ref);
    bool ok = gpu.size() == ref.size();
    psl::ErrorStats st;
    if (ok)
    {
      st = psl::CompareImages(gpu.data(), ref.data(), f.Covered.data(), W, H);
      ok = st.Count > 5000 && !st.NonFinite && st.Mean <= 0.5 / 255 && st.P999 <= 4.0 / 255;
    }
    std::cout << "LIC stage alone, " << c.Name
              << ", whole viewport vs CPU reference: " << st.ToString()
              << (ok ? "  PASS" : "  FAIL") << "\n";
    failures += ok ? 0 : 1;
    if (c.Integrator == 1)
    {
      whole = gpu;
    }
  }
  // a stripe with buffer zones, and one without, against the whole viewport (RK2)
  const int ob = 40, oe = 72, zone = 16;
  for (int z : { zone, 0 })
  {
    const int pb = ob - z, pe = oe + z;
    const std::vector<float> stripe = RunStage(ctx, f, depth, pb, pe, ob, oe, 1, 0);
    bool ok =
      stripe.size() == static_cast<std::size_t>(W) * (pe - pb) && whole.size() == f.Covered.size();
    psl::ErrorStats st;
    if (ok)
    {
      const std::size_t o = static_cast<std::size_t>(ob - pb) * W;
      st = psl::CompareImages(stripe.data() + o, whole.data() + static_cast<std::size_t>(ob) * W,
        f.Covered.data() + static_cast<std::size_t>(ob) * W, W, oe - ob);
      ok = z > 0 ? st.Count > 2000 && st.FractionWithin >= 0.999
                 : st.Count > 2000 && st.Max > 8.0 / 255; // no zone: the borders must break
    }
    std::cout << "LIC stage alone, stripe rows " << ob << ".." << oe << ", buffer zone " << z
              << " rows, vs the whole viewport: " << st.ToString()
              << (z > 0 ? " (expected equal)" : " (expected to differ at the borders)")
              << (ok ? "  PASS" : "  FAIL") << "\n";
    failures += ok ? 0 : 1;
  }
  failures += CheckShadeStage(ctx, f, depth);
  failures += CheckMaskedContrast(ctx, f, depth);
  return failures == 0 ? 0 : 1;
}
