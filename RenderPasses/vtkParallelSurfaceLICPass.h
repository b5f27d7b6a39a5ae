// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkParallelSurfaceLICPass
 * @brief   Render pass that draws chosen props with surface line integral convolution.
 *
 * vtkParallelSurfaceLICPass renders the props given to AddLICProp() with surface LIC and hands
 * every other prop to its delegate pass (a vtkRenderStepsPass by default), so it can replace a
 * renderer's default passes: `renderer->SetPass(licPass)`.
 *
 * A LIC frame has three stages: the projection rasterises the LIC surfaces once and projects
 * their vectors (a point array, VectorArrayName, or a vector volume, SetVectorVolume()) into
 * image space; the LIC integrates a streamline through every covered pixel and convolves a
 * screen-anchored noise along it (optionally a second, enhanced pass and a contrast stretch); the
 * shading blends the LIC into the surface colour of the prop's own mapper and writes it with the
 * projection's depth, so the LIC surfaces depth-composite with the other geometry. The CPU
 * function psl::ReferenceLIC (psl_lic_reference.h) is the LIC stage's specification.
 *
 * On several MPI ranks (Controller, by default the global one) every rank renders one horizontal
 * stripe with buffer zones and the root assembles them (vtkPSLStripeCompositer, which makes every
 * MPI call); the stripe heights follow LoadBalancing. All ranks must call Render() for the same
 * frames; every rank reaches every collective on every path, a frame's errors and warnings are
 * the same on every rank (GetLastError(), GetLastWarning()), and a failed or empty rank's rows
 * show the LIC surfaces without LIC. GetLastStagePlan() says which stages ran and why.
 *
 * Bad vectors (NaN, Inf, zero) never produce NaN pixels; a LIC prop without usable vectors is
 * reported once and drawn without LIC. LIC props must use a vtkPolyDataMapper; a vector volume
 * must be axis aligned. The stages, the parallel frame and their reasons: docs/design.md and
 * docs/architecture.md.
 */
#ifndef vtkParallelSurfaceLICPass_h
#define vtkParallelSurfaceLICPass_h

#include "PSLRenderPassesModule.h" // for export macro
#include "vtkRenderPass.h"

#include "psl_frame_settings.h" // for psl::FrameSettings

// Set/Get of a setting kept in Settings (psl_frame_settings.h, where its default and its range
// are): what vtkSetMacro, vtkSetClampMacro and vtkGetMacro do for a member, on
// this->Settings.<name>.
#define vtkPSLSettingGetMacro(name, type)                                                          \
  virtual type Get##name()                                                                         \
  {                                                                                                \
    return this->Settings.name;                                                                    \
  }
#define vtkPSLSettingSetMacro(name, type)                                                          \
  virtual void Set##name(type _arg)                                                                \
  {                                                                                                \
    if (this->Settings.name != _arg)                                                               \
    {                                                                                              \
      this->Settings.name = _arg;                                                                  \
      this->Modified();                                                                            \
    }                                                                                              \
  }
#define vtkPSLSettingClampMacro(name, type)                                                        \
  virtual void Set##name(type _arg)                                                                \
  {                                                                                                \
    const type _v = _arg < psl::range::name##Min                                                   \
                      ? psl::range::name##Min                                                      \
                      : (_arg > psl::range::name##Max ? psl::range::name##Max : _arg);             \
    if (this->Settings.name != _v)                                                                 \
    {                                                                                              \
      this->Settings.name = _v;                                                                    \
      this->Modified();                                                                            \
    }                                                                                              \
  }                                                                                                \
  virtual type Get##name##MinValue()                                                               \
  {                                                                                                \
    return psl::range::name##Min;                                                                  \
  }                                                                                                \
  virtual type Get##name##MaxValue()                                                               \
  {                                                                                                \
    return psl::range::name##Max;                                                                  \
  }

#include <iosfwd>  // for std::ostream
#include <memory>  // for std::unique_ptr
#include <string>  // for std::string
#include <utility> // for std::pair
#include <vector>  // for std::vector

namespace psl {
class StagePlan;
struct BrickGrid;
struct HaloRows;
struct ContrastBounds;
struct Extent;
struct RankReport;
struct ContrastHistogram;
struct RowRange;
struct ShadeRequest;
enum class FieldMode;
}
class vtkActor;
class vtkRenderState;
class vtkFloatArray;
class vtkImageData;
class vtkIntArray;
class vtkMultiProcessController;
class vtkPSLStripeCompositer;
class vtkRenderer;
class vtkProp;
class vtkPropCollection;

class PSLRENDERPASSES_EXPORT vtkParallelSurfaceLICPass : public vtkRenderPass
{
public:
  static vtkParallelSurfaceLICPass* New();
  vtkTypeMacro(vtkParallelSurfaceLICPass, vtkRenderPass);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  enum IntegratorType
  {
    EULER = 0,
    RK2 = 1, ///< explicit midpoint
    RK4 = 2
  };

  enum KernelType
  {
    BOX = 0,
    HANN = 1,
    ANIMATED = 2, ///< the Hann window times a ripple moved by AnimationPhase (Forssell and Cohen)
    ORIENTED = 3  ///< a one-sided ramp over sparse droplets: a still direction cue (OLIC)
  };

  enum ColorModeType
  {
    BLEND = 0,    ///< mix(surface colour, LIC grey, LICIntensity)
    MULTIPLY = 1, ///< surface colour * clamp(LIC + MapModeBias, 0, 1)
    LIGHTNESS = 2 ///< the LIC moves the colour's CIELAB lightness by LICIntensity; hue, chroma kept
  };

  enum LoadBalancingType
  {
    STATIC_STRIPES = 0, ///< equal stripe heights
    TIME_BASED = 1,     ///< heights from the last frame's per-rank stage times (damped)
    PIXEL_COUNTING = 2  ///< heights from a down-sampled render's covered pixels per row
  };

  void Render(const vtkRenderState* s) override;
  void ReleaseGraphicsResources(vtkWindow* w) override;

  ///@{
  /**
   * Props drawn with surface LIC. Others go to the delegate pass. Empty by default.
   */
  void AddLICProp(vtkProp* prop);
  void RemoveLICProp(vtkProp* prop);
  void RemoveAllLICProps();
  vtkPropCollection* GetLICProps();
  ///@}

  ///@{
  /**
   * Pass that renders everything except the LIC props (and clears the framebuffer).
   * Default: a vtkRenderStepsPass, created on first use.
   */
  void SetDelegatePass(vtkRenderPass* pass);
  vtkGetObjectMacro(DelegatePass, vtkRenderPass);
  ///@}

  ///@{
  /**
   * Name of the 3-component point-data vector array of the LIC surfaces. Empty (the default) means
   * the active point vectors. Ignored when a vector volume is set.
   */
  vtkSetStdStringFromCharMacro(VectorArrayName);
  vtkGetCharFromStdStringMacro(VectorArrayName);
  ///@}

  ///@{
  /**
   * A 3D vector volume sampled at each fragment's world position instead of the surface's point
   * vectors (nullptr, the default, means point vectors). The array is VolumeArrayName (empty: the
   * active point vectors) and must have 3 components.
   */
  void SetVectorVolume(vtkImageData* volume);
  vtkGetObjectMacro(VectorVolume, vtkImageData);
  vtkSetStdStringFromCharMacro(VolumeArrayName);
  vtkGetCharFromStdStringMacro(VolumeArrayName);
  ///@}

  ///@{
  /**
   * Integration steps in each direction, clamped to [0, 1000]. Default 40.
   */
  vtkPSLSettingClampMacro(NumberOfSteps, int);
  vtkPSLSettingGetMacro(NumberOfSteps, int);
  ///@}

  ///@{
  /**
   * Step size in pixels (with normalised vectors: pixels per step). Default 0.25; values that are
   * not finite or not positive are replaced by it at render time (with a warning).
   */
  vtkPSLSettingSetMacro(StepSize, double);
  vtkPSLSettingGetMacro(StepSize, double);
  ///@}

  ///@{
  /**
   * Integrator: EULER, RK2 (midpoint) or RK4. Default RK2: at the default 0.25 px steps its
   * image is as close to a converged LIC as RK4's, in less time (docs/error-report.md).
   */
  vtkPSLSettingClampMacro(Integrator, int);
  vtkPSLSettingGetMacro(Integrator, int);
  ///@}

  ///@{
  /**
   * Convolution kernel: BOX, HANN or ANIMATED. Default BOX. ANIMATED is Forssell and Cohen's
   * animated LIC: the Hann window times a ripple (one period each way) shifted by
   * AnimationPhase, so that stepping the phase from 0 towards 1 moves the streaks' texture along
   * the flow, (NumberOfSteps + 1) x StepSize pixels per cycle with NormalizeVectors on (a uniform
   * speed) and that many units of time otherwise (a speed that follows the vector magnitude);
   * phase 1 is phase 0, so a cycle of phases loops seamlessly (psl::KernelWeight). The enhanced
   * LIC's second pass keeps the Hann window.
   * ORIENTED is Wegenkittl, Groeller and Purgathofer's oriented LIC (OLIC): a ramp weighing the
   * forward samples only, 1 - s / (NumberOfSteps + 1), over sparse droplets (psl::DropletNoise,
   * unless GenerateNoiseTexture is on: then the generated noise, best made sparse with
   * ImpulseNoiseProbability), so that each droplet draws a streak brightening downstream up to
   * its head: the still image shows which way the flow goes. It integrates forward only (about
   * half the LIC stage's steps), and the enhanced LIC's second pass is not run (it would smear
   * the streaks both ways; the stage plan says so).
   */
  vtkPSLSettingClampMacro(Kernel, int);
  vtkPSLSettingGetMacro(Kernel, int);
  ///@}

  ///@{
  /**
   * The animated kernel's phase: any real number, taken modulo 1 (1.25 is 0.25); a non-finite
   * phase is 0. Default 0. Only the ANIMATED kernel reads it.
   */
  vtkPSLSettingSetMacro(AnimationPhase, double);
  vtkPSLSettingGetMacro(AnimationPhase, double);
  ///@}

  ///@{
  /**
   * Normalise the image-space vectors to unit length (streamlines of equal length everywhere).
   * Off: vectors keep their image-space magnitude (pixels per unit time), clamped to
   * MaxVectorMagnitude. Defaults: NormalizeVectors on, MaxVectorMagnitude 1e4.
   */
  vtkPSLSettingSetMacro(NormalizeVectors, bool);
  vtkPSLSettingGetMacro(NormalizeVectors, bool);
  vtkBooleanMacro(NormalizeVectors, bool);
  vtkPSLSettingSetMacro(MaxVectorMagnitude, double);
  vtkPSLSettingGetMacro(MaxVectorMagnitude, double);
  ///@}

  ///@{
  /**
   * Enhanced LIC, as the built-in's (psl::ReferenceEnhancedLIC): a second LIC pass of half the
   * steps over the high-pass filtered (sharpened) result of the first, for crisper streaks;
   * seam-free across stripes and bricks (the buffer zones cover both passes). The first pass is
   * stretched to its full range before the high-pass where the built-in does so (a LIC contrast
   * stretch, EnhanceContrast LIC or LIC and Color), and every stretch maps the least to the
   * greatest value, as the built-in's. RobustContrast (ours) stretches the first pass always and
   * every stretch over the robust range (0.5% saturating at each end): the crisper, harsher look
   * of this plugin before December 2026 (the noise's value range then has no visible effect).
   * EnhancedLIC is on by default as the built-in's: a script or state written for the built-in sets
   * it by ParaView's link of the two properties only when it changes the built-in's value, so a
   * different default would silently differ. Defaults: EnhancedLIC on, RobustContrast off.
   */
  vtkPSLSettingSetMacro(EnhancedLIC, bool);
  vtkPSLSettingGetMacro(EnhancedLIC, bool);
  vtkBooleanMacro(EnhancedLIC, bool);
  vtkPSLSettingSetMacro(RobustContrast, bool);
  vtkPSLSettingGetMacro(RobustContrast, bool);
  vtkBooleanMacro(RobustContrast, bool);
  ///@}

  /// Contrast enhancement modes: VTK's names and values (vtkSurfaceLICInterface's), which are
  /// ParaView's too, so that a value passes through unchanged.
  enum ContrastModes
  {
    ENHANCE_CONTRAST_OFF = 0,   ///< no stretch
    ENHANCE_CONTRAST_LIC = 1,   ///< stretch the LIC intensities (before the colour blend)
    ENHANCE_CONTRAST_COLOR = 3, ///< stretch the HSL lightness of the final colour
    ENHANCE_CONTRAST_BOTH = 4   ///< both
  };

  ///@{
  /**
   * Contrast enhancement (ContrastModes). The LIC stretch maps the robust range of the covered
   * pixels' LIC intensities to [0, 1]; the colour stretch does the same to the HSL lightness of
   * the blended colour. The robust range is taken from a histogram of every rank's covered pixels
   * (1024 bins, summed over the ranks by the compositer, one small collective): from its 0.5%
   * to its 99.5% quantile, so that no single pixel decides it; the Low/High factors then trim a
   * fraction of it as the built-in's do: lo + Low (hi - lo) .. hi - High (hi - lo). Default
   * ENHANCE_CONTRAST_OFF, as the built-in's (true: ENHANCE_CONTRAST_LIC, false:
   * ENHANCE_CONTRAST_OFF): ParaView's link carries a built-in script's setting to ours only when it
   * changes the built-in's value, so a different default would silently differ.
   */
  vtkPSLSettingClampMacro(EnhanceContrast, int);
  vtkPSLSettingGetMacro(EnhanceContrast, int);
  vtkBooleanMacro(EnhanceContrast, int);
  ///@}

  ///@{
  /// The Low/High factors of the LIC and of the colour stretch, each in [0, 1]. Default 0.
  vtkPSLSettingClampMacro(LowLICContrastEnhancementFactor, double);
  vtkPSLSettingGetMacro(LowLICContrastEnhancementFactor, double);
  vtkPSLSettingClampMacro(HighLICContrastEnhancementFactor, double);
  vtkPSLSettingGetMacro(HighLICContrastEnhancementFactor, double);
  vtkPSLSettingClampMacro(LowColorContrastEnhancementFactor, double);
  vtkPSLSettingGetMacro(LowColorContrastEnhancementFactor, double);
  vtkPSLSettingClampMacro(HighColorContrastEnhancementFactor, double);
  vtkPSLSettingGetMacro(HighColorContrastEnhancementFactor, double);
  ///@}

  ///@{
  /**
   * Shading (psl::ShadeColor, the built-in's): ColorMode BLEND mixes the lit surface colour with
   * the LIC grey by LICIntensity, in [0, 1]; MULTIPLY scales the colour by the LIC plus
   * MapModeBias, clamp(lic + bias, 0, 1), and ignores LICIntensity. LIGHTNESS (ours, beyond the
   * built-in) moves only the CIELAB lightness of the colour, by LICIntensity x 100 x (lic - 1/2),
   * keeping its hue and chroma (psl::LICOntoCIELightness), the LIC stretched to its range first:
   * the colour map stays readable under the streaks. MapModeBias is clamped to [-1, 1] (ParaView
   * offers -0.25 .. 0.25). Defaults: ColorMode BLEND, LICIntensity 0.8, MapModeBias 0.
   */
  vtkPSLSettingClampMacro(ColorMode, int);
  vtkPSLSettingGetMacro(ColorMode, int);
  vtkPSLSettingClampMacro(LICIntensity, double);
  vtkPSLSettingGetMacro(LICIntensity, double);
  vtkPSLSettingClampMacro(MapModeBias, double);
  vtkPSLSettingGetMacro(MapModeBias, double);
  ///@}

  ///@{
  /**
   * Anti-aliasing passes over the LIC, after its last pass and before the contrast stretch, as
   * the built-in's (psl::AntiAlias: a separable 3-tap smoothing, each pass darkening by 1%); the
   * buffer zones grow by a row a pass. Values above psl::MaxAntiAliasPasses (16) are clamped at
   * render time, with a warning; negative values mean 0. Default 0.
   */
  vtkPSLSettingSetMacro(AntiAlias, int);
  vtkPSLSettingGetMacro(AntiAlias, int);
  ///@}

  ///@{
  /**
   * Seed of the screen-anchored noise. Default 1.
   */
  vtkPSLSettingSetMacro(NoiseSeed, unsigned int);
  vtkPSLSettingGetMacro(NoiseSeed, unsigned int);
  ///@}

  ///@{
  /**
   * The generated noise (the built-in's noise controls, psl::NoiseParams): off, the LIC convolves
   * the screen-anchored white noise of NoiseSeed; on, the noise of NoiseType (0 uniform, 1
   * Gaussian, 2 Perlin) in grains of NoiseGrainSize pixels, repeating every NoiseTextureSize
   * pixels, quantised to NumberOfNoiseLevels levels over [MinNoiseValue, MaxNoiseValue], a grain
   * taking a value with probability ImpulseNoiseProbability and ImpulseNoiseBackgroundValue
   * otherwise, seeded by NoiseSeed. Every value is evaluated per global pixel, so the noise is
   * the same on every rank and stripe. Values out of range are clamped at render time with a
   * warning (psl::SanitizeNoise). Defaults: GenerateNoiseTexture off, NoiseType 1,
   * NoiseTextureSize 128, NoiseGrainSize 2, MinNoiseValue 0, MaxNoiseValue 0.8,
   * NumberOfNoiseLevels 1024, ImpulseNoiseProbability 1, ImpulseNoiseBackgroundValue 0.
   */
  vtkPSLSettingSetMacro(GenerateNoiseTexture, bool);
  vtkPSLSettingGetMacro(GenerateNoiseTexture, bool);
  vtkBooleanMacro(GenerateNoiseTexture, bool);
  vtkPSLSettingSetMacro(NoiseType, int);
  vtkPSLSettingGetMacro(NoiseType, int);
  vtkPSLSettingSetMacro(NoiseTextureSize, int);
  vtkPSLSettingGetMacro(NoiseTextureSize, int);
  vtkPSLSettingSetMacro(NoiseGrainSize, int);
  vtkPSLSettingGetMacro(NoiseGrainSize, int);
  vtkPSLSettingSetMacro(MinNoiseValue, double);
  vtkPSLSettingGetMacro(MinNoiseValue, double);
  vtkPSLSettingSetMacro(MaxNoiseValue, double);
  vtkPSLSettingGetMacro(MaxNoiseValue, double);
  vtkPSLSettingSetMacro(NumberOfNoiseLevels, int);
  vtkPSLSettingGetMacro(NumberOfNoiseLevels, int);
  vtkPSLSettingSetMacro(ImpulseNoiseProbability, double);
  vtkPSLSettingGetMacro(ImpulseNoiseProbability, double);
  vtkPSLSettingSetMacro(ImpulseNoiseBackgroundValue, double);
  vtkPSLSettingGetMacro(ImpulseNoiseBackgroundValue, double);
  ///@}

  /// Contrast range applied in the last frame (lo, hi); (0, 1) when none.
  void GetLastContrastRange(double range[2]);

  ///@{
  /**
   * When on, every stage starts and ends with glFinish(), so that its recorded wall and process CPU
   * times are the stage's own work; for benchmarks. Default off (times are then only the time to
   * submit the work; time-based balancing turns the glFinish() on for its frames).
   */
  vtkSetMacro(MeasureStageTimes, bool);
  vtkGetMacro(MeasureStageTimes, bool);
  vtkBooleanMacro(MeasureStageTimes, bool);
  ///@}

  ///@{
  /**
   * Controller of the ranks that render together. Default: the global controller at construction
   * (nullptr or one process: single-rank rendering, no compositing, no MPI traffic).
   */
  void SetController(vtkMultiProcessController* controller);
  vtkGetObjectMacro(Controller, vtkMultiProcessController);
  ///@}

  ///@{
  /**
   * Sort-first stripes across the controller's ranks (see the class description). Default on.
   * Ignored with one rank and while a stripe is set by the testing interface (vtkPSLPassTesting).
   */
  vtkSetMacro(StripeCompositing, bool);
  vtkGetMacro(StripeCompositing, bool);
  vtkBooleanMacro(StripeCompositing, bool);
  ///@}

  ///@{
  /**
   * How stripe heights are chosen: STATIC_STRIPES, TIME_BASED or PIXEL_COUNTING. Default
   * PIXEL_COUNTING.
   */
  vtkPSLSettingClampMacro(LoadBalancing, int);
  vtkPSLSettingGetMacro(LoadBalancing, int);
  ///@}

  ///@{
  /**
   * Scale of the buffer-zone height: 1 is the exact reach of the streamlines, 0 switches the zones
   * off and shows the seams of the reference's Figure 2.2. Clamped to [0, 16]. Default 1.
   */
  vtkPSLSettingClampMacro(BufferZoneScale, double);
  vtkPSLSettingGetMacro(BufferZoneScale, double);
  ///@}

  ///@{
  /**
   * Smallest height of a non-empty stripe, in rows (when the image has enough rows for every rank),
   * clamped to [1, 4096]. Default 8.
   */
  vtkPSLSettingClampMacro(MinimumStripeHeight, int);
  vtkPSLSettingGetMacro(MinimumStripeHeight, int);
  ///@}

  ///@{
  /**
   * Pixel counting renders at 1/PixelCountFactor of the viewport per dimension. Default 8,
   * clamped to [1, 64]: the count's cost falls with the factor while the balance hardly depends
   * on it (the counted shares are corrected by each rank's measured work); much beyond 8 a
   * surface a few pixels wide drops out of the count (docs/error-report.md).
   */
  vtkPSLSettingClampMacro(PixelCountFactor, int);
  vtkPSLSettingGetMacro(PixelCountFactor, int);
  ///@}

  ///@{
  /**
   * Time-based balancing learns a per-row cost from the stripes' measured times
   * (psl::TimeBalancer); each frame's measurement is blended in with this weight. Default 0.75,
   * clamped to [0.05, 1]: it converges from static stripes faster than 0.5 and balances as well
   * afterwards; 1 (no memory) converges fastest but follows every frame's jitter
   * (docs/error-report.md).
   */
  vtkSetClampMacro(TimeBalanceDamping, double, psl::range::TimeBalanceDampingMin,
    psl::range::TimeBalanceDampingMax);
  vtkGetMacro(TimeBalanceDamping, double);
  ///@}

  ///@{
  /**
   * Compress stripes before they travel (forwarded to the compositer). Default on.
   */
  void SetCompressStripes(bool compress);
  bool GetCompressStripes();
  vtkBooleanMacro(CompressStripes, bool);
  /// The compositer that moves the stripes (for its traffic statistics).
  vtkPSLStripeCompositer* GetCompositer();
  ///@}

  ///@{
  /**
   * The last parallel frame: stripe boundaries (ranks + 1 values, row 0 at the bottom; empty after
   * a single-rank frame), the error reported on every rank (empty when none), and on the root
   * each rank's statistics: keys "cpu.<stage>" and "wall.<stage>" (seconds; stages count,
   * projection, colors, lic, shade, readback, encode; delegate, decode, composite and balance (the
   * balancer's model update) for the root), "work"
   * (the sum of those before the gather: what time-based balancing equalises), "own.begin",
   * "own.end", "proj.begin", "proj.end", "bytes" (received from that rank), "raw" (its stripe's
   * raw RGBA8 + depth size), "brick.bytes" (bricked: the projected-field pieces it sent; its
   * "cpu.brick" stage is their projection, encoding and compositing), "volume.texture.bytes",
   * "volume.host.bytes" (the vector field it holds) and "rss.peak.bytes". Unknown keys give 0.
   */
  void GetLastStripeBoundaries(vtkIntArray* out);
  const char* GetLastError();
  /**
   * The last frame's warnings about its input, one per line, on every rank (in parallel the
   * warnings of every rank, each line naming its rank): LIC props drawn without LIC because their
   * vectors are missing, cell data or not 3 components; every LIC surface empty. Printed once
   * (vtkWarningMacro) while they stay the same.
   */
  const char* GetLastWarning();
  int GetLastNumberOfRanks();
  double GetLastRankValue(int rank, const char* key);
  ///@}

  ///@{
  /**
   * Object-space bricking (parallel frames with a vector volume): each rank's VectorVolume is only
   * its brick of the field (a sub-extent of the whole, sharing one sample layer with each
   * neighbour brick; see psl_bricks.h). Each rank projects the part of the LIC surfaces inside its
   * brick over the rows the brick can reach, sends each stripe's piece (covered pixels,
   * compressed) to that stripe's owner, and the owner depth-composites the pieces into its
   * stripe's projected field before the LIC. Default off (every rank holds the whole field).
   *
   * The bricks of all ranks must tile one grid (same spacing, origins on one grid, every cell in
   * exactly one brick, neighbours sharing their face's sample layer: see psl::ValidateBricks);
   * otherwise every rank's frame fails with the same message naming the offending brick. A rank
   * may hold no brick, or several (AddVectorBrick()). The root's setting is used on every rank.
   */
  vtkPSLSettingSetMacro(BrickedVectorField, bool);
  vtkPSLSettingGetMacro(BrickedVectorField, bool);
  vtkBooleanMacro(BrickedVectorField, bool);
  ///@}

  ///@{
  /**
   * Distributed surfaces (ParaView's distributed data): each rank's LIC props hold only its own
   * piece of the surfaces. Each rank projects its pieces (with the whole VectorVolume, or the
   * point vectors) over the rows they reach and sends each stripe's part (covered pixels,
   * compressed) to the stripe's owner, which depth-composites the parts before the LIC, as for
   * bricks; pixel counting sums every rank's count of its own pieces. Seam-free across the data
   * partitions. BrickedVectorField is ignored in this mode. Default off (every rank holds the
   * whole surfaces, and projects them within its stripe only). The root's setting is used on
   * every rank.
   */
  vtkPSLSettingSetMacro(DistributedSurfaces, bool);
  vtkPSLSettingGetMacro(DistributedSurfaces, bool);
  vtkBooleanMacro(DistributedSurfaces, bool);
  ///@}

  ///@{
  /**
   * Masking, as the built-in's (psl_mask.h): a pixel whose vector magnitude is at most
   * MaskThreshold gets no LIC and is drawn in the lit surface colour blended with MaskColor by
   * MaskIntensity. The magnitude is that of the tangential vector's screen part (MaskOnSurface
   * on) or of the vector (off), in the data's units. A non-finite threshold is replaced by 0 at
   * render time with a warning; the colour and the intensity are clamped to [0, 1]. Defaults:
   * MaskOnSurface on, MaskThreshold 0, MaskColorRed 0.5, MaskColorGreen 0.5, MaskColorBlue 0.5,
   * MaskIntensity 0.
   */
  vtkPSLSettingSetMacro(MaskOnSurface, bool);
  vtkPSLSettingGetMacro(MaskOnSurface, bool);
  vtkBooleanMacro(MaskOnSurface, bool);
  vtkPSLSettingSetMacro(MaskThreshold, double);
  vtkPSLSettingGetMacro(MaskThreshold, double);
  vtkPSLSettingSetMacro(MaskColorRed, double);
  vtkPSLSettingGetMacro(MaskColorRed, double);
  vtkPSLSettingSetMacro(MaskColorGreen, double);
  vtkPSLSettingGetMacro(MaskColorGreen, double);
  vtkPSLSettingSetMacro(MaskColorBlue, double);
  vtkPSLSettingGetMacro(MaskColorBlue, double);
  void SetMaskColor(double r, double g, double b)
  {
    this->SetMaskColorRed(r);
    this->SetMaskColorGreen(g);
    this->SetMaskColorBlue(b);
  }
  vtkPSLSettingSetMacro(MaskIntensity, double);
  vtkPSLSettingGetMacro(MaskIntensity, double);
  ///@}

  ///@{
  /**
   * What the mask threshold is compared with: MASK_BY_VECTORS (0, the built-in's) the vector
   * magnitude (MaskOnSurface), or MASK_BY_ARRAY (1) the value of the point array MaskArrayName
   * (one component) of the LIC surfaces, masked where it is at most MaskThreshold. A surface
   * without that array (or with one of another size) is masked by its vectors, with a warning;
   * so are a rank's bricks (their projection does not carry the array). Defaults: Masking 0,
   * MaskArrayName empty.
   */
  vtkPSLSettingClampMacro(Masking, int);
  vtkPSLSettingGetMacro(Masking, int);
  vtkSetStdStringFromCharMacro(MaskArrayName);
  vtkGetCharFromStdStringMacro(MaskArrayName);
  ///@}

  ///@{
  /**
   * Interactive (LOD) renders, as the built-in's UseLICForLOD: when InteractiveRender is on (the
   * caller says this frame is an interactive one; ParaView's representation does) and
   * UseLICForLOD off, the LIC props are drawn as plain surfaces by the delegate (their mappers'
   * colours and lighting, no LIC stage runs) and the stage plan says so; UseLICForLOD on draws
   * the LIC in interactive frames too. Every rank must be told the same (ParaView decides LOD
   * renders for all ranks alike). Defaults: InteractiveRender off, UseLICForLOD off.
   */
  vtkSetMacro(InteractiveRender, bool);
  vtkGetMacro(InteractiveRender, bool);
  vtkBooleanMacro(InteractiveRender, bool);
  vtkSetMacro(UseLICForLOD, bool);
  vtkGetMacro(UseLICForLOD, bool);
  vtkBooleanMacro(UseLICForLOD, bool);
  ///@}

  enum InteractiveLICMode
  {
    INTERACTIVE_STILL = 0,      ///< the still frame's LIC
    INTERACTIVE_PLAIN = 1,      ///< plain surfaces (the built-in with UseLICForLOD off)
    INTERACTIVE_PROGRESSIVE = 2 ///< a cheaper LIC within InteractiveBudget
  };
  ///@{
  /**
   * What interactive frames (InteractiveRender on) draw: INTERACTIVE_STILL the still frame's
   * LIC; INTERACTIVE_PLAIN the plain surfaces, as the built-in with UseLICForLOD off;
   * INTERACTIVE_PROGRESSIVE a LIC that fits InteractiveBudget (a fraction of the last still
   * frame's time): fewer, longer steps (the streaks keep their length; in both passes of the
   * enhanced LIC), no anti-aliasing (psl_progressive.h: a cost model measured on the still frames,
   * corrected by each interactive frame's time; the stage plan gives the quality and why). The next
   * still frame is the full LIC again. UseLICForLOD on makes INTERACTIVE_PLAIN draw the still LIC
   * (the built-in's control). In parallel the root's choice holds for every rank. While
   * PROGRESSIVE, still frames time their stages (one glFinish a stage) for the model. Defaults:
   * INTERACTIVE_PLAIN, InteractiveBudget 0.3 (clamped to [0.05, 1]).
   */
  vtkSetClampMacro(
    InteractiveLIC, int, psl::range::InteractiveLICMin, psl::range::InteractiveLICMax);
  vtkGetMacro(InteractiveLIC, int);
  vtkSetClampMacro(
    InteractiveBudget, double, psl::range::InteractiveBudgetMin, psl::range::InteractiveBudgetMax);
  vtkGetMacro(InteractiveBudget, double);
  ///@}

  ///@{
  /**
   * Who draws the props that are not LIC props, in parallel frames. Off (the default): the root
   * draws them for the whole frame and the other ranks skip them (every rank holds the same
   * scene; the root's image is the result). On: every rank draws its own, for an image
   * compositor that merges the ranks' images by depth afterwards (ParaView's IceT), the LIC
   * surfaces then being in the root's image only.
   */
  vtkSetMacro(OtherPropsOnEveryRank, bool);
  vtkGetMacro(OtherPropsOnEveryRank, bool);
  vtkBooleanMacro(OtherPropsOnEveryRank, bool);
  ///@}

  ///@{
  /**
   * More bricks than ranks (bricked frames only): bricks this rank holds besides VectorVolume,
   * each a sub-extent of the same grid with the same vector array. Each is its own 3D texture;
   * the projection draws the surface inside each brick with that brick's texture, all into this
   * rank's one projected field. For fields whose piece per rank is larger than a 3D texture may
   * be, or data that arrives in more pieces than ranks. Ignored when BrickedVectorField is off.
   * Default: none.
   */
  void AddVectorBrick(vtkImageData* brick);
  void RemoveAllVectorBricks();
  ///@}

  ///@{
  /**
   * How a rank waits for the others before each collective of a parallel frame: 1 sleeps in short
   * naps between non-blocking checks (no busy waiting: right when ranks share cores, as with an
   * oversubscribed pvserver), 0 leaves the waiting to MPI (lowest latency when every rank has its
   * own cores), -1 (the default) chooses 1 when the host runs more ranks than it has cores
   * (Open MPI's OMPI_COMM_WORLD_LOCAL_SIZE or MPICH's MPI_LOCALNRANKS against the core count).
   */
  vtkSetClampMacro(
    SleepWhileWaiting, int, psl::range::SleepWhileWaitingMin, psl::range::SleepWhileWaitingMax);
  vtkGetMacro(SleepWhileWaiting, int);
  ///@}

  /**
   * Process CPU time of a stage in the last frame (see GetLastStageTime()).
   */
  double GetLastStageCPUTime(const char* stage);

  /**
   * The last frame: which stages ran or were skipped (and why), their times in seconds when
   * MeasureStageTimes is on, the number of covered pixels when intermediates were captured.
   */
  /**
   * The status of a stage in the last frame's plan: "ran", "skipped", "failed", "note" (an
   * entry that informs, as the stripe's rows or the balancing), or null when the plan has no
   * such stage ("projection", "lic", "shade", "colors", "contrast", "readback", "composite",
   * "bricking", "balance", "stripe", "fallback", "frame", ...; the names of GetLastStagePlan()'s
   * lines).
   */
  const char* GetLastStageStatus(const char* stage);
  const char* GetLastStagePlan();
  double GetLastStageTime(const char* stage);

protected:
  vtkParallelSurfaceLICPass();
  ~vtkParallelSurfaceLICPass() override;

  /// The settings every rank of a parallel frame shares, with their defaults (one list).
  psl::FrameSettings Settings;
  vtkMultiProcessController* Controller = nullptr;
  bool StripeCompositing = true;
  double TimeBalanceDamping = 0.75;
  int SleepWhileWaiting = -1;
  bool OtherPropsOnEveryRank = false;
  bool InteractiveRender = false;
  bool UseLICForLOD = false;
  int InteractiveLIC = INTERACTIVE_PLAIN;
  double InteractiveBudget = 0.3;
  std::string MaskArrayName;

  vtkRenderPass* DelegatePass = nullptr;
  vtkImageData* VectorVolume = nullptr;
  std::string VectorArrayName;
  std::string VolumeArrayName;
  bool MeasureStageTimes = false;

private:
  vtkParallelSurfaceLICPass(const vtkParallelSurfaceLICPass&) = delete;
  void operator=(const vtkParallelSurfaceLICPass&) = delete;

  // The three stages of a stripe: rows `own` are shaded, rows `proj` (own and its buffer zones)
  // projected; `mode`: where the projected field comes from; `toStripeTarget`: shade into the
  // stripe target (a non-root rank's stripe) instead of the framebuffer.
  bool RenderLICStages(vtkRenderer* ren, const psl::RowRange& own, const psl::RowRange& proj,
    psl::FieldMode mode, bool toStripeTarget, psl::StagePlan& plan, std::string& error);
  // Sort the frame's props: the LIC actors (FrameActors) and the rest for the delegate.
  void SplitProps(const vtkRenderState* s, std::vector<vtkProp*>& others, psl::StagePlan& plan);
  // frames with a translucent LIC prop: the LIC image and the skins (vtkPSLTranslucentSurfaces)
  void BeginTranslucentFrame(bool plain, psl::StagePlan& plan);
  void DrawSkins(vtkRenderer* ren, bool withLIC, psl::StagePlan& plan);
  // the delegate's translucent pass, inside depth peeling when the renderer asks for it
  vtkRenderPass* TranslucentPassOf(const vtkRenderState* s, vtkRenderPass* pass);
  // The one-rank frame (also a stripe set by SetStripe()).
  void RenderSerial(vtkRenderer* ren, vtkRenderState* delegateState, psl::StagePlan& plan);
  void ReportWarnings();
  // The settings every rank of a parallel frame shares (psl_frame_settings.h), and their copy back.
  psl::FrameSettings CurrentSettings() const;
  void ApplySettings(const psl::FrameSettings& settings);
  // The delegate's steps under the LIC surfaces (underLIC) or over them (translucent geometry,
  // volumes, overlays).
  void RenderDelegate(const vtkRenderState* s, bool underLIC);
  void RenderDelegateSteps(const vtkRenderState* s, bool underLIC);
  // The renderer's FXAA (a renderer with a pass skips its own), when its UseFXAA is on.
  void ApplyFXAA(vtkRenderer* ren);
  // A tile of a larger image (psl_tiles.h): plan the frame as the whole image's part and give the
  // LIC stages the camera before tiling (or say why each tile is shaded on its own).
  void BeginTiles(vtkRenderer* ren, psl::StagePlan& plan);
  // What the whole image's LIC of a tile depends on (empty when not tiled): equal keys of two
  // tiles of one screenshot let the second shade the first's LIC again.
  std::vector<double> WholeImageKey(vtkRenderer* ren);
  // Queue what the LIC does not draw of a LIC actor (lines, vertices, blocks lacking the vectors)
  // for the delegate, and warn about the blocks.
  void AddRemainder(vtkActor* actor, std::vector<vtkProp*>& others, psl::StagePlan& plan);
  // Masking by array: warn when a LIC actor's surface lacks a usable mask array.
  void CheckMaskArray(vtkActor* actor);
  void DrawPlainSurfaces(
    vtkRenderer* ren, const std::vector<std::pair<int, int>>& rows, psl::StagePlan& plan);
  void CallReduceHistogram(unsigned long long* counts, int n, psl::HaloRows* halo);
  bool SleepsWhileWaiting();
  // What this frame's interactive mode is (UseLICForLOD folded in).
  int EffectiveInteractiveLIC() const;
  // A progressive frame: this frame's settings made cheaper (the plan says how and why); the
  // end of a frame in PROGRESSIVE mode: the model measured, the still settings restored.
  void BeginProgressiveFrame(psl::StagePlan& plan);
  void EndProgressiveFrame(bool progressive, const psl::FrameSettings& still, double start);
  std::vector<vtkImageData*> LocalBricks();
  bool UsesVectorVolume();
  bool Measure() const;

  friend class vtkPSLParallelFrame;
  friend class vtkPSLPassTesting; // the tests' interface to the internals (built with the tests)
  class vtkInternals;
  std::unique_ptr<vtkInternals> Internals;
};

#undef vtkPSLSettingGetMacro
#undef vtkPSLSettingSetMacro
#undef vtkPSLSettingClampMacro

#endif
