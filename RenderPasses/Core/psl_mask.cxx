// SPDX-License-Identifier: BSD-3-Clause
#include "psl_mask.h"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace psl {
double MaskMagnitude(const double v[3], const double n[3], bool onSurface)
{
  if (!onSurface)
  {
    return std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
  }
  double nl = std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
  const double u[3] = { nl > 0 ? n[0] / nl : 0.0, nl > 0 ? n[1] / nl : 0.0,
    nl > 0 ? n[2] / nl : 1.0 };
  const double d = v[0] * u[0] + v[1] * u[1] + v[2] * u[2];
  const double tx = v[0] - d * u[0], ty = v[1] - d * u[1];
  return std::sqrt(tx * tx + ty * ty);
}

void MaskedColor(float rgb[3], const MaskParams& p)
{
  for (int c = 0; c < 3; ++c)
  {
    const double o = rgb[c] + p.Intensity * (p.Color[c] - rgb[c]);
    rgb[c] = static_cast<float>(std::min(1.0, std::max(0.0, o)));
  }
}

MaskParams SanitizeMask(MaskParams p, std::string& warnings)
{
  auto clamp01 = [&](double& v, const char* name, double fallback) {
    const double old = v;
    v = std::isfinite(v) ? std::min(1.0, std::max(0.0, v)) : fallback;
    if (!(v == old))
    {
      std::ostringstream os;
      os << name << " " << old << " is outside [0, 1]; using " << v << ".\n";
      warnings += os.str();
    }
  };
  if (!std::isfinite(p.Threshold))
  {
    std::ostringstream os;
    os << "MaskThreshold " << p.Threshold << " is not a finite number; using 0.\n";
    warnings += os.str();
    p.Threshold = 0.0;
  }
  clamp01(p.Intensity, "MaskIntensity", 0.0);
  const char* names[3] = { "MaskColor red", "MaskColor green", "MaskColor blue" };
  for (int c = 0; c < 3; ++c)
  {
    clamp01(p.Color[c], names[c], 0.5);
  }
  return p;
}
}
