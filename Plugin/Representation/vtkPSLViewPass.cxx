// SPDX-License-Identifier: BSD-3-Clause
#include "vtkPSLViewPass.h"

#include "vtkActor.h"
#include "vtkBoundingBox.h"
#include "vtkMath.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPSLParallelSettings.h"
#include "vtkPVRenderView.h"
#include "vtkPVSynchronizedRenderer.h"
#include "vtkParallelSurfaceLICPass.h"
#include "vtkProp3D.h"
#include "vtkRenderStepsPass.h"
#include "vtkRenderer.h"
#include "vtkSmartPointer.h"

#include <map>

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
};
std::map<vtkPVRenderView*, ViewPass>& ViewPasses()
{
  static std::map<vtkPVRenderView*, ViewPass> passes;
  return passes;
}
}

//------------------------------------------------------------------------------
vtkParallelSurfaceLICPass* vtkPSLViewPass::Acquire(vtkPVRenderView* rv, vtkActor* actor)
{
  vtkPVSynchronizedRenderer* sync = rv ? ViewAccess::Synchronizer(rv) : nullptr;
  if (!sync)
  {
    return nullptr;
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
    vp.Pass->GetParallelSettings()->OtherPropsOnEveryRankOn();
    sync->SetRenderPass(vp.Pass);
    vp.Bounds->PickableOff();
    rv->GetRenderer()->AddActor(vp.Bounds);
  }
  ++vp.Users;
  vp.Pass->AddLICProp(actor);
  return vp.Pass;
}

//------------------------------------------------------------------------------
void vtkPSLViewPass::Release(vtkPVRenderView* rv, vtkActor* actor)
{
  auto it = rv ? ViewPasses().find(rv) : ViewPasses().end();
  if (it == ViewPasses().end())
  {
    return;
  }
  ViewPass& vp = it->second;
  vp.Pass->RemoveLICProp(actor);
  if (--vp.Users > 0)
  {
    return;
  }
  if (vtkPVSynchronizedRenderer* sync = ViewAccess::Synchronizer(rv))
  {
    if (sync->GetRenderPass() == vp.Pass)
    {
      sync->SetRenderPass(vp.Previous);
    }
  }
  rv->GetRenderer()->RemoveActor(vp.Bounds);
  ViewPasses().erase(it);
}

//------------------------------------------------------------------------------
vtkParallelSurfaceLICPass* vtkPSLViewPass::Find(vtkPVRenderView* rv)
{
  auto it = rv ? ViewPasses().find(rv) : ViewPasses().end();
  return it == ViewPasses().end() ? nullptr : it->second.Pass.GetPointer();
}

//------------------------------------------------------------------------------
vtkParallelSurfaceLICPass* vtkPSLViewPass::PrepareFrame(vtkPVRenderView* rv)
{
  auto it = rv ? ViewPasses().find(rv) : ViewPasses().end();
  if (it == ViewPasses().end())
  {
    return nullptr;
  }
  it->second.Bounds->SetBox(ViewAccess::GlobalBounds(rv));
  return it->second.Pass;
}
