// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkPSLPassTesting
 * @brief   The testing interface of vtkParallelSurfaceLICPass: fault injection and the LIC
 *          stage's debug output. Built into the tests only (not in the plugin or the package).
 *
 * - InjectFailure(): make rank `rank` (-1: every rank) fail in a stage: "count", "projection",
 *   "lic", "shade", "readback", the root's "composite"; throw from the LIC stages ("exception");
 *   raise a real OpenGL error that the stages' error check must catch ("glerror"); or throw
 *   std::bad_alloc as a failed allocation would ("alloc"). An empty stage clears it. A failed
 *   frame completes on every rank with the error in GetLastFrame()->GetError(); the rows of the
 * failed ranks show the LIC surfaces drawn without LIC.
 * - SetLICOutput(): what the LIC stage writes into its target (GetCapturedLIC()): 0 (the default)
 *   the LIC; 1 or 2 the x or y displacement in pixels of each pixel's forward streamline after
 *   NumberOfSteps steps (or where it stopped), so that the GPU integrator's end points can be
 *   compared with an exact flow map. Local to this process.
 * - SetCaptureIntermediates(): keep the last frame's intermediates in host memory: the projected
 *   image-space vectors (2 components, GetCapturedVectors()), the projection depth
 *   (GetCapturedDepth()) and the raw LIC intensity before the contrast stretch (-1 on uncovered
 *   pixels, GetCapturedLIC()), of GetCapturedSize() pixels. Default off (no read-back).
 * - SetStripe(): a sort-first stripe set by hand, as a rank of a parallel frame renders it (the
 *   modelled frames of the benchmarks): the pass computes LIC for viewport rows
 *   [ownBegin, ownEnd) only and projects rows [projBegin, projEnd) (the stripe plus its buffer
 *   zones, see psl::ProjectedRows), so that a pixel gets the same projected vector as in a
 *   whole-viewport render. Rows count from the bottom of the viewport; only the owned rows are
 *   shaded into the framebuffer. ClearStripe(): the whole viewport again (the default).
 * - SetHistogramReduction(): a stand-in for the sum over the ranks of the contrast histograms
 *   (the enhanced LIC's first-pass stretch, the LIC and colour contrast), so that stripes
 *   rendered one after another in one process can be given the histograms a parallel frame's
 *   ranks would share. The function gets each reduction's counts in frame order and replaces
 *   them with the global counts. An empty function restores the default (the counts of this
 *   process, or the compositer's reduction inside a parallel frame).
 */
#ifndef vtkPSLPassTesting_h
#define vtkPSLPassTesting_h

#include <functional> // for std::function
#include <string>     // for std::string

class vtkFloatArray;
class vtkParallelSurfaceLICPass;

class vtkPSLPassTesting
{
public:
  static void InjectFailure(
    vtkParallelSurfaceLICPass* pass, const std::string& stage, int rank = -1);
  static void SetLICOutput(vtkParallelSurfaceLICPass* pass, int mode);

  ///@{
  /// The intermediates of the last frame (see the class description).
  static void SetCaptureIntermediates(vtkParallelSurfaceLICPass* pass, bool on);
  static vtkFloatArray* GetCapturedVectors(vtkParallelSurfaceLICPass* pass);
  static vtkFloatArray* GetCapturedDepth(vtkParallelSurfaceLICPass* pass);
  static vtkFloatArray* GetCapturedLIC(vtkParallelSurfaceLICPass* pass);
  static void GetCapturedSize(vtkParallelSurfaceLICPass* pass, int size[2]);
  ///@}

  ///@{
  /// A stripe set by hand (see the class description).
  static void SetStripe(
    vtkParallelSurfaceLICPass* pass, int ownBegin, int ownEnd, int projBegin, int projEnd);
  static void ClearStripe(vtkParallelSurfaceLICPass* pass);
  ///@}
  static void SetHistogramReduction(
    vtkParallelSurfaceLICPass* pass, std::function<void(unsigned long long* counts, int n)> reduce);
};

#endif
