// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkPSLParallelFrame
 * @brief   One parallel frame of a vtkParallelSurfaceLICPass (private to the module).
 *
 * Render() is the sort-first frame on every rank, one method per step, in the order of the
 * compositer's collectives (vtkPSLStripeCompositer: every rank calls each of them, whatever
 * failed locally):
 *
 * 1. BeginParallelFrame(): the root's camera, viewport and settings;
 * 2. AgreeOnTranslucentFrame(), PlanParallelStripes(): whether the frame draws the LIC surfaces
 *    by their skins on every rank; the stripes (pixel counting: the count stage's covered rows);
 * 3. the other props: by the root (or every rank, an image compositor merging them);
 * 4. ExchangeBrickPieces(): sort-last, for bricked vector fields and distributed surfaces;
 * 5. RenderStripe(): the three stages on this rank's stripe (the contrast reductions);
 * 6. ReadBackStripe(), MakeReport(): the stripe and the report to the root;
 * 7. CompositeStripes() (root): the other ranks' stripes drawn, the reports read;
 * 8. ShareImage(): with a translucent LIC surface, the root's LIC image to every rank (the
 *    root shaded and composited into it in 5 and 7);
 * 9. FinishParallelFrame(): the frame's status on every rank, the fallback where it failed,
 *    the LIC surfaces' skins (translucent frames), the translucent geometry and overlays.
 *
 * It holds no state of its own: a frame's state is the pass's (vtkPSLPassState); the steps that
 * draw are the pass's (vtkPSLFrameSteps); MPI goes through the compositer.
 */
#ifndef vtkPSLParallelFrame_h
#define vtkPSLParallelFrame_h

#include <iosfwd> // for std::ostream
#include <string> // for std::string
#include <vector> // for std::vector

#include <utility> // for std::pair

class vtkImageData;
class vtkObject;
class vtkPSLPassState;
class vtkRenderState;
class vtkRenderer;
namespace psl {
class StagePlan;
struct RankReport;
struct RowRange;
enum class FieldMode;
}

/// What a parallel frame asks of its pass: the steps that draw, and what the pass's inputs are.
class vtkPSLFrameSteps
{
public:
  virtual ~vtkPSLFrameSteps() = default;
  /// The three stages on rows `own` (projected over `proj`); false with `error` on a failure.
  virtual bool RenderLICStages(vtkRenderer* ren, const psl::RowRange& own,
    const psl::RowRange& proj, psl::FieldMode mode, bool toStripeTarget, psl::StagePlan& plan,
    std::string& error) = 0;
  /// The delegate's steps under the LIC surfaces (underLIC) or over them.
  virtual void RenderDelegate(const vtkRenderState* s, bool underLIC) = 0;
  /// The LIC surfaces' skins of a translucent frame, with or without the LIC.
  virtual void DrawSkins(vtkRenderer* ren, bool withLIC, psl::StagePlan& plan) = 0;
  /// The LIC surfaces without LIC on the given row ranges (a failed rank's stripe).
  virtual void DrawPlainSurfaces(
    vtkRenderer* ren, const std::vector<std::pair<int, int>>& rows, psl::StagePlan& plan) = 0;
  /// Whether the vectors come from a vector volume, this rank's bricks, and the inputs' names.
  virtual bool UsesVectorVolume() = 0;
  virtual std::vector<vtkImageData*> LocalBricks() = 0;
  virtual vtkImageData* GetVectorVolume() = 0;
  virtual const std::string& GetVectorArrayName() = 0;
  /// Whether a rank naps between checks while it waits for the others.
  virtual bool SleepsWhileWaiting() = 0;
  /// The pass, for the frame's messages (vtkErrorWithObjectMacro).
  virtual vtkObject* Self() = 0;
};

class vtkPSLParallelFrame
{
public:
  vtkPSLParallelFrame(vtkPSLFrameSteps& steps, vtkPSLPassState& state);

  /// The frame: `s` the renderer's state, `delegateState` the props the delegate draws.
  void Render(const vtkRenderState* s, vtkRenderState* delegateState, psl::StagePlan& plan);

private:
  void BeginParallelFrame(
    vtkRenderer* ren, int& width, int& height, std::string& error, psl::StagePlan& plan);
  void PlanParallelStripes(
    vtkRenderer* ren, int width, int height, std::string& error, psl::StagePlan& plan);
  // Project this rank's part of the field (rows `reach`) for the exchange; false when nothing was.
  bool ProjectPart(vtkRenderer* ren, const psl::RowRange& reach, std::string& error);
  bool ExchangeBrickPieces(
    vtkRenderer* ren, int width, int height, std::string& error, psl::StagePlan& plan);
  int ExpectedReductions() const;
  bool RenderStripe(vtkRenderer* ren, const psl::RowRange& own, const psl::RowRange& proj,
    bool bricked, std::string& error, psl::StagePlan& plan);
  bool ReadBackStripe(int width, const psl::RowRange& own, const psl::RowRange& proj, bool ran,
    std::string& error, psl::StagePlan& plan);
  psl::RankReport MakeReport(const psl::RowRange& own, const psl::RowRange& proj, bool ran,
    bool bricked, const std::string& error, bool errorEverywhere);
  // Root: draw the other ranks' stripes; a failure in `error`.
  void CompositeStripes(
    vtkRenderer* ren, int width, int height, std::string& error, psl::StagePlan& plan);
  // Collective: whether the frame is a translucent one (vtkPSLTranslucentSurfaces), agreed.
  void AgreeOnTranslucentFrame(const vtkRenderState* delegateState, psl::StagePlan& plan);
  // Collective in a translucent frame: the root's LIC image to every rank.
  void ShareImage(psl::StagePlan& plan);
  void FinishParallelFrame(vtkRenderer* ren, vtkRenderState* delegateState,
    const std::string& status, const std::string& warnings, const std::vector<int>& failedRows,
    psl::StagePlan& plan);

  vtkPSLFrameSteps& P;
  vtkPSLPassState& I;
};

#endif
