// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkPSLParallelSettings
 * @brief   How a vtkParallelSurfaceLICPass shares a frame among MPI ranks.
 *
 * The pass owns one (vtkParallelSurfaceLICPass::GetParallelSettings()). With a controller of
 * several ranks and StripeCompositing on, every rank renders one horizontal stripe with buffer
 * zones and the root assembles them (vtkPSLStripeCompositer, whose calls are every collective of
 * a frame); the stripe heights follow LoadBalancing. The shared settings (LoadBalancing,
 * BufferZoneScale, MinimumStripeHeight, PixelCountFactor, BrickedVectorField,
 * DistributedSurfaces) are the root's on every rank; the others are each rank's own.
 * docs/design.md explains the stripes, the balancers and the sort-last exchange;
 * docs/error-report.md the defaults.
 */
#ifndef vtkPSLParallelSettings_h
#define vtkPSLParallelSettings_h

#include "PSLRenderPassesModule.h" // for export macro
#include "vtkObject.h"

#include <memory> // for std::unique_ptr

class vtkImageData;
class vtkMultiProcessController;

class PSLRENDERPASSES_EXPORT vtkPSLParallelSettings : public vtkObject
{
public:
  static vtkPSLParallelSettings* New();
  vtkTypeMacro(vtkPSLParallelSettings, vtkObject);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  enum LoadBalancingType
  {
    STATIC_STRIPES = 0, ///< equal stripe heights
    TIME_BASED = 1,     ///< heights from the last frame's per-rank stage times (damped)
    PIXEL_COUNTING = 2  ///< heights from a down-sampled render's covered pixels per row
  };

  ///@{
  /**
   * The ranks that render together. Default: the global controller when the pass is made
   * (nullptr or one process: single-rank rendering, no compositing, no MPI traffic).
   */
  void SetController(vtkMultiProcessController* controller);
  vtkGetObjectMacro(Controller, vtkMultiProcessController);
  ///@}

  ///@{
  /// Sort-first stripes across the controller's ranks. Ignored with one rank. Default on.
  vtkSetMacro(StripeCompositing, bool);
  vtkGetMacro(StripeCompositing, bool);
  vtkBooleanMacro(StripeCompositing, bool);
  ///@}

  ///@{
  /// How stripe heights are chosen (LoadBalancingType). Default PIXEL_COUNTING.
  virtual void SetLoadBalancing(int mode);
  virtual int GetLoadBalancing();
  ///@}

  ///@{
  /**
   * Scale of the buffer-zone height: 1 is the exact reach of the streamlines, 0 switches the
   * zones off (and shows the seams). Clamped to [0, 16]. Default 1.
   */
  virtual void SetBufferZoneScale(double scale);
  virtual double GetBufferZoneScale();
  ///@}

  ///@{
  /// Smallest height of a non-empty stripe in rows, clamped to [1, 4096]. Default 8.
  virtual void SetMinimumStripeHeight(int rows);
  virtual int GetMinimumStripeHeight();
  ///@}

  ///@{
  /// Pixel counting renders at 1/PixelCountFactor of the viewport per dimension, clamped to
  /// [1, 64]. Default 8.
  virtual void SetPixelCountFactor(int factor);
  virtual int GetPixelCountFactor();
  ///@}

  ///@{
  /// The weight of each frame's measurement in time-based balancing, clamped to [0.05, 1].
  /// Default 0.75.
  virtual void SetTimeBalanceDamping(double damping);
  vtkGetMacro(TimeBalanceDamping, double);
  ///@}

  ///@{
  /// Compress stripes and field pieces before they travel. Default on.
  vtkSetMacro(CompressStripes, bool);
  vtkGetMacro(CompressStripes, bool);
  vtkBooleanMacro(CompressStripes, bool);
  ///@}

  ///@{
  /**
   * How a rank waits for the others before each collective: 1 sleeps in short naps between
   * non-blocking checks (ranks sharing cores), 0 leaves the waiting to MPI, -1 (the default)
   * chooses 1 when the host runs more ranks than it has cores.
   */
  virtual void SetSleepWhileWaiting(int mode);
  vtkGetMacro(SleepWhileWaiting, int);
  ///@}

  ///@{
  /**
   * Who draws the props that are not LIC props. Off (the default): the root, for the whole
   * frame. On: every rank its own, for an image compositor that merges the ranks' images by
   * depth afterwards (ParaView's IceT); the LIC surfaces are then in the root's image only.
   */
  vtkSetMacro(OtherPropsOnEveryRank, bool);
  vtkGetMacro(OtherPropsOnEveryRank, bool);
  vtkBooleanMacro(OtherPropsOnEveryRank, bool);
  ///@}

  ///@{
  /**
   * Object-space bricking (with a vector volume): each rank's vector volume is only its brick of
   * the field; the bricks of all ranks must tile one grid (psl::ValidateBricks), or every rank's
   * frame fails with the same message. Each rank projects the surface inside its brick and sends
   * each stripe's piece to that stripe's owner, which depth-composites the pieces. Default off.
   */
  virtual void SetBrickedVectorField(bool bricked);
  virtual bool GetBrickedVectorField();
  vtkBooleanMacro(BrickedVectorField, bool);
  ///@}

  ///@{
  /**
   * More bricks than ranks: bricks this rank holds besides the pass's vector volume, each a
   * sub-extent of the same grid with the same vector array (one 3D texture each). Used only
   * with BrickedVectorField on. Default: none.
   */
  void AddVectorBrick(vtkImageData* brick);
  void RemoveAllVectorBricks();
  int GetNumberOfVectorBricks();
  vtkImageData* GetVectorBrick(int i);
  ///@}

  ///@{
  /**
   * Distributed surfaces (ParaView's distributed data): each rank's LIC props hold only its own
   * piece of the surfaces; each rank projects its pieces over the rows they reach and the
   * stripes' owners depth-composite the parts before the LIC, seam-free across the pieces.
   * BrickedVectorField is ignored then. Default off (every rank holds the whole surfaces).
   */
  virtual void SetDistributedSurfaces(bool distributed);
  virtual bool GetDistributedSurfaces();
  vtkBooleanMacro(DistributedSurfaces, bool);
  ///@}

protected:
  vtkPSLParallelSettings();
  ~vtkPSLParallelSettings() override;

  vtkMultiProcessController* Controller = nullptr;
  // (their defaults: the settings table, docs/pass-api.md)
  bool StripeCompositing;
  double TimeBalanceDamping;
  bool CompressStripes;
  int SleepWhileWaiting;
  bool OtherPropsOnEveryRank;

private:
  vtkPSLParallelSettings(const vtkPSLParallelSettings&) = delete;
  template<class T>
  void SetClamped(T& member, T value, T lo, T hi);
  void operator=(const vtkPSLParallelSettings&) = delete;

  class vtkInternals;
  std::unique_ptr<vtkInternals> Internals;
};

#endif
