// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkPSLViewPass
 * @brief   The vtkParallelSurfaceLICPass of a ParaView render view, shared by its Parallel
 *          Surface LIC representations: the one place where the plugin reaches into the view.
 *
 * The first representation shown in a view installs the pass as the view's geometry pass (in
 * its vtkPVSynchronizedRenderer; the view's previous pass becomes the pass's delegate's
 * successor and is restored when the last representation leaves), with a vtkRenderStepsPass
 * delegate (it draws the props the pass hands it; ParaView's default pass draws every prop) and
 * OtherPropsOnEveryRank on (IceT merges the ranks' images). Before each frame PrepareFrame()
 * gives every rank a prop with the bounds of all the visible geometry (IceT composites only
 * ranks whose props reach the view; the pass assembles the LIC on the root, which may hold no
 * piece of the surface). The view's FXAA is left as the user set it: the pass applies it on one
 * rank, ParaView after compositing on several.
 *
 * ParaView 5.11 keeps the synchronized renderers and the global geometry bounds in protected
 * members of vtkPVRenderView; this class reads them through pointers to members formed in a
 * derived class (it writes none of them), and nothing else in the plugin does.
 */
#ifndef vtkPSLViewPass_h
#define vtkPSLViewPass_h

#include "PSLRepresentationModule.h" // for export macro

class vtkActor;
class vtkPVRenderView;
class vtkParallelSurfaceLICPass;

class PSLREPRESENTATION_EXPORT vtkPSLViewPass
{
public:
  /**
   * Install the view's pass if needed and add `actor` as a LIC prop; one call per shown
   * representation. Null (nothing installed) when the view has no synchronized renderer.
   */
  static vtkParallelSurfaceLICPass* Acquire(vtkPVRenderView* view, vtkActor* actor);

  /// Remove `actor`; the last representation restores the view's previous pass.
  static void Release(vtkPVRenderView* view, vtkActor* actor);

  /// The view's pass, or null.
  static vtkParallelSurfaceLICPass* Find(vtkPVRenderView* view);

  /// Before a frame: the bounds prop set. Returns the view's pass, or null.
  static vtkParallelSurfaceLICPass* PrepareFrame(vtkPVRenderView* view);
};

#endif
