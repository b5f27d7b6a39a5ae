// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkPSLPassTesting
 * @brief   The testing interface of vtkParallelSurfaceLICPass: fault injection and the LIC
 *          stage's debug output (not part of the pass's API).
 *
 * - InjectFailure(): make rank `rank` (-1: every rank) fail in a stage: "count", "projection",
 *   "lic", "shade", "readback", the root's "composite"; throw from the LIC stages ("exception");
 *   raise a real OpenGL error that the stages' error check must catch ("glerror"); or throw
 *   std::bad_alloc as a failed allocation would ("alloc"). An empty stage clears it. A failed
 *   frame completes on every rank with the error in GetLastError(); the rows of the failed ranks
 *   show the LIC surfaces drawn without LIC.
 * - SetLICOutput(): what the LIC stage writes into its target (GetCapturedLIC()): 0 (the default)
 *   the LIC; 1 or 2 the x or y displacement in pixels of each pixel's forward streamline after
 *   NumberOfSteps steps (or where it stopped), so that the GPU integrator's end points can be
 *   compared with an exact flow map. Local to this process.
 */
#ifndef vtkPSLPassTesting_h
#define vtkPSLPassTesting_h

#include "PSLRenderPassesModule.h" // for export macro

#include <string> // for std::string

class vtkParallelSurfaceLICPass;

class PSLRENDERPASSES_EXPORT vtkPSLPassTesting
{
public:
  static void InjectFailure(
    vtkParallelSurfaceLICPass* pass, const std::string& stage, int rank = -1);
  static void SetLICOutput(vtkParallelSurfaceLICPass* pass, int mode);
};

#endif
