// SPDX-License-Identifier: BSD-3-Clause
#include "vtkPSLStripeRenderer.h"

#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkObjectFactory.h"
#include "vtkOpenGLRenderWindow.h"
#include "vtkPSLGLUtilities.h"
#include "vtkPSLLICStage.h"
#include "vtkPSLPixelCountStage.h"
#include "vtkPSLProjectionStage.h"
#include "vtkPSLShadeStage.h"
#include "vtkPSLSurfaceGeometry.h"
#include "vtkRenderer.h"

#include "psl_contrast.h"
#include "psl_lic_reference.h"
#include "psl_stage_plan.h"
#include "psl_stripes.h"

#include <algorithm>
#include <cmath>
#include <ostream>
#include <sstream>

vtkStandardNewMacro(vtkPSLStripeRenderer);

//------------------------------------------------------------------------------
vtkPSLStripeRenderer::vtkPSLStripeRenderer() = default;
vtkPSLStripeRenderer::~vtkPSLStripeRenderer() = default;

//------------------------------------------------------------------------------
void vtkPSLStripeRenderer::Tic()
{
  if (this->Inputs.Measure)
  {
    glFinish();
  }
  this->Clock.Start();
}

//------------------------------------------------------------------------------
void vtkPSLStripeRenderer::Toc(const char* stage)
{
  if (this->Inputs.Measure)
  {
    glFinish();
  }
  this->Clock.Stop(stage);
}

//------------------------------------------------------------------------------
bool vtkPSLStripeRenderer::Failed(const char* stage, std::string& error)
{
  return this->Inputs.Owner->Fail(stage, error);
}

//------------------------------------------------------------------------------
bool vtkPSLStripeRenderer::Render(const psl::RowRange& ownRows, const psl::RowRange& projRows,
  psl::FieldMode mode, bool toStripeTarget, psl::StagePlan& plan, std::string& error,
  std::string& warnings)
{
  psl::RowRange own = ownRows, proj = projRows;
  FrameInputs& in = this->Inputs;
  this->HaveLastShade = false;
  const psl::FrameSettings& S = in.Settings;
  int w = 0, h = 0, x0 = 0, y0 = 0;
  this->FrameViewport(w, h, x0, y0);
  // Rows of the viewport this renderer projects (proj) and owns (own).
  own.Begin = std::min(std::max(own.Begin, 0), h);
  own.End = std::min(std::max(own.End, own.Begin), h);
  proj.Begin = std::min(std::max(proj.Begin, 0), own.Begin);
  proj.End = std::min(std::max(proj.End, own.End), h);
  const bool noProps = in.Actors.empty() && mode != psl::FieldMode::FromField;
  if (noProps || w < 1 || h < 1 || own.Empty())
  {
    const char* why = noProps            ? "no LIC prop"
                      : (w < 1 || h < 1) ? "empty viewport"
                                         : "empty stripe";
    for (const char* stage : { "projection", "lic", "shade" })
    {
      plan.Add(stage, psl::StageStatus::Skipped) << "skipped (" << why << ")";
    }
    return false;
  }
  psl::gl::ClearErrors();
  if (this->Failed("projection", error))
  {
    plan.Add("projection", psl::StageStatus::Failed) << "failed (" << error << ")";
    return false;
  }
  if (!this->AllocateTargets(w, proj.End - proj.Begin, h))
  {
    error = "could not allocate the LIC render targets (" + std::to_string(w) + "x" +
            std::to_string(proj.End - proj.Begin) + ")";
    vtkErrorMacro(<< error);
    plan.Add("projection", psl::StageStatus::Failed) << "failed (render targets)";
    return false;
  }
  this->Tic();
  // settings that cannot change this frame's image: a warning and a line of the plan each
  for (const std::string& why : psl::IneffectiveSettings(S))
  {
    plan.Add("settings", psl::StageStatus::Note) << "no effect: " << why;
    if (warnings.find(why) == std::string::npos)
    {
      warnings += "No effect: " + why + ".\n";
    }
  }
  // once per viewport size and noise
  // the oriented LIC convolves sparse droplets unless the noise is generated
  const bool droplets = S.Kernel == 3 && !S.GenerateNoiseTexture;
  std::string unused;
  const psl::NoiseParams noise =
    droplets ? psl::SanitizeNoise(
                 psl::DropletNoise(static_cast<unsigned int>(S.NoiseGeneratorSeed)), w, h, unused)
             : this->NoiseOf(w, h, warnings);
  this->LIC->UpdateNoise(w, h, static_cast<unsigned int>(S.NoiseGeneratorSeed),
    S.GenerateNoiseTexture || droplets ? &noise : nullptr);
  this->Toc("noise");
  if (!this->ProjectionStage(proj, mode, plan, error))
  {
    return false;
  }
  if (mode == psl::FieldMode::ProjectOnly)
  {
    // bricked: the projected field of this rank's part, read back for the exchange
    this->Projection->ReadField(this->Field, w, proj.End - proj.Begin);
    return true;
  }
  if (this->Failed("lic", error) || this->Failed("glerror", error) ||
      psl::gl::CheckErrors("projection", error))
  {
    plan.Add("lic", psl::StageStatus::Failed) << "failed (" << error << ")";
    return false;
  }
  psl::ShadeRequest shade;
  if (!this->LICStage(w, h, own, proj, shade, plan, warnings))
  {
    plan.Add("shade", psl::StageStatus::Failed) << "failed (LIC or shading shader)";
    error = "the LIC or shading shader did not compile";
    return false;
  }
  if (this->Failed("shade", error) || this->Failed("alloc", error) ||
      psl::gl::CheckErrors("lic", error))
  {
    plan.Add("shade", psl::StageStatus::Failed) << "failed (" << error << ")";
    return false;
  }
  shade.Origin[0] = x0;
  shade.Origin[1] = y0;
  shade.ToStripeTarget = toStripeTarget;
  const bool shaded = this->ShadeStage(shade, plan, error);
  this->LastShade = shade;
  this->HaveLastShade = shaded && !toStripeTarget && own.Begin == 0 && own.End == h;
  return shaded;
}

//------------------------------------------------------------------------------
bool vtkPSLStripeRenderer::ReshadeTile(
  const psl::TileFrame& tile, psl::StagePlan& plan, std::string& error)
{
  if (!this->HaveLastShade)
  {
    return false;
  }
  this->Inputs.Tile = tile;
  int w = 0, h = 0, x0 = 0, y0 = 0;
  this->FrameViewport(w, h, x0, y0);
  psl::ShadeRequest shade = this->LastShade;
  shade.Origin[0] = x0;
  shade.Origin[1] = y0;
  for (const char* stage : { "projection", "lic" })
  {
    plan.Add(stage, psl::StageStatus::Skipped)
      << "skipped (the whole image's, computed for an earlier tile of this screenshot)";
  }
  psl::gl::ClearErrors();
  const bool shaded = this->ShadeStage(shade, plan, error);
  this->HaveLastShade = shaded;
  return shaded;
}

//------------------------------------------------------------------------------
void vtkPSLStripeRenderer::FrameViewport(int& w, int& h, int& x0, int& y0) const
{
  const FrameInputs& in = this->Inputs;
  in.Renderer->GetTiledSizeAndOrigin(&w, &h, &x0, &y0);
  if (in.Tile.Tiled)
  {
    w = in.Tile.FullSize[0];
    h = in.Tile.FullSize[1];
    x0 -= in.Tile.Offset[0];
    y0 -= in.Tile.Offset[1];
  }
}

//------------------------------------------------------------------------------
bool vtkPSLStripeRenderer::AllocateTargets(int w, int rows, int h)
{
  FrameInputs& in = this->Inputs;
  const psl::FrameSettings& S = in.Settings;
  if (!this->Projection->Allocate(in.Context, w, rows, h))
  {
    return false;
  }
  const int capacity = this->Projection->GetCapacity();
  vtkTextureObject* depth = this->Projection->GetDepthTexture();
  return this->LIC->Allocate(in.Context, w, capacity, depth) &&
         this->Shade->Allocate(in.Context, w, capacity, depth);
}

//------------------------------------------------------------------------------
void vtkPSLStripeRenderer::ColorStage(const vtkPSLProjectionStage::Request& r, bool skip,
  bool keepMask, psl::StagePlan& plan, const std::string& twoDraws)
{
  // The mappers light with the renderer's lights (ParaView's light kit), which the delegate's
  // lights pass sets up only where the delegate runs.
  this->Tic();
  if (skip)
  {
    this->Projection->ClearColors();
    this->Toc("colors");
    plan.Add("colors", psl::StageStatus::Skipped) << "skipped (the stripe's owner draws them)";
    return;
  }
  this->Inputs.Owner->Lights();
  const int coloured = this->Projection->DrawColors(r, keepMask);
  this->Toc("colors");
  plan.Add("colors", psl::StageStatus::Ran)
    << "ran (" << coloured << " prop(s) drawn by their own mappers"
    << (keepMask ? ", the pieces' mask kept" : "")
    << (twoDraws.empty() ? std::string() : ", not in the vectors' draw: " + twoDraws) << ")";
}

//------------------------------------------------------------------------------
bool vtkPSLStripeRenderer::ProjectionStage(
  const psl::RowRange& rows, psl::FieldMode mode, psl::StagePlan& plan, std::string& error)
{
  FrameInputs& in = this->Inputs;
  const psl::FrameSettings& S = in.Settings;
  int w = 0, h = 0, x0 = 0, y0 = 0;
  this->FrameViewport(w, h, x0, y0);
  const int fh = rows.End - rows.Begin;
  this->Tic();
  vtkPSLProjectionStage::Request r;
  r.Renderer = in.Renderer;
  r.Actors = &in.Actors;
  r.Width = w;
  r.Height = h;
  r.RowBegin = rows.Begin;
  r.RowEnd = rows.End;
  // A bricked field on replicated surfaces: a rank's pieces carry vectors and mask flags, and the
  // colours (which do not depend on the field) are drawn on the stripe's owner, as without
  // bricks. Distributed surfaces: the pieces carry the colours of the surfaces they hold.
  if (mode == psl::FieldMode::FromField)
  {
    this->Projection->UploadField(this->Field, w, fh);
    this->Toc("projection");
    plan.Add("projection", psl::StageStatus::Ran)
      << "composited from the " << (S.DistributedSurfaces ? "surfaces'" : "bricks'") << " pieces ("
      << w << "x" << fh << " rows " << rows.Begin << ".." << rows.End << ")";
    if (!S.DistributedSurfaces)
    {
      this->ColorStage(r, false, true, plan);
    }
    return true;
  }
  r.Geometry = this->Geometry;
  r.VectorArray = in.VectorArray;
  r.VolumeMode = in.VolumeMode;
  // the volumes: VectorVolume, or (a rank's part of a bricked field) every brick of this rank
  r.BricksOnly = mode == psl::FieldMode::ProjectOnly && !S.DistributedSurfaces;
  std::vector<vtkImageData*> volumes;
  if (r.BricksOnly)
  {
    volumes = in.Bricks;
  }
  else if (r.VolumeMode && in.VectorVolume)
  {
    volumes.push_back(in.VectorVolume);
  }
  this->Geometry->UploadVolumes(volumes, in.VolumeArray, in.Context);
  r.Volumes = volumes.size();
  r.Normalize = S.NormalizeVectors;
  r.MaxMagnitude = S.MaxVectorMagnitude;
  r.ColumnBegin = in.ColumnBegin;
  r.ColumnEnd = in.ColumnEnd;
  r.MaskOnSurface = S.MaskOnSurface;
  r.MaskByArray = S.Masking == 1;
  std::string said; // (the LIC stage reports the mask's sanitised values)
  r.MaskThreshold = this->MaskOf(said).Threshold;
  // the colours in the vectors' draw where the actors allow it, else first: the vector pass then
  // writes each pixel's mask flag into their alpha
  const std::string twoDraws = vtkPSLProjectionStage::WhyNotOneDraw(r);
  r.OneDraw = twoDraws.empty();
  this->Toc("projection");
  if (r.OneDraw)
  {
    this->Inputs.Owner->Lights();
    plan.Add("colors", psl::StageStatus::Ran)
      << "ran (in the vectors' draw: " << in.Actors.size()
      << " prop(s) coloured by mappers that mirror their own)";
  }
  else
  {
    this->ColorStage(r, r.BricksOnly, false, plan, twoDraws);
  }
  this->Tic();
  std::size_t triangles = 0;
  int props = 0;
  if (!this->Projection->Project(r, triangles, props, error))
  {
    vtkErrorMacro(<< error);
    plan.Add("projection", psl::StageStatus::Failed) << "failed (shader)";
    return false;
  }
  this->PropsDrawn = props;
  this->Toc("projection");
  plan.Add("projection", psl::StageStatus::Ran)
    << "ran (" << in.Actors.size() << " prop(s), " << triangles << " triangles, "
    << (r.BricksOnly    ? std::to_string(volumes.size()) + " brick(s)"
         : r.VolumeMode ? std::string("vector volume")
                        : std::string("point vectors"))
    << ", " << w << "x" << fh
    << (fh != h ? " rows " + std::to_string(rows.Begin) + ".." + std::to_string(rows.End)
                : std::string())
    << ")";
  return true;
}

//------------------------------------------------------------------------------
void vtkPSLStripeRenderer::MaskArrayWarnings(std::string& warnings)
{
  const psl::FrameSettings& S = this->Inputs.Settings;
  if (S.Masking != 1)
  {
    return;
  }
  auto add = [&](const std::string& line) {
    if (warnings.find(line) == std::string::npos)
    {
      warnings += line;
    }
  };
  if (S.BrickedVectorField && !S.DistributedSurfaces)
  {
    add("Masking by array is not available with a bricked vector field: the bricks' surfaces are "
        "masked by their vectors.\n");
  }
  // (a surface without a usable mask array: vtkParallelSurfaceLICPass::CheckMaskArray)
}

//------------------------------------------------------------------------------
psl::MaskParams vtkPSLStripeRenderer::MaskOf(std::string& warnings) const
{
  const psl::FrameSettings& S = this->Inputs.Settings;
  psl::MaskParams p;
  p.OnSurface = S.MaskOnSurface;
  p.Threshold = S.MaskThreshold;
  p.Color[0] = S.MaskColorRed;
  p.Color[1] = S.MaskColorGreen;
  p.Color[2] = S.MaskColorBlue;
  p.Intensity = S.MaskIntensity;
  std::string changed;
  p = psl::SanitizeMask(p, changed);
  if (!changed.empty() && warnings.find(changed) == std::string::npos)
  {
    warnings += changed;
  }
  return p;
}

//------------------------------------------------------------------------------
psl::NoiseParams vtkPSLStripeRenderer::NoiseOf(int w, int h, std::string& warnings) const
{
  const psl::FrameSettings& S = this->Inputs.Settings;
  psl::NoiseParams p;
  p.Type = S.NoiseType;
  p.TextureSize = S.NoiseTextureSize;
  p.GrainSize = S.NoiseGrainSize;
  p.Min = S.MinNoiseValue;
  p.Max = S.MaxNoiseValue;
  p.Levels = S.NumberOfNoiseLevels;
  p.ImpulseProbability = S.ImpulseNoiseProbability;
  p.ImpulseBackground = S.ImpulseNoiseBackgroundValue;
  p.Seed = static_cast<unsigned int>(S.NoiseGeneratorSeed);
  std::string changed;
  p = psl::SanitizeNoise(p, w, h, changed);
  if (S.GenerateNoiseTexture && warnings.find(changed) == std::string::npos)
  {
    warnings += changed;
  }
  return p;
}

//------------------------------------------------------------------------------
namespace {
// The LIC stage's request for the settings (the rows, the integration, the kernel, the margins
// and the anti-aliasing; a warning for each value replaced).
vtkPSLLICStage::Request LICRequestOf(const psl::FrameSettings& S, int w, int h,
  const psl::RowRange& own, const psl::RowRange& proj, bool haloExchange, std::string& warnings)
{
  psl::LICParams params;
  params.Steps = S.NumberOfSteps;
  params.StepSize = S.StepSize;
  const psl::LICParams safe = psl::SanitizeParams(params, 0.25);
  if (safe.StepSize != params.StepSize && warnings.find("StepSize") == std::string::npos)
  {
    std::ostringstream os;
    os << "StepSize " << S.StepSize << " is not a positive finite number; using " << safe.StepSize
       << ".\n";
    warnings += os.str();
  }
  vtkPSLLICStage::Request r;
  r.Width = w;
  r.Height = h;
  r.RowBegin = proj.Begin;
  r.RowEnd = proj.End;
  r.OwnBegin = own.Begin;
  r.OwnEnd = own.End;
  r.Integrator = S.Integrator;
  r.Kernel = S.Kernel;
  r.Phase = S.AnimationPhase;
  if (S.Kernel == 2 && !std::isfinite(S.AnimationPhase) &&
      warnings.find("AnimationPhase") == std::string::npos)
  {
    warnings += "AnimationPhase is not a finite number; using 0.\n";
  }
  r.Steps = safe.Steps;
  r.StepSize = safe.StepSize;
  r.Margins = psl::MarginsOf(S, haloExchange);
  r.AntiAlias = std::min(std::max(S.AntiAlias, 0), psl::MaxAntiAliasPasses);
  if (r.AntiAlias != S.AntiAlias && S.AntiAlias > 0 &&
      warnings.find("AntiAlias") == std::string::npos)
  {
    warnings += "AntiAlias " + std::to_string(S.AntiAlias) + " is more than " +
                std::to_string(psl::MaxAntiAliasPasses) + " passes; using " +
                std::to_string(r.AntiAlias) + ".\n";
  }
  return r;
}

// The stretches the settings ask for (the enhanced LIC's first-pass stretch, the LIC and the
// colour contrast), and the shading's blend that the colour contrast measures.
vtkPSLLICStage::ContrastRequest ContrastRequestOf(const psl::FrameSettings& S)
{
  vtkPSLLICStage::ContrastRequest c;
  c.Enhanced = psl::EnhancedLICRuns(S);
  c.StretchFirst = psl::StretchesFirstPass(S);
  c.Tail = psl::ContrastTail(S);
  c.StretchLIC = psl::StretchesLIC(S);
  c.EnhancedSkipWhy = S.EnhancedLIC
                        ? "the oriented LIC: a second pass would smear its streaks both ways"
                        : "EnhancedLIC off";
  c.Mode = static_cast<int>(psl::ContrastModeFromVTK(S.EnhanceContrast)); // psl::ContrastMode
  c.LowLIC = S.LowLICContrastEnhancementFactor;
  c.HighLIC = S.HighLICContrastEnhancementFactor;
  c.LowColor = S.LowColorContrastEnhancementFactor;
  c.HighColor = S.HighColorContrastEnhancementFactor;
  c.ColorMode = S.ColorMode;
  c.Intensity = S.LICIntensity;
  c.Bias = S.MapModeBias;
  return c;
}
}

//------------------------------------------------------------------------------
bool vtkPSLStripeRenderer::LICStage(int w, int h, const psl::RowRange& own,
  const psl::RowRange& proj, psl::ShadeRequest& shade, psl::StagePlan& plan, std::string& warnings)
{
  FrameInputs& in = this->Inputs;
  const psl::FrameSettings& S = in.Settings;
  this->Tic();
  vtkPSLLICStage::Request r = LICRequestOf(S, w, h, own, proj, in.HaloExchange, warnings);
  r.Vectors = this->Projection->GetVectorTexture();
  r.Endpoint = in.DebugLICOutput;
  this->MaskArrayWarnings(warnings);
  vtkPSLLICStage::ContrastRequest c = ContrastRequestOf(S);
  c.MeasureCoverage = in.MeasureCoverage;
  c.Reduce = [&in](unsigned long long* counts, int n, psl::HaloRows* halo) {
    in.Owner->Reduce(counts, n, halo);
  };
  c.Colors = [&]() {
    this->Projection->ReadColors(w, own.Begin - proj.Begin, own.End - own.Begin, this->OwnColors);
    return this->OwnColors.data();
  };
  vtkPSLLICStage::Result res;
  const bool ok = this->LIC->Run(r, c, res, plan);
  // covered pixels per owned row (-1: not measured)
  this->RowCoverage = res.CoverageMeasured ? res.Coverage.RowCounts
                                           : std::vector<int>(std::max(own.End - own.Begin, 0), -1);
  vtkPSLLICStage::StretchOf(res.LICStretch, shade.Stretch);
  shade.LICCenter = res.LICCenter;
  this->ContrastRange[0] = shade.Stretch[0];
  this->ContrastRange[1] = shade.Stretch[0] + 1.0 / shade.Stretch[1];
  this->Toc("lic");
  if (in.Capture)
  {
    const int fh = proj.End - proj.Begin;
    this->Projection->ReadVectors(w, fh, this->CapturedVectors);
    this->Projection->ReadDepth(w, fh, this->CapturedDepth);
    this->LIC->ReadAll(w, fh, this->CapturedLIC);
    this->CapturedSize[0] = w;
    this->CapturedSize[1] = fh;
  }
  shade.LIC = this->LIC->GetLICTexture();
  shade.Colors = this->Projection->GetColorTexture();
  shade.Depth = this->Projection->GetDepthTexture();
  shade.Width = w;
  shade.RowBegin = proj.Begin;
  shade.RowEnd = proj.End;
  shade.OwnBegin = own.Begin;
  shade.OwnEnd = own.End;
  std::copy(res.Coverage.Box, res.Coverage.Box + 4, shade.Covered);
  shade.ColorMode = S.ColorMode;
  shade.Intensity = S.LICIntensity;
  shade.Bias = S.MapModeBias;
  const psl::MaskParams mask = this->MaskOf(warnings);
  shade.MaskIntensity = mask.Intensity;
  std::copy(mask.Color, mask.Color + 3, shade.MaskColor);
  shade.StretchLightness = res.ColorStretch.Valid;
  vtkPSLLICStage::StretchOf(res.ColorStretch, shade.LightStretch);
  return ok;
}

//------------------------------------------------------------------------------
bool vtkPSLStripeRenderer::ShadeStage(
  const psl::ShadeRequest& r, psl::StagePlan& plan, std::string& error)
{
  FrameInputs& in = this->Inputs;
  const psl::FrameSettings& S = in.Settings;
  this->Tic();
  const bool ok = this->Shade->Shade(r);
  if (ok)
  {
    plan.Add("shade", psl::StageStatus::Ran)
      << "ran" << (r.ToStripeTarget ? " (into the stripe target)" : "") << "";
  }
  else
  {
    plan.Add("shade", psl::StageStatus::Failed) << "failed (LIC or shading shader)";
    error = "the LIC or shading shader did not compile";
  }
  this->Toc("shade");
  if (ok && psl::gl::CheckErrors("shade", error))
  {
    plan.Add("shade", psl::StageStatus::Failed) << "failed (" << error << ")";
    return false;
  }
  return ok;
}

//------------------------------------------------------------------------------
void vtkPSLStripeRenderer::ReleaseGraphicsResources(vtkWindow* w, bool contextLost)
{
  this->HaveLastShade = false;
  this->Geometry->ReleaseGraphicsResources(w, contextLost);
  this->Projection->ReleaseGraphicsResources(w, contextLost);
  this->LIC->ReleaseGraphicsResources(w, contextLost);
  this->Shade->ReleaseGraphicsResources(w, contextLost);
  this->Count->ReleaseGraphicsResources(w, contextLost);
}

//------------------------------------------------------------------------------
void vtkPSLStripeRenderer::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "LIC actors this frame: " << this->Inputs.Actors.size() << "\n";
  os << indent << "Geometry:\n";
  this->Geometry->PrintSelf(os, indent.GetNextIndent());
  os << indent << "Projection:\n";
  this->Projection->PrintSelf(os, indent.GetNextIndent());
  os << indent << "LIC:\n";
  this->LIC->PrintSelf(os, indent.GetNextIndent());
  os << indent << "Shade:\n";
  this->Shade->PrintSelf(os, indent.GetNextIndent());
  os << indent << "Count:\n";
  this->Count->PrintSelf(os, indent.GetNextIndent());
}
