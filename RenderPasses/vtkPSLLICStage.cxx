// SPDX-License-Identifier: BSD-3-Clause
#include "vtkPSLLICStage.h"

#include "vtkFloatArray.h"
#include "vtkObjectFactory.h"
#include "vtkOpenGLFramebufferObject.h"
#include "vtkOpenGLQuadHelper.h"
#include "vtkOpenGLRenderWindow.h"
#include "vtkPSLGLUtilities.h"
#include "vtkShaderProgram.h"
#include "vtkTextureObject.h"

#include "psl_lic_reference.h"
#include "psl_noise.h"
#include "psl_stage_plan.h"

#include "psl_antialias_fs.h"
#include "psl_highpass_fs.h"
#include "psl_lic_fs.h"
#include "psl_pack_fs.h"

#include <algorithm>
#include <ostream>
#include <string>
#include <vector>

vtkStandardNewMacro(vtkPSLLICStage);

//------------------------------------------------------------------------------
vtkPSLLICStage::vtkPSLLICStage()
  : Quads(new psl::gl::QuadCache)
{}
vtkPSLLICStage::~vtkPSLLICStage() = default;

//------------------------------------------------------------------------------
bool vtkPSLLICStage::Allocate(vtkOpenGLRenderWindow* context, int w, int h, vtkTextureObject* depth)
{
  if (this->Allocated && this->Context == context && this->Size[0] == w && this->Size[1] == h &&
      this->Depth == depth)
  {
    return true;
  }
  this->Context = context;
  psl::gl::SetUpTexture(this->LICTex, context, false);
  psl::gl::SetUpTexture(this->HighPassTex, context, true);
  psl::gl::SetUpTexture(this->FieldTex, context, true);
  bool ok = this->LICTex->Allocate2D(w, h, 1, VTK_FLOAT);
  ok = ok && this->HighPassTex->Allocate2D(w, h, 1, VTK_FLOAT);
  // The field's rows are a power of two, so that its texture coordinates (p * 1/rows) are exact
  // and a stripe's bilinear samples are bit for bit those of the whole image (the width is the
  // same on every rank). The depth attachment may be smaller: the draws are scissored to it.
  int rows = 1;
  while (rows < h)
  {
    rows *= 2;
  }
  ok = ok && this->FieldTex->Allocate2D(w, rows, 4, VTK_FLOAT);
  this->FieldRows = rows;
  if (ok)
  {
    this->LICFBO->SetContext(context);
    this->HighPassFBO->SetContext(context);
    this->FieldFBO->SetContext(context);
    vtkOpenGLState* st = context->GetState();
    st->PushFramebufferBindings();
    ok = psl::gl::AttachTargets(this->LICFBO, { this->LICTex }, depth);
    ok = psl::gl::AttachTargets(this->HighPassFBO, { this->HighPassTex }, depth) && ok;
    ok = psl::gl::AttachTargets(this->FieldFBO, { this->FieldTex }, depth) && ok;
    st->PopFramebufferBindings();
  }
  this->Allocated = ok;
  this->Size[0] = w;
  this->Size[1] = h;
  this->Depth = depth;
  return ok;
}

//------------------------------------------------------------------------------
bool vtkPSLLICStage::UpdateNoise(int w, int h, unsigned int seed, const psl::NoiseParams* generated)
{
  if (this->NoiseSize[0] == w && this->NoiseSize[1] == h && this->NoiseSeed == seed &&
      this->NoiseGenerated == (generated != nullptr) &&
      (!generated || *generated == this->NoiseMade))
  {
    return false;
  }
  psl::gl::SetUpTexture(this->NoiseTex, this->Context, true);
  // (the texture keeps the formats of its last creation otherwise)
  this->NoiseTex->ResetFormatAndType();
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  if (generated)
  {
    std::vector<float> values;
    psl::FillGeneratedNoise(values, 0, 0, w, h, *generated);
    this->NoiseTex->Create2DFromRaw(w, h, 1, VTK_FLOAT, values.data());
    this->NoiseMade = *generated;
  }
  else
  {
    std::vector<std::uint8_t> bytes;
    psl::FillNoise(bytes, 0, 0, w, h, seed);
    std::vector<float> values = psl::NoiseToFloat(bytes); // psl::WhiteNoiseValue
    this->NoiseTex->Create2DFromRaw(w, h, 1, VTK_FLOAT, values.data());
  }
  this->NoiseGenerated = generated != nullptr;
  this->NoiseSize[0] = w;
  this->NoiseSize[1] = h;
  this->NoiseSeed = seed;
  return true;
}

//------------------------------------------------------------------------------
void vtkPSLLICStage::SetUpState(const Request& r, int margin)
{
  // the owned rows of the field and `margin` rows beyond them within the projected rows (the rest
  // of the buffer zones is read, not computed), covered pixels only
  vtkOpenGLState* st = this->Context->GetState();
  const int b = std::max(r.RowBegin, r.OwnBegin - margin),
            e = std::min(r.RowEnd, r.OwnEnd + margin);
  st->vtkglViewport(0, 0, r.Width, r.RowEnd - r.RowBegin);
  st->vtkglScissor(0, b - r.RowBegin, r.Width, std::max(0, e - b));
  st->vtkglEnable(GL_SCISSOR_TEST);
  st->vtkglDisable(GL_BLEND);
  st->vtkglDisable(GL_CULL_FACE);
  st->vtkglEnable(GL_DEPTH_TEST);
  st->vtkglDepthMask(GL_FALSE);
  st->vtkglDepthFunc(GL_GREATER); // a quad at depth 1 shades covered pixels only
}

//------------------------------------------------------------------------------
bool vtkPSLLICStage::Pack(const Request& r, vtkTextureObject* noise, int noiseRow)
{
  vtkOpenGLQuadHelper* q = this->Quads->Get(this->Context, "pack", psl_pack_fs);
  if (!q)
  {
    return false;
  }
  vtkOpenGLState* st = this->Context->GetState();
  psl::gl::SavedState saved(st);
  st->PushFramebufferBindings();
  this->FieldFBO->Bind();
  this->FieldFBO->ActivateDrawBuffers(1);
  // every texel of the projected rows (the LIC reads the buffer zones too), covered or not
  st->vtkglViewport(0, 0, r.Width, r.RowEnd - r.RowBegin);
  st->vtkglDisable(GL_SCISSOR_TEST);
  st->vtkglDisable(GL_BLEND);
  st->vtkglDisable(GL_DEPTH_TEST);
  st->vtkglDepthMask(GL_FALSE);
  const int offset[2] = { 0, noiseRow };
  r.Vectors->Activate();
  noise->Activate();
  q->Program->SetUniformi("vectorTex", r.Vectors->GetTextureUnit());
  q->Program->SetUniformi("noiseTex", noise->GetTextureUnit());
  q->Program->SetUniform2i("noiseOffset", offset);
  q->Program->SetUniformf("quadDepth", 1.0f);
  q->Render();
  noise->Deactivate();
  r.Vectors->Deactivate();
  st->PopFramebufferBindings();
  return true;
}

//------------------------------------------------------------------------------
bool vtkPSLLICStage::Convolve(const Request& r, bool highPassInput, int steps, int margin)
{
  // the noise of the whole viewport at this stripe's offset, or the (field-sized) high-pass image
  vtkTextureObject* noise = highPassInput ? this->HighPassTex.GetPointer() : this->NoiseTex;
  if (!this->Pack(r, noise, highPassInput ? 0 : r.RowBegin))
  {
    return false;
  }
  vtkOpenGLState* st = this->Context->GetState();
  psl::gl::SavedState saved(st);
  st->PushFramebufferBindings();
  this->SetUpState(r, margin);
  this->LICFBO->Bind();
  this->LICFBO->ActivateDrawBuffers(1);
  st->vtkglDisable(GL_SCISSOR_TEST);
  st->vtkglClearColor(-1, -1, -1, -1);
  st->vtkglClear(GL_COLOR_BUFFER_BIT);
  st->vtkglEnable(GL_SCISSOR_TEST);
  // the enhanced LIC's second pass smooths with the Hann window: the first pass's ripple alone
  // moves the texture (a second ripple would add its own motion)
  const int kernel = highPassInput && r.Kernel == 2 ? 1 : r.Kernel;
  const std::string defines = "#define PSL_INTEGRATOR " + std::to_string(r.Integrator) +
                              "\n#define PSL_KERNEL " + std::to_string(kernel) +
                              "\n#define PSL_ENDPOINT " + std::to_string(r.Endpoint) + "\n";
  vtkOpenGLQuadHelper* q =
    this->Quads->Get(this->Context, "lic" + defines, psl::gl::WithDefines(psl_lic_fs, defines));
  if (!q)
  {
    st->PopFramebufferBindings();
    return false;
  }
  const int fh = r.RowEnd - r.RowBegin;
  const float fieldSize[2] = { static_cast<float>(r.Width), static_cast<float>(fh) };
  const float invFieldSize[2] = { 1.0f / r.Width, 1.0f / static_cast<float>(this->FieldRows) };
  const float zero2[2] = { 0.0f, 0.0f };
  // streamlines are integrated in the whole viewport's pixel coordinates (the same float values
  // on every rank), the field's rows taken at the stripe's offset (an exact subtraction)
  const float origin[2] = { 0.0f, static_cast<float>(r.RowBegin) };
  this->FieldTex->Activate();
  q->Program->SetUniformi("fieldTex", this->FieldTex->GetTextureUnit());
  q->Program->SetUniform2f("fieldSize", fieldSize);
  q->Program->SetUniform2f("invFieldSize", invFieldSize);
  q->Program->SetUniform2f("fragOffset", zero2);
  q->Program->SetUniform2f("fieldOrigin", origin);
  q->Program->SetUniformi("steps", steps);
  q->Program->SetUniformf("stepSize", static_cast<float>(r.StepSize));
  if (kernel == 2)
  {
    q->Program->SetUniformf("phase", static_cast<float>(psl::WrapPhase(r.Phase)));
  }
  q->Program->SetUniformf("quadDepth", 1.0f);
  q->Render();
  this->FieldTex->Deactivate();
  st->PopFramebufferBindings();
  return true;
}

//------------------------------------------------------------------------------
bool vtkPSLLICStage::HighPass(const Request& r, const float stretch[2], int margin)
{
  vtkOpenGLState* st = this->Context->GetState();
  psl::gl::SavedState saved(st);
  st->PushFramebufferBindings();
  this->SetUpState(r, margin);
  this->HighPassFBO->Bind();
  this->HighPassFBO->ActivateDrawBuffers(1);
  st->vtkglDisable(GL_SCISSOR_TEST);
  st->vtkglClearColor(0, 0, 0, 0); // uncovered texels read as 0 by the second LIC pass
  st->vtkglClear(GL_COLOR_BUFFER_BIT);
  st->vtkglEnable(GL_SCISSOR_TEST);
  vtkOpenGLQuadHelper* q = this->Quads->Get(this->Context, "highpass", psl_highpass_fs);
  if (q)
  {
    const float fieldSize[2] = { static_cast<float>(r.Width),
      static_cast<float>(r.RowEnd - r.RowBegin) };
    const float zero2[2] = { 0.0f, 0.0f };
    this->LICTex->Activate();
    q->Program->SetUniformi("licTex", this->LICTex->GetTextureUnit());
    q->Program->SetUniform2f("fieldSize", fieldSize);
    q->Program->SetUniform2f("fragOffset", zero2);
    q->Program->SetUniform2f("stretch", stretch);
    q->Program->SetUniformf("quadDepth", 1.0f);
    q->Render();
    this->LICTex->Deactivate();
  }
  st->PopFramebufferBindings();
  return q != nullptr;
}

//------------------------------------------------------------------------------
bool vtkPSLLICStage::AntiAlias(const Request& r, int passes, int margin)
{
  vtkOpenGLState* st = this->Context->GetState();
  psl::gl::SavedState saved(st);
  st->PushFramebufferBindings();
  this->SetUpState(r, margin);
  vtkOpenGLQuadHelper* q = this->Quads->Get(this->Context, "antialias", psl_antialias_fs);
  const float fieldSize[2] = { static_cast<float>(r.Width),
    static_cast<float>(r.RowEnd - r.RowBegin) };
  const float zero2[2] = { 0.0f, 0.0f };
  for (int k = 0; q && k < 2 * passes; ++k)
  {
    // horizontal: the LIC into the scratch (cleared: uncovered), vertical: back into the LIC
    const bool vertical = k % 2 == 1;
    vtkTextureObject* src = vertical ? this->HighPassTex.GetPointer() : this->LICTex.GetPointer();
    vtkOpenGLFramebufferObject* dst = vertical ? this->LICFBO : this->HighPassFBO;
    dst->Bind();
    dst->ActivateDrawBuffers(1);
    if (!vertical)
    {
      st->vtkglDisable(GL_SCISSOR_TEST);
      st->vtkglClearColor(-1, -1, -1, -1);
      st->vtkglClear(GL_COLOR_BUFFER_BIT);
      st->vtkglEnable(GL_SCISSOR_TEST);
    }
    const int direction[2] = { vertical ? 0 : 1, vertical ? 1 : 0 };
    src->Activate();
    q->Program->SetUniformi("licTex", src->GetTextureUnit());
    q->Program->SetUniform2f("fieldSize", fieldSize);
    q->Program->SetUniform2f("fragOffset", zero2);
    q->Program->SetUniform2i("direction", direction);
    q->Program->SetUniformf("quadDepth", 1.0f);
    q->Render();
    src->Deactivate();
  }
  st->PopFramebufferBindings();
  return q != nullptr;
}

//------------------------------------------------------------------------------
void vtkPSLLICStage::UploadHalo(const Request& r, const psl::HaloRows& halo)
{
  // each transfer's rows into the LIC target, clipped to the projected rows it holds
  this->LICTex->Activate();
  glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
  for (std::size_t i = 0; i < halo.Received.size() && i < halo.Data.size(); ++i)
  {
    const psl::RowRange& rows = halo.Received[i].Rows;
    const int b = std::max(rows.Begin, r.RowBegin), e = std::min(rows.End, r.RowEnd);
    if (e <= b || halo.Data[i].size() < static_cast<std::size_t>(rows.Size()) * r.Width)
    {
      continue;
    }
    const float* data = halo.Data[i].data() + static_cast<std::size_t>(b - rows.Begin) * r.Width;
    glTexSubImage2D(GL_TEXTURE_2D, 0, 0, b - r.RowBegin, r.Width, e - b, GL_RED, GL_FLOAT, data);
  }
  this->LICTex->Deactivate();
}

//------------------------------------------------------------------------------
void vtkPSLLICStage::ReadOwnRows(const Request& r, vtkFloatArray* out)
{
  psl::gl::ReadBack(this->Context, this->LICFBO, 0, GL_RED, 1, r.Width, r.OwnEnd - r.OwnBegin, out,
    r.OwnBegin - r.RowBegin);
}

//------------------------------------------------------------------------------
void vtkPSLLICStage::ReadAll(int w, int rows, vtkFloatArray* out)
{
  psl::gl::ReadBack(this->Context, this->LICFBO, 0, GL_RED, 1, w, rows, out);
}

//------------------------------------------------------------------------------
namespace {
const char* IntegratorName(int integrator)
{
  return integrator == 2 ? "RK4" : integrator == 1 ? "RK2" : "Euler";
}

std::string KernelName(const vtkPSLLICStage::Request& r)
{
  if (r.Kernel == 2)
  {
    return "animated (phase " + std::to_string(psl::WrapPhase(r.Phase)) + ")";
  }
  return r.Kernel == 3   ? "oriented (a ramp over droplets, or the generated noise)"
         : r.Kernel == 1 ? "Hann"
                         : "box";
}

std::string BoundsText(const psl::ContrastBounds& b)
{
  return b.Valid ? "bounds " + std::to_string(b.Lo) + " .. " + std::to_string(b.Hi)
                 : std::string("too narrow: not stretched");
}
}

//------------------------------------------------------------------------------
void vtkPSLLICStage::StretchOf(const psl::ContrastBounds& b, float out[2])
{
  out[0] = b.Valid ? static_cast<float>(b.Lo) : 0.0f;
  out[1] = b.Valid ? static_cast<float>(1.0 / (b.Hi - b.Lo)) : 1.0f;
}

//------------------------------------------------------------------------------
namespace {
// The owned rows' LIC values and surface colours, read back when a step first needs them: the
// covered pixels per row (time-based balancing), their bounding box (the shading is scissored to
// it) and the histograms the stretches are taken from.
class OwnRows
{
public:
  OwnRows(vtkPSLLICStage* stage, const vtkPSLLICStage::Request& r,
    const vtkPSLLICStage::ContrastRequest& c, vtkPSLLICStage::Result& out)
    : Stage(stage)
    , R(r)
    , C(c)
    , Out(out)
    , Pixels(static_cast<std::size_t>(r.Width) * (r.OwnEnd - r.OwnBegin))
  {}
  // Read the LIC values back (once per stretch: each reads the LIC as it is then).
  const float* ReadLIC()
  {
    this->Stage->ReadOwnRows(this->R, this->LIC);
    this->Out.Coverage = psl::CoverageOfLIC(this->LIC->GetPointer(0), this->R.Width,
      this->R.OwnEnd - this->R.OwnBegin, this->R.OwnBegin - this->R.RowBegin);
    this->Out.CoverageMeasured = true;
    return this->LIC->GetPointer(0);
  }
  const float* LastLIC() { return this->LIC->GetPointer(0); }
  // The surface colours with the mask flags, read once (masked pixels show no LIC, so they stay
  // out of the stretches, as the built-in's).
  const unsigned char* Colors()
  {
    if (!this->ColorRows && this->C.Colors)
    {
      this->ColorRows = this->C.Colors();
    }
    return this->ColorRows;
  }
  // The robust bounds of a histogram summed over the ranks (`halo`: the reduction also exchanges
  // the halo rows).
  psl::ContrastBounds GlobalBounds(psl::ContrastHistogram& hist, double low, double high,
    psl::HaloRows* halo = nullptr, double tail = -1.0)
  {
    std::vector<unsigned long long> counts(hist.Count.begin(), hist.Count.end());
    this->C.Reduce(counts.data(), static_cast<int>(counts.size()), halo);
    std::copy(counts.begin(), counts.end(), hist.Count.begin());
    hist.RecountTotal();
    return psl::RobustBounds(hist, low, high, tail < 0 ? this->C.Tail : tail);
  }
  // The robust bounds of the LIC as it is now, over the covered pixels that are not masked
  // (`halo`: these owned rows go to the neighbours, their rows come back).
  // (`tail` < 0: the request's; `mean`: the mean of every rank's values, if asked)
  psl::ContrastBounds LICBounds(double low, double high, psl::HaloRows* halo = nullptr,
    double tail = -1.0, double* mean = nullptr)
  {
    psl::ContrastHistogram hist;
    const float* lic = this->ReadLIC();
    psl::LICHistogramOf(lic, this->Colors(), this->Pixels, hist);
    if (halo)
    {
      halo->Own = lic;
    }
    const psl::ContrastBounds b = this->GlobalBounds(hist, low, high, halo, tail);
    if (mean)
    {
      *mean = psl::HistogramMean(hist);
    }
    return b;
  }
  std::size_t Size() const { return this->Pixels; }

private:
  vtkPSLLICStage* Stage;
  const vtkPSLLICStage::Request& R;
  const vtkPSLLICStage::ContrastRequest& C;
  vtkPSLLICStage::Result& Out;
  std::size_t Pixels;
  vtkNew<vtkFloatArray> LIC;
  const unsigned char* ColorRows = nullptr;
};

// The enhanced LIC's high-pass and second pass (or the plan's reason why not).
bool EnhancedPasses(vtkPSLLICStage* stage, const vtkPSLLICStage::Request& r,
  const vtkPSLLICStage::ContrastRequest& c, OwnRows& own, psl::StagePlan& plan)
{
  if (!c.Enhanced)
  {
    plan.Add("enhanced lic", psl::StageStatus::Skipped) << "skipped (" << c.EnhancedSkipWhy << ")";
    return true;
  }
  // the first pass is stretched to its full robust range (no factors) where the built-in does
  // (or always, RobustContrast); in a parallel frame the rows beyond the stripe that the
  // high-pass reads come from their owners. The range's reduction also carries that exchange,
  // so it runs whether the stretch is used or not (every rank reaches it either way).
  float stretch[2];
  psl::HaloRows halo;
  const bool exchange = r.Margins.Halo > 0;
  vtkPSLLICStage::StretchOf(own.LICBounds(0.0, 0.0, exchange ? &halo : nullptr), stretch);
  if (!c.StretchFirst)
  {
    stretch[0] = 0.0f;
    stretch[1] = 1.0f;
  }
  if (exchange)
  {
    stage->UploadHalo(r, halo);
  }
  const bool high = stage->HighPass(r, stretch, r.Margins.HighPass);
  const int steps2 = psl::EnhancedSecondPassSteps(r.Steps);
  const bool ok = high && stage->Convolve(r, true, steps2, r.Margins.SecondPass);
  plan.Add("enhanced lic", ok ? psl::StageStatus::Ran : psl::StageStatus::Failed)
    << (ok ? "ran" : "failed") << " (high-pass 3x3 of the "
    << (c.StretchFirst ? "stretched" : "unstretched, as the built-in without a LIC stretch,")
    << " first pass, second LIC of " << steps2 << " steps each way; first pass "
    << (exchange ? "received " + std::to_string(r.Margins.Halo) + " rows beyond the stripe from " +
                     std::to_string(halo.Received.size()) + " transfer(s)"
                 : "computed " + std::to_string(r.Margins.FirstPass) + " rows beyond the stripe")
    << ")";
  return ok;
}

// The LIC and the colour contrast stretches (one global reduction each).
void Stretches(const vtkPSLLICStage::ContrastRequest& c, OwnRows& own, vtkPSLLICStage::Result& out,
  psl::StagePlan& plan)
{
  const bool licContrast = c.StretchLIC;
  const bool colorContrast = c.Mode == 2 || c.Mode == 3;
  if (licContrast)
  {
    // ColorMode Lightness alone stretches over the robust range (the LIC's spread, not its
    // outliers, sets the streaks' lightness swing) and moves the colour about the LIC's mean
    const bool lightnessOnly = !(c.Mode == 1 || c.Mode == 3);
    double mean = 0.5;
    out.LICStretch = own.LICBounds(
      c.LowLIC, c.HighLIC, nullptr, lightnessOnly ? psl::DefaultContrastTail : -1.0, &mean);
    out.LICCenter = psl::Stretch(static_cast<float>(mean), out.LICStretch);
    plan.Add("contrast", psl::StageStatus::Ran)
      << "ran (LIC" << (c.Mode == 1 || c.Mode == 3 ? "" : ", for ColorMode Lightness")
      << ": range of the covered pixels over all ranks, " << BoundsText(out.LICStretch) << ")";
  }
  else
  {
    plan.Add("contrast", psl::StageStatus::Skipped)
      << "skipped (EnhanceContrast " << (c.Mode == 0 ? "off" : "Color Only") << ")";
    if (colorContrast || c.MeasureCoverage)
    {
      own.ReadLIC(); // the covered pixels per row, for time-based balancing and the colour stretch
    }
  }
  if (colorContrast)
  {
    psl::ContrastHistogram hist;
    if (const unsigned char* rgba = own.Colors())
    {
      psl::BlendedLightnessHistogram(own.LastLIC(), rgba, own.Size(), out.LICStretch, c.ColorMode,
        c.Intensity, c.Bias, hist, out.LICCenter);
    }
    out.ColorStretch = own.GlobalBounds(hist, c.LowColor, c.HighColor);
    plan.Add("color contrast", psl::StageStatus::Ran)
      << "ran (HSL lightness of the blended colour over all ranks, " << BoundsText(out.ColorStretch)
      << ")";
  }
  else
  {
    plan.Add("color contrast", psl::StageStatus::Skipped)
      << "skipped (EnhanceContrast " << (c.Mode == 1 ? "LIC Only" : "off") << ")";
  }
}
}

//------------------------------------------------------------------------------
bool vtkPSLLICStage::Run(
  const Request& r, const ContrastRequest& c, Result& out, psl::StagePlan& plan)
{
  out = Result();
  out.Coverage.Box[1] = r.OwnBegin - r.RowBegin;
  out.Coverage.Box[2] = r.Width;
  out.Coverage.Box[3] = r.OwnEnd - r.RowBegin;
  // the first pass also covers the rows the high-pass (enhanced) or the anti-aliasing reads
  bool ok = this->Convolve(r, false, r.Steps, r.Margins.FirstPass);
  plan.Add("lic", ok ? psl::StageStatus::Ran : psl::StageStatus::Failed)
    << (ok ? "ran" : "failed (shader)") << " (" << IntegratorName(r.Integrator) << ", " << r.Steps
    << " steps of " << r.StepSize << (r.Kernel == 3 ? " px forward, " : " px each way, ")
    << KernelName(r) << " kernel)";
  OwnRows own(this, r, c, out);
  if (ok)
  {
    ok = EnhancedPasses(this, r, c, own, plan);
  }
  else
  {
    plan.Add("enhanced lic", psl::StageStatus::Skipped) << "skipped (the first pass failed)";
  }
  if (ok && r.AntiAlias > 0)
  {
    // on the last pass's rows: the first's, or the enhanced second's
    ok = this->AntiAlias(r, r.AntiAlias, c.Enhanced ? r.Margins.SecondPass : r.Margins.FirstPass);
    plan.Add("anti-alias", ok ? psl::StageStatus::Ran : psl::StageStatus::Failed)
      << (ok ? "ran" : "failed") << " (" << r.AntiAlias << " pass(es) of the 3-tap filter)";
  }
  else
  {
    plan.Add("anti-alias", psl::StageStatus::Skipped)
      << (r.AntiAlias > 0 ? "skipped (an earlier LIC step failed)" : "skipped (AntiAlias 0)");
  }
  if (ok)
  {
    Stretches(c, own, out, plan);
  }
  else
  {
    plan.Add("contrast", psl::StageStatus::Skipped) << "skipped (an earlier LIC step failed)";
    plan.Add("color contrast", psl::StageStatus::Skipped) << "skipped (an earlier LIC step failed)";
  }
  return ok;
}

//------------------------------------------------------------------------------
void vtkPSLLICStage::ReleaseGraphicsResources(vtkWindow* w, bool contextLost)
{
  this->Quads->Release(w, contextLost);
  this->Allocated = false;
  this->Size[0] = this->Size[1] = 0;
  this->NoiseSize[0] = this->NoiseSize[1] = 0;
  this->Depth = nullptr;
  if (contextLost)
  {
    return;
  }
  this->LICTex->ReleaseGraphicsResources(w);
  this->HighPassTex->ReleaseGraphicsResources(w);
  this->NoiseTex->ReleaseGraphicsResources(w);
  this->FieldTex->ReleaseGraphicsResources(w);
  this->LICFBO->ReleaseGraphicsResources(w);
  this->HighPassFBO->ReleaseGraphicsResources(w);
  this->FieldFBO->ReleaseGraphicsResources(w);
}

//------------------------------------------------------------------------------
void vtkPSLLICStage::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Targets: " << (this->Allocated ? "" : "not allocated, ") << this->Size[0] << "x"
     << this->Size[1] << "\n";
  os << indent << "Noise: " << this->NoiseSize[0] << "x" << this->NoiseSize[1] << ", seed "
     << this->NoiseSeed << "\n";
}
