// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkPSLLICStage
 * @brief   Second stage of surface LIC: line integral convolution of the projected field.
 *
 * Convolves screen-anchored noise (the whole viewport's, sampled at the stripe's row offset, so
 * stripes join without seams) along the projected vectors of the owned rows of a stripe, reading
 * the buffer zones around them. Before each convolution Pack() copies the vectors and the noise
 * texel for texel into one RGBA32F field, so that the LIC shader's one fetch at a streamline's new
 * position gives both its noise sample and its next step's vector (one fetch a step fewer, the
 * same bilinear weights). A quad at depth 1 tested GL_GREATER against the projection's
 * depth shades covered pixels only; uncovered ones keep -1. For the enhanced LIC, HighPass()
 * writes the high-pass filtered first result, which a second Convolve() (half the steps) takes
 * as its input. AntiAlias() smooths the last pass's result. Each step computes the rows its
 * successor reads (Request::Margins beyond the owned rows, within the projected rows), so a
 * stripe's pixels are the whole image's.
 */
#ifndef vtkPSLLICStage_h
#define vtkPSLLICStage_h

#include "PSLRenderPassesModule.h" // for export macro
#include "vtkNew.h"                // for vtkNew
#include "vtkObject.h"
#include "vtkWeakPointer.h" // for vtkWeakPointer

#include "psl_contrast.h" // for psl::ContrastBounds
#include "psl_field.h"    // for psl::LICCoverage
#include "psl_noise.h"    // for psl::NoiseParams
#include "psl_stripes.h"  // for psl::LICMargins

#include <functional> // for std::function
#include <iosfwd>     // for std::ostream
#include <memory>     // for std::unique_ptr

class vtkFloatArray;
class vtkOpenGLFramebufferObject;
class vtkOpenGLRenderWindow;
class vtkTextureObject;
class vtkWindow;
namespace psl {
class StagePlan;
namespace gl {
class QuadCache;
}
}

class PSLRENDERPASSES_EXPORT vtkPSLLICStage : public vtkObject
{
public:
  static vtkPSLLICStage* New();
  vtkTypeMacro(vtkPSLLICStage, vtkObject);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /// One convolution of a stripe.
  struct Request
  {
    vtkTextureObject* Vectors = nullptr; ///< the projected vectors (RG32F)
    int Width = 0, Height = 0;           ///< the viewport
    int RowBegin = 0, RowEnd = 0;        ///< the projected rows (the field's rows)
    int OwnBegin = 0, OwnEnd = 0;        ///< the owned rows, convolved
    int Integrator = 0;                  ///< 0 Euler, 1 RK2, 2 RK4
    int Kernel = 0;                      ///< 0 box, 1 Hann, 2 animated (psl::KernelWeight)
    double Phase = 0.0;                  ///< the animated kernel's phase (modulo 1)
    int Endpoint = 0;                    ///< debug output of the shader (0: the LIC)
    int Steps = 0;                       ///< steps each way
    double StepSize = 0.25;              ///< pixels per step
    psl::LICMargins Margins;             ///< rows each step computes beyond the owned rows
    int AntiAlias = 0;                   ///< anti-aliasing passes (psl::AntiAlias)
  };

  /**
   * Targets of width x capacity (the projection's capacity), sharing the projection's depth
   * texture. False if they could not be allocated.
   */
  bool Allocate(vtkOpenGLRenderWindow* context, int width, int capacity, vtkTextureObject* depth);

  /**
   * The noise of the whole width x height viewport: the white noise of `seed`, or with
   * `generated` that noise (psl::FillGeneratedNoise, R32F); true when it was (re)made.
   */
  bool UpdateNoise(int width, int height, unsigned int seed, const psl::NoiseParams* generated);

  /**
   * Convolve the noise (or, with `highPassInput`, the high-pass image) with `steps` steps each
   * way into the LIC target, on the owned rows and `margin` rows beyond them. False if the shader
   * did not compile.
   */
  bool Convolve(const Request& r, bool highPassInput, int steps, int margin);

  /// The high-pass filter of the LIC target (stretched by `stretch`: offset, scale) for the
  /// enhanced LIC's second pass, on the owned rows and `margin` rows beyond them. False if the
  /// shader did not compile.
  bool HighPass(const Request& r, const float stretch[2], int margin);

  /**
   * `passes` anti-aliasing passes over the LIC target (psl::AntiAlias), on the owned rows and
   * `margin` rows beyond them (the high-pass target is the scratch). False if the shader did not
   * compile.
   */
  bool AntiAlias(const Request& r, int passes, int margin);

  /// The halo rows received from the neighbour stripes (psl::HaloRows) into the LIC target, the
  /// first pass's values beyond the owned rows that the high-pass reads.
  void UploadHalo(const Request& r, const psl::HaloRows& halo);

  /// The contrast stretches of a LIC.
  struct ContrastRequest
  {
    bool Enhanced = false; ///< the enhanced LIC (two passes)
    bool StretchFirst =
      false; ///< its first pass stretched before the high-pass (psl_frame_settings.h)
    double Tail = psl::DefaultContrastTail; ///< saturated share at each end (psl::ContrastTail)
    bool StretchLIC = false; ///< the LIC stretched before the shading (psl::StretchesLIC)
    std::string EnhancedSkipWhy = "EnhancedLIC off"; ///< the stage plan's reason when not
    int Mode = 1; ///< 0 off, 1 LIC, 2 colour, 3 both (the pass's ContrastModes)
    double LowLIC = 0, HighLIC = 0, LowColor = 0, HighColor = 0; ///< the factors
    bool MeasureCoverage = false; ///< read the covered pixels per row even without a stretch
    /// Sums histogram counts over the ranks (a collective in parallel frames).
    /// The first call of a frame with a halo (Margins.Halo > 0) passes the owned rows' first
    /// pass and receives the halo rows (psl::HaloRows).
    std::function<void(unsigned long long* counts, int n, psl::HaloRows* halo)> Reduce;
    /// The shading's blend of the LIC and the colour (for the colour contrast's lightness).
    int ColorMode = 0;
    double Intensity = 0.8, Bias = 0.0;
    /// The RGBA8 surface colours of the owned rows, alpha below 128 where masked (read back from
    /// the projection stage when a stretch first needs them, at most once a frame).
    std::function<const unsigned char*()> Colors;
  };

  /// What Run() found.
  struct Result
  {
    psl::LICCoverage Coverage;     ///< covered pixels (box: the owned rows when not measured)
    bool CoverageMeasured = false; ///< Coverage.RowCounts holds the owned rows' counts
    psl::ContrastBounds LICStretch, ColorStretch;
    float LICCenter = 0.5f; ///< the stretched LIC's mean (ColorMode Lightness moves about it)
  };

  /**
   * The stage: the LIC (the enhanced LIC's two passes), then the global robust ranges of the
   * stretches (one reduction each, always in this order: enhanced LIC's first pass, LIC, colour),
   * each over the covered pixels that are not masked.
   * False if a shader did not compile. The stage plan's lines go to `plan`.
   */
  bool Run(const Request& r, const ContrastRequest& c, Result& out, psl::StagePlan& plan);

  /// The shaders' stretch (offset, scale) of contrast bounds (identity when not valid).
  static void StretchOf(const psl::ContrastBounds& b, float out[2]);

  /// Read the LIC values of the owned rows into `out`.
  void ReadOwnRows(const Request& r, vtkFloatArray* out);

  /// Read w x rows LIC values (all projected rows) into `out`.
  void ReadAll(int w, int rows, vtkFloatArray* out);

  /// The LIC target (R32F, -1 where uncovered).
  vtkTextureObject* GetLICTexture() { return this->LICTex; }

  /// Release the GPU resources; with `contextLost` without GL calls.
  void ReleaseGraphicsResources(vtkWindow* w, bool contextLost);

protected:
  vtkPSLLICStage();
  ~vtkPSLLICStage() override;

private:
  vtkPSLLICStage(const vtkPSLLICStage&) = delete;
  void operator=(const vtkPSLLICStage&) = delete;

  // the state of a quad over the owned rows and `margin` rows beyond them, covered pixels only
  void SetUpState(const Request& r, int margin);

  // the field's vectors and `noise` (at row offset `noiseRow`) packed into FieldTex, on all the
  // projected rows; false if the shader did not compile
  bool Pack(const Request& r, vtkTextureObject* noise, int noiseRow);

  vtkWeakPointer<vtkOpenGLRenderWindow> Context;
  vtkNew<vtkTextureObject> LICTex;      // R32F
  vtkNew<vtkTextureObject> HighPassTex; // R32F
  vtkNew<vtkTextureObject> NoiseTex;    // R8
  vtkNew<vtkTextureObject> FieldTex;    // RGBA32F: the vectors and the noise, packed (Pack())
  vtkNew<vtkOpenGLFramebufferObject> LICFBO;
  vtkNew<vtkOpenGLFramebufferObject> HighPassFBO;
  vtkNew<vtkOpenGLFramebufferObject> FieldFBO;
  std::unique_ptr<psl::gl::QuadCache> Quads;
  bool Allocated = false;
  int FieldRows = 0; // the field texture's rows (a power of two)
  int Size[2] = { 0, 0 };
  vtkTextureObject* Depth = nullptr;
  int NoiseSize[2] = { 0, 0 };
  unsigned int NoiseSeed = 0;
  bool NoiseGenerated = false;
  psl::NoiseParams NoiseMade; // the generated noise's parameters
};

#endif
