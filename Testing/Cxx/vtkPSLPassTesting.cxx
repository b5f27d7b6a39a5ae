// SPDX-License-Identifier: BSD-3-Clause
#include "vtkPSLPassTesting.h"

#include "vtkPSLParallelSettings.h"
#include "vtkParallelSurfaceLICPass.h"
#include "vtkParallelSurfaceLICPassInternals.h"

#include "vtkMultiProcessController.h"
#include "vtkPSLStripeRenderer.h"
#include "vtk_glew.h"

#include <algorithm>
#include <new>

//------------------------------------------------------------------------------
void vtkPSLPassTesting::InjectFailure(
  vtkParallelSurfaceLICPass* pass, const std::string& stage, int rank)
{
  if (stage.empty())
  {
    pass->Internals->Fault = nullptr;
    return;
  }
  vtkMultiProcessController* controller = pass->GetParallelSettings()->GetController();
  pass->Internals->Fault = [stage, rank, controller](const char* at, std::string& error) {
    const int self = controller ? controller->GetLocalProcessId() : 0;
    if (stage != at || (rank >= 0 && rank != self))
    {
      return false;
    }
    if (stage == "glerror")
    {
      glEnable(0x7FFF); // a real OpenGL error (GL_INVALID_ENUM) the stage's error check must catch
      return false;
    }
    if (stage == "alloc")
    {
      throw std::bad_alloc(); // what a failed allocation of a working buffer throws
    }
    error = "injected failure in stage '" + stage + "'";
    return true;
  };
}

//------------------------------------------------------------------------------
void vtkPSLPassTesting::SetLICOutput(vtkParallelSurfaceLICPass* pass, int mode)
{
  pass->Internals->LICOutput = std::min(2, std::max(0, mode));
}

//------------------------------------------------------------------------------
void vtkPSLPassTesting::SetCaptureIntermediates(vtkParallelSurfaceLICPass* pass, bool on)
{
  pass->Internals->Capture = on;
}
vtkFloatArray* vtkPSLPassTesting::GetCapturedVectors(vtkParallelSurfaceLICPass* pass)
{
  return pass->Internals->Stripe->GetCapturedVectors();
}
vtkFloatArray* vtkPSLPassTesting::GetCapturedDepth(vtkParallelSurfaceLICPass* pass)
{
  return pass->Internals->Stripe->GetCapturedDepth();
}
vtkFloatArray* vtkPSLPassTesting::GetCapturedLIC(vtkParallelSurfaceLICPass* pass)
{
  return pass->Internals->Stripe->GetCapturedLIC();
}
void vtkPSLPassTesting::GetCapturedSize(vtkParallelSurfaceLICPass* pass, int size[2])
{
  size[0] = pass->Internals->Stripe->GetCapturedSize()[0];
  size[1] = pass->Internals->Stripe->GetCapturedSize()[1];
}

//------------------------------------------------------------------------------
void vtkPSLPassTesting::SetStripe(
  vtkParallelSurfaceLICPass* pass, int ownBegin, int ownEnd, int projBegin, int projEnd)
{
  auto& I = *pass->Internals;
  const int v[4] = { ownBegin, ownEnd, projBegin, projEnd };
  if (!I.StripeSet || !std::equal(v, v + 4, I.StripeRows))
  {
    std::copy(v, v + 4, I.StripeRows);
    I.StripeSet = true;
    pass->Modified();
  }
}
void vtkPSLPassTesting::ClearStripe(vtkParallelSurfaceLICPass* pass)
{
  if (pass->Internals->StripeSet)
  {
    pass->Internals->StripeSet = false;
    pass->Modified();
  }
}

//------------------------------------------------------------------------------
void vtkPSLPassTesting::SetHistogramReduction(
  vtkParallelSurfaceLICPass* pass, std::function<void(unsigned long long*, int)> reduce)
{
  pass->Internals->TestReduction = std::move(reduce);
}
