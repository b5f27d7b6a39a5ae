// SPDX-License-Identifier: BSD-3-Clause
#include "psl_progressive.h"

#include "psl_lic_reference.h"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace psl {
namespace {
double ClampBudget(double budget)
{
  return std::isfinite(budget) ? std::min(1.0, std::max(0.05, budget)) : 0.3;
}

// A LIC's cost in single passes of its steps.
double Passes(const FrameSettings& s)
{
  return (EnhancedLICRuns(s) ? 1.5 : 1.0) +
         0.05 * std::min(std::max(s.AntiAlias, 0), MaxAntiAliasPasses);
}
}

ProgressiveQuality ChooseProgressive(
  const FrameSettings& still, const ProgressiveModel& m, double budget)
{
  const double b = ClampBudget(budget);
  ProgressiveQuality q;
  std::ostringstream why;
  // the progressive LIC's cost per step against the still one's (no anti-aliasing)
  FrameSettings noAntiAlias = still;
  noAntiAlias.AntiAlias = 0;
  const double ratio = Passes(still) / Passes(noAntiAlias);
  double fraction = b; // before any still frame was measured: the budget itself
  if (m.Valid && m.StillFrame > 0 && m.StillLIC > 0)
  {
    const double rest = std::max(0.0, m.StillFrame - m.StillLIC);
    fraction = m.Correction * ratio * (b * m.StillFrame - rest) / m.StillLIC;
    why << "the last still frame " << m.StillFrame * 1e3 << " ms, its LIC " << m.StillLIC * 1e3
        << " ms, correction " << m.Correction;
  }
  else
  {
    why << "no still frame measured yet";
  }
  q.Fraction =
    std::min(1.0, std::max(MinProgressiveFraction, std::isfinite(fraction) ? fraction : 1.0));
  const int steps = std::max(1, still.NumberOfSteps);
  q.Steps = std::max(1, static_cast<int>(std::lround(steps * q.Fraction)));
  q.StepSize = still.StepSize * steps / q.Steps;
  if (m.Valid && m.StillFrame > 0)
  {
    q.Predicted =
      (m.StillFrame - m.StillLIC + m.StillLIC * q.Steps / (ratio * steps)) / m.StillFrame;
  }
  q.Why = why.str();
  return q;
}

FrameSettings ProgressiveSettings(const FrameSettings& still, const ProgressiveQuality& q)
{
  FrameSettings s = still;
  s.NumberOfSteps = q.Steps;
  s.StepSize = q.StepSize;
  s.AntiAlias = 0;
  return s;
}

void MeasuredStill(ProgressiveModel& m, double frame, double lic)
{
  if (frame > 0 && lic > 0 && std::isfinite(frame) && std::isfinite(lic))
  {
    m.StillFrame = frame;
    m.StillLIC = std::min(lic, frame);
    m.Valid = true;
  }
}

void MeasuredProgressive(ProgressiveModel& m, double frame, double budget)
{
  if (!m.Valid || !(frame > 0) || !std::isfinite(frame))
  {
    return;
  }
  const double target = ClampBudget(budget) * m.StillFrame;
  m.Correction = std::min(4.0, std::max(0.25, m.Correction * std::sqrt(target / frame)));
}
}
