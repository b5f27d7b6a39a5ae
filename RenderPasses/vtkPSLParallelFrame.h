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
 * It holds no state of its own: a frame's state is the pass's (vtkParallelSurfaceLICPass::
 * vtkInternals); GL work goes through the pass's stages, MPI through the compositer.
 */
#ifndef vtkPSLParallelFrame_h
#define vtkPSLParallelFrame_h

#include <iosfwd> // for std::ostream
#include <string> // for std::string
#include <vector> // for std::vector

class vtkParallelSurfaceLICPass;
class vtkRenderState;
class vtkRenderer;
namespace psl {
class StagePlan;
struct RankReport;
struct RowRange;
}

class vtkPSLParallelFrame
{
public:
  explicit vtkPSLParallelFrame(vtkParallelSurfaceLICPass* pass);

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

  vtkParallelSurfaceLICPass* P;
};

#endif
