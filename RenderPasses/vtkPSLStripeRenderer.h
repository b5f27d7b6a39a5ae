// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkPSLStripeRenderer
 * @brief   Surface LIC of one stripe of the viewport: the projection, LIC and shading stages.
 *
 * Render() runs the three stages on the rows `own` of the viewport, projecting the rows `proj`
 * (own and its buffer zones), in order:
 *
 * 1. projection (vtkPSLProjectionStage): the screen-space vectors and depth of the LIC surfaces,
 *    and their colours drawn by their own mappers; or, for a sort-last exchange, this rank's part
 *    read back (FieldMode::ProjectOnly) or the composited field uploaded (FieldMode::FromField);
 * 2. LIC (vtkPSLLICStage): the convolution of the owned rows and the contrast stretches;
 * 3. shading (vtkPSLShadeStage): into the framebuffer, or into the stripe target of a non-root
 *    rank.
 *
 * Each stage adds its lines to the stage plan and its time to the stage clock. The renderer
 * owns the stages, the LIC surfaces' geometry and the pixel-count stage, so that they live and
 * are released together. It makes no MPI call: the contrast's reductions go through the
 * FrameInputs::Reduce hook.
 */
#ifndef vtkPSLStripeRenderer_h
#define vtkPSLStripeRenderer_h

#include "PSLRenderPassesModule.h" // for export macro
#include "vtkNew.h"                // for vtkNew
#include "vtkObject.h"
#include "vtkPSLProjectionStage.h" // for vtkPSLProjectionStage::Request
#include "vtkPSLShadeStage.h"      // for psl::ShadeRequest

#include "psl_clock.h"          // for psl::StageClock
#include "psl_field.h"          // for psl::ProjectedField
#include "psl_frame_settings.h" // for psl::FrameSettings
#include "psl_mask.h"           // for psl::MaskParams
#include "psl_noise.h"          // for psl::NoiseParams
#include "psl_tiles.h"          // for psl::TileFrame

#include <iosfwd> // for std::ostream
#include <string> // for std::string
#include <vector> // for std::vector

class vtkActor;
class vtkFloatArray;
class vtkImageData;
class vtkOpenGLRenderWindow;
class vtkPSLLICStage;
class vtkPSLPixelCountStage;
class vtkPSLShadeStage;
class vtkPSLSurfaceGeometry;
class vtkRenderer;
class vtkWindow;
namespace psl {
class StagePlan;
struct HaloRows;
struct RowRange;
struct ShadeRequest;
}

class PSLRENDERPASSES_EXPORT vtkPSLStripeRenderer : public vtkObject
{
public:
  static vtkPSLStripeRenderer* New();
  vtkTypeMacro(vtkPSLStripeRenderer, vtkObject);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /// What the stages read of a frame (the pass sets it before each frame).
  /// What the stages ask of the pass that owns them during a frame.
  class Hooks
  {
  public:
    virtual ~Hooks() = default;
    /// Fault injection: true (with the error) to fail the named stage.
    virtual bool Fail(const char* stage, std::string& error) = 0;
    /// Sums histogram counts over the ranks (a collective in parallel frames; the first of a
    /// frame also exchanges the enhanced LIC's halo, vtkPSLStripeCompositer::AllReduceHistogram).
    virtual void Reduce(unsigned long long* counts, int n, psl::HaloRows* halo) = 0;
    /// Sets up the renderer's lights for the mappers (the colour pass).
    virtual void Lights() = 0;
  };

  struct FrameInputs
  {
    vtkRenderer* Renderer = nullptr;
    vtkOpenGLRenderWindow* Context = nullptr;
    std::vector<vtkActor*> Actors; ///< the frame's LIC actors
    psl::FrameSettings Settings;
    std::string VectorArray;              ///< point vectors (the active ones when empty)
    std::string VolumeArray;              ///< the volumes' vectors (the active ones when empty)
    vtkImageData* VectorVolume = nullptr; ///< the vector volume, if any
    std::vector<vtkImageData*> Bricks;    ///< this rank's bricks (bricked vector field)
    bool VolumeMode = false;              ///< the vectors come from a volume
    bool Measure = false;                 ///< finish each stage's GL work before timing it
    bool MeasureCoverage = false;         ///< measure covered pixels per row (time based)
    bool Capture = false;                 ///< keep the intermediate results
    int DebugLICOutput = 0;               ///< the LIC shader's debug output
    /// What the stages ask of their owner during the frame (required).
    Hooks* Owner = nullptr;
    /// The enhanced LIC's first pass takes its halo rows from the neighbours (parallel frames).
    bool HaloExchange = false;
    /// The columns the projection is scissored to ([begin, end); end -1: the whole width).
    int ColumnBegin = 0, ColumnEnd = -1;
    /// A tile of a larger image: the stages render the whole image (psl_tiles.h).
    psl::TileFrame Tile;
  };
  FrameInputs& GetInputs() { return this->Inputs; }

  /**
   * The stages on a stripe (see the class description); `toStripeTarget`: shade into the stripe
   * target instead of the framebuffer. False with `error` set when a stage failed (or nothing
   * was drawn); warnings about the input go to `warnings` (one per line).
   */
  bool Render(const psl::RowRange& own, const psl::RowRange& proj, psl::FieldMode mode,
    bool toStripeTarget, psl::StagePlan& plan, std::string& error, std::string& warnings);

  ///@{
  /// The parts: the LIC surfaces' geometry, the stages.
  vtkPSLSurfaceGeometry* GetGeometry() { return this->Geometry; }
  vtkPSLShadeStage* GetShadeStage() { return this->Shade; }
  vtkPSLPixelCountStage* GetCountStage() { return this->Count; }
  vtkPSLProjectionStage* GetProjectionStage() { return this->Projection; }
  ///@}

  /**
   * The tiles of a screenshot after its first: shade the tile's part of the whole image's LIC
   * that the last frame computed (Render() on the whole image, into the framebuffer, without an
   * error) instead of computing it again. False, with nothing drawn, when there is none.
   */
  bool ReshadeTile(const psl::TileFrame& tile, psl::StagePlan& plan, std::string& error);

  /// The projected field a sort-last exchange reads and composites.
  psl::ProjectedField& GetField() { return this->Field; }
  /// The stage clock (the pass times its own steps on it too).
  psl::StageClock& GetClock() { return this->Clock; }
  /// Covered pixels per owned row of the last LIC (-1 where not measured).
  const std::vector<int>& GetRowCoverage() const { return this->RowCoverage; }
  /// The LIC stretch of the last frame (offset, offset + range).
  const double* GetContrastRange() const { return this->ContrastRange; }
  /// Props drawn by the last projection.
  int GetLastPropsDrawn() const { return this->PropsDrawn; }

  ///@{
  /// The intermediate results of the last frame with Capture on: vectors (2 components), depth,
  /// LIC, of GetCapturedSize() pixels.
  vtkFloatArray* GetCapturedVectors() { return this->CapturedVectors; }
  vtkFloatArray* GetCapturedDepth() { return this->CapturedDepth; }
  vtkFloatArray* GetCapturedLIC() { return this->CapturedLIC; }
  const int* GetCapturedSize() const { return this->CapturedSize; }
  ///@}

  /// Start/stop a timed stage (finishing the GL work first when measuring).
  void Tic();
  void Toc(const char* stage);

  /// Release the GPU resources; with `contextLost` without GL calls.
  void ReleaseGraphicsResources(vtkWindow* w, bool contextLost);

protected:
  vtkPSLStripeRenderer();
  ~vtkPSLStripeRenderer() override;

private:
  vtkPSLStripeRenderer(const vtkPSLStripeRenderer&) = delete;
  void operator=(const vtkPSLStripeRenderer&) = delete;

  bool AllocateTargets(int w, int rows, int h);
  // The frame's viewport: the renderer's, or for a tile of a larger image the whole image, its
  // origin moved so that the tile's pixels land on the renderer's.
  void FrameViewport(int& w, int& h, int& x0, int& y0) const;
  // The generated noise's parameters of the frame's settings for a w x h viewport, sanitised
  // (a line in `warnings` for each value changed, when GenerateNoiseTexture is on).
  psl::NoiseParams NoiseOf(int w, int h, std::string& warnings) const;
  // The masking of the frame's settings, sanitised (a line in `warnings` for each value changed).
  psl::MaskParams MaskOf(std::string& warnings) const;
  // The warning that a bricked field cannot be masked by the mask array (Masking 1).
  void MaskArrayWarnings(std::string& warnings);
  /// The colours' draw (`skip`: cleared, a rank's bricks; `keepMask`: over a composited field's
  /// mask flags) with its timing and its line of the plan (`twoDraws`: why the colours are not
  /// drawn with the vectors, for the plan).
  void ColorStage(const vtkPSLProjectionStage::Request& r, bool skip, bool keepMask,
    psl::StagePlan& plan, const std::string& twoDraws = std::string());
  bool ProjectionStage(
    const psl::RowRange& rows, psl::FieldMode mode, psl::StagePlan& plan, std::string& error);
  bool LICStage(int w, int h, const psl::RowRange& own, const psl::RowRange& proj,
    psl::ShadeRequest& shade, psl::StagePlan& plan, std::string& warnings);
  bool ShadeStage(const psl::ShadeRequest& r, psl::StagePlan& plan, std::string& error);
  bool Failed(const char* stage, std::string& error);

  FrameInputs Inputs;
  vtkNew<vtkPSLSurfaceGeometry> Geometry;
  vtkNew<vtkPSLProjectionStage> Projection;
  vtkNew<vtkPSLLICStage> LIC;
  vtkNew<vtkPSLShadeStage> Shade;
  vtkNew<vtkPSLPixelCountStage> Count;
  psl::ProjectedField Field;
  psl::StageClock Clock;
  std::vector<int> RowCoverage;
  std::vector<unsigned char> OwnColors; // the owned rows' surface colours, for the stretches
  double ContrastRange[2] = { 0, 1 };
  psl::ShadeRequest LastShade; // the last frame's shading of the whole viewport (ReshadeTile)
  bool HaveLastShade = false;
  int PropsDrawn = 0;
  vtkNew<vtkFloatArray> CapturedVectors;
  vtkNew<vtkFloatArray> CapturedDepth;
  vtkNew<vtkFloatArray> CapturedLIC;
  int CapturedSize[2] = { 0, 0 };
};

#endif
