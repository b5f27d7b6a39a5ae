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
#include "vtkMatrix3x3.h"
#include "vtkMatrix4x4.h"
#include "vtkMultiProcessController.h"
#include "vtkObjectFactory.h"
#include "vtkOpenGLBufferObject.h"
#include "vtkOpenGLFramebufferObject.h"
#include "vtkOpenGLQuadHelper.h"
#include "vtkOpenGLRenderWindow.h"
#include "vtkOpenGLShaderCache.h"
#include "vtkOpenGLState.h"
#include "vtkPSLGLUtilities.h"
#include "vtkPSLLICStage.h"
#include "vtkPSLPixelCountStage.h"
#include "vtkPSLProjectionStage.h"
#include "vtkPSLShadeStage.h"
#include "vtkPSLStripeCompositer.h"
#include "vtkPSLSurfaceGeometry.h"
#include "vtkPSLSurfaceInput.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkPolyDataMapper.h"
#include "vtkPropCollection.h"
#include "vtkProperty.h"
#include "vtkRenderState.h"
#include "vtkRenderStepsPass.h"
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

namespace {}

//------------------------------------------------------------------------------
class vtkParallelSurfaceLICPass::vtkInternals
{
public:
  vtkNew<vtkPropCollection> LICProps;
  vtkNew<vtkPSLSurfaceGeometry> Surfaces; // the LIC surfaces and vector volumes on the GPU
  vtkPolyData* SurfaceOf(vtkActor* actor) { return this->Surfaces->GetInput()->SurfaceOf(actor); }

  vtkWeakPointer<vtkOpenGLRenderWindow> Context; // weak: the window may go first
  vtkNew<vtkPSLProjectionStage> Projection;
  vtkNew<vtkPSLLICStage> LIC;
  vtkNew<vtkPSLShadeStage> Shade;
  vtkNew<vtkPSLPixelCountStage> Count;
  std::vector<vtkSmartPointer<vtkImageData>> ExtraBricks;

  vtkNew<vtkFloatArray> CapturedVectors;
  vtkNew<vtkFloatArray> CapturedDepth;
  vtkNew<vtkFloatArray> CapturedLIC;
  int CapturedSize[2] = { 0, 0 };
  double ContrastRange[2] = { 0, 1 };

  std::string Plan;
  std::map<std::string, double> Times;    // wall seconds per stage
  std::map<std::string, double> CpuTimes; // process CPU seconds per stage
  std::string LastWarning;       // the last warning printed (a repeated one is printed once)
  std::string FrameWarnings;     // this rank's problems with the frame's input (one per line)
  std::string Warning;           // the frame's warnings (every rank's, in parallel frames)
  int EmptyLICProps = 0;         // LIC props whose surface is empty on this rank, this frame
  std::string Error;             // the last frame's error (every rank, parallel frames)
  std::string LastReportedError; // to report a repeated error once
  std::vector<vtkActor*> FrameActors;
  bool MeasureFrame = false;

  // sort-first state
  vtkNew<vtkPSLStripeCompositer> Compositer;
  bool ParallelActive = false; // inside a parallel frame: the contrast reductions are collective
  double ReduceWall = 0, ReduceCpu = 0;
  psl::ProjectedField Field;    // bricked: this rank's part, then the composited field
  std::vector<int> RowCoverage; // covered pixels per owned row of the last LIC (-1: none)
  // Working buffers of a parallel frame, reused from frame to frame: steady-state frames allocate
  // nothing (fresh multi-megabyte blocks would be page-faulted in again every frame once glibc
  // serves them with mmap, as it does after a process freed blocks above its mmap threshold).
  struct ScratchBuffers
  {
    std::vector<unsigned char> StripeRGBA;
    std::vector<float> StripeDepth;
  } Scratch;

  double TicWall = 0, TicCpu = 0;
  void Tic(bool finish)
  {
    if (finish)
    {
      glFinish();
    }
    this->ReduceWall = this->ReduceCpu = 0;
    this->TicWall = psl::WallSeconds();
    this->TicCpu = psl::CpuSeconds();
  }
  void Toc(bool finish, const char* stage)
  {
    if (finish)
    {
      glFinish();
    }
    this->Times[stage] += psl::WallSeconds() - this->TicWall - this->ReduceWall;
    this->CpuTimes[stage] += psl::CpuSeconds() - this->TicCpu - this->ReduceCpu;
  }

  void Release(vtkWindow* w)
  {
    // A window whose X display is already closed (ParaView tearing down its views at exit)
    // cannot be made current: the stages drop their GL handles without GL calls.
    const bool lost =
      w && !w->GetGenericDisplayId() && !(this->Context && this->Context->IsCurrent());
    this->Surfaces->ReleaseGraphicsResources(w, lost);
    this->Projection->ReleaseGraphicsResources(w, lost);
    this->LIC->ReleaseGraphicsResources(w, lost);
    this->Shade->ReleaseGraphicsResources(w, lost);
    this->Count->ReleaseGraphicsResources(w, lost);
    this->Context = nullptr;
  }
};

//------------------------------------------------------------------------------
vtkStandardNewMacro(vtkParallelSurfaceLICPass);

//------------------------------------------------------------------------------
vtkParallelSurfaceLICPass::vtkParallelSurfaceLICPass()
  : Internals(new vtkInternals)
{
  this->SetController(vtkMultiProcessController::GetGlobalController());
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
  this->SetController(nullptr);
}

//------------------------------------------------------------------------------
void vtkParallelSurfaceLICPass::SetController(vtkMultiProcessController* controller)
{
  vtkSetObjectBodyMacro(Controller, vtkMultiProcessController, controller);
}

//------------------------------------------------------------------------------
void vtkParallelSurfaceLICPass::SetCompressStripes(bool compress)
{
  if (this->Internals->Compositer->GetCompressStripes() != compress)
  {
    this->Internals->Compositer->SetCompressStripes(compress);
    this->Modified();
  }
}
bool vtkParallelSurfaceLICPass::GetCompressStripes()
{
  return this->Internals->Compositer->GetCompressStripes();
}
vtkPSLStripeCompositer* vtkParallelSurfaceLICPass::GetCompositer()
{
  return this->Internals->Compositer;
}

//------------------------------------------------------------------------------
void vtkParallelSurfaceLICPass::GetLastStripeBoundaries(vtkIntArray* out)
{
  if (!out)
  {
    return;
  }
  out->SetNumberOfComponents(1);
  const std::vector<int>& b = this->Internals->Compositer->GetBoundaries();
  out->SetNumberOfTuples(static_cast<vtkIdType>(b.size()));
  for (std::size_t i = 0; i < b.size(); ++i)
  {
    out->SetValue(static_cast<vtkIdType>(i), b[i]);
  }
}
const char* vtkParallelSurfaceLICPass::GetLastError()
{
  return this->Internals->Error.c_str();
}
int vtkParallelSurfaceLICPass::GetLastNumberOfRanks()
{
  return this->Internals->Compositer->GetNumberOfRankStats();
}
double vtkParallelSurfaceLICPass::GetLastRankValue(int rank, const char* key)
{
  return key ? this->Internals->Compositer->GetRankValue(rank, key) : 0.0;
}
double vtkParallelSurfaceLICPass::GetLastStageCPUTime(const char* stage)
{
  auto it = this->Internals->CpuTimes.find(stage ? stage : "");
  return it == this->Internals->CpuTimes.end() ? 0.0 : it->second;
}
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
void vtkParallelSurfaceLICPass::AddVectorBrick(vtkImageData* brick)
{
  if (brick)
  {
    this->Internals->ExtraBricks.emplace_back(brick);
    this->Modified();
  }
}

//------------------------------------------------------------------------------
void vtkParallelSurfaceLICPass::RemoveAllVectorBricks()
{
  if (!this->Internals->ExtraBricks.empty())
  {
    this->Internals->ExtraBricks.clear();
    this->Modified();
  }
}

//------------------------------------------------------------------------------
int vtkParallelSurfaceLICPass::GetNumberOfVectorBricks()
{
  return static_cast<int>(this->LocalBricks().size());
}

//------------------------------------------------------------------------------
vtkImageData* vtkParallelSurfaceLICPass::GetVectorBrick(int index)
{
  const std::vector<vtkImageData*> b = this->LocalBricks();
  return index >= 0 && index < static_cast<int>(b.size()) ? b[index] : nullptr;
}

//------------------------------------------------------------------------------
std::vector<vtkImageData*> vtkParallelSurfaceLICPass::LocalBricks()
{
  std::vector<vtkImageData*> b;
  if (this->VectorVolume)
  {
    b.push_back(this->VectorVolume);
  }
  for (const auto& e : this->Internals->ExtraBricks)
  {
    b.push_back(e);
  }
  return b;
}

//------------------------------------------------------------------------------
bool vtkParallelSurfaceLICPass::UsesVectorVolume()
{
  // a bricked rank may hold no brick itself: its stripe's field comes from the others
  return this->VectorVolume != nullptr ||
         (this->BrickedVectorField && !this->Internals->ExtraBricks.empty()) ||
         (this->BrickedVectorField && this->Controller &&
           this->Controller->GetNumberOfProcesses() > 1 && this->StripeCompositing &&
           !this->StripeSet);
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
    this->Internals->LICProps->RemoveItem(prop);
    this->Modified();
  }
}

//------------------------------------------------------------------------------
void vtkParallelSurfaceLICPass::RemoveAllLICProps()
{
  this->Internals->Surfaces->ForgetAll();
  this->Internals->LICProps->RemoveAllItems();
  this->Modified();
}

//------------------------------------------------------------------------------
vtkPropCollection* vtkParallelSurfaceLICPass::GetLICProps()
{
  return this->Internals->LICProps;
}

//------------------------------------------------------------------------------
vtkFloatArray* vtkParallelSurfaceLICPass::GetCapturedVectors()
{
  return this->Internals->CapturedVectors;
}
vtkFloatArray* vtkParallelSurfaceLICPass::GetCapturedDepth()
{
  return this->Internals->CapturedDepth;
}
vtkFloatArray* vtkParallelSurfaceLICPass::GetCapturedLIC()
{
  return this->Internals->CapturedLIC;
}
void vtkParallelSurfaceLICPass::GetCapturedSize(int size[2])
{
  size[0] = this->Internals->CapturedSize[0];
  size[1] = this->Internals->CapturedSize[1];
}
void vtkParallelSurfaceLICPass::GetLastContrastRange(double range[2])
{
  range[0] = this->Internals->ContrastRange[0];
  range[1] = this->Internals->ContrastRange[1];
}
const char* vtkParallelSurfaceLICPass::GetLastStagePlan()
{
  return this->Internals->Plan.c_str();
}
double vtkParallelSurfaceLICPass::GetLastStageTime(const char* stage)
{
  auto it = this->Internals->Times.find(stage ? stage : "");
  return it == this->Internals->Times.end() ? 0.0 : it->second;
}

//------------------------------------------------------------------------------
void vtkParallelSurfaceLICPass::SetStripe(int ownBegin, int ownEnd, int projBegin, int projEnd)
{
  const int v[4] = { ownBegin, ownEnd, projBegin, projEnd };
  if (!this->StripeSet || !std::equal(v, v + 4, this->StripeRows))
  {
    std::copy(v, v + 4, this->StripeRows);
    this->StripeSet = true;
    this->Modified();
  }
}

//------------------------------------------------------------------------------
void vtkParallelSurfaceLICPass::ClearStripe()
{
  if (this->StripeSet)
  {
    this->StripeSet = false;
    this->Modified();
  }
}

//------------------------------------------------------------------------------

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
  std::ostringstream plan;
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

  // the LIC props with usable vectors are ours, the rest (and their remainders) the delegate's
  std::vector<vtkProp*> others;
  this->SplitProps(s, others, plan);
  vtkRenderState s2(ren);
  s2.SetPropArrayAndCount(
    others.empty() ? nullptr : others.data(), static_cast<int>(others.size()));
  s2.SetFrameBuffer(s->GetFrameBuffer());
  s2.SetRequiredKeys(s->GetRequiredKeys());

  vtkMultiProcessController* ctrl = this->Controller;
  const int ranks = ctrl ? ctrl->GetNumberOfProcesses() : 1;
  const bool parallel = ranks > 1 && this->StripeCompositing && !this->StripeSet;
  // Both dynamic balancers feed on the ranks' per-stage CPU times, which are only right when each
  // stage ends with the GL work it queued (glFinish): unfinished, an asynchronous stage's work is
  // charged to whichever later stage waits for it (with EnhanceContrast off nothing in the LIC
  // stage waits, so the LIC was charged to the next frame's projection, a "fixed" cost, and the
  // pixel-counting controller handed one rank the whole image every other frame).
  I.MeasureFrame =
    this->MeasureStageTimes ||
    (parallel && (this->LoadBalancing == TIME_BASED || this->LoadBalancing == PIXEL_COUNTING));
  if (parallel)
  {
    this->RenderParallel(s, &s2, plan);
  }
  else
  {
    plan << "sort-first: off ("
         << (!ctrl              ? "no controller"
              : ranks <= 1      ? "one rank: no compositing, no MPI traffic"
              : this->StripeSet ? "stripe set by SetStripe()"
                                : "StripeCompositing off")
         << ")\n";
    this->RenderSerial(ren, &s2, plan);
  }
  this->ReportWarnings();
  I.Plan = plan.str();
}

//------------------------------------------------------------------------------
void vtkParallelSurfaceLICPass::SplitProps(
  const vtkRenderState* s, std::vector<vtkProp*>& others, std::ostream& plan)
{
  vtkInternals& I = *this->Internals;
  I.FrameWarnings.clear();
  I.EmptyLICProps = 0;
  I.FrameActors.clear();
  const bool volumeMode = this->UsesVectorVolume();
  I.Surfaces->GetInput()->SetVectorRequirement(!volumeMode, this->VectorArrayName);
  for (int k = 0; k < s->GetPropArrayCount(); ++k)
  {
    vtkProp* prop = s->GetPropArray()[k];
    vtkActor* actor = vtkActor::SafeDownCast(prop);
    if (!actor || !I.LICProps->IsItemPresent(prop))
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
      plan << (verdict == vtkPSLSurfaceGeometry::Verdict::NoPolygons ? "prop drawn without LIC: "
                                                                     : "prop skipped: ")
           << why << "\n";
      others.push_back(prop);
      continue;
    }
    I.FrameActors.push_back(actor);
    this->AddRemainder(actor, others, plan);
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
void vtkParallelSurfaceLICPass::RenderSerial(
  vtkRenderer* ren, vtkRenderState* s2, std::ostream& plan)
{
  // one renderer: the delegate under the LIC, the stages on the whole viewport (or the stripe set
  // by SetStripe()), the fallback where they failed, the delegate over the LIC
  vtkInternals& I = *this->Internals;
  I.Tic(this->Measure());
  this->RenderDelegate(s2, true);
  I.Toc(this->Measure(), "delegate");
  int w = 0, h = 0, x0 = 0, y0 = 0;
  ren->GetTiledSizeAndOrigin(&w, &h, &x0, &y0);
  psl::RowRange own{ 0, h }, proj{ 0, h };
  if (this->StripeSet)
  {
    own = { this->StripeRows[0], this->StripeRows[1] };
    proj = { this->StripeRows[2], this->StripeRows[3] };
  }
  std::string error;
  try
  {
    if (this->InjectedFailure("exception", error))
    {
      throw std::runtime_error(error);
    }
    this->RenderLICStages(ren, own, proj, psl::FieldMode::Project, false, plan, error);
  }
  catch (const std::exception& e)
  {
    error = std::string("exception: ") + e.what();
  }
  I.Error = error;
  I.Warning = I.FrameWarnings;
  if (I.FrameActors.empty() && I.EmptyLICProps > 0 && I.Warning.empty())
  {
    I.Warning = "Surface LIC: every LIC surface is empty (nothing to draw with LIC).\n";
  }
  if (!error.empty())
  {
    if (error != I.LastReportedError)
    {
      vtkErrorMacro("Surface LIC frame failed: " << error);
    }
    this->DrawPlainSurfaces(ren, { { own.Begin, own.End } }, plan);
  }
  this->RenderDelegate(s2, false);
  I.LastReportedError = error;
}

//------------------------------------------------------------------------------
void vtkParallelSurfaceLICPass::AddRemainder(
  vtkActor* actor, std::vector<vtkProp*>& others, std::ostream& plan)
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
    plan << "prop remainder drawn without LIC: "
         << (lacking.empty() ? std::string("its lines and vertices")
                             : lacking + " and any lines and vertices")
         << "\n";
    others.push_back(rest);
  }
}

//------------------------------------------------------------------------------
void vtkParallelSurfaceLICPass::RenderDelegate(const vtkRenderState* s, bool underLIC)
{
  // A vtkRenderStepsPass delegate (the default, and ParaView's) runs in two parts around the LIC
  // surfaces: camera, lights and opaque geometry under them, then translucent geometry, volumes
  // and 2D overlays (a scalar bar) over them, which the LIC's shading would otherwise overwrite
  // (translucent geometry writes no depth). Any other delegate runs whole, under the LIC.
  auto* steps = vtkRenderStepsPass::SafeDownCast(this->DelegatePass);
  if (!steps)
  {
    if (underLIC)
    {
      this->DelegatePass->Render(s);
      this->NumberOfRenderedProps += this->DelegatePass->GetNumberOfRenderedProps();
    }
    return;
  }
  vtkRenderPass* over[3] = { steps->GetTranslucentPass(), steps->GetVolumetricPass(),
    steps->GetOverlayPass() };
  if (underLIC)
  {
    vtkSmartPointer<vtkRenderPass> keep[3] = { over[0], over[1], over[2] };
    steps->SetTranslucentPass(nullptr);
    steps->SetVolumetricPass(nullptr);
    steps->SetOverlayPass(nullptr);
    steps->Render(s);
    this->NumberOfRenderedProps += steps->GetNumberOfRenderedProps();
    steps->SetTranslucentPass(keep[0]);
    steps->SetVolumetricPass(keep[1]);
    steps->SetOverlayPass(keep[2]);
    return;
  }
  for (vtkRenderPass* pass : over)
  {
    if (pass)
    {
      pass->Render(s);
      this->NumberOfRenderedProps += pass->GetNumberOfRenderedProps();
    }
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

const char* vtkParallelSurfaceLICPass::GetLastWarning()
{
  return this->Internals->Warning.c_str();
}

//------------------------------------------------------------------------------
void vtkParallelSurfaceLICPass::DrawPlainSurfaces(
  vtkRenderer* ren, const std::vector<std::pair<int, int>>& rows, std::ostream& plan)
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
    const int b = std::max(0, r.first), e = std::min(h, r.second);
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
  plan << "fallback: the LIC surfaces drawn without LIC in rows " << which.str()
       << " (the frame failed there)\n";
}

//------------------------------------------------------------------------------
psl::FrameSettings vtkParallelSurfaceLICPass::CurrentSettings() const
{
  psl::FrameSettings f;
#define PSL_COPY_IN(type, name) f.name = this->name;
  PSL_FRAME_SETTINGS(PSL_COPY_IN)
#undef PSL_COPY_IN
  return f;
}

//------------------------------------------------------------------------------
void vtkParallelSurfaceLICPass::ApplySettings(const psl::FrameSettings& f)
{
  // (members, not the setters: no Modified() inside a frame)
#define PSL_COPY_OUT(type, name) this->name = f.name;
  PSL_FRAME_SETTINGS(PSL_COPY_OUT)
#undef PSL_COPY_OUT
}

//------------------------------------------------------------------------------
void vtkParallelSurfaceLICPass::RenderParallel(
  const vtkRenderState* s, vtkRenderState* s2, std::ostream& plan)
{
  // Every rank calls the compositer's collectives below in the same order, whatever fails.
  vtkInternals& I = *this->Internals;
  vtkPSLStripeCompositer* C = I.Compositer;
  const int rank = this->Controller->GetLocalProcessId();
  vtkRenderer* ren = s->GetRenderer();
  std::string error; // this rank's failure, if any
  C->SetController(this->Controller);
  C->SetSleepWhileWaiting(this->SleepsWhileWaiting());
  I.ParallelActive = true;

  // ---- 1. the root's camera, viewport and settings drive the frame; 2. the stripes ----
  int W = 0, H = 0;
  this->BeginParallelFrame(ren, W, H, error, plan);
  this->PlanParallelStripes(ren, W, H, error, plan);
  const psl::RowRange own = C->GetOwnRows(), proj = C->GetProjectedRows();

  // ---- 3. the root draws the other props of the whole frame (or every rank its own) ----
  if (rank == 0 || this->OtherPropsOnEveryRank)
  {
    I.Tic(this->Measure());
    this->RenderDelegate(s2, true);
    I.Toc(this->Measure(), "delegate");
    plan << (this->OtherPropsOnEveryRank
               ? "delegate: ran (this rank's other props; an image compositor merges the ranks)\n"
               : "delegate: ran (root: the other props of the whole frame)\n");
  }
  else
  {
    plan << "delegate: skipped (non-root rank: the root draws the other props)\n";
  }

  // ---- 3b. sort-last: project this rank's bricks or pieces, exchange, depth-composite ----
  bool bricked = false;
  bool errorEverywhere = false; // a failure in the exchange leaves pieces missing in any stripe
  if (this->BrickedVectorField || this->DistributedSurfaces)
  {
    const bool before = error.empty();
    bricked = this->ExchangeBrickPieces(ren, W, H, error, plan);
    errorEverywhere = before && !error.empty();
  }
  else
  {
    plan << "bricking: skipped (BrickedVectorField and DistributedSurfaces off)\n";
  }

  // ---- 4. LIC of this rank's stripe (the contrast reductions are collective) ----
  const bool ran = this->RenderStripe(ren, own, proj, bricked, error, plan);
  C->JoinReductions(this->ExpectedReductions(), psl::ContrastHistogram::Bins);

  // ---- 5. read back the shaded stripe (non-root); 6. send it to the root with the report ----
  const bool send = this->ReadBackStripe(W, own, proj, ran, error, plan);
  psl::RankReport report = this->MakeReport(own, proj, ran, bricked, error, errorEverywhere);
  I.Tic(false);
  const std::vector<unsigned char>& rgba = I.Scratch.StripeRGBA;
  const std::vector<float>& depth = I.Scratch.StripeDepth;
  const bool gathered = C->GatherStripes(W, H, send ? own.Begin : 0, send ? own.End : 0,
    send ? rgba.data() : nullptr, send ? depth.data() : nullptr, report);
  I.Toc(false, "gather");
  if (rank != 0)
  {
    I.Times["encode"] = C->GetLastEncodeTime();
    I.CpuTimes["encode"] = C->GetLastEncodeCPUTime();
    plan << "send: ran (" << C->GetLastBytesSent() << " bytes, raw " << C->GetLastRawBytes() << ", "
         << (C->GetCompressStripes() ? "compressed" : "uncompressed") << ")\n";
  }

  // ---- 7. root: composite the stripes, collect the reports, plan the next frame ----
  std::string status, warnings;
  std::vector<int> failedRows; // row ranges (begin, end) whose LIC failed
  if (rank == 0)
  {
    vtkPSLStripeCompositer::RootOutcome root;
    root.Error = error;
    root.ErrorEverywhere = errorEverywhere;
    root.Gathered = gathered;
    this->CompositeStripes(ren, W, H, root.CompositeError, plan);
    root.CpuTimes["composite"] = I.CpuTimes["composite"];
    root.WallTimes["composite"] = I.Times["composite"];
    C->FinishFrame(root, status, warnings, failedRows);
  }

  // ---- 8. every rank learns whether the frame failed anywhere, and its warnings ----
  C->BroadcastStatus(status, warnings, failedRows);
  this->FinishParallelFrame(ren, s2, status, warnings, failedRows, plan);
}

//------------------------------------------------------------------------------
void vtkParallelSurfaceLICPass::BeginParallelFrame(
  vtkRenderer* ren, int& W, int& H, std::string& error, std::ostream& plan)
{
  vtkInternals& I = *this->Internals;
  const int rank = this->Controller->GetLocalProcessId();
  int w = 0, h = 0, x0 = 0, y0 = 0;
  ren->GetTiledSizeAndOrigin(&w, &h, &x0, &y0);
  W = w;
  H = h;
  std::vector<double> settings(psl::FrameSettings::Count, 0.0);
  this->CurrentSettings().Write(settings.data());
  bool differed = false;
  I.Tic(false);
  I.Compositer->BeginFrame(ren->GetActiveCamera(), W, H, settings, this->LoadBalancing, differed);
  I.Toc(false, "sync");
  if (differed)
  {
    vtkWarningMacro("Rank " << rank << ": LIC settings differ from the root's; using the root's.");
    psl::FrameSettings root;
    root.Read(settings.data());
    this->ApplySettings(root);
  }
  if (rank != 0 && (W != w || H != h))
  {
    error = "viewport " + std::to_string(w) + "x" + std::to_string(h) +
            " differs from the root's " + std::to_string(W) + "x" + std::to_string(H);
  }
  plan << "sort-first: on (rank " << rank << " of " << this->Controller->GetNumberOfProcesses()
       << ", " << W << "x" << H << ")\n";
}

//------------------------------------------------------------------------------
void vtkParallelSurfaceLICPass::PlanParallelStripes(
  vtkRenderer* ren, int W, int H, std::string& error, std::ostream& plan)
{
  vtkInternals& I = *this->Internals;
  vtkPSLStripeCompositer::StripeRequest r;
  r.Balancing = this->LoadBalancing;
  r.Distributed = this->DistributedSurfaces;
  r.Width = W;
  r.Height = H;
  r.MinimumHeight = this->MinimumStripeHeight;
  r.PixelCountFactor = this->PixelCountFactor;
  r.TimeBalanceDamping = this->TimeBalanceDamping;
  r.Steps = this->NumberOfSteps;
  r.StepSize = this->StepSize;
  r.MaxVector = this->NormalizeVectors ? 1.0 : this->MaxVectorMagnitude;
  r.BufferZoneScale = this->BufferZoneScale;
  // the pixel count (root, or every rank with distributed surfaces) is the "count" stage; the
  // rest of the plan (its reduction and broadcast) is "sync"
  double countWall = 0, countCpu = 0;
  auto count = [&](
                 int cw, int ch, std::vector<double>& rows, std::string& method, std::string& err) {
    I.Tic(this->Measure());
    const double w0 = psl::WallSeconds(), c0 = psl::CpuSeconds();
    bool ok = !this->InjectedFailure("count", err) &&
              I.Count->Count(I.Context, ren, I.FrameActors, I.Surfaces, this->UsesVectorVolume(),
                this->VectorArrayName, cw, ch, rows, err);
    method = I.Count->GetLastPath();
    I.Toc(this->Measure(), "count");
    countWall += psl::WallSeconds() - w0;
    countCpu += psl::CpuSeconds() - c0;
    return ok;
  };
  const double w0 = psl::WallSeconds(), c0 = psl::CpuSeconds();
  I.Compositer->PlanStripes(r, count, error, plan);
  I.Times["sync"] += psl::WallSeconds() - w0 - countWall;
  I.CpuTimes["sync"] += psl::CpuSeconds() - c0 - countCpu;
}

//------------------------------------------------------------------------------
int vtkParallelSurfaceLICPass::ExpectedReductions() const
{
  // one histogram reduction per stretch: the enhanced LIC's first pass, the LIC, the colour
  return (this->EnhancedLIC ? 1 : 0) +
         (this->EnhanceContrast == CONTRAST_LIC ||
           this->EnhanceContrast == CONTRAST_LIC_AND_COLOR) +
         (this->EnhanceContrast == CONTRAST_COLOR ||
           this->EnhanceContrast == CONTRAST_LIC_AND_COLOR);
}

//------------------------------------------------------------------------------
bool vtkParallelSurfaceLICPass::RenderStripe(vtkRenderer* ren, const psl::RowRange& own,
  const psl::RowRange& proj, bool bricked, std::string& error, std::ostream& plan)
{
  if (!error.empty())
  {
    plan << "projection: skipped (" << error << ")\nlic: skipped\nshade: skipped\n";
    return false;
  }
  if (own.Empty())
  {
    plan << "projection: skipped (empty stripe)\nlic: skipped (empty stripe)\nshade: skipped "
            "(empty stripe)\n";
    return false;
  }
  try
  {
    if (this->InjectedFailure("exception", error))
    {
      throw std::runtime_error(error);
    }
    const bool root = this->Controller->GetLocalProcessId() == 0;
    return this->RenderLICStages(ren, own, proj,
      bricked ? psl::FieldMode::FromField : psl::FieldMode::Project, !root, plan, error);
  }
  catch (const std::exception& e)
  {
    error = std::string("exception: ") + e.what();
    return false;
  }
}

//------------------------------------------------------------------------------
bool vtkParallelSurfaceLICPass::ReadBackStripe(int W, const psl::RowRange& own,
  const psl::RowRange& proj, bool ran, std::string& error, std::ostream& plan)
{
  vtkInternals& I = *this->Internals;
  const int rank = this->Controller->GetLocalProcessId();
  std::vector<unsigned char>& rgba = I.Scratch.StripeRGBA;
  std::vector<float>& depth = I.Scratch.StripeDepth;
  rgba.clear();
  depth.clear();
  if (rank != 0 && ran && error.empty() && !this->InjectedFailure("readback", error))
  {
    I.Tic(this->Measure());
    const int rows = own.End - own.Begin;
    rgba.resize(static_cast<std::size_t>(4) * W * rows);
    depth.resize(static_cast<std::size_t>(W) * rows);
    I.Shade->ReadStripe(W, own.Begin - proj.Begin, rows, rgba.data(), depth.data());
    I.Toc(this->Measure(), "readback");
    plan << "readback: ran (" << W << "x" << rows << " RGBA8 + depth)\n";
  }
  else if (rank == 0)
  {
    plan << "readback: skipped (root: its stripe is already in the framebuffer)\n";
  }
  else
  {
    plan << "readback: skipped (" << (error.empty() ? "nothing rendered" : error) << ")\n";
  }
  return rank != 0 && !rgba.empty();
}

//------------------------------------------------------------------------------
psl::RankReport vtkParallelSurfaceLICPass::MakeReport(const psl::RowRange& own,
  const psl::RowRange& proj, bool ran, bool bricked, const std::string& error, bool errorEverywhere)
{
  vtkInternals& I = *this->Internals;
  psl::RankReport rep;
  rep.Rank = this->Controller->GetLocalProcessId();
  rep.OwnBegin = own.Begin;
  rep.OwnEnd = own.End;
  rep.ProjBegin = proj.Begin;
  rep.ProjEnd = proj.End;
  rep.CpuTimes = I.CpuTimes;
  rep.WallTimes = I.Times;
  if (this->LoadBalancing == TIME_BASED && ran &&
      static_cast<int>(I.RowCoverage.size()) == own.End - own.Begin && !I.RowCoverage.empty() &&
      I.RowCoverage[0] >= 0)
  {
    rep.Profile = I.RowCoverage;
  }
  // memory: the vector field this rank holds (3D textures and host arrays) and its peak RSS
  for (vtkImageData* v :
    (this->BrickedVectorField
        ? this->LocalBricks()
        : std::vector<vtkImageData*>(this->VectorVolume ? 1 : 0, this->VectorVolume)))
  {
    int dims[3];
    v->GetDimensions(dims);
    rep.VolumeHostBytes += 12.0 * dims[0] * dims[1] * dims[2];
  }
  rep.VolumeTextureBytes = I.Surfaces->GetVolumeTextureBytes();
  rep.BrickBytes = bricked ? I.Compositer->GetLastPieceBytesSent() : 0.0;
  rusage ru;
  getrusage(RUSAGE_SELF, &ru);
  rep.PeakRSSBytes = 1024.0 * static_cast<double>(ru.ru_maxrss);
  rep.Error = error;
  rep.ErrorEverywhere = !error.empty() && errorEverywhere;
  std::istringstream warnings(I.FrameWarnings);
  std::string line;
  while (std::getline(warnings, line))
  {
    rep.Warnings.push_back(line);
  }
  rep.LICProps = static_cast<int>(I.FrameActors.size());
  rep.EmptyLICProps = I.EmptyLICProps;
  return rep;
}

//------------------------------------------------------------------------------
void vtkParallelSurfaceLICPass::CompositeStripes(
  vtkRenderer* ren, int W, int H, std::string& error, std::ostream& plan)
{
  vtkInternals& I = *this->Internals;
  I.Tic(this->Measure());
  bool drawn = false;
  try
  {
    std::string injected;
    if (this->InjectedFailure("composite", injected))
    {
      throw std::runtime_error(injected);
    }
    int vw = 0, vh = 0, origin[2] = { 0, 0 };
    ren->GetTiledSizeAndOrigin(&vw, &vh, &origin[0], &origin[1]);
    drawn = vw == W && vh == H && I.Shade->DrawAssembled(I.Compositer, origin, W, H);
  }
  catch (const std::exception& e)
  {
    error = e.what();
  }
  I.Toc(this->Measure(), "composite");
  plan << "composite: " << (drawn ? "ran" : "skipped (no covered pixel from other ranks)")
       << " (rows " << I.Compositer->GetAssembledRowBegin() << ".."
       << I.Compositer->GetAssembledRowEnd() << ")\n";
}

//------------------------------------------------------------------------------
void vtkParallelSurfaceLICPass::FinishParallelFrame(vtkRenderer* ren, vtkRenderState* s2,
  const std::string& status, const std::string& warnings, const std::vector<int>& failedRows,
  std::ostream& plan)
{
  vtkInternals& I = *this->Internals;
  const bool draws = this->Controller->GetLocalProcessId() == 0 || this->OtherPropsOnEveryRank;
  I.Warning = warnings;
  I.Error = status;
  while (!I.Error.empty() && I.Error.back() == '\n')
  {
    I.Error.pop_back();
  }
  if (!I.Error.empty())
  {
    // the rows whose LIC failed, drawn without LIC by the root, and by every rank where every
    // rank draws its own props
    if (draws)
    {
      std::vector<std::pair<int, int>> rows;
      for (std::size_t k = 0; k + 1 < failedRows.size(); k += 2)
      {
        rows.emplace_back(failedRows[k], failedRows[k + 1]);
      }
      this->DrawPlainSurfaces(ren, rows, plan);
    }
    plan << "frame: failed on some rank(s): " << I.Error << "\n";
    if (I.Error != I.LastReportedError)
    {
      vtkErrorMacro("Parallel surface LIC frame failed (reported on every rank):\n" << I.Error);
    }
  }
  if (draws)
  {
    this->RenderDelegate(s2, false);
  }
  I.LastReportedError = I.Error;
  I.ParallelActive = false;
}

//------------------------------------------------------------------------------
bool vtkParallelSurfaceLICPass::ExchangeBrickPieces(
  vtkRenderer* ren, int W, int H, std::string& error, std::ostream& plan)
{
  // Every rank reaches every collective below, whatever fails locally.
  vtkInternals& I = *this->Internals;
  vtkPSLStripeCompositer* C = I.Compositer;
  const int rank = this->Controller->GetLocalProcessId();
  // Distributed surfaces: each rank projects its own pieces of the LIC surfaces, all of them
  // (with the whole vector volume, or point vectors), and the pieces are composited as below.
  const bool distributed = this->DistributedSurfaces;
  if (distributed && this->BrickedVectorField && rank == 0)
  {
    vtkWarningMacro(
      "BrickedVectorField is ignored with DistributedSurfaces (a rank's surface "
      "pieces need not lie inside one brick); every rank uses its whole VectorVolume.");
  }
  // (1) every rank's bricks to everyone; all validate the same list
  const std::vector<vtkImageData*> mine =
    distributed ? std::vector<vtkImageData*>() : this->LocalBricks();
  std::vector<psl::BrickGrid> grids;
  std::size_t firstMine = 0;
  C->ShareBricks(vtkPSLSurfaceGeometry::DescribeBricks(mine), grids, firstMine);
  if (grids.empty() && !distributed)
  {
    plan << "bricking: skipped (no rank holds a vector volume brick)\n";
    return false;
  }
  psl::Extent whole;
  std::string verr;
  if (!distributed && !I.Surfaces->AssignBricks(mine, grids, firstMine, whole, verr))
  {
    // the same message on every rank (they validated the same list)
    error = error.empty() ? verr : error;
    if (rank == 0)
    {
      vtkErrorMacro(<< verr);
    }
    plan << "bricking: failed (" << verr << ")\n";
    return true;
  }
  // (2) the rows this rank's bricks (or pieces) reach on screen, projected alone
  psl::RowRange reach;
  if (error.empty() && (!mine.empty() || distributed))
  {
    vtkNew<vtkMatrix4x4> wcdc;
    psl::gl::WorldToDevice(ren, wcdc);
    reach = I.Surfaces->RowsReached(I.FrameActors, wcdc->GetData(), H,
      distributed ? 0 : mine.size(), this->UsesVectorVolume(), this->VectorArrayName);
  }
  // the whole exchange is the "brick" stage (the stages run inside it are not counted again)
  if (this->Measure())
  {
    glFinish();
  }
  const double brickWall0 = psl::WallSeconds(), brickCpu0 = psl::CpuSeconds();
  const auto savedTimes = I.Times;
  const auto savedCpuTimes = I.CpuTimes;
  bool projected = false;
  if (!reach.Empty())
  {
    std::ostringstream sub;
    std::string perr;
    try
    {
      projected =
        this->RenderLICStages(ren, reach, reach, psl::FieldMode::ProjectOnly, false, sub, perr);
    }
    catch (const std::exception& ex)
    {
      perr = std::string("exception: ") + ex.what();
    }
    if (!perr.empty() && error.empty())
    {
      error = perr;
    }
  }
  const double brickCpu1 = psl::CpuSeconds();
  // (3) the pieces to the stripes they reach, depth-composited into this stripe's field
  const int pieces = C->ExchangeField(I.Field, reach, projected, W, error);
  I.Times = savedTimes;
  I.CpuTimes = savedCpuTimes;
  I.Times["brick"] += psl::WallSeconds() - brickWall0 - C->GetLastWaitTime();
  const double brickCpu = psl::CpuSeconds() - brickCpu0 - C->GetLastWaitCPUTime();
  I.CpuTimes["brick"] += brickCpu;
  // its parts: projection and readback, packing of the pieces, unpacking and compositing
  I.CpuTimes["brick.project"] += brickCpu1 - brickCpu0;
  I.CpuTimes["brick.pack"] += C->GetLastPackCPUTime();
  I.CpuTimes["brick.composite"] += brickCpu - (brickCpu1 - brickCpu0) - C->GetLastPackCPUTime();
  I.Times["sync"] += C->GetLastWaitTime();
  I.CpuTimes["sync"] += C->GetLastWaitCPUTime();
  if (distributed)
  {
    plan << "bricking: ran (distributed surfaces: this rank's pieces";
  }
  else
  {
    plan << "bricking: ran (" << mine.size() << " of " << grids.size() << " brick(s) here, whole "
         << whole.Lo[0] << ".." << whole.Hi[0] << " x " << whole.Lo[1] << ".." << whole.Hi[1]
         << " x " << whole.Lo[2] << ".." << whole.Hi[2];
  }
  const psl::RowRange proj = C->GetProjectedRows();
  plan << ", projected rows " << reach.Begin << ".." << reach.End << ", " << pieces
       << " piece(s) composited into rows " << proj.Begin << ".." << proj.End << ", "
       << C->GetLastPixelsTaken() << " pixels taken, " << C->GetLastPieceBytesSent()
       << " bytes sent)\n";
  return true;
}

//------------------------------------------------------------------------------
void vtkParallelSurfaceLICPass::CallReduceHistogram(unsigned long long* counts, int n)
{
  // a parallel frame sums the histogram over the ranks (a collective of the compositer; its
  // time is not the stage's)
  vtkInternals& I = *this->Internals;
  const double w0 = psl::WallSeconds(), c0 = psl::CpuSeconds();
  if (I.ParallelActive)
  {
    I.Compositer->AllReduceHistogram(counts, n);
  }
  I.ReduceWall += psl::WallSeconds() - w0;
  I.ReduceCpu += psl::CpuSeconds() - c0;
}

//------------------------------------------------------------------------------
bool vtkParallelSurfaceLICPass::SleepsWhileWaiting()
{
  if (this->SleepWhileWaiting >= 0)
  {
    return this->SleepWhileWaiting > 0;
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
bool vtkParallelSurfaceLICPass::InjectedFailure(const char* stage, std::string& error)
{
  if (this->DebugFailStage.empty() || this->DebugFailStage != stage)
  {
    return false;
  }
  const int rank = this->Controller ? this->Controller->GetLocalProcessId() : 0;
  if (this->DebugFailRank >= 0 && this->DebugFailRank != rank)
  {
    return false;
  }
  if (this->DebugFailStage == "glerror")
  {
    // a real OpenGL error (GL_INVALID_ENUM), which the stage's error check must catch
    glEnable(0x7FFF);
    return false;
  }
  if (this->DebugFailStage == "alloc")
  {
    // what a failed allocation of a working buffer throws
    throw std::bad_alloc();
  }
  error = "injected failure in stage '" + this->DebugFailStage + "'";
  return true;
}

//------------------------------------------------------------------------------
bool vtkParallelSurfaceLICPass::RenderLICStages(vtkRenderer* ren, const psl::RowRange& ownRows,
  const psl::RowRange& projRows, psl::FieldMode mode, bool toStripeTarget, std::ostream& plan,
  std::string& error)
{
  psl::RowRange own = ownRows, proj = projRows;
  vtkInternals& I = *this->Internals;
  int w = 0, h = 0, x0 = 0, y0 = 0;
  ren->GetTiledSizeAndOrigin(&w, &h, &x0, &y0);
  // Rows of the viewport this renderer projects (proj) and owns (own).
  own.Begin = std::min(std::max(own.Begin, 0), h);
  own.End = std::min(std::max(own.End, own.Begin), h);
  proj.Begin = std::min(std::max(proj.Begin, 0), own.Begin);
  proj.End = std::min(std::max(proj.End, own.End), h);
  const bool noProps = I.FrameActors.empty() && mode != psl::FieldMode::FromField;
  if (noProps || w < 1 || h < 1 || own.Empty())
  {
    const char* why = noProps            ? "no LIC prop"
                      : (w < 1 || h < 1) ? "empty viewport"
                                         : "empty stripe";
    plan << "projection: skipped (" << why << ")\nlic: skipped (" << why << ")\nshade: skipped ("
         << why << ")\n";
    return false;
  }
  psl::gl::ClearErrors();
  if (this->InjectedFailure("projection", error))
  {
    plan << "projection: failed (" << error << ")\n";
    return false;
  }
  if (!this->AllocateStageTargets(w, proj.End - proj.Begin, h))
  {
    error = "could not allocate the LIC render targets (" + std::to_string(w) + "x" +
            std::to_string(proj.End - proj.Begin) + ")";
    vtkErrorMacro(<< error);
    plan << "projection: failed (render targets)\n";
    return false;
  }
  I.Tic(this->Measure());
  I.LIC->UpdateNoise(w, h, this->NoiseSeed); // once per viewport size and seed
  I.Toc(this->Measure(), "noise");
  if (!this->ProjectionStage(ren, proj, mode, plan, error))
  {
    return false;
  }
  if (mode == psl::FieldMode::ProjectOnly)
  {
    // bricked: the projected field of this rank's part, read back for the exchange
    I.Projection->ReadField(I.Field, w, proj.End - proj.Begin);
    return true;
  }
  if (this->InjectedFailure("lic", error) || this->InjectedFailure("glerror", error) ||
      psl::gl::CheckErrors("projection", error))
  {
    plan << "lic: failed (" << error << ")\n";
    return false;
  }
  psl::ShadeRequest shade;
  if (!this->LICStage(w, h, own, proj, shade, plan))
  {
    plan << "shade: failed (LIC or shading shader)\n";
    error = "the LIC or shading shader did not compile";
    return false;
  }
  if (this->InjectedFailure("shade", error) || this->InjectedFailure("alloc", error) ||
      psl::gl::CheckErrors("lic", error))
  {
    plan << "shade: failed (" << error << ")\n";
    return false;
  }
  shade.Origin[0] = x0;
  shade.Origin[1] = y0;
  shade.ToStripeTarget = toStripeTarget;
  return this->ShadeStage(shade, plan, error);
}

//------------------------------------------------------------------------------
bool vtkParallelSurfaceLICPass::AllocateStageTargets(int w, int rows, int h)
{
  vtkInternals& I = *this->Internals;
  if (!I.Projection->Allocate(I.Context, w, rows, h))
  {
    return false;
  }
  const int capacity = I.Projection->GetCapacity();
  vtkTextureObject* depth = I.Projection->GetDepthTexture();
  return I.LIC->Allocate(I.Context, w, capacity, depth) &&
         I.Shade->Allocate(I.Context, w, capacity, depth);
}

//------------------------------------------------------------------------------
bool vtkParallelSurfaceLICPass::ProjectionStage(vtkRenderer* ren, const psl::RowRange& rows,
  psl::FieldMode mode, std::ostream& plan, std::string& error)
{
  vtkInternals& I = *this->Internals;
  int w = 0, h = 0, x0 = 0, y0 = 0;
  ren->GetTiledSizeAndOrigin(&w, &h, &x0, &y0);
  const int fh = rows.End - rows.Begin;
  I.Tic(this->Measure());
  if (mode == psl::FieldMode::FromField)
  {
    // bricked: the projected field was composited from the ranks' pieces
    I.Projection->UploadField(I.Field, w, fh);
    I.Toc(this->Measure(), "projection");
    plan << "projection: composited from the bricks' pieces (" << w << "x" << fh << " rows "
         << rows.Begin << ".." << rows.End << ")\n";
    return true;
  }
  vtkPSLProjectionStage::Request r;
  r.Renderer = ren;
  r.Actors = &I.FrameActors;
  r.Geometry = I.Surfaces;
  r.VectorArray = this->VectorArrayName;
  r.VolumeMode = this->UsesVectorVolume();
  // the volumes: VectorVolume, or (a rank's part of a bricked field) every brick of this rank
  r.BricksOnly = mode == psl::FieldMode::ProjectOnly && !this->DistributedSurfaces;
  std::vector<vtkImageData*> volumes;
  if (r.BricksOnly)
  {
    volumes = this->LocalBricks();
  }
  else if (r.VolumeMode && this->VectorVolume)
  {
    volumes.push_back(this->VectorVolume);
  }
  I.Surfaces->UploadVolumes(volumes, this->VolumeArrayName, I.Context);
  r.Volumes = volumes.size();
  r.Normalize = this->NormalizeVectors;
  r.MaxMagnitude = this->MaxVectorMagnitude;
  r.Width = w;
  r.Height = h;
  r.RowBegin = rows.Begin;
  r.RowEnd = rows.End;
  std::size_t triangles = 0;
  int props = 0;
  if (!I.Projection->Project(r, triangles, props, error))
  {
    vtkErrorMacro(<< error);
    plan << "projection: failed (shader)\n";
    return false;
  }
  this->NumberOfRenderedProps += props;
  I.Toc(this->Measure(), "projection");
  I.Tic(this->Measure());
  // the mappers light with the renderer's lights (ParaView's light kit), which the delegate's
  // lights pass sets up only where the delegate runs
  this->UpdateLightGeometry(ren);
  this->UpdateLights(ren);
  const int coloured = I.Projection->DrawColors(r);
  I.Toc(this->Measure(), "colors");
  plan << "colors: ran (" << coloured << " prop(s) drawn by their own mappers)\n";
  plan << "projection: ran (" << I.FrameActors.size() << " prop(s), " << triangles << " triangles, "
       << (r.BricksOnly    ? std::to_string(volumes.size()) + " brick(s)"
            : r.VolumeMode ? std::string("vector volume")
                           : std::string("point vectors"))
       << ", " << w << "x" << fh
       << (fh != h ? " rows " + std::to_string(rows.Begin) + ".." + std::to_string(rows.End)
                   : std::string())
       << ")\n";
  return true;
}

//------------------------------------------------------------------------------
bool vtkParallelSurfaceLICPass::LICStage(int w, int h, const psl::RowRange& own,
  const psl::RowRange& proj, psl::ShadeRequest& shade, std::ostream& plan)
{
  vtkInternals& I = *this->Internals;
  psl::LICParams params;
  params.Steps = this->NumberOfSteps;
  params.StepSize = this->StepSize;
  const psl::LICParams safe = psl::SanitizeParams(params, 0.25);
  if (safe.StepSize != params.StepSize && I.FrameWarnings.find("StepSize") == std::string::npos)
  {
    std::ostringstream os;
    os << "StepSize " << this->StepSize << " is not a positive finite number; using "
       << safe.StepSize << ".\n";
    I.FrameWarnings += os.str();
  }
  I.Tic(this->Measure());
  vtkPSLLICStage::Request r;
  r.Vectors = I.Projection->GetVectorTexture();
  r.Width = w;
  r.Height = h;
  r.RowBegin = proj.Begin;
  r.RowEnd = proj.End;
  r.OwnBegin = own.Begin;
  r.OwnEnd = own.End;
  r.Integrator = this->Integrator;
  r.Kernel = this->Kernel;
  r.Endpoint = this->DebugLICOutput;
  r.Steps = safe.Steps;
  r.StepSize = safe.StepSize;
  vtkPSLLICStage::ContrastRequest c;
  c.Enhanced = this->EnhancedLIC;
  c.Mode = this->EnhanceContrast;
  c.LowLIC = this->LowLICContrastEnhancementFactor;
  c.HighLIC = this->HighLICContrastEnhancementFactor;
  c.LowColor = this->LowColorContrastEnhancementFactor;
  c.HighColor = this->HighColorContrastEnhancementFactor;
  c.MeasureCoverage = I.ParallelActive && this->LoadBalancing == TIME_BASED;
  c.Reduce = [this](unsigned long long* counts, int n) { this->CallReduceHistogram(counts, n); };
  c.Lightness = [&](const float* lic, const psl::ContrastBounds& s, psl::ContrastHistogram& hist) {
    I.Projection->LightnessHistogram(lic, w, own.Begin - proj.Begin, own.End - own.Begin, s,
      this->ColorMode, this->LICIntensity, hist);
  };
  vtkPSLLICStage::Result res;
  const bool ok = I.LIC->Run(r, c, res, plan);
  // covered pixels per owned row (-1: not measured)
  I.RowCoverage = res.CoverageMeasured ? res.Coverage.RowCounts
                                       : std::vector<int>(std::max(own.End - own.Begin, 0), -1);
  vtkPSLLICStage::StretchOf(res.LICStretch, shade.Stretch);
  I.ContrastRange[0] = shade.Stretch[0];
  I.ContrastRange[1] = shade.Stretch[0] + 1.0 / shade.Stretch[1];
  I.Toc(this->Measure(), "lic");
  if (this->CaptureIntermediates)
  {
    const int fh = proj.End - proj.Begin;
    I.Projection->ReadVectors(w, fh, I.CapturedVectors);
    I.Projection->ReadDepth(w, fh, I.CapturedDepth);
    I.LIC->ReadAll(w, fh, I.CapturedLIC);
    I.CapturedSize[0] = w;
    I.CapturedSize[1] = fh;
  }
  shade.LIC = I.LIC->GetLICTexture();
  shade.Colors = I.Projection->GetColorTexture();
  shade.Depth = I.Projection->GetDepthTexture();
  shade.Width = w;
  shade.RowBegin = proj.Begin;
  shade.RowEnd = proj.End;
  shade.OwnBegin = own.Begin;
  shade.OwnEnd = own.End;
  std::copy(res.Coverage.Box, res.Coverage.Box + 4, shade.Covered);
  shade.ColorMode = this->ColorMode;
  shade.Intensity = this->LICIntensity;
  shade.StretchLightness = res.ColorStretch.Valid;
  vtkPSLLICStage::StretchOf(res.ColorStretch, shade.LightStretch);
  return ok;
}

//------------------------------------------------------------------------------
bool vtkParallelSurfaceLICPass::ShadeStage(
  const psl::ShadeRequest& r, std::ostream& plan, std::string& error)
{
  vtkInternals& I = *this->Internals;
  I.Tic(this->Measure());
  const bool ok = I.Shade->Shade(r);
  if (ok)
  {
    plan << "shade: ran" << (r.ToStripeTarget ? " (into the stripe target)" : "") << "\n";
  }
  else
  {
    plan << "shade: failed (LIC or shading shader)\n";
    error = "the LIC or shading shader did not compile";
  }
  I.Toc(this->Measure(), "shade");
  if (ok && psl::gl::CheckErrors("shade", error))
  {
    plan << "shade: failed (" << error << ")\n";
    return false;
  }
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
  os << indent << "NumberOfSteps: " << this->NumberOfSteps << "\n";
  os << indent << "StepSize: " << this->StepSize << "\n";
  os << indent << "Integrator: " << this->Integrator << "\n";
  os << indent << "Kernel: " << this->Kernel << "\n";
  os << indent << "NormalizeVectors: " << this->NormalizeVectors << "\n";
  os << indent << "MaxVectorMagnitude: " << this->MaxVectorMagnitude << "\n";
  os << indent << "EnhancedLIC: " << this->EnhancedLIC << "\n";
  os << indent << "EnhanceContrast: " << this->EnhanceContrast << "\n";
  os << indent << "LIC contrast factors (low, high): " << this->LowLICContrastEnhancementFactor
     << " " << this->HighLICContrastEnhancementFactor << "\n";
  os << indent << "Color contrast factors (low, high): " << this->LowColorContrastEnhancementFactor
     << " " << this->HighColorContrastEnhancementFactor << "\n";
  os << indent << "ColorMode: " << this->ColorMode << "\n";
  os << indent << "LICIntensity: " << this->LICIntensity << "\n";
  os << indent << "NoiseSeed: " << this->NoiseSeed << "\n";
  os << indent << "CaptureIntermediates: " << this->CaptureIntermediates << "\n";
  os << indent << "MeasureStageTimes: " << this->MeasureStageTimes << "\n";
  os << indent << "Controller: " << this->Controller << "\n";
  os << indent << "StripeCompositing: " << this->StripeCompositing << "\n";
  os << indent << "LoadBalancing: " << this->LoadBalancing << "\n";
  os << indent << "BufferZoneScale: " << this->BufferZoneScale << "\n";
  os << indent << "MinimumStripeHeight: " << this->MinimumStripeHeight << "\n";
  os << indent << "PixelCountFactor: " << this->PixelCountFactor << "\n";
  os << indent << "TimeBalanceDamping: " << this->TimeBalanceDamping << "\n";
  os << indent << "CompressStripes: " << this->GetCompressStripes() << "\n";
  os << indent << "SleepWhileWaiting: " << this->SleepWhileWaiting << "\n";
  os << indent << "BrickedVectorField: " << this->BrickedVectorField << "\n";
  os << indent << "DistributedSurfaces: " << this->DistributedSurfaces << "\n";
  os << indent << "OtherPropsOnEveryRank: " << this->OtherPropsOnEveryRank << "\n";
  os << indent << "Extra vector bricks: " << this->Internals->ExtraBricks.size() << "\n";
  os << indent << "DebugFailStage: " << this->DebugFailStage << " (rank " << this->DebugFailRank
     << ")\n";
  os << indent << "DebugLICOutput: " << this->DebugLICOutput << "\n";
  os << indent << "Stripe: "
     << (this->StripeSet
            ? "own rows " + std::to_string(this->StripeRows[0]) + ".." +
                std::to_string(this->StripeRows[1]) + ", projected " +
                std::to_string(this->StripeRows[2]) + ".." + std::to_string(this->StripeRows[3])
            : std::string("whole viewport"))
     << "\n";
  os << indent << "LastStagePlan:\n" << this->Internals->Plan;
}
