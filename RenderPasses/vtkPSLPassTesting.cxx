// SPDX-License-Identifier: BSD-3-Clause
#include "vtkPSLPassTesting.h"

#include "vtkParallelSurfaceLICPass.h"

#include <algorithm>

//------------------------------------------------------------------------------
void vtkPSLPassTesting::InjectFailure(
  vtkParallelSurfaceLICPass* pass, const std::string& stage, int rank)
{
  pass->DebugFailStage = stage;
  pass->DebugFailRank = rank;
}

//------------------------------------------------------------------------------
void vtkPSLPassTesting::SetLICOutput(vtkParallelSurfaceLICPass* pass, int mode)
{
  pass->DebugLICOutput = std::min(2, std::max(0, mode));
}
