// SPDX-License-Identifier: BSD-3-Clause
#include "vtkPSLRepresentation.h"

#include "vtkBoundingBox.h"
#include "vtkInformation.h"
#include "vtkLogger.h"
#include "vtkMath.h"
#include "vtkMultiProcessController.h"
#include "vtkObjectFactory.h"
#include "vtkPVLODActor.h"
#include "vtkPVRenderView.h"
#include "vtkPVSynchronizedRenderer.h"
#include "vtkParallelSurfaceLICPass.h"
#include "vtkProp3D.h"
#include "vtkRenderStepsPass.h"
#include "vtkRenderer.h"
#include "vtkSmartPointer.h"

#include <map>
#include <sstream>

vtkStandardNewMacro(vtkPSLRepresentation);

namespace {
// The view's geometry render pass lives in its vtkPVSynchronizedRenderer, and the visible
// geometry's bounds (reduced over the ranks) in GeometryBounds, protected members of
// vtkPVRenderView: reached through pointers to members formed in a derived class.
struct ViewAccess : public vtkPVRenderView
{
  static vtkPVSynchronizedRenderer* Synchronizer(vtkPVRenderView* view)
  {
    return view->*(&ViewAccess::SynchronizedRenderers);
  }
  static const vtkBoundingBox& GlobalBounds(vtkPVRenderView* view)
  {
    return view->*(&ViewAccess::GeometryBounds);
  }
  /// The view's FXAA flag, written without Modified(): see DisableFXAA().
  static bool& FXAA(vtkPVRenderView* view) { return view->*(&ViewAccess::UseFXAA); }
};

// A prop that draws nothing and has given bounds. IceT composites only the ranks whose visible
// props' bounds reach the view; the pass assembles the LIC image on the root, which may hold no
// piece of the surface at all, so every rank gets a prop with the bounds of all the visible
// geometry.
class vtkPSLBoundsProp : public vtkProp3D
{
public:
  static vtkPSLBoundsProp* New();
  vtkTypeMacro(vtkPSLBoundsProp, vtkProp3D);
  double* GetBounds() override { return this->Box; }
  void SetBox(const vtkBoundingBox& b)
  {
    if (b.IsValid())
    {
      b.GetBounds(this->Box);
    }
    else
    {
      vtkMath::UninitializeBounds(this->Box);
    }
  }
  int RenderOpaqueGeometry(vtkViewport*) override { return 0; }
  vtkTypeBool HasTranslucentPolygonalGeometry() override { return 0; }
  vtkTypeBool HasOpaqueGeometry() override { return 0; }

protected:
  vtkPSLBoundsProp() { vtkMath::UninitializeBounds(this->Box); }
  double Box[6];
};
vtkStandardNewMacro(vtkPSLBoundsProp);

// One pass per render view (of this process), shared by its Parallel Surface LIC
// representations; the pass that was installed before is restored with the last one.
struct ViewPass
{
  vtkSmartPointer<vtkParallelSurfaceLICPass> Pass;
  vtkSmartPointer<vtkRenderPass> Previous;
  vtkNew<vtkPSLBoundsProp> Bounds;
  int Users = 0;
  bool RestoreFXAA = false; // the view had FXAA on when the pass turned it off
};
// FXAA is off in a view while it shows LIC: the LIC's noise is pixel-scale contrast, which FXAA
// blurs. ParaView applies FXAA after IceT's composite, that is only when rendering on several
// ranks (on one rank our render pass replaces the renderer's own FXAA step), so with FXAA the
// LIC image depended on the number of ranks. vtkPVRenderView::Render() hands its UseFXAA to the
// renderer and to IceT after the representations' REQUEST_RENDER, so the view's flag itself is
// cleared there, before each frame (the user's setting is kept and restored with the pass). It
// is written without Modified(): the view's modification time must not change in the middle of
// a render (ParaView's ranks compare it to decide on data delivery).
void DisableFXAA(vtkPVRenderView* rv, ViewPass& vp)
{
  bool& fxaa = ViewAccess::FXAA(rv);
  if (fxaa)
  {
    vp.RestoreFXAA = true;
    fxaa = false;
  }
}

std::map<vtkPVRenderView*, ViewPass>& ViewPasses()
{
  static std::map<vtkPVRenderView*, ViewPass> passes;
  return passes;
}
}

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
  auto* rv = vtkPVRenderView::SafeDownCast(this->PassView);
  auto it = rv ? ViewPasses().find(rv) : ViewPasses().end();
  return it == ViewPasses().end() ? nullptr : it->second.Pass.GetPointer();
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
  if (!rv || this->PassInstalled)
  {
    return;
  }
  vtkPVSynchronizedRenderer* sync = ViewAccess::Synchronizer(rv);
  if (!sync)
  {
    return;
  }
  ViewPass& vp = ViewPasses()[rv];
  if (!vp.Pass)
  {
    vp.Pass = vtkSmartPointer<vtkParallelSurfaceLICPass>::New();
    vp.Previous = sync->GetRenderPass();
    // the delegate draws the props the pass hands it (not the LIC props): vtkRenderStepsPass
    // honours the render state's prop list, ParaView's vtkPVDefaultPass draws every prop
    vtkNew<vtkRenderStepsPass> steps;
    vp.Pass->SetDelegatePass(steps);
    // ParaView: each rank draws its own other representations, IceT merges the ranks' images
    vp.Pass->OtherPropsOnEveryRankOn();
    sync->SetRenderPass(vp.Pass);
    vp.Bounds->PickableOff();
    rv->GetRenderer()->AddActor(vp.Bounds);
  }
  ++vp.Users;
  vp.Pass->AddLICProp(this->Actor);
  this->PassInstalled = true;
}

//------------------------------------------------------------------------------
void vtkPSLRepresentation::UninstallPass()
{
  auto* rv = vtkPVRenderView::SafeDownCast(this->PassView);
  auto it = rv ? ViewPasses().find(rv) : ViewPasses().end();
  if (!this->PassInstalled || it == ViewPasses().end())
  {
    this->PassInstalled = false;
    return;
  }
  this->PassInstalled = false;
  ViewPass& vp = it->second;
  vp.Pass->RemoveLICProp(this->Actor);
  if (--vp.Users <= 0)
  {
    if (vtkPVSynchronizedRenderer* sync = ViewAccess::Synchronizer(rv))
    {
      if (sync->GetRenderPass() == vp.Pass)
      {
        sync->SetRenderPass(vp.Previous);
      }
    }
    rv->GetRenderer()->RemoveActor(vp.Bounds);
    if (vp.RestoreFXAA)
    {
      ViewAccess::FXAA(rv) = true;
    }
    ViewPasses().erase(it);
  }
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
    this->ConfigurePass();
  }
  return 1;
}

//------------------------------------------------------------------------------
void vtkPSLRepresentation::ConfigurePass()
{
  auto* rv = vtkPVRenderView::SafeDownCast(this->PassView);
  auto it = rv ? ViewPasses().find(rv) : ViewPasses().end();
  if (it == ViewPasses().end())
  {
    return;
  }
  it->second.Bounds->SetBox(ViewAccess::GlobalBounds(rv));
  DisableFXAA(rv, it->second);
  vtkParallelSurfaceLICPass* pass = it->second.Pass;
  pass->SetVectorArrayName(this->VectorArrayName.c_str());
#define PSL_FORWARD(name, setter) pass->setter(this->name);
  PSL_REPRESENTATION_FORWARDED(PSL_FORWARD)
#undef PSL_FORWARD
  // the settings that need a conversion
  pass->SetNormalizeVectors(this->NormalizeVectors != 0);
  pass->SetEnhancedLIC(this->EnhancedLIC != 0);
  // ParaView's values (0, 1, 3, 4) to the pass's modes (0 .. 3)
  const int contrast = this->EnhanceContrast;
  pass->SetEnhanceContrast(contrast >= 3 ? contrast - 1 : (contrast > 0 ? 1 : 0));
  pass->SetNoiseSeed(static_cast<unsigned int>(this->NoiseSeed));
  pass->SetCompressStripes(this->CompressStripes != 0);
  pass->SetStripeCompositing(this->StripeCompositing != 0);
  pass->SetDistributedSurfaces(this->Delivery == DISTRIBUTED);
  pass->SetMeasureStageTimes(this->LogFrames != 0);
  if (this->LogFrames && pass->GetLastNumberOfRanks() > 0)
  {
    vtkLog(INFO, "Parallel Surface LIC, last frame: " << this->GetLastFrameSummary() << "\n"
                                                      << pass->GetLastStagePlan());
  }
}

//------------------------------------------------------------------------------
const char* vtkPSLRepresentation::GetLastStagePlan()
{
  vtkParallelSurfaceLICPass* pass = this->GetPass();
  this->PlanCopy = pass ? pass->GetLastStagePlan() : "";
  return this->PlanCopy.c_str();
}

//------------------------------------------------------------------------------
const char* vtkPSLRepresentation::GetLastWarning()
{
  vtkParallelSurfaceLICPass* pass = this->GetPass();
  this->WarningCopy = pass ? pass->GetLastWarning() : "";
  return this->WarningCopy.c_str();
}

//------------------------------------------------------------------------------
const char* vtkPSLRepresentation::GetLastFrameSummary()
{
  std::ostringstream os;
  vtkParallelSurfaceLICPass* pass = this->GetPass();
  const int n = pass ? pass->GetLastNumberOfRanks() : 0;
  if (n > 0)
  {
    os.precision(3);
    os << n << " rank(s); work (ms) per rank:";
    for (int r = 0; r < n; ++r)
    {
      os << " " << 1e3 * pass->GetLastRankValue(r, "work");
    }
    const char* err = pass->GetLastError();
    if (err && *err)
    {
      os << "; error: " << err;
    }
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
}
