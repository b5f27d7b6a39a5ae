// SPDX-License-Identifier: BSD-3-Clause
#include "vtkPSLParallelSettings.h"

#include "vtkImageData.h"
#include "vtkMultiProcessController.h"
#include "vtkObjectFactory.h"
#include "vtkSmartPointer.h"

#include "psl_frame_settings.h"

#include <algorithm>
#include <vector>

class vtkPSLParallelSettings::vtkInternals
{
public:
  psl::FrameSettings Shared; // only its PSL_PARALLEL_FRAME_SETTINGS are used
  std::vector<vtkSmartPointer<vtkImageData>> Bricks;
};

vtkStandardNewMacro(vtkPSLParallelSettings);

//------------------------------------------------------------------------------
vtkPSLParallelSettings::vtkPSLParallelSettings()
  : Internals(new vtkInternals)
{
  // the own settings' defaults, from the table (psl_settings_table.h)
#define PSL_OWN_DEFAULT(type, name, value) this->name = value;
  PSL_PARALLEL_OWN_SETTINGS(PSL_OWN_DEFAULT)
#undef PSL_OWN_DEFAULT
  this->SetController(vtkMultiProcessController::GetGlobalController());
}

//------------------------------------------------------------------------------
vtkPSLParallelSettings::~vtkPSLParallelSettings()
{
  this->SetController(nullptr);
}

//------------------------------------------------------------------------------
void vtkPSLParallelSettings::SetController(vtkMultiProcessController* controller)
{
  vtkSetObjectBodyMacro(Controller, vtkMultiProcessController, controller);
}

// The shared settings' accessors, from the table (psl_frame_settings.h): clamped to their range.
#define PSL_PARALLEL_ACCESSORS(type, name, value)                                                  \
  PSL_SETTING_ACCESSORS(vtkPSLParallelSettings, this->Internals->Shared, type, name)
PSL_PARALLEL_FRAME_SETTINGS(PSL_PARALLEL_ACCESSORS)
#undef PSL_PARALLEL_ACCESSORS

//------------------------------------------------------------------------------
void vtkPSLParallelSettings::SetTimeBalanceDamping(double damping)
{
  this->SetClamped(this->TimeBalanceDamping, damping, psl::range::TimeBalanceDampingMin,
    psl::range::TimeBalanceDampingMax);
}

//------------------------------------------------------------------------------
void vtkPSLParallelSettings::SetSleepWhileWaiting(int mode)
{
  this->SetClamped(this->SleepWhileWaiting, mode, psl::range::SleepWhileWaitingMin,
    psl::range::SleepWhileWaitingMax);
}

//------------------------------------------------------------------------------
template<class T>
void vtkPSLParallelSettings::SetClamped(T& member, T value, T lo, T hi)
{
  value = std::min(std::max(value, lo), hi);
  if (member != value)
  {
    member = value;
    this->Modified();
  }
}

//------------------------------------------------------------------------------
void vtkPSLParallelSettings::AddVectorBrick(vtkImageData* brick)
{
  if (brick)
  {
    this->Internals->Bricks.emplace_back(brick);
    this->Modified();
  }
}

//------------------------------------------------------------------------------
void vtkPSLParallelSettings::RemoveAllVectorBricks()
{
  if (!this->Internals->Bricks.empty())
  {
    this->Internals->Bricks.clear();
    this->Modified();
  }
}

//------------------------------------------------------------------------------
int vtkPSLParallelSettings::GetNumberOfVectorBricks()
{
  return static_cast<int>(this->Internals->Bricks.size());
}

//------------------------------------------------------------------------------
vtkImageData* vtkPSLParallelSettings::GetVectorBrick(int i)
{
  return i >= 0 && i < this->GetNumberOfVectorBricks() ? this->Internals->Bricks[i].Get() : nullptr;
}

//------------------------------------------------------------------------------
void vtkPSLParallelSettings::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Controller: " << this->Controller << "\n";
  os << indent << "StripeCompositing: " << this->StripeCompositing << "\n";
#define PSL_PRINT(type, name, value)                                                               \
  os << indent << #name ": " << this->Internals->Shared.name << "\n";
  PSL_PARALLEL_FRAME_SETTINGS(PSL_PRINT)
#undef PSL_PRINT
  os << indent << "TimeBalanceDamping: " << this->TimeBalanceDamping << "\n";
  os << indent << "CompressStripes: " << this->CompressStripes << "\n";
  os << indent << "SleepWhileWaiting: " << this->SleepWhileWaiting << "\n";
  os << indent << "OtherPropsOnEveryRank: " << this->OtherPropsOnEveryRank << "\n";
  os << indent << "Vector bricks: " << this->Internals->Bricks.size() << "\n";
}
