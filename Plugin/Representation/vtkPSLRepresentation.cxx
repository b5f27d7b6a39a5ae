// SPDX-License-Identifier: BSD-3-Clause
#include "vtkPSLRepresentation.h"

#include "vtkPSLViewPass.h"

#include "vtkInformation.h"
#include "vtkLogger.h"
#include "vtkMultiProcessController.h"
#include "vtkObjectFactory.h"
#include "vtkPSLFrameReport.h"
#include "vtkPSLParallelSettings.h"
#include "vtkPVLODActor.h"
#include "vtkPVRenderView.h"
#include "vtkParallelSurfaceLICPass.h"
#include "vtkRenderer.h"

#include <functional>
#include <map>
#include <sstream>

vtkStandardNewMacro(vtkPSLRepresentation);

//------------------------------------------------------------------------------
vtkPSLRepresentation::vtkPSLRepresentation() = default;

//------------------------------------------------------------------------------
vtkPSLRepresentation::~vtkPSLRepresentation() = default;

//------------------------------------------------------------------------------
void vtkPSLRepresentation::SelectInputVectors(int, int, int, int, const char* name)
{
  const std::string n = name ? name : "";
  if (n != this->VectorArrayName)
  {
    this->VectorArrayName = n;
    this->Modified();
  }
}

//------------------------------------------------------------------------------
void vtkPSLRepresentation::SelectMaskArray(int, int, int, int, const char* name)
{
  const std::string n = name ? name : "";
  if (n != this->MaskArrayName)
  {
    this->MaskArrayName = n;
    this->Modified();
  }
}

//------------------------------------------------------------------------------
void vtkPSLRepresentation::SetDelivery(int mode)
{
  mode = mode == REPLICATED ? REPLICATED : DISTRIBUTED;
  if (mode != this->Delivery)
  {
    this->Delivery = mode;
    // the data must be delivered again
    this->MarkModified();
  }
}

//------------------------------------------------------------------------------
vtkParallelSurfaceLICPass* vtkPSLRepresentation::GetPass()
{
  return vtkPSLViewPass::Find(vtkPVRenderView::SafeDownCast(this->PassView));
}

//------------------------------------------------------------------------------
bool vtkPSLRepresentation::AddToView(vtkView* view)
{
  auto* rv = vtkPVRenderView::SafeDownCast(view);
  if (!rv || !this->Superclass::AddToView(view))
  {
    return false;
  }
  this->PassView = view;
  if (this->GetVisibility())
  {
    this->InstallPass();
  }
  return true;
}

//------------------------------------------------------------------------------
bool vtkPSLRepresentation::RemoveFromView(vtkView* view)
{
  if (view == this->PassView)
  {
    this->UninstallPass();
    this->PassView = nullptr;
  }
  return this->Superclass::RemoveFromView(view);
}

//------------------------------------------------------------------------------
void vtkPSLRepresentation::SetVisibility(bool visible)
{
  this->Superclass::SetVisibility(visible);
  // ParaView adds every representation type of a source to the view and shows one: the pass
  // is in the view only while a Parallel Surface LIC representation is the one shown
  if (visible)
  {
    this->InstallPass();
  }
  else
  {
    this->UninstallPass();
  }
}

//------------------------------------------------------------------------------
void vtkPSLRepresentation::InstallPass()
{
  auto* rv = vtkPVRenderView::SafeDownCast(this->PassView);
  if (rv && !this->PassInstalled)
  {
    this->PassInstalled = vtkPSLViewPass::Acquire(rv, this->Actor) != nullptr;
  }
}

//------------------------------------------------------------------------------
void vtkPSLRepresentation::UninstallPass()
{
  auto* rv = vtkPVRenderView::SafeDownCast(this->PassView);
  if (rv && this->PassInstalled)
  {
    vtkPSLViewPass::Release(rv, this->Actor);
  }
  this->PassInstalled = false;
}

//------------------------------------------------------------------------------
int vtkPSLRepresentation::ProcessViewRequest(
  vtkInformationRequestKey* request_type, vtkInformation* inInfo, vtkInformation* outInfo)
{
  if (!this->Superclass::ProcessViewRequest(request_type, inInfo, outInfo))
  {
    return 0;
  }
  if (request_type == vtkPVView::REQUEST_UPDATE())
  {
    // the pass's collectives need every rank in every frame, data or not
    outInfo->Set(vtkPVRenderView::RENDER_EMPTY_IMAGES(), 1);
    if (this->Delivery == REPLICATED)
    {
      vtkPVRenderView::SetDeliverToAllProcesses(inInfo, this, true);
    }
  }
  else if (request_type == vtkPVView::REQUEST_RENDER())
  {
    // (ParaView marks interactive renders that use the LOD geometry, on every rank alike)
    this->InteractiveRender = inInfo->Has(vtkPVRenderView::USE_LOD()) != 0;
    this->ConfigurePass();
  }
  return 1;
}

//------------------------------------------------------------------------------
void vtkPSLRepresentation::ConfigurePass()
{
  vtkParallelSurfaceLICPass* pass =
    vtkPSLViewPass::PrepareFrame(vtkPVRenderView::SafeDownCast(this->PassView));
  if (!pass)
  {
    return;
  }
  pass->SetVectorArrayName(this->VectorArrayName.c_str());
  pass->SetMaskArrayName(this->MaskArrayName.c_str());
#define PSL_FORWARD(name, setter) pass->setter(this->name);
  PSL_REPRESENTATION_FORWARDED(PSL_FORWARD)
#undef PSL_FORWARD
  // the settings that need a conversion
  pass->SetNormalizeVectors(this->NormalizeVectors != 0);
  pass->SetEnhancedLIC(this->EnhancedLIC != 0);
  pass->SetEnhanceContrast(this->EnhanceContrast); // ParaView's values are VTK's, the pass's
  vtkPSLParallelSettings* parallel = pass->GetParallelSettings();
  parallel->SetCompressStripes(this->CompressStripes != 0);
  parallel->SetStripeCompositing(this->StripeCompositing != 0);
  parallel->SetDistributedSurfaces(this->Delivery == DISTRIBUTED);
  pass->SetMeasureStageTimes(this->LogFrames != 0);
  pass->SetUseLICForLOD(this->UseLICForLOD != 0);
  pass->SetMaskColor(this->MaskColor[0], this->MaskColor[1], this->MaskColor[2]);
  pass->SetInteractiveRender(this->InteractiveRender);
  this->ConfigureAnimation(pass);
  if (this->LogFrames && pass->GetLastFrame()->GetNumberOfRanks() > 0)
  {
    vtkLog(INFO, "Parallel Surface LIC, last frame: " << this->GetLastFrameSummary() << "\n"
                                                      << pass->GetLastFrame()->GetStagePlan());
  }
}

//------------------------------------------------------------------------------
void vtkPSLRepresentation::ConfigureAnimation(vtkParallelSurfaceLICPass* pass)
{
  // AnimateLIC: the animated kernel, its phase following the view time (every rank has the same
  // view time; the pass shares the root's phase with the others all the same)
  pass->SetKernel(this->OrientedLIC  ? vtkParallelSurfaceLICPass::ORIENTED
                  : this->AnimateLIC ? vtkParallelSurfaceLICPass::ANIMATED
                                     : this->Kernel);
  double phase = this->AnimationPhase;
  vtkPVView* view = vtkPVView::SafeDownCast(this->PassView);
  if (this->AnimateLIC && view && this->AnimationPeriod > 0)
  {
    phase += view->GetViewTime() / this->AnimationPeriod;
  }
  pass->SetAnimationPhase(phase);
}

//------------------------------------------------------------------------------
const char* vtkPSLRepresentation::GetLastStagePlan()
{
  vtkParallelSurfaceLICPass* pass = this->GetPass();
  this->PlanCopy = pass ? pass->GetLastFrame()->GetStagePlan() : "";
  return this->PlanCopy.c_str();
}

//------------------------------------------------------------------------------
const char* vtkPSLRepresentation::GetLastWarning()
{
  vtkParallelSurfaceLICPass* pass = this->GetPass();
  this->WarningCopy = pass ? pass->GetLastFrame()->GetWarning() : "";
  return this->WarningCopy.c_str();
}

//------------------------------------------------------------------------------
const char* vtkPSLRepresentation::GetLastFrameSummary()
{
  std::ostringstream os;
  os.precision(3);
  vtkParallelSurfaceLICPass* pass = this->GetPass();
  const vtkPSLFrameRecord empty;
  const vtkPSLFrameRecord& frame = pass ? pass->GetLastFrame()->GetRecord() : empty;
  const int n = static_cast<int>(frame.Ranks.size());
  // each rank's CPU time per stage; with LogFrames on the stages are bracketed by glFinish, so
  // each one's CPU time is its own
  auto stages = [&os](const std::map<std::string, double>& cpu) {
    const char* sep = " ";
    for (const char* stage : { "count", "delegate", "noise", "brick", "brick.project", "brick.pack",
           "brick.composite", "projection", "colors", "lic", "shade", "readback", "encode",
           "decode", "composite", "sync" })
    {
      auto it = cpu.find(stage);
      const double ms = it == cpu.end() ? 0.0 : 1e3 * it->second;
      if (ms > 0)
      {
        os << sep << stage << " " << ms;
        sep = ", ";
      }
    }
  };
  if (n > 0)
  {
    os << n << " rank(s); work (ms) per rank:";
    for (int r = 0; r < n; ++r)
    {
      os << " " << 1e3 * frame.Ranks[r].WorkSeconds;
    }
    os << "; stage CPU (ms):";
    for (int r = 0; r < n; ++r)
    {
      os << (r ? ";" : "") << " rank " << r;
      stages(frame.Ranks[r].StageCPUSeconds);
    }
    if (!frame.Error.empty())
    {
      os << "; error: " << frame.Error;
    }
  }
  else if (frame.StageCPUSeconds.count("lic") && frame.StageCPUSeconds.at("lic") > 0)
  {
    os << "1 rank (no compositing); stage CPU (ms): rank 0";
    stages(frame.StageCPUSeconds);
  }
  this->SummaryCopy = os.str();
  return this->SummaryCopy.c_str();
}

//------------------------------------------------------------------------------
void vtkPSLRepresentation::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "VectorArrayName: " << this->VectorArrayName << "\n";
#define PSL_PRINT_CLAMPED(type, name, def, lo, hi) os << indent << #name ": " << this->name << "\n";
#define PSL_PRINT_PLAIN(type, name, def) os << indent << #name ": " << this->name << "\n";
  PSL_REPRESENTATION_CLAMPED(PSL_PRINT_CLAMPED)
  PSL_REPRESENTATION_PLAIN(PSL_PRINT_PLAIN)
#undef PSL_PRINT_CLAMPED
#undef PSL_PRINT_PLAIN
  os << indent << "Delivery: " << (this->Delivery == REPLICATED ? "REPLICATED" : "DISTRIBUTED")
     << "\n";
  os << indent << "MaskColor: " << this->MaskColor[0] << " " << this->MaskColor[1] << " "
     << this->MaskColor[2] << "\n";
}
