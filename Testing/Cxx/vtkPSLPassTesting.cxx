// SPDX-License-Identifier: BSD-3-Clause
#include "vtkPSLPassTesting.h"

#include "vtkParallelSurfaceLICPass.h"
#include "vtkParallelSurfaceLICPassInternals.h"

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

//------------------------------------------------------------------------------
void vtkPSLPassTesting::SetCaptureIntermediates(vtkParallelSurfaceLICPass* pass, bool on)
{
  pass->CaptureIntermediates = on;
}
vtkFloatArray* vtkPSLPassTesting::GetCapturedVectors(vtkParallelSurfaceLICPass* pass)
{
  return pass->GetCapturedVectors();
}
vtkFloatArray* vtkPSLPassTesting::GetCapturedDepth(vtkParallelSurfaceLICPass* pass)
{
  return pass->GetCapturedDepth();
}
vtkFloatArray* vtkPSLPassTesting::GetCapturedLIC(vtkParallelSurfaceLICPass* pass)
{
  return pass->GetCapturedLIC();
}
void vtkPSLPassTesting::GetCapturedSize(vtkParallelSurfaceLICPass* pass, int size[2])
{
  pass->GetCapturedSize(size);
}

//------------------------------------------------------------------------------
void vtkPSLPassTesting::SetStripe(
  vtkParallelSurfaceLICPass* pass, int ownBegin, int ownEnd, int projBegin, int projEnd)
{
  pass->SetStripe(ownBegin, ownEnd, projBegin, projEnd);
}
void vtkPSLPassTesting::ClearStripe(vtkParallelSurfaceLICPass* pass)
{
  pass->ClearStripe();
}

//------------------------------------------------------------------------------
void vtkPSLPassTesting::SetHistogramReduction(
  vtkParallelSurfaceLICPass* pass, std::function<void(unsigned long long*, int)> reduce)
{
  pass->Internals->TestReduction = std::move(reduce);
}
