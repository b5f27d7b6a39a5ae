// SPDX-License-Identifier: BSD-3-Clause
#include "psl_frame_settings.h"

#include "psl_contrast.h"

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

bool EnhancedLICRuns(const FrameSettings& s)
{
  return s.EnhancedLIC && s.Kernel != 3;
}

LICMargins MarginsOf(const FrameSettings& s, bool haloExchange)
{
  LICParams p;
  p.Steps = s.NumberOfSteps;
  p.StepSize = s.StepSize;
  p = SanitizeParams(p, 0.25);
  return LICPipelineMargins(p.Steps, p.StepSize, s.NormalizeVectors ? 1.0 : s.MaxVectorMagnitude,
    s.BufferZoneScale, EnhancedLICRuns(s), std::min(std::max(s.AntiAlias, 0), MaxAntiAliasPasses),
    haloExchange);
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

bool StretchesFirstPass(const FrameSettings& s)
{
  return s.RobustContrast || ContrastOnLIC(ContrastModeFromVTK(s.EnhanceContrast));
}

bool StretchesLIC(const FrameSettings& s)
{
  return ContrastOnLIC(ContrastModeFromVTK(s.EnhanceContrast)) || s.ColorMode == 2;
}

double ContrastTail(const FrameSettings& s)
{
  return s.RobustContrast ? DefaultContrastTail : 0.0;
}

std::vector<std::string> IneffectiveSettings(const FrameSettings& s)
{
  const FrameSettings d;
  std::vector<std::string> out;
  const bool range = s.MinNoiseValue != d.MinNoiseValue || s.MaxNoiseValue != d.MaxNoiseValue;
  const bool levels = s.NumberOfNoiseLevels != d.NumberOfNoiseLevels;
  const bool impulse = s.ImpulseNoiseProbability != d.ImpulseNoiseProbability ||
                       s.ImpulseNoiseBackgroundValue != d.ImpulseNoiseBackgroundValue;
  const bool shape = s.NoiseType != d.NoiseType || s.NoiseTextureSize != d.NoiseTextureSize ||
                     s.NoiseGrainSize != d.NoiseGrainSize;
  const bool licStretch = StretchesLIC(s);
  const bool colorStretch = ContrastOnColor(ContrastModeFromVTK(s.EnhanceContrast));
  if (!s.GenerateNoiseTexture && (range || levels || impulse || shape))
  {
    out.emplace_back("the generated noise's controls (NoiseType, NoiseTextureSize, NoiseGrainSize, "
                     "Min/MaxNoiseValue, NumberOfNoiseLevels, ImpulseNoise*) have no effect while "
                     "GenerateNoiseTexture is off");
  }
  else if (s.GenerateNoiseTexture && s.NoiseType == 2 && (range || levels || impulse))
  {
    out.emplace_back("Min/MaxNoiseValue, NumberOfNoiseLevels and the impulse controls are not used "
                     "by Perlin noise (NoiseType 2)");
  }
  else if (s.GenerateNoiseTexture && range && (licStretch || (s.EnhancedLIC && s.RobustContrast)))
  {
    out.emplace_back(
      std::string("Min/MaxNoiseValue have no visible effect under ") +
      (licStretch ? "the LIC contrast stretch (EnhanceContrast LIC, or ColorMode Lightness)"
                  : "the enhanced LIC's stretch of its first pass (RobustContrast)") +
      ": it maps the LIC's range to [0, 1] whatever the noise's");
  }
  if (s.MapModeBias != d.MapModeBias && s.ColorMode != 1)
  {
    out.emplace_back("MapModeBias applies to ColorMode Multiply only");
  }
  if (s.LICIntensity != d.LICIntensity && s.ColorMode == 1)
  {
    out.emplace_back("LICIntensity is not used by ColorMode Multiply (MapModeBias is)");
  }
  if (!licStretch &&
      (s.LowLICContrastEnhancementFactor != 0 || s.HighLICContrastEnhancementFactor != 0))
  {
    out.emplace_back("the LIC contrast factors apply only when EnhanceContrast stretches the LIC");
  }
  if (!colorStretch &&
      (s.LowColorContrastEnhancementFactor != 0 || s.HighColorContrastEnhancementFactor != 0))
  {
    out.emplace_back(
      "the colour contrast factors apply only when EnhanceContrast stretches the colour");
  }
  if (s.AnimationPhase != d.AnimationPhase && s.Kernel != 2)
  {
    out.emplace_back("AnimationPhase moves the streaks only with the animated kernel (Kernel 2; "
                     "in ParaView AnimateLIC on and OrientedLIC off)");
  }
  return out;
}

} // namespace psl
