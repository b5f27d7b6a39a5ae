// SPDX-License-Identifier: BSD-3-Clause
#include "vtkPSLFrameReport.h"

#include "vtkIntArray.h"
#include "vtkObjectFactory.h"

vtkStandardNewMacro(vtkPSLFrameReport);

namespace {
double Seconds(const std::map<std::string, double>& times, const char* stage)
{
  auto it = times.find(stage ? stage : "");
  return it == times.end() ? 0.0 : it->second;
}
}

//------------------------------------------------------------------------------
void vtkPSLFrameReport::SetRecord(const vtkPSLFrameRecord& record)
{
  this->Record = record;
  this->Modified();
}

//------------------------------------------------------------------------------
const char* vtkPSLFrameReport::GetStagePlan()
{
  return this->Record.StagePlan.c_str();
}

//------------------------------------------------------------------------------
const char* vtkPSLFrameReport::GetStageStatus(const char* stage)
{
  auto it = this->Record.StageStatus.find(stage ? stage : "");
  return it == this->Record.StageStatus.end() ? nullptr : it->second.c_str();
}

//------------------------------------------------------------------------------
double vtkPSLFrameReport::GetStageTime(const char* stage)
{
  return Seconds(this->Record.StageSeconds, stage);
}

//------------------------------------------------------------------------------
double vtkPSLFrameReport::GetStageCPUTime(const char* stage)
{
  return Seconds(this->Record.StageCPUSeconds, stage);
}

//------------------------------------------------------------------------------
const char* vtkPSLFrameReport::GetError()
{
  return this->Record.Error.c_str();
}

//------------------------------------------------------------------------------
const char* vtkPSLFrameReport::GetWarning()
{
  return this->Record.Warning.c_str();
}

//------------------------------------------------------------------------------
void vtkPSLFrameReport::GetContrastRange(double range[2])
{
  range[0] = this->Record.ContrastRange[0];
  range[1] = this->Record.ContrastRange[1];
}

//------------------------------------------------------------------------------
void vtkPSLFrameReport::GetStripeBoundaries(vtkIntArray* out)
{
  if (!out)
  {
    return;
  }
  const std::vector<int>& b = this->Record.StripeBoundaries;
  out->SetNumberOfComponents(1);
  out->SetNumberOfTuples(static_cast<vtkIdType>(b.size()));
  for (std::size_t i = 0; i < b.size(); ++i)
  {
    out->SetValue(static_cast<vtkIdType>(i), b[i]);
  }
}

//------------------------------------------------------------------------------
int vtkPSLFrameReport::GetNumberOfRanks()
{
  return static_cast<int>(this->Record.Ranks.size());
}

//------------------------------------------------------------------------------
void vtkPSLFrameReport::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Error: " << this->Record.Error << "\n";
  os << indent << "Warning: " << this->Record.Warning << "\n";
  os << indent << "ContrastRange: " << this->Record.ContrastRange[0] << ", "
     << this->Record.ContrastRange[1] << "\n";
  os << indent << "Stripe boundaries:";
  for (int b : this->Record.StripeBoundaries)
  {
    os << " " << b;
  }
  os << "\n" << indent << "Ranks: " << this->Record.Ranks.size() << "\n";
  os << indent << "StagePlan:\n" << this->Record.StagePlan;
}
