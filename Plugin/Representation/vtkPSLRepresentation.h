// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkPSLRepresentation
 * @brief   ParaView's "Parallel Surface LIC" representation.
 *
 * A geometry representation (the "Surface" representation's pipeline: surface extraction, data
 * delivery, colouring, LOD) whose actor is drawn by a vtkParallelSurfaceLICPass: one pass per
 * render view, installed as the view's geometry render pass (inside IceT's compositing in
 * parallel) while at least one such representation is shown in the view (ParaView adds every
 * representation type of a source to the view and shows one).
 * Other representations of the view are drawn by the pass's delegate, a vtkRenderStepsPass.
 *
 * Data: with `Delivery` DISTRIBUTED (the default) every pvserver/pvbatch rank keeps its own
 * piece of the surface; the pass projects each rank's piece and depth-composites the projected
 * vectors into the stripes before the LIC, so streaks continue across the data partitions.
 * REPLICATED delivers the whole surface to every rank (sort-first only: cheaper for small data).
 * The representation asks IceT to render empty images, so every rank reaches the pass's
 * collectives, data or not.
 *
 * The LIC settings are the pass's (see vtkParallelSurfaceLICPass); with several Parallel Surface
 * LIC representations in one view, the one rendered last sets them for the frame. OrientedLIC
 * (default off) replaces the kernel with the pass's ORIENTED kernel (a still direction cue; it
 * takes precedence over AnimateLIC). AnimateLIC
 * (default off) replaces the kernel with the pass's ANIMATED kernel, whose phase is
 * AnimationPhase (default 0) plus the view time divided by AnimationPeriod (default 1; 0: the
 * phase does not follow the time), so that an animation of the view time moves the streaks.
 */
#ifndef vtkPSLRepresentation_h
#define vtkPSLRepresentation_h

#include "PSLRepresentationModule.h" // for export macro
#include "vtkGeometryRepresentationWithFaces.h"

#include "vtkPSLRepresentationSettings.h" // the settings list

#include <string> // for std::string

class vtkParallelSurfaceLICPass;

class PSLREPRESENTATION_EXPORT vtkPSLRepresentation : public vtkGeometryRepresentationWithFaces
{
public:
  static vtkPSLRepresentation* New();
  vtkTypeMacro(vtkPSLRepresentation, vtkGeometryRepresentationWithFaces);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  int ProcessViewRequest(vtkInformationRequestKey* request_type, vtkInformation* inInfo,
    vtkInformation* outInfo) override;

  /// Shown: the view's pass draws this representation's actor (installed with the first).
  void SetVisibility(bool visible) override;

  /// How the surface reaches the rendering ranks.
  enum DeliveryType
  {
    DISTRIBUTED = 0, ///< each rank keeps its piece; projected vectors composited into stripes
    REPLICATED = 1   ///< every rank gets the whole surface; sort-first stripes only
  };

  ///@{
  /**
   * The point vector array (ParaView's SelectInputVectors signature; only the name is used).
   * Default: the active point vectors.
   */
  void SelectInputVectors(int, int, int, int attributeMode, const char* name);
  /// The mask array (Masking "Mask Array"; the same signature; only the name is used).
  void SelectMaskArray(int, int, int, int attributeMode, const char* name);
  ///@}

  ///@{
  /// The colour of masked pixels (MaskColor, the built-in's; vtkParallelSurfaceLICPass). Default
  /// grey (0.5, 0.5, 0.5).
  vtkSetVector3Macro(MaskColor, double);
  vtkGetVector3Macro(MaskColor, double);
  ///@}

  ///@{
  /**
   * The LIC and parallel settings, forwarded to the view's pass; names, defaults and clamps come
   * from the property table of Plugin/make_representation_xml.py (vtkPSLRepresentationSettings.h,
   * generated with Representation.xml). Defaults as vtkParallelSurfaceLICPass's;
   * EnhanceContrast takes ParaView's values: 0 Off, 1 LIC Only, 3 Color Only, 4 LIC and Color;
   * StripeCompositing off: no stripes, every rank renders the LIC of the surface it holds over
   * the whole view (with REPLICATED delivery: the one-rank image on every rank, for reference);
   * LogFrames: log each frame's stage plan and per-rank stage times on the root (vtkLog, INFO).
   */
#define PSL_DECLARE_CLAMPED(type, name, def, lo, hi)                                               \
  vtkSetClampMacro(name, type, lo, hi);                                                            \
  vtkGetMacro(name, type);
#define PSL_DECLARE_PLAIN(type, name, def)                                                         \
  vtkSetMacro(name, type);                                                                         \
  vtkGetMacro(name, type);
  PSL_REPRESENTATION_CLAMPED(PSL_DECLARE_CLAMPED)
  PSL_REPRESENTATION_PLAIN(PSL_DECLARE_PLAIN)
#undef PSL_DECLARE_CLAMPED
#undef PSL_DECLARE_PLAIN
  ///@}

  ///@{
  /**
   * How the surface reaches the rendering ranks (DeliveryType). Default DISTRIBUTED.
   */
  void SetDelivery(int mode);
  vtkGetMacro(Delivery, int);
  ///@}

  /**
   * The last frame's stage plan on this process (its first line names the balancing), and a
   * one-line summary of the last parallel frame (root: each rank's work and CPU time per stage,
   * the stages bracketed by glFinish with LogFrames on), and the last frame's
   * input warnings of every rank (empty when none). For the GUI's information properties and for
   * scripts.
   */
  const char* GetLastStagePlan();
  const char* GetLastFrameSummary();
  const char* GetLastWarning();

  /// The view's pass (nullptr until the representation is added to a render view).
  vtkParallelSurfaceLICPass* GetPass();

protected:
  vtkPSLRepresentation();
  ~vtkPSLRepresentation() override;

  bool AddToView(vtkView* view) override;
  bool RemoveFromView(vtkView* view) override;

  void InstallPass();
  void UninstallPass();
  bool PassInstalled = false;
  bool InteractiveRender = false; // this render uses the LOD geometry (ParaView's USE_LOD)
  double MaskColor[3] = { 0.5, 0.5, 0.5 };

  /// Copy this representation's settings into the view's pass.
  void ConfigurePass();
  /// The kernel and the phase: OrientedLIC's oriented kernel, or AnimateLIC's animated kernel
  /// whose phase follows the view time.
  void ConfigureAnimation(vtkParallelSurfaceLICPass* pass);

  std::string VectorArrayName;
  std::string MaskArrayName;
#define PSL_MEMBER_CLAMPED(type, name, def, lo, hi) type name = def;
#define PSL_MEMBER_PLAIN(type, name, def) type name = def;
  PSL_REPRESENTATION_CLAMPED(PSL_MEMBER_CLAMPED)
  PSL_REPRESENTATION_PLAIN(PSL_MEMBER_PLAIN)
#undef PSL_MEMBER_CLAMPED
#undef PSL_MEMBER_PLAIN
  int Delivery = DISTRIBUTED;
  std::string PlanCopy;
  std::string WarningCopy;
  std::string SummaryCopy;
  vtkView* PassView = nullptr;

private:
  vtkPSLRepresentation(const vtkPSLRepresentation&) = delete;
  void operator=(const vtkPSLRepresentation&) = delete;
};

#endif
