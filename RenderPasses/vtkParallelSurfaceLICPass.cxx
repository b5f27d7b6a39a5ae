// SPDX-License-Identifier: BSD-3-Clause
#include "vtkParallelSurfaceLICPass.h"

#include "vtkActor.h"
#include "vtkAppendPolyData.h"
#include "vtkCamera.h"
#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkCompositeDataIterator.h"
#include "vtkCompositeDataSet.h"
#include "vtkDataArray.h"
#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkIntArray.h"
#include "vtkLogger.h"
#include "vtkMapper.h"
#include "vtkMatrix3x3.h"
#include "vtkMatrix4x4.h"
#include "vtkMultiProcessController.h"
#include "vtkObjectFactory.h"
#include "vtkOpenGLBufferObject.h"
#include "vtkOpenGLFXAAFilter.h"
#include "vtkOpenGLFramebufferObject.h"
#include "vtkOpenGLQuadHelper.h"
#include "vtkOpenGLRenderWindow.h"
#include "vtkOpenGLRenderer.h"
#include "vtkOpenGLShaderCache.h"
#include "vtkOpenGLState.h"
#include "vtkPSLFrameReport.h"
#include "vtkPSLGLUtilities.h"
#include "vtkPSLParallelFrame.h"
#include "vtkPSLParallelSettings.h"
#include "vtkPSLPixelCountStage.h"
#include "vtkPSLShadeStage.h"
#include "vtkPSLStripeCompositer.h"
#include "vtkPSLStripeRenderer.h"
#include "vtkPSLSurfaceGeometry.h"
#include "vtkPSLSurfaceInput.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkPolyDataMapper.h"
#include "vtkPropCollection.h"
#include "vtkProperty.h"
#include "vtkRenderState.h"
#include "vtkRenderStepsPass.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkScalarsToColors.h"
#include "vtkShaderProgram.h"
#include "vtkSmartPointer.h"
#include "vtkTextureObject.h"
#include "vtkUnsignedCharArray.h"
#include "vtkWeakPointer.h"
#include "vtk_glew.h"

#include "psl_bricks.h"
#include "psl_clock.h"
#include "psl_contrast.h"
#include "psl_coverage.h"
#include "psl_field.h"
#include "psl_frame_settings.h"
#include "psl_lic_reference.h"
#include "psl_noise.h"
#include "psl_pixel_balancer.h"
#include "psl_rank_report.h"
#include "psl_stage_plan.h"
#include "psl_stripes.h"
#include "psl_tile_codec.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdlib>
#include <functional>
#include <limits>
#include <map>
#include <new>
#include <sstream>
#include <stdexcept>
#include <thread>

#include <sys/resource.h>
#include <vector>

#include "vtkParallelSurfaceLICPassInternals.h"

//------------------------------------------------------------------------------
// The pass's side of a frame: the steps its parallel frame asks for (vtkPSLFrameSteps) and the
// stages' hooks (fault injection, the reduction over the ranks, the lights).
class vtkParallelSurfaceLICPass::vtkFrameSteps final
  : public vtkPSLFrameSteps
  , public vtkPSLStripeRenderer::Hooks
{
public:
  explicit vtkFrameSteps(vtkParallelSurfaceLICPass* pass)
    : Pass(pass)
  {}
  bool RenderLICStages(vtkRenderer* ren, const psl::RowRange& own, const psl::RowRange& proj,
    psl::FieldMode mode, bool toStripeTarget, psl::StagePlan& plan, std::string& error) override
  {
    return this->Pass->RenderLICStages(ren, own, proj, mode, toStripeTarget, plan, error);
  }
  void RenderDelegate(const vtkRenderState* s, bool underLIC) override
  {
    this->Pass->RenderDelegate(s, underLIC);
  }
  void DrawSkins(vtkRenderer* ren, bool withLIC, psl::StagePlan& plan) override
  {
    this->Pass->DrawSkins(ren, withLIC, plan);
  }
  void DrawPlainSurfaces(
    vtkRenderer* ren, const std::vector<std::pair<int, int>>& rows, psl::StagePlan& plan) override
  {
    this->Pass->DrawPlainSurfaces(ren, rows, plan);
  }
  bool UsesVectorVolume() override { return this->Pass->UsesVectorVolume(); }
  std::vector<vtkImageData*> LocalBricks() override { return this->Pass->LocalBricks(); }
  vtkImageData* GetVectorVolume() override { return this->Pass->VectorVolume; }
  const std::string& GetVectorArrayName() override { return this->Pass->VectorArrayName; }
  bool SleepsWhileWaiting() override { return this->Pass->SleepsWhileWaiting(); }
  vtkObject* Self() override { return this->Pass; }
  bool Fail(const char* stage, std::string& error) override
  {
    return this->Pass->Internals->Failed(stage, error);
  }
  void Reduce(unsigned long long* counts, int n, psl::HaloRows* halo) override
  {
    this->Pass->CallReduceHistogram(counts, n, halo);
  }
  void Lights() override
  {
    vtkRenderer* ren = this->Pass->Internals->Stripe->GetInputs().Renderer;
    this->Pass->UpdateLightGeometry(ren);
    this->Pass->UpdateLights(ren);
  }

private:
  vtkParallelSurfaceLICPass* Pass;
};

//------------------------------------------------------------------------------
vtkStandardNewMacro(vtkParallelSurfaceLICPass);

//------------------------------------------------------------------------------
vtkParallelSurfaceLICPass::vtkParallelSurfaceLICPass()
  : Internals(new vtkInternals)
  , Steps(new vtkFrameSteps(this))
{
  // the pass's own settings' defaults, from the table (psl_settings_table.h)
#define PSL_OWN_DEFAULT(type, name, value) this->name = value;
  PSL_PASS_OWN_SETTINGS(PSL_OWN_DEFAULT)
#undef PSL_OWN_DEFAULT
}

//------------------------------------------------------------------------------
vtkParallelSurfaceLICPass::~vtkParallelSurfaceLICPass()
{
  if (this->Internals->Context)
  {
    this->Internals->Context->MakeCurrent();
    this->ReleaseGraphicsResources(this->Internals->Context);
  }
  this->SetDelegatePass(nullptr);
  this->SetVectorVolume(nullptr);
}

// The LIC settings' accessors, from the table (psl_frame_settings.h): clamped to their range.
#define PSL_PASS_ACCESSORS(type, name, value)                                                      \
  PSL_SETTING_ACCESSORS(vtkParallelSurfaceLICPass, this->Internals->Settings, type, name)
PSL_LIC_SETTINGS(PSL_PASS_ACCESSORS)
#undef PSL_PASS_ACCESSORS

//------------------------------------------------------------------------------
void vtkParallelSurfaceLICPass::SetMaskColor(double r, double g, double b)
{
  this->SetMaskColorRed(r);
  this->SetMaskColorGreen(g);
  this->SetMaskColorBlue(b);
}

//------------------------------------------------------------------------------
void vtkParallelSurfaceLICPass::SetInteractiveLIC(int mode)
{
  mode = std::min(std::max(mode, psl::range::InteractiveLICMin), psl::range::InteractiveLICMax);
  if (this->InteractiveLIC != mode)
  {
    this->InteractiveLIC = mode;
    this->Modified();
  }
}

//------------------------------------------------------------------------------
void vtkParallelSurfaceLICPass::SetInteractiveBudget(double budget)
{
  budget =
    std::min(std::max(budget, psl::range::InteractiveBudgetMin), psl::range::InteractiveBudgetMax);
  if (this->InteractiveBudget != budget)
  {
    this->InteractiveBudget = budget;
    this->Modified();
  }
}

//------------------------------------------------------------------------------
vtkPSLParallelSettings* vtkParallelSurfaceLICPass::GetParallelSettings()
{
  return this->Internals->Parallel;
}

//------------------------------------------------------------------------------
vtkPSLFrameReport* vtkParallelSurfaceLICPass::GetLastFrame()
{
  return this->Internals->Report;
}

//------------------------------------------------------------------------------
vtkMTimeType vtkParallelSurfaceLICPass::GetMTime()
{
  return std::max(this->Superclass::GetMTime(), this->Internals->Parallel->GetMTime());
}

//------------------------------------------------------------------------------
bool vtkParallelSurfaceLICPass::Measure() const
{
  return this->Internals->MeasureFrame;
}

//------------------------------------------------------------------------------
void vtkParallelSurfaceLICPass::SetDelegatePass(vtkRenderPass* pass)
{
  vtkSetObjectBodyMacro(DelegatePass, vtkRenderPass, pass);
}

//------------------------------------------------------------------------------
void vtkParallelSurfaceLICPass::SetVectorVolume(vtkImageData* volume)
{
  vtkSetObjectBodyMacro(VectorVolume, vtkImageData, volume);
}

//------------------------------------------------------------------------------
std::vector<vtkImageData*> vtkParallelSurfaceLICPass::LocalBricks()
{
  std::vector<vtkImageData*> b;
  if (this->VectorVolume)
  {
    b.push_back(this->VectorVolume);
  }
  vtkPSLParallelSettings* p = this->Internals->Parallel;
  for (int i = 0; i < p->GetNumberOfVectorBricks(); ++i)
  {
    b.push_back(p->GetVectorBrick(i));
  }
  return b;
}

//------------------------------------------------------------------------------
bool vtkParallelSurfaceLICPass::UsesVectorVolume()
{
  // a bricked rank may hold no brick itself: its stripe's field comes from the others
  vtkPSLParallelSettings* p = this->Internals->Parallel;
  vtkMultiProcessController* ctrl = p->GetController();
  const bool bricked = this->Internals->Settings.BrickedVectorField;
  return this->VectorVolume != nullptr || (bricked && p->GetNumberOfVectorBricks() > 0) ||
         (bricked && ctrl && ctrl->GetNumberOfProcesses() > 1 && p->GetStripeCompositing() &&
           !this->Internals->StripeSet);
}

//------------------------------------------------------------------------------
void vtkParallelSurfaceLICPass::AddLICProp(vtkProp* prop)
{
  if (prop && !this->Internals->LICProps->IsItemPresent(prop))
  {
    this->Internals->LICProps->AddItem(prop);
    this->Modified();
  }
}

//------------------------------------------------------------------------------
void vtkParallelSurfaceLICPass::RemoveLICProp(vtkProp* prop)
{
  if (prop && this->Internals->LICProps->IsItemPresent(prop))
  {
    this->Internals->Surfaces->Forget(prop);
    this->Internals->Translucent->Forget(prop);
    if (auto* actor = vtkActor::SafeDownCast(prop))
    {
      this->Internals->Stripe->GetProjectionStage()->Forget(actor);
    }
    this->Internals->LICProps->RemoveItem(prop);
    this->Modified();
  }
}

//------------------------------------------------------------------------------
void vtkParallelSurfaceLICPass::RemoveAllLICProps()
{
  this->Internals->Surfaces->ForgetAll();
  this->Internals->Translucent->Forget(nullptr);
  this->Internals->Stripe->GetProjectionStage()->Forget(nullptr);
  this->Internals->LICProps->RemoveAllItems();
  this->Modified();
}

//------------------------------------------------------------------------------
vtkPropCollection* vtkParallelSurfaceLICPass::GetLICProps()
{
  return this->Internals->LICProps;
}

//------------------------------------------------------------------------------
void vtkParallelSurfaceLICPass::ReleaseGraphicsResources(vtkWindow* w)
{
  this->Internals->Release(w);
  if (this->DelegatePass)
  {
    this->DelegatePass->ReleaseGraphicsResources(w);
  }
}

//------------------------------------------------------------------------------
void vtkParallelSurfaceLICPass::Render(const vtkRenderState* s)
{
  vtkInternals& I = *this->Internals;
  this->NumberOfRenderedProps = 0;
  I.Times.clear();
  I.CpuTimes.clear();
  I.Error.clear();
  psl::StagePlan& plan = I.StagePlan;
  plan.Clear();
  vtkRenderer* ren = s->GetRenderer();
  auto* renWin = vtkOpenGLRenderWindow::SafeDownCast(ren->GetRenderWindow());
  if (!renWin)
  {
    vtkErrorMacro("vtkParallelSurfaceLICPass needs an OpenGL render window.");
    return;
  }
  if (I.Context && I.Context != renWin)
  {
    this->ReleaseGraphicsResources(I.Context);
  }
  I.Context = renWin;
  if (!this->DelegatePass)
  {
    vtkNew<vtkRenderStepsPass> steps;
    this->SetDelegatePass(steps);
  }

  // the frame's settings: the parallel ones (shared: the root's reach the others) join the LIC's
  vtkPSLParallelSettings* par = I.Parallel;
  I.Settings = this->CurrentSettings();
  I.Compositer->SetController(par->GetController());
  I.Compositer->SetCompressStripes(par->GetCompressStripes());
  vtkVLogF(vtkPSLStripeCompositer::CollectiveLogVerbosity, "Render begin");
  // an interactive frame in PROGRESSIVE mode: a cheaper LIC (the root's settings reach the others)
  const int interactiveMode = this->EffectiveInteractiveLIC();
  const bool progressive = this->InteractiveRender && interactiveMode == INTERACTIVE_PROGRESSIVE;
  const psl::FrameSettings still = this->Internals->Settings;
  const double frameStart = psl::WallSeconds();
  if (progressive)
  {
    this->BeginProgressiveFrame(plan);
  }
  // the LIC props with usable vectors are ours, the rest (and their remainders) the delegate's
  std::vector<vtkProp*> others;
  this->SplitProps(s, others, plan);
  this->BeginTiles(ren, plan);
  vtkRenderState s2(ren);
  s2.SetPropArrayAndCount(
    others.empty() ? nullptr : others.data(), static_cast<int>(others.size()));
  s2.SetFrameBuffer(s->GetFrameBuffer());
  s2.SetRequiredKeys(s->GetRequiredKeys());

  vtkMultiProcessController* ctrl = par->GetController();
  const int ranks = ctrl ? ctrl->GetNumberOfProcesses() : 1;
  const bool parallel = ranks > 1 && par->GetStripeCompositing() && !this->Internals->StripeSet;
  // Both dynamic balancers feed on the ranks' per-stage CPU times, which are only right when each
  // stage ends with the GL work it queued (glFinish): unfinished, an asynchronous stage's work is
  // charged to whichever later stage waits for it (with EnhanceContrast off nothing in the LIC
  // stage waits, so the LIC was charged to the next frame's projection, a "fixed" cost, and the
  // pixel-counting controller handed one rank the whole image every other frame).
  I.MeasureFrame =
    this->MeasureStageTimes || interactiveMode == INTERACTIVE_PROGRESSIVE ||
    (parallel &&
      (this->Internals->Settings.LoadBalancing == vtkPSLParallelSettings::TIME_BASED ||
        this->Internals->Settings.LoadBalancing == vtkPSLParallelSettings::PIXEL_COUNTING));
  if (parallel)
  {
    vtkPSLParallelFrame(*this->Steps, *this->Internals).Render(s, &s2, plan);
  }
  else
  {
    plan.Add("sort-first", psl::StageStatus::Note)
      << "off ("
      << (!ctrl                         ? "no controller"
           : ranks <= 1                 ? "one rank: no compositing, no MPI traffic"
           : this->Internals->StripeSet ? "stripe set by SetStripe()"
                                        : "StripeCompositing off")
      << ")";
    this->RenderSerial(ren, &s2, plan);
  }
  if (interactiveMode == INTERACTIVE_PROGRESSIVE)
  {
    this->EndProgressiveFrame(progressive, still, frameStart);
  }
  this->Internals->Tiles.UseTileCamera(ren, true);
  this->ReportWarnings();
  I.Plan = plan.Text();
  this->ReportFrame();
  vtkVLogF(vtkPSLStripeCompositer::CollectiveLogVerbosity, "Render end");
}

//------------------------------------------------------------------------------
void vtkParallelSurfaceLICPass::SplitProps(
  const vtkRenderState* s, std::vector<vtkProp*>& others, psl::StagePlan& plan)
{
  vtkInternals& I = *this->Internals;
  I.FrameWarnings.clear();
  I.EmptyLICProps = 0;
  I.FrameActors.clear();
  const bool volumeMode = this->UsesVectorVolume();
  I.Surfaces->GetInput()->SetVectorRequirement(!volumeMode, this->VectorArrayName);
  // the mask array, copied with each surface (its geometry is rebuilt when it changes)
  I.Surfaces->SetMaskArray(
    this->Internals->Settings.Masking == 1 ? this->MaskArrayName : std::string());
  // an interactive frame without LIC (UseLICForLOD off): the LIC props are plain surfaces
  const bool plain =
    this->InteractiveRender && this->EffectiveInteractiveLIC() == INTERACTIVE_PLAIN;
  if (plain)
  {
    plan.Add("interactive", psl::StageStatus::Note)
      << "interactive render with UseLICForLOD off: the LIC props are drawn as plain surfaces";
  }
  this->BeginTranslucentFrame(plain, plan);
  for (int k = 0; k < s->GetPropArrayCount(); ++k)
  {
    vtkProp* prop = s->GetPropArray()[k];
    vtkActor* actor = vtkActor::SafeDownCast(prop);
    if (!actor || !I.LICProps->IsItemPresent(prop) || plain)
    {
      others.push_back(prop);
      continue;
    }
    std::string why;
    const auto verdict = I.Surfaces->Classify(actor, volumeMode, this->VectorArrayName, why);
    if (verdict != vtkPSLSurfaceGeometry::Verdict::Lic)
    {
      // (an empty piece of distributed data, or lines and vertices only: not worth a warning)
      if (verdict == vtkPSLSurfaceGeometry::Verdict::Unusable)
      {
        I.FrameWarnings += "Surface LIC skipped for a prop (drawn without LIC): " + why + ".\n";
      }
      const bool drawn = verdict == vtkPSLSurfaceGeometry::Verdict::NoPolygons;
      plan.Add(drawn ? "prop drawn without LIC" : "prop skipped",
        drawn ? psl::StageStatus::Note : psl::StageStatus::Skipped)
        << why;
      others.push_back(prop);
      continue;
    }
    I.FrameActors.push_back(actor);
    // its skin, drawn in a translucent frame (the translucent ones in the delegate's
    // translucent pass, which skips them when their Opacity is 1)
    vtkActor* skin = I.Translucent->SkinOf(actor, I.SurfaceOf(actor));
    if (vtkPSLTranslucentSurfaces::IsTranslucent(actor))
    {
      others.push_back(skin);
    }
    this->AddRemainder(actor, others, plan);
    this->CheckMaskArray(actor);
  }
  // visible LIC props with an empty surface (the renderer leaves a prop without bounds out of
  // the prop list)
  vtkCollectionSimpleIterator cit;
  I.LICProps->InitTraversal(cit);
  while (vtkProp* prop = I.LICProps->GetNextProp(cit))
  {
    auto* actor = vtkActor::SafeDownCast(prop);
    if (actor && actor->GetVisibility() &&
        std::find(I.FrameActors.begin(), I.FrameActors.end(), actor) == I.FrameActors.end())
    {
      vtkPolyData* pd = I.SurfaceOf(actor);
      I.EmptyLICProps += (!pd || pd->GetNumberOfPoints() == 0) ? 1 : 0;
    }
  }
}

//------------------------------------------------------------------------------
void vtkParallelSurfaceLICPass::BeginTranslucentFrame(bool plain, psl::StagePlan& plan)
{
  // A frame with a visible translucent LIC prop draws its LIC surfaces by their skins from the
  // LIC image (vtkPSLTranslucentSurfaces). Decided from the LIC props, which every rank of a
  // ParaView view holds alike (the root's choice drives the image's broadcast all the same).
  vtkInternals& I = *this->Internals;
  double opacity = 1.0;
  vtkCollectionSimpleIterator cit;
  I.LICProps->InitTraversal(cit);
  while (vtkProp* prop = I.LICProps->GetNextProp(cit))
  {
    auto* actor = vtkActor::SafeDownCast(prop);
    if (vtkPSLTranslucentSurfaces::IsTranslucent(actor))
    {
      opacity = std::min(opacity, actor->GetProperty()->GetOpacity());
    }
  }
  const bool active = opacity < 1.0 && !plain;
  I.Translucent->BeginFrame(active);
  if (active)
  {
    plan.Add("translucent", psl::StageStatus::Note)
      << "a LIC prop's Opacity is " << opacity
      << ": the LIC of the nearest LIC layer into the LIC image, every LIC surface drawn by its "
         "mapper from it (the translucent ones in the translucent pass)";
  }
}

//------------------------------------------------------------------------------
void vtkParallelSurfaceLICPass::CheckMaskArray(vtkActor* actor)
{
  // masking by array: a LIC surface without a one-component point array of that name is masked
  // by its vectors (the projection's uniform follows the surface's geometry), with a warning
  if (this->Internals->Settings.Masking != 1)
  {
    return;
  }
  vtkInternals& I = *this->Internals;
  vtkPolyData* pd = I.SurfaceOf(actor);
  vtkDataArray* m = pd ? pd->GetPointData()->GetArray(this->MaskArrayName.c_str()) : nullptr;
  std::string why;
  if (!m && pd && pd->GetNumberOfPoints() > 0)
  {
    why = "it has no point array '" + this->MaskArrayName + "'";
  }
  else if (m && m->GetNumberOfComponents() != 1)
  {
    why = "its mask array '" + this->MaskArrayName + "' has " +
          std::to_string(m->GetNumberOfComponents()) + " components, not 1";
  }
  if (!why.empty())
  {
    I.FrameWarnings +=
      "Masking by array: a LIC prop is masked by its vectors instead (" + why + ").\n";
  }
}

//------------------------------------------------------------------------------
void vtkParallelSurfaceLICPass::RenderSerial(
  vtkRenderer* ren, vtkRenderState* s2, psl::StagePlan& plan)
{
  // one renderer: the delegate under the LIC, the stages on the whole viewport (or the stripe set
  // by SetStripe()), the fallback where they failed, the delegate over the LIC
  vtkInternals& I = *this->Internals;
  I.Tic(this->Measure());
  this->RenderDelegate(s2, true);
  I.Toc(this->Measure(), "delegate");
  int w = 0, h = 0, x0 = 0, y0 = 0;
  this->Internals->Tiles.FrameViewport(ren, w, h, x0, y0);
  psl::RowRange own{ 0, h }, proj{ 0, h };
  if (this->Internals->StripeSet)
  {
    own = { this->Internals->StripeRows[0], this->Internals->StripeRows[1] };
    proj = { this->Internals->StripeRows[2], this->Internals->StripeRows[3] };
  }
  std::string error;
  // a frame with a translucent LIC surface shades into the LIC image, not the framebuffer
  const bool toImage =
    I.Translucent->GetActive() && I.Translucent->BeginImage(I.Context, ren, error);
  // a later tile of a screenshot whose whole-image LIC the last frame computed: shade it again
  const std::vector<double> key = this->WholeImageKey(ren);
  const bool reuse =
    error.empty() && I.Tiles.CanReuse(key) && I.Stripe->ReshadeTile(I.Tiles.Frame(), plan, error);
  try
  {
    if (this->Internals->Failed("exception", error))
    {
      throw std::runtime_error(error);
    }
    if (!reuse && error.empty())
    {
      this->RenderLICStages(ren, own, proj, psl::FieldMode::Project, false, plan, error);
    }
  }
  catch (const std::exception& e)
  {
    error = std::string("exception: ") + e.what();
  }
  if (toImage)
  {
    I.Translucent->EndImage();
  }
  I.Error = error;
  I.Warning = I.FrameWarnings;
  if (I.FrameActors.empty() && I.EmptyLICProps > 0 && I.Warning.empty())
  {
    I.Warning = "Surface LIC: every LIC surface is empty (nothing to draw with LIC).\n";
  }
  I.Tiles.Remember(key, error.empty());
  if (!error.empty())
  {
    if (error != I.LastReportedError)
    {
      vtkErrorMacro("Surface LIC frame failed: " << error);
    }
    if (!I.Translucent->GetActive())
    {
      this->DrawPlainSurfaces(ren, { { own.Begin, own.End } }, plan);
    }
  }
  this->DrawSkins(ren, error.empty(), plan);
  this->RenderDelegate(s2, false);
  I.Translucent->Finish();
  I.LastReportedError = error;
}

//------------------------------------------------------------------------------
void vtkParallelSurfaceLICPass::DrawSkins(vtkRenderer* ren, bool withLIC, psl::StagePlan& plan)
{
  // the opaque skins now, with the tile's camera as the delegate's props; the translucent ones
  // are the delegate's (their LIC image stays bound until Finish())
  vtkInternals& I = *this->Internals;
  if (!I.Translucent->GetActive())
  {
    return;
  }
  vtkPSLTiledScreenshot::TileCameraScope tileCamera(I.Tiles, ren);
  const int drawn = I.Translucent->DrawOpaqueSkins(ren, withLIC);
  plan.Add("skins", psl::StageStatus::Ran)
    << "ran (" << drawn << " opaque, " << I.Translucent->GetTranslucentSkins().size()
    << " translucent LIC surfaces by their mappers" << (withLIC ? "" : ", without LIC") << ")";
}

//------------------------------------------------------------------------------
void vtkParallelSurfaceLICPass::AddRemainder(
  vtkActor* actor, std::vector<vtkProp*>& others, psl::StagePlan& plan)
{
  vtkInternals& I = *this->Internals;
  const std::string lacking = I.Surfaces->GetInput()->BlocksLacking(actor);
  if (!lacking.empty())
  {
    const std::string what = this->VectorArrayName.empty()
                               ? std::string("the active point vectors")
                               : "the point array '" + this->VectorArrayName + "'";
    I.FrameWarnings += "Surface LIC skipped for " + lacking +
                       " of a prop (drawn without LIC): " + "they lack " + what + ".\n";
  }
  if (vtkActor* rest = I.Surfaces->GetInput()->RemainderOf(actor))
  {
    // lines, vertices and blocks without the vectors: drawn by the delegate with the actor's
    // mapper settings, as the Surface representation draws them
    plan.Add("prop remainder drawn without LIC", psl::StageStatus::Note)
      << (lacking.empty() ? std::string("its lines and vertices")
                          : lacking + " and any lines and vertices");
    others.push_back(rest);
  }
}

//------------------------------------------------------------------------------
void vtkParallelSurfaceLICPass::ReportWarnings()
{
  vtkInternals& I = *this->Internals;
  if (I.Warning != I.LastWarning && !I.Warning.empty())
  {
    std::string text = I.Warning;
    while (!text.empty() && text.back() == '\n')
    {
      text.pop_back();
    }
    vtkWarningMacro(<< text);
  }
  I.LastWarning = I.Warning;
}

//------------------------------------------------------------------------------
//------------------------------------------------------------------------------
void vtkParallelSurfaceLICPass::ReportFrame()
{
  vtkInternals& I = *this->Internals;
  vtkPSLFrameRecord r;
  r.StagePlan = I.Plan;
  for (const psl::StageEntry& e : I.StagePlan.Entries())
  {
    r.StageStatus[e.Stage] = psl::ToString(e.Status); // (a stage's last entry)
  }
  r.StageSeconds = I.Times;
  r.StageCPUSeconds = I.CpuTimes;
  r.Error = I.Error;
  r.Warning = I.Warning;
  r.ContrastRange[0] = I.Stripe->GetContrastRange()[0];
  r.ContrastRange[1] = I.Stripe->GetContrastRange()[1];
  r.StripeBoundaries = I.Compositer->GetBoundaries();
  r.BytesSent = I.Compositer->GetLastBytesSent();
  r.Ranks = I.Compositer->GetRankStats();
  I.Report->SetRecord(r);
}

//------------------------------------------------------------------------------
void vtkParallelSurfaceLICPass::DrawPlainSurfaces(
  vtkRenderer* ren, const std::vector<std::pair<int, int>>& rows, psl::StagePlan& plan)
{
  // A failed frame still shows the LIC surfaces, drawn by their own mappers without LIC, in the
  // rows whose LIC failed (the other rows keep their LIC).
  vtkInternals& I = *this->Internals;
  if (I.FrameActors.empty() || rows.empty() || !I.Context)
  {
    return;
  }
  int w = 0, h = 0, x0 = 0, y0 = 0;
  ren->GetTiledSizeAndOrigin(&w, &h, &x0, &y0);
  const psl::TileFrame& tile = I.Tiles.Frame();
  const int tileRow = tile.Tiled ? tile.Offset[1] : 0; // rows are the whole image's
  vtkPSLTiledScreenshot::TileCameraScope tileCamera(I.Tiles, ren);
  vtkOpenGLState* st = I.Context->GetState();
  vtkOpenGLState::ScopedglEnableDisable scissorSaver(st, GL_SCISSOR_TEST);
  vtkOpenGLState::ScopedglScissor scissorBoxSaver(st);
  vtkOpenGLState::ScopedglViewport viewportSaver(st);
  vtkOpenGLState::ScopedglDepthFunc depthFuncSaver(st);
  vtkOpenGLState::ScopedglDepthMask depthMaskSaver(st);
  st->vtkglViewport(x0, y0, w, h);
  st->vtkglEnable(GL_SCISSOR_TEST);
  st->vtkglEnable(GL_DEPTH_TEST);
  st->vtkglDepthFunc(GL_LEQUAL);
  st->vtkglDepthMask(GL_TRUE);
  std::ostringstream which;
  for (const auto& r : rows)
  {
    const int b = std::max(0, r.first - tileRow), e = std::min(h, r.second - tileRow);
    if (e <= b)
    {
      continue;
    }
    which << (which.tellp() > 0 ? ", " : "") << b << ".." << e;
    st->vtkglScissor(x0, y0 + b, w, e - b);
    for (vtkActor* actor : I.FrameActors)
    {
      actor->RenderOpaqueGeometry(ren);
    }
  }
  plan.Add("fallback", psl::StageStatus::Ran)
    << "the LIC surfaces drawn without LIC in rows " << which.str() << " (the frame failed there)";
}

//------------------------------------------------------------------------------
void vtkParallelSurfaceLICPass::BeginTiles(vtkRenderer* ren, psl::StagePlan& plan)
{
  const std::string warning = this->Internals->Tiles.Begin(ren, plan);
  if (!warning.empty())
  {
    this->Internals->FrameWarnings += warning + ".\n";
  }
}

//------------------------------------------------------------------------------
std::vector<double> vtkParallelSurfaceLICPass::WholeImageKey(vtkRenderer* ren)
{
  vtkInternals& I = *this->Internals;
  if (this->Internals->StripeSet || !I.Tiles.Frame().Tiled)
  {
    return std::vector<double>(); // (nothing to gather for an untiled frame)
  }
  std::vector<double> settings(psl::FrameSettings::Count, 0.0);
  this->CurrentSettings().Write(settings.data());
  std::vector<vtkObject*> objects = { this, this->VectorVolume };
  for (vtkActor* actor : I.FrameActors)
  {
    vtkMapper* mapper = actor->GetMapper();
    objects.insert(
      objects.end(), { actor, mapper, mapper ? mapper->GetInputDataObject(0, 0) : nullptr,
                       mapper ? mapper->GetLookupTable() : nullptr });
  }
  return I.Tiles.Key(ren, settings, objects);
}

//------------------------------------------------------------------------------
psl::FrameSettings vtkParallelSurfaceLICPass::CurrentSettings() const
{
  psl::FrameSettings s = this->Internals->Settings;
  vtkPSLParallelSettings* p = this->Internals->Parallel;
#define PSL_PARALLEL_COPY(type, name, value) s.name = p->Get##name();
  PSL_PARALLEL_FRAME_SETTINGS(PSL_PARALLEL_COPY)
#undef PSL_PARALLEL_COPY
  return s;
}

//------------------------------------------------------------------------------
void vtkParallelSurfaceLICPass::ApplySettings(const psl::FrameSettings& f)
{
  // (not the setters: no Modified() inside a frame)
  this->Internals->Settings = f;
}

//------------------------------------------------------------------------------
void vtkParallelSurfaceLICPass::CallReduceHistogram(
  unsigned long long* counts, int n, psl::HaloRows* halo)
{
  // a parallel frame sums the histogram over the ranks (a collective of the compositer; its
  // time is not the stage's)
  vtkInternals& I = *this->Internals;
  const double w0 = psl::WallSeconds(), c0 = psl::CpuSeconds();
  if (I.TestReduction)
  {
    I.TestReduction(counts, n);
  }
  else if (I.ParallelActive)
  {
    I.Compositer->AllReduceHistogram(counts, n, halo);
  }
  I.Stripe->GetClock().Exclude(psl::WallSeconds() - w0, psl::CpuSeconds() - c0);
}

//------------------------------------------------------------------------------
int vtkParallelSurfaceLICPass::EffectiveInteractiveLIC() const
{
  return this->InteractiveLIC == INTERACTIVE_PLAIN && this->UseLICForLOD ? INTERACTIVE_STILL
                                                                         : this->InteractiveLIC;
}

//------------------------------------------------------------------------------
void vtkParallelSurfaceLICPass::BeginProgressiveFrame(psl::StagePlan& plan)
{
  const psl::ProgressiveQuality q = psl::ChooseProgressive(
    this->Internals->Settings, this->Internals->Progressive, this->InteractiveBudget);
  plan.Add("interactive", psl::StageStatus::Note)
    << "progressive LIC: " << q.Steps << " of " << this->Internals->Settings.NumberOfSteps
    << " steps of " << q.StepSize << " (the streaks keep their length)"
    << (psl::EnhancedLICRuns(this->Internals->Settings) ? ", in both enhanced passes" : "")
    << ", no anti-aliasing, for a budget of " << this->InteractiveBudget
    << " of the last still frame"
    << (q.Predicted > 0 ? " (predicted " + std::to_string(q.Predicted) + ")" : std::string())
    << "; " << q.Why;
  this->Internals->Settings = psl::ProgressiveSettings(this->Internals->Settings, q);
}

//------------------------------------------------------------------------------
void vtkParallelSurfaceLICPass::EndProgressiveFrame(
  bool progressive, const psl::FrameSettings& still, double start)
{
  vtkInternals& I = *this->Internals;
  glFinish(); // the frame's time, for the model
  const double frame = psl::WallSeconds() - start;
  if (progressive)
  {
    psl::MeasuredProgressive(I.Progressive, frame, this->InteractiveBudget);
    this->Internals->Settings = still; // (not the setters: no Modified() inside a frame)
  }
  else
  {
    psl::MeasuredStill(I.Progressive, frame, I.Times["lic"]);
  }
}

//------------------------------------------------------------------------------
bool vtkParallelSurfaceLICPass::SleepsWhileWaiting()
{
  const int sleep = this->Internals->Parallel->GetSleepWhileWaiting();
  if (sleep >= 0)
  {
    return sleep > 0;
  }
  // automatic: on when this host runs more ranks than it has cores (an oversubscribed pvserver),
  // where MPI's busy waiting would take the cores from the ranks that still work
  const char* vars[] = { "OMPI_COMM_WORLD_LOCAL_SIZE", "MPI_LOCALNRANKS",
    "MV2_COMM_WORLD_LOCAL_SIZE" };
  for (const char* v : vars)
  {
    if (const char* value = std::getenv(v))
    {
      const long local = std::strtol(value, nullptr, 10);
      const unsigned cores = std::thread::hardware_concurrency();
      return cores > 0 && local > static_cast<long>(cores);
    }
  }
  return false;
}

//------------------------------------------------------------------------------
bool vtkParallelSurfaceLICPass::RenderLICStages(vtkRenderer* ren, const psl::RowRange& own,
  const psl::RowRange& proj, psl::FieldMode mode, bool toStripeTarget, psl::StagePlan& plan,
  std::string& error)
{
  vtkInternals& I = *this->Internals;
  vtkPSLStripeRenderer::FrameInputs& in = I.Stripe->GetInputs();
  in.Renderer = ren;
  in.Context = I.Context;
  in.Actors = I.FrameActors;
  in.Settings = this->CurrentSettings();
  in.VectorArray = this->VectorArrayName;
  in.VolumeArray = this->VolumeArrayName;
  in.VectorVolume = this->VectorVolume;
  in.Bricks = this->LocalBricks();
  in.VolumeMode = this->UsesVectorVolume();
  in.Measure = this->Measure();
  in.MeasureCoverage = I.ParallelActive && this->Internals->Settings.LoadBalancing ==
                                             vtkPSLParallelSettings::TIME_BASED;
  in.Capture = I.Capture;
  in.DebugLICOutput = I.LICOutput;
  in.Owner = this->Steps.get();
  in.HaloExchange = I.ParallelActive;
  in.ColumnBegin = I.ProjectColumns[0];
  in.ColumnEnd = I.ProjectColumns[1];
  in.Tile = I.Tiles.Frame();
  const bool ok = I.Stripe->Render(own, proj, mode, toStripeTarget, plan, error, I.FrameWarnings);
  this->NumberOfRenderedProps += I.Stripe->GetLastPropsDrawn();
  return ok;
}

//------------------------------------------------------------------------------
void vtkParallelSurfaceLICPass::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "DelegatePass: " << this->DelegatePass << "\n";
  os << indent << "LICProps: " << this->Internals->LICProps->GetNumberOfItems() << "\n";
  os << indent << "VectorArrayName: " << this->VectorArrayName << "\n";
  os << indent << "VectorVolume: " << this->VectorVolume << "\n";
  os << indent << "VolumeArrayName: " << this->VolumeArrayName << "\n";
  // the settings every rank of a frame shares (psl_frame_settings.h)
#define PSL_PRINT(type, name, value)                                                               \
  os << indent << #name ": " << this->Internals->Settings.name << "\n";
  PSL_FRAME_SETTINGS(PSL_PRINT)
#undef PSL_PRINT
  os << indent << "MeasureStageTimes: " << this->MeasureStageTimes << "\n";
  os << indent << "InteractiveRender: " << this->InteractiveRender << "\n";
  os << indent << "UseLICForLOD: " << this->UseLICForLOD << "\n";
  os << indent << "InteractiveLIC: " << this->InteractiveLIC << "\n";
  os << indent << "InteractiveBudget: " << this->InteractiveBudget << "\n";
  os << indent << "ParallelSettings:\n";
  this->Internals->Parallel->PrintSelf(os, indent.GetNextIndent());
  os << indent << "LastStagePlan:\n" << this->Internals->Plan;
  os << indent << "Stripe renderer:\n";
  this->Internals->Stripe->PrintSelf(os, indent.GetNextIndent());
  os << indent << "Compositer:\n";
  this->Internals->Compositer->PrintSelf(os, indent.GetNextIndent());
}
