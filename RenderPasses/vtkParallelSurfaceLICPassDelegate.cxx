// SPDX-License-Identifier: BSD-3-Clause
// vtkParallelSurfaceLICPass: how the delegate pass runs around the LIC surfaces (its two parts,
// the renderer's translucency techniques and FXAA), apart from the frame's algorithm.
#include "vtkParallelSurfaceLICPass.h"

#include "vtkOpenGLRenderer.h"
#include "vtkParallelSurfaceLICPassInternals.h"
#include "vtkRenderState.h"
#include "vtkRenderStepsPass.h"
#include "vtkRenderer.h"

//------------------------------------------------------------------------------
void vtkParallelSurfaceLICPass::RenderDelegate(const vtkRenderState* s, bool underLIC)
{
  // A vtkRenderStepsPass delegate (the default, and ParaView's) runs in two parts around the LIC
  // surfaces: camera, lights and opaque geometry under them, then translucent geometry, volumes
  // and 2D overlays (a scalar bar) over them, which the LIC's shading would otherwise overwrite
  // (translucent geometry writes no depth). Any other delegate runs whole, under the LIC. The
  // renderer's FXAA comes where vtkOpenGLRenderer puts it: after the translucent geometry,
  // before volumes and overlays. The delegate draws with the tile's camera (tiled screenshots).
  vtkPSLTiledScreenshot::TileCameraScope tileCamera(this->Internals->Tiles, s->GetRenderer());
  this->RenderDelegateSteps(s, underLIC);
}

//------------------------------------------------------------------------------
void vtkParallelSurfaceLICPass::RenderDelegateSteps(const vtkRenderState* s, bool underLIC)
{
  auto* steps = vtkRenderStepsPass::SafeDownCast(this->DelegatePass);
  if (!steps)
  {
    if (underLIC)
    {
      this->DelegatePass->Render(s);
      this->NumberOfRenderedProps += this->DelegatePass->GetNumberOfRenderedProps();
    }
    else
    {
      this->ApplyFXAA(s->GetRenderer());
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
  over[0] = this->TranslucentPassOf(s, over[0]);
  for (vtkRenderPass* pass : over)
  {
    if (pass)
    {
      pass->Render(s);
      this->NumberOfRenderedProps += pass->GetNumberOfRenderedProps();
    }
    if (pass == over[0])
    {
      this->ApplyFXAA(s->GetRenderer());
    }
  }
}

//------------------------------------------------------------------------------
vtkRenderPass* vtkParallelSurfaceLICPass::TranslucentPassOf(
  const vtkRenderState* s, vtkRenderPass* pass)
{
  // A renderer with a render pass skips its own translucency techniques, as it skips its FXAA:
  // the delegate's translucent pass runs inside VTK's dual depth peeling pass when the renderer
  // asks for depth peeling (ParaView's default; the renderer's peel count and occlusion ratio),
  // else inside VTK's order-independent translucency pass, as vtkOpenGLRenderer draws it.
  psl::StagePlan& plan = this->Internals->StagePlan;
  vtkRenderer* ren = s->GetRenderer();
  if (!pass || !vtkPSLTranslucentSurfaces::HasTranslucentProps(s))
  {
    plan.Add("translucency", psl::StageStatus::Skipped) << "skipped (no translucent geometry)";
    return pass;
  }
  if (!ren->GetUseDepthPeeling())
  {
    vtkOrderIndependentTranslucentPass* oit = this->Internals->OIT;
    if (oit->GetTranslucentPass() != pass)
    {
      oit->SetTranslucentPass(pass);
    }
    plan.Add("translucency", psl::StageStatus::Note)
      << "order-independent (the renderer's UseDepthPeeling is off; VTK's OIT pass)";
    return oit;
  }
  vtkDualDepthPeelingPass* peeling = this->Internals->Peeling;
  if (peeling->GetTranslucentPass() != pass)
  {
    peeling->SetTranslucentPass(pass);
  }
  peeling->SetMaximumNumberOfPeels(ren->GetMaximumNumberOfPeels());
  peeling->SetOcclusionRatio(ren->GetOcclusionRatio());
  plan.Add("translucency", psl::StageStatus::Note)
    << "depth peeling (the renderer's UseDepthPeeling; VTK's dual depth peeling, at most "
    << ren->GetMaximumNumberOfPeels() << " peels)";
  return peeling;
}

//------------------------------------------------------------------------------
void vtkParallelSurfaceLICPass::ApplyFXAA(vtkRenderer* ren)
{
  // A renderer with a render pass skips its own FXAA step, so the pass runs VTK's FXAA filter
  // when the renderer asks for FXAA. Parallel renderers (vtkSynchronizedRenderers, IceT) turn
  // the renderer's flag off for the frame and apply FXAA to the composited image instead: the
  // same filter on the same assembled image, so the picture does not depend on the rank count.
  auto* glRen = vtkOpenGLRenderer::SafeDownCast(ren);
  psl::StagePlan& plan = this->Internals->StagePlan;
  if (!glRen || !glRen->GetUseFXAA())
  {
    plan.Add("fxaa", psl::StageStatus::Skipped)
      << "skipped (the renderer's UseFXAA is off; a parallel renderer applies its FXAA after "
         "compositing)";
    return;
  }
  vtkOpenGLFXAAFilter* fxaa = this->Internals->FXAA;
  if (glRen->GetFXAAOptions())
  {
    fxaa->UpdateConfiguration(glRen->GetFXAAOptions());
  }
  fxaa->Execute(glRen);
  plan.Add("fxaa", psl::StageStatus::Ran) << "ran (the renderer's UseFXAA, VTK's FXAA filter)";
}
