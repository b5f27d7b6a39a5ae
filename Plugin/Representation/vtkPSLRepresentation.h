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
 * LIC representations in one view, the one rendered last sets them for the frame.
 */
#ifndef vtkPSLRepresentation_h
#define vtkPSLRepresentation_h

#include "PSLRepresentationModule.h" // for export macro
#include "vtkGeometryRepresentationWithFaces.h"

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
  ///@}

  ///@{
  /// LIC settings, forwarded to the view's pass; defaults as vtkParallelSurfaceLICPass's.
  vtkSetClampMacro(NumberOfSteps, int, 0, 1000);
  vtkGetMacro(NumberOfSteps, int);
  vtkSetMacro(StepSize, double);
  vtkGetMacro(StepSize, double);
  vtkSetClampMacro(Integrator, int, 0, 2);
  vtkGetMacro(Integrator, int);
  vtkSetClampMacro(Kernel, int, 0, 1);
  vtkGetMacro(Kernel, int);
  vtkSetMacro(NormalizeVectors, int);
  vtkGetMacro(NormalizeVectors, int);
  vtkSetMacro(MaxVectorMagnitude, double);
  vtkGetMacro(MaxVectorMagnitude, double);
  vtkSetMacro(EnhancedLIC, int);
  vtkGetMacro(EnhancedLIC, int);
  /// ParaView's EnhanceContrast values: 0 Off, 1 LIC Only, 3 Color Only, 4 LIC and Color.
  vtkSetMacro(EnhanceContrast, int);
  vtkGetMacro(EnhanceContrast, int);
  vtkSetClampMacro(LowLICContrastEnhancementFactor, double, 0.0, 1.0);
  vtkGetMacro(LowLICContrastEnhancementFactor, double);
  vtkSetClampMacro(HighLICContrastEnhancementFactor, double, 0.0, 1.0);
  vtkGetMacro(HighLICContrastEnhancementFactor, double);
  vtkSetClampMacro(LowColorContrastEnhancementFactor, double, 0.0, 1.0);
  vtkGetMacro(LowColorContrastEnhancementFactor, double);
  vtkSetClampMacro(HighColorContrastEnhancementFactor, double, 0.0, 1.0);
  vtkGetMacro(HighColorContrastEnhancementFactor, double);
  vtkSetClampMacro(LICColorMode, int, 0, 1);
  vtkGetMacro(LICColorMode, int);
  vtkSetClampMacro(LICIntensity, double, 0.0, 1.0);
  vtkGetMacro(LICIntensity, double);
  vtkSetMacro(NoiseSeed, int);
  vtkGetMacro(NoiseSeed, int);
  ///@}

  ///@{
  /// Parallel settings, forwarded to the view's pass; defaults as vtkParallelSurfaceLICPass's.
  vtkSetClampMacro(LoadBalancing, int, 0, 2);
  vtkGetMacro(LoadBalancing, int);
  vtkSetClampMacro(BufferZoneScale, double, 0.0, 16.0);
  vtkGetMacro(BufferZoneScale, double);
  vtkSetClampMacro(PixelCountFactor, int, 1, 64);
  vtkGetMacro(PixelCountFactor, int);
  vtkSetClampMacro(MinimumStripeHeight, int, 1, 1 << 20);
  vtkGetMacro(MinimumStripeHeight, int);
  vtkSetClampMacro(TimeBalanceDamping, double, 0.05, 1.0);
  vtkGetMacro(TimeBalanceDamping, double);
  vtkSetMacro(CompressStripes, int);
  vtkGetMacro(CompressStripes, int);
  /**
   * Off: no stripes; every rank renders the LIC of the surface it holds over the whole view
   * (with REPLICATED delivery: the one-rank image on every rank, for reference). Default on.
   */
  vtkSetMacro(StripeCompositing, int);
  vtkGetMacro(StripeCompositing, int);
  ///@}

  ///@{
  /**
   * How the surface reaches the rendering ranks (DeliveryType). Default DISTRIBUTED.
   */
  void SetDelivery(int mode);
  vtkGetMacro(Delivery, int);
  ///@}

  ///@{
  /**
   * Log each frame's stage plan (which stages ran and why, the balancing chosen) and per-rank
   * stage times on the root (vtkLog, verbosity INFO). Default off.
   */
  vtkSetMacro(LogFrames, int);
  vtkGetMacro(LogFrames, int);
  ///@}

  /**
   * The last frame's stage plan on this process (its first line names the balancing), and a
   * one-line summary of the last parallel frame's per-rank work (root), and the last frame's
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

  /// Copy this representation's settings into the view's pass.
  void ConfigurePass();

  std::string VectorArrayName;
  int NumberOfSteps = 40;
  double StepSize = 0.25;
  int Integrator = 1;
  int Kernel = 0;
  int NormalizeVectors = 1;
  double MaxVectorMagnitude = 1e4;
  int EnhancedLIC = 0;
  int EnhanceContrast = 1;
  double LowLICContrastEnhancementFactor = 0.0;
  double HighLICContrastEnhancementFactor = 0.0;
  double LowColorContrastEnhancementFactor = 0.0;
  double HighColorContrastEnhancementFactor = 0.0;
  int LICColorMode = 0;
  double LICIntensity = 0.8;
  int NoiseSeed = 1;
  int LoadBalancing = 2;
  double BufferZoneScale = 1.0;
  int PixelCountFactor = 8;
  int MinimumStripeHeight = 8;
  double TimeBalanceDamping = 0.75;
  int CompressStripes = 1;
  int StripeCompositing = 1;
  int Delivery = DISTRIBUTED;
  int LogFrames = 0;
  std::string PlanCopy;
  std::string WarningCopy;
  std::string SummaryCopy;
  vtkView* PassView = nullptr;

private:
  vtkPSLRepresentation(const vtkPSLRepresentation&) = delete;
  void operator=(const vtkPSLRepresentation&) = delete;
};

#endif
