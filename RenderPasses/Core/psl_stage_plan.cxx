// SPDX-License-Identifier: BSD-3-Clause
#include "psl_stage_plan.h"

namespace psl {
const char* ToString(StageStatus s)
{
  switch (s)
  {
    case StageStatus::Ran:
      return "ran";
    case StageStatus::Skipped:
      return "skipped";
    case StageStatus::Failed:
      return "failed";
    case StageStatus::Note:
      break;
  }
  return "note";
}

StagePlan::StagePlan() = default;

void StagePlan::Clear()
{
  this->List.clear();
  this->Pending.str(std::string());
  this->Pending.clear();
  this->Open = false;
}

void StagePlan::Flush()
{
  if (this->Open)
  {
    StageEntry& e = this->List.back();
    e.Text = this->Pending.str();
    if (e.Text.empty())
    {
      e.Text = ToString(e.Status);
    }
    this->Pending.str(std::string());
    this->Pending.clear();
    this->Open = false;
  }
}

std::ostream& StagePlan::Add(const std::string& stage, StageStatus status)
{
  this->Flush();
  StageEntry e;
  e.Stage = stage;
  e.Status = status;
  this->List.push_back(e);
  this->Open = true;
  return this->Pending;
}

void StagePlan::Append(StagePlan& other)
{
  this->Flush();
  for (const StageEntry& e : other.Entries())
  {
    this->List.push_back(e);
  }
}

const std::vector<StageEntry>& StagePlan::Entries()
{
  this->Flush();
  return this->List;
}

const StageEntry* StagePlan::Find(const std::string& stage)
{
  this->Flush();
  for (auto it = this->List.rbegin(); it != this->List.rend(); ++it)
  {
    if (it->Stage == stage)
    {
      return &*it;
    }
  }
  return nullptr;
}

std::string StagePlan::Text()
{
  this->Flush();
  std::string out;
  for (const StageEntry& e : this->List)
  {
    out += e.Stage + ": " + e.Text + "\n";
  }
  return out;
}
}
