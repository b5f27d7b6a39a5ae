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
 * The LIC settings have the names, values and defaults of VTK's vtkSurfaceLICInterface where it
 * has the same setting; docs/pass-api.md details each one. On several MPI ranks the frame is
 * shared as GetParallelSettings() says (sort-first stripes with buffer zones,
 * vtkPSLParallelSettings). All ranks must call Render() for the same frames; every rank reaches
 * every collective on every path, and a failed or empty rank's rows show the LIC surfaces without
 * LIC. GetLastFrame() says what the last frame did: its stage plan, times, error and warnings
 * (vtkPSLFrameReport).
 *
 * Bad vectors (NaN, Inf, zero) never produce NaN pixels; a LIC prop without usable vectors is
 * reported once and drawn without LIC. LIC props must use a vtkPolyDataMapper; a vector volume
 * must be axis aligned. The stages and their reasons: docs/design.md and docs/architecture.md.
 */
#ifndef vtkParallelSurfaceLICPass_h
#define vtkParallelSurfaceLICPass_h

#include "PSLRenderPassesModule.h" // for export macro
#include "vtkRenderPass.h"

#include <memory>  // for std::unique_ptr
#include <string>  // for std::string
#include <utility> // for std::pair
#include <vector>  // for std::vector

namespace psl {
class StagePlan;
struct FrameSettings;
struct HaloRows;
struct RowRange;
enum class FieldMode;
}
class vtkActor;
class vtkImageData;
class vtkPSLFrameReport;
class vtkPSLParallelSettings;
class vtkProp;
class vtkPropCollection;
class vtkRenderState;
class vtkRenderer;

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

  /// Contrast enhancement modes: vtkSurfaceLICInterface's names and values (ParaView's too).
  enum ContrastModes
  {
    ENHANCE_CONTRAST_OFF = 0,   ///< no stretch
    ENHANCE_CONTRAST_LIC = 1,   ///< stretch the LIC intensities (before the colour blend)
    ENHANCE_CONTRAST_COLOR = 3, ///< stretch the HSL lightness of the final colour
    ENHANCE_CONTRAST_BOTH = 4   ///< both
  };

  enum ColorModeType
  {
    BLEND = 0,    ///< mix(surface colour, LIC grey, LICIntensity)
    MULTIPLY = 1, ///< surface colour * clamp(LIC + MapModeBias, 0, 1)
    LIGHTNESS = 2 ///< the LIC moves the colour's CIELAB lightness by LICIntensity; hue, chroma kept
  };

  enum InteractiveLICMode
  {
    INTERACTIVE_STILL = 0,      ///< the still frame's LIC
    INTERACTIVE_PLAIN = 1,      ///< plain surfaces (the built-in with UseLICForLOD off)
    INTERACTIVE_PROGRESSIVE = 2 ///< a cheaper LIC within InteractiveBudget
  };

  void Render(const vtkRenderState* s) override;
  void ReleaseGraphicsResources(vtkWindow* w) override;
  vtkMTimeType GetMTime() override;

  ///@{
  /// Props drawn with surface LIC (empty by default); the others go to the delegate pass.
  void AddLICProp(vtkProp* prop);
  void RemoveLICProp(vtkProp* prop);
  void RemoveAllLICProps();
  vtkPropCollection* GetLICProps();
  ///@}

  ///@{
  /// The pass that renders everything except the LIC props (and clears the framebuffer).
  /// Default: a vtkRenderStepsPass, created on first use.
  void SetDelegatePass(vtkRenderPass* pass);
  vtkGetObjectMacro(DelegatePass, vtkRenderPass);
  ///@}

  ///@{
  /// The 3-component point vector array of the LIC surfaces; empty (the default) means the
  /// active point vectors. Ignored when a vector volume is set.
  vtkSetStdStringFromCharMacro(VectorArrayName);
  vtkGetCharFromStdStringMacro(VectorArrayName);
  ///@}

  ///@{
  /// A 3D vector volume sampled at each fragment's world position instead of the point vectors
  /// (nullptr, the default); its array is VolumeArrayName (empty: the active point vectors).
  void SetVectorVolume(vtkImageData* volume);
  vtkGetObjectMacro(VectorVolume, vtkImageData);
  vtkSetStdStringFromCharMacro(VolumeArrayName);
  vtkGetCharFromStdStringMacro(VolumeArrayName);
  ///@}

  ///@{
  /**
   * The streamlines: NumberOfSteps in each direction (clamped to [0, 1000], default 40) of
   * StepSize pixels (default 0.25; a value that is not positive and finite is replaced by it, with
   * a warning) with the Integrator (IntegratorType, default RK2), on vectors normalised to unit
   * length (NormalizeVectors, default on) or clamped to MaxVectorMagnitude (default 1e4).
   */
  virtual void SetNumberOfSteps(int steps);
  virtual int GetNumberOfSteps();
  virtual void SetStepSize(double pixels);
  virtual double GetStepSize();
  virtual void SetIntegrator(int integrator);
  virtual int GetIntegrator();
  virtual void SetNormalizeVectors(bool normalize);
  virtual bool GetNormalizeVectors();
  vtkBooleanMacro(NormalizeVectors, bool);
  virtual void SetMaxVectorMagnitude(double magnitude);
  virtual double GetMaxVectorMagnitude();
  ///@}

  ///@{
  /**
   * The convolution kernel (KernelType, default BOX) and the ANIMATED kernel's phase, taken
   * modulo 1 (default 0): stepping it from 0 to 1 moves the streaks' texture along the flow by
   * one seamless cycle. ORIENTED integrates forward only and skips the enhanced second pass.
   */
  virtual void SetKernel(int kernel);
  virtual int GetKernel();
  virtual void SetAnimationPhase(double phase);
  virtual double GetAnimationPhase();
  ///@}

  ///@{
  /**
   * The enhanced LIC, as the built-in's: a second pass of half the steps over the high-pass
   * filtered first pass, for crisper streaks (default on). RobustContrast (ours, default off)
   * stretches the first pass always and every stretch over the 0.5%..99.5% range: a crisper,
   * harsher look.
   */
  virtual void SetEnhancedLIC(bool enhanced);
  virtual bool GetEnhancedLIC();
  vtkBooleanMacro(EnhancedLIC, bool);
  virtual void SetRobustContrast(bool robust);
  virtual bool GetRobustContrast();
  vtkBooleanMacro(RobustContrast, bool);
  ///@}

  ///@{
  /**
   * Contrast enhancement (ContrastModes, default ENHANCE_CONTRAST_OFF), from the least to the
   * greatest value of every rank's covered pixels (an exact histogram summed over the ranks),
   * trimmed by the Low/High factors as the built-in's: lo + Low (hi - lo) .. hi - High (hi - lo).
   * The factors are clamped to [0, 1], default 0.
   */
  virtual void SetEnhanceContrast(int mode);
  virtual int GetEnhanceContrast();
  virtual void SetLowLICContrastEnhancementFactor(double factor);
  virtual double GetLowLICContrastEnhancementFactor();
  virtual void SetHighLICContrastEnhancementFactor(double factor);
  virtual double GetHighLICContrastEnhancementFactor();
  virtual void SetLowColorContrastEnhancementFactor(double factor);
  virtual double GetLowColorContrastEnhancementFactor();
  virtual void SetHighColorContrastEnhancementFactor(double factor);
  virtual double GetHighColorContrastEnhancementFactor();
  ///@}

  ///@{
  /**
   * Shading (ColorModeType, default BLEND): BLEND mixes the lit surface colour with the LIC by
   * LICIntensity (clamped to [0, 1], default 0.8); MULTIPLY scales the colour by the LIC plus
   * MapModeBias (clamped to [-1, 1], default 0); LIGHTNESS moves only the CIELAB lightness by
   * LICIntensity, keeping the colour map's hue and chroma.
   */
  virtual void SetColorMode(int mode);
  virtual int GetColorMode();
  virtual void SetLICIntensity(double intensity);
  virtual double GetLICIntensity();
  virtual void SetMapModeBias(double bias);
  virtual double GetMapModeBias();
  ///@}

  ///@{
  /// Anti-aliasing passes over the LIC, as the built-in's (at most 16, with a warning; default 0).
  virtual void SetAntiAlias(int passes);
  virtual int GetAntiAlias();
  ///@}

  ///@{
  /**
   * The noise, per global pixel (the same on every rank and stripe): off, screen-anchored white
   * noise seeded by NoiseGeneratorSeed (default 1); GenerateNoiseTexture on (default off), the
   * built-in's generated noise and its controls, with its defaults (NoiseType 1 Gaussian,
   * NoiseTextureSize 128, NoiseGrainSize 2, Min/MaxNoiseValue 0 / 0.8, NumberOfNoiseLevels 1024,
   * ImpulseNoiseProbability 1, ImpulseNoiseBackgroundValue 0), out-of-range values clamped at
   * render time with a warning.
   */
  virtual void SetNoiseGeneratorSeed(int seed);
  virtual int GetNoiseGeneratorSeed();
  virtual void SetGenerateNoiseTexture(bool generate);
  virtual bool GetGenerateNoiseTexture();
  vtkBooleanMacro(GenerateNoiseTexture, bool);
  virtual void SetNoiseType(int type);
  virtual int GetNoiseType();
  virtual void SetNoiseTextureSize(int size);
  virtual int GetNoiseTextureSize();
  virtual void SetNoiseGrainSize(int size);
  virtual int GetNoiseGrainSize();
  virtual void SetMinNoiseValue(double value);
  virtual double GetMinNoiseValue();
  virtual void SetMaxNoiseValue(double value);
  virtual double GetMaxNoiseValue();
  virtual void SetNumberOfNoiseLevels(int levels);
  virtual int GetNumberOfNoiseLevels();
  virtual void SetImpulseNoiseProbability(double probability);
  virtual double GetImpulseNoiseProbability();
  virtual void SetImpulseNoiseBackgroundValue(double value);
  virtual double GetImpulseNoiseBackgroundValue();
  ///@}

  ///@{
  /**
   * Masking, as the built-in's: a pixel whose vector magnitude (MaskOnSurface on, the default:
   * its screen part) is at most MaskThreshold (default 0) gets no LIC and is drawn in the lit
   * colour blended with MaskColor (default grey 0.5) by MaskIntensity (default 0). Masking 1
   * compares the point array MaskArrayName instead of the magnitude (default 0: the vectors).
   */
  virtual void SetMaskOnSurface(bool onSurface);
  virtual bool GetMaskOnSurface();
  vtkBooleanMacro(MaskOnSurface, bool);
  virtual void SetMaskThreshold(double threshold);
  virtual double GetMaskThreshold();
  virtual void SetMaskColorRed(double red);
  virtual double GetMaskColorRed();
  virtual void SetMaskColorGreen(double green);
  virtual double GetMaskColorGreen();
  virtual void SetMaskColorBlue(double blue);
  virtual double GetMaskColorBlue();
  void SetMaskColor(double r, double g, double b);
  virtual void SetMaskIntensity(double intensity);
  virtual double GetMaskIntensity();
  virtual void SetMasking(int masking);
  virtual int GetMasking();
  vtkSetStdStringFromCharMacro(MaskArrayName);
  vtkGetCharFromStdStringMacro(MaskArrayName);
  ///@}

  ///@{
  /**
   * Interactive (LOD) frames: the caller says a frame is one (InteractiveRender, as ParaView's
   * representation does, alike on every rank); InteractiveLIC (InteractiveLICMode, default
   * INTERACTIVE_PLAIN) says what they draw; UseLICForLOD on (the built-in's control, default off)
   * turns PLAIN into the still LIC; PROGRESSIVE fits InteractiveBudget (a fraction of the last
   * still frame's time, clamped to [0.05, 1], default 0.3).
   */
  vtkSetMacro(InteractiveRender, bool);
  vtkGetMacro(InteractiveRender, bool);
  vtkBooleanMacro(InteractiveRender, bool);
  vtkSetMacro(UseLICForLOD, bool);
  vtkGetMacro(UseLICForLOD, bool);
  vtkBooleanMacro(UseLICForLOD, bool);
  virtual void SetInteractiveLIC(int mode);
  vtkGetMacro(InteractiveLIC, int);
  virtual void SetInteractiveBudget(double budget);
  vtkGetMacro(InteractiveBudget, double);
  ///@}

  /// How the frame is shared among MPI ranks (the controller, the stripes, the balancing).
  vtkPSLParallelSettings* GetParallelSettings();

  ///@{
  /// When on, every stage ends with glFinish() so that its recorded times are its own work
  /// (benchmarks; default off).
  vtkSetMacro(MeasureStageTimes, bool);
  vtkGetMacro(MeasureStageTimes, bool);
  vtkBooleanMacro(MeasureStageTimes, bool);
  ///@}

  /// What the last frame did: its stage plan, stage times, error, warnings and statistics.
  vtkPSLFrameReport* GetLastFrame();

protected:
  vtkParallelSurfaceLICPass();
  ~vtkParallelSurfaceLICPass() override;

  // (their defaults: the settings table, docs/pass-api.md)
  bool InteractiveRender;
  bool UseLICForLOD;
  int InteractiveLIC;
  double InteractiveBudget;
  bool MeasureStageTimes;
  vtkRenderPass* DelegatePass = nullptr;
  vtkImageData* VectorVolume = nullptr;
  std::string VectorArrayName;
  std::string VolumeArrayName;
  std::string MaskArrayName;

private:
  vtkParallelSurfaceLICPass(const vtkParallelSurfaceLICPass&) = delete;
  void operator=(const vtkParallelSurfaceLICPass&) = delete;

  // The frame's steps (vtkParallelSurfaceLICPass.cxx; the parallel frame: vtkPSLParallelFrame).
  bool RenderLICStages(vtkRenderer* ren, const psl::RowRange& own, const psl::RowRange& proj,
    psl::FieldMode mode, bool toStripeTarget, psl::StagePlan& plan, std::string& error);
  void SplitProps(const vtkRenderState* s, std::vector<vtkProp*>& others, psl::StagePlan& plan);
  void BeginTranslucentFrame(bool plain, psl::StagePlan& plan);
  void DrawSkins(vtkRenderer* ren, bool withLIC, psl::StagePlan& plan);
  vtkRenderPass* TranslucentPassOf(const vtkRenderState* s, vtkRenderPass* pass);
  void RenderSerial(vtkRenderer* ren, vtkRenderState* delegateState, psl::StagePlan& plan);
  void ReportWarnings();
  void ReportFrame();
  psl::FrameSettings CurrentSettings() const;
  void ApplySettings(const psl::FrameSettings& settings);
  void RenderDelegate(const vtkRenderState* s, bool underLIC);
  void RenderDelegateSteps(const vtkRenderState* s, bool underLIC);
  void ApplyFXAA(vtkRenderer* ren);
  void BeginTiles(vtkRenderer* ren, psl::StagePlan& plan);
  std::vector<double> WholeImageKey(vtkRenderer* ren);
  void AddRemainder(vtkActor* actor, std::vector<vtkProp*>& others, psl::StagePlan& plan);
  void CheckMaskArray(vtkActor* actor);
  void DrawPlainSurfaces(
    vtkRenderer* ren, const std::vector<std::pair<int, int>>& rows, psl::StagePlan& plan);
  void CallReduceHistogram(unsigned long long* counts, int n, psl::HaloRows* halo);
  bool SleepsWhileWaiting();
  int EffectiveInteractiveLIC() const;
  void BeginProgressiveFrame(psl::StagePlan& plan);
  void EndProgressiveFrame(bool progressive, const psl::FrameSettings& still, double start);
  std::vector<vtkImageData*> LocalBricks();
  bool UsesVectorVolume();
  bool Measure() const;

  friend class vtkPSLPassTesting; // the tests' interface to the internals (built with the tests)
  class vtkInternals;
  std::unique_ptr<vtkInternals> Internals;
  class vtkFrameSteps; // what the parallel frame and the stages ask of the pass
  std::unique_ptr<vtkFrameSteps> Steps;
};

#endif
