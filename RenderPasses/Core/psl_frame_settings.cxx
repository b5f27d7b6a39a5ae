// SPDX-License-Identifier: BSD-3-Clause
#include "psl_frame_settings.h"

#include "psl_lic_reference.h"
#include "psl_stripes.h"

#include <algorithm>

namespace psl {

namespace {
#define PSL_FRAME_SETTING_ONE(type, name, value) +1
constexpr int SettingCount = 0 PSL_FRAME_SETTINGS(PSL_FRAME_SETTING_ONE);
#undef PSL_FRAME_SETTING_ONE

template<typename T>
T FromDouble(double v)
{
  return static_cast<T>(v);
}
template<>
bool FromDouble<bool>(double v)
{
  return v != 0.0;
}
}

const int FrameSettings::Count = SettingCount;

LICMargins MarginsOf(const FrameSettings& s)
{
  LICParams p;
  p.Steps = s.NumberOfSteps;
  p.StepSize = s.StepSize;
  p = SanitizeParams(p, 0.25);
  return LICPipelineMargins(p.Steps, p.StepSize, s.NormalizeVectors ? 1.0 : s.MaxVectorMagnitude,
    s.BufferZoneScale, s.EnhancedLIC, std::min(std::max(s.AntiAlias, 0), MaxAntiAliasPasses));
}

void FrameSettings::Write(double* out) const
{
  int k = 0;
#define PSL_FRAME_SETTING_WRITE(type, name, value) out[k++] = static_cast<double>(this->name);
  PSL_FRAME_SETTINGS(PSL_FRAME_SETTING_WRITE)
#undef PSL_FRAME_SETTING_WRITE
}

void FrameSettings::Read(const double* in)
{
  int k = 0;
#define PSL_FRAME_SETTING_READ(type, name, value) this->name = FromDouble<type>(in[k++]);
  PSL_FRAME_SETTINGS(PSL_FRAME_SETTING_READ)
#undef PSL_FRAME_SETTING_READ
}

bool FrameSettings::operator==(const FrameSettings& o) const
{
  bool same = true;
#define PSL_FRAME_SETTING_SAME(type, name, value) same = same && this->name == o.name;
  PSL_FRAME_SETTINGS(PSL_FRAME_SETTING_SAME)
#undef PSL_FRAME_SETTING_SAME
  return same;
}

} // namespace psl
