// SPDX-License-Identifier: BSD-3-Clause
#include "psl_lic_reference.h"

#include "psl_contrast.h"
#include "psl_noise.h"
#include "psl_stripes.h"

#include <algorithm>
#include <cmath>

namespace psl {
namespace {
struct V2
{
  double x, y;
};

inline V2 operator+(V2 a, V2 b)
{
  return { a.x + b.x, a.y + b.y };
}
inline V2 operator*(double s, V2 a)
{
  return { s * a.x, s * a.y };
}

class Field
{
public:
  explicit Field(const VectorImage& img)
    : Img(img)
  {}

  V2 Texel(int i, int j) const
  {
    i = std::min(std::max(i, 0), this->Img.Width - 1);
    j = std::min(std::max(j, 0), this->Img.Height - 1);
    const std::size_t k = 2 * (static_cast<std::size_t>(j) * this->Img.Width + i);
    double x = this->Img.Vectors[k];
    double y = this->Img.Vectors[k + 1];
    return { std::isfinite(x) ? x : 0.0, std::isfinite(y) ? y : 0.0 };
  }

  V2 Sample(V2 p) const
  {
    const double u = p.x - 0.5;
    const double v = p.y - 0.5;
    const double fu = std::floor(u);
    const double fv = std::floor(v);
    const int i = static_cast<int>(fu);
    const int j = static_cast<int>(fv);
    const double a = u - fu;
    const double b = v - fv;
    const V2 v00 = this->Texel(i, j);
    const V2 v10 = this->Texel(i + 1, j);
    const V2 v01 = this->Texel(i, j + 1);
    const V2 v11 = this->Texel(i + 1, j + 1);
    const V2 r0 = (1 - a) * v00 + a * v10;
    const V2 r1 = (1 - a) * v01 + a * v11;
    return (1 - b) * r0 + b * r1;
  }

  bool Inside(V2 p) const
  {
    return p.x >= 0 && p.y >= 0 && p.x < this->Img.Width && p.y < this->Img.Height;
  }

private:
  const VectorImage& Img;
};

// One integration step from p with signed step h. Returns false if the streamline stops here.
inline bool Step(const Field& f, Integrator m, double h, V2& p)
{
  const V2 k1 = f.Sample(p);
  if (k1.x * k1.x + k1.y * k1.y < StopEpsilon2)
  {
    return false;
  }
  switch (m)
  {
    case Integrator::Euler:
      p = p + h * k1;
      break;
    case Integrator::RK2: {
      const V2 k2 = f.Sample(p + (0.5 * h) * k1);
      p = p + h * k2;
      break;
    }
    case Integrator::RK4:
    default: {
      const V2 k2 = f.Sample(p + (0.5 * h) * k1);
      const V2 k3 = f.Sample(p + (0.5 * h) * k2);
      const V2 k4 = f.Sample(p + h * k3);
      p = p + (h / 6.0) * (k1 + 2.0 * k2 + 2.0 * k3 + k4);
      break;
    }
  }
  return f.Inside(p);
}
}

bool Advance(const VectorImage& field, Integrator method, double h, double p[2])
{
  const Field f(field);
  V2 q = { p[0], p[1] };
  const bool ok = Step(f, method, h, q);
  p[0] = q.x;
  p[1] = q.y;
  return ok;
}

LICParams SanitizeParams(LICParams p, double fallbackStep)
{
  p.Steps = std::min(std::max(p.Steps, 0), MaxSteps);
  if (!std::isfinite(p.StepSize) || p.StepSize <= 0)
  {
    p.StepSize = fallbackStep;
  }
  return p;
}

void ReferenceLIC(
  const VectorImage& field, const float* noise, const LICParams& params, std::vector<float>& out)
{
  const int w = field.Width;
  const int h = field.Height;
  out.assign(static_cast<std::size_t>(w) * h, -1.0f);
  const Field f(field);
  auto texel = [&](int i, int j) {
    i = std::min(std::max(i, 0), w - 1);
    j = std::min(std::max(j, 0), h - 1);
    return std::max(0.0, static_cast<double>(noise[static_cast<std::size_t>(j) * w + i]));
  };
  auto noiseAt = [&](V2 p) {
    const double u = p.x - 0.5, v = p.y - 0.5;
    const double fu = std::floor(u), fv = std::floor(v);
    const int i = static_cast<int>(fu), j = static_cast<int>(fv);
    const double a = u - fu, b = v - fv;
    const double r0 = (1 - a) * texel(i, j) + a * texel(i + 1, j);
    const double r1 = (1 - a) * texel(i, j + 1) + a * texel(i + 1, j + 1);
    return (1 - b) * r0 + b * r1;
  };
  for (int j = 0; j < h; ++j)
  {
    for (int i = 0; i < w; ++i)
    {
      const std::size_t k = static_cast<std::size_t>(j) * w + i;
      if (!field.Covered[k])
      {
        continue;
      }
      const V2 p0 = { i + 0.5, j + 0.5 };
      double wsum = KernelWeight(params, 0);
      double acc = wsum * noiseAt(p0);
      for (int dir = -1; dir <= 1; dir += 2)
      {
        V2 p = p0;
        const double hstep = dir * params.StepSize;
        for (int s = 1; s <= params.Steps; ++s)
        {
          if (!Step(f, params.Method, hstep, p))
          {
            break;
          }
          const double wt = KernelWeight(params, dir * s);
          acc += wt * noiseAt(p);
          wsum += wt;
        }
      }
      // (the animated kernel can weigh every sample taken 0: the centre's noise then)
      out[k] = static_cast<float>(wsum > 0 ? acc / wsum : noiseAt(p0));
    }
  }
}

double WrapPhase(double phase)
{
  if (!std::isfinite(phase))
  {
    return 0.0;
  }
  const double f = phase - std::floor(phase);
  return f < 1.0 ? f : 0.0; // (a phase just below an integer can round up to 1)
}

double KernelWeight(const LICParams& p, int s)
{
  constexpr double pi = 3.14159265358979323846;
  const double u = static_cast<double>(s) / (p.Steps + 1);
  switch (p.Weights)
  {
    case Kernel::Hann:
      return 0.5 * (1.0 + std::cos(pi * u));
    case Kernel::Oriented:
      return s < 0 ? 0.0 : 1.0 - u;
    case Kernel::Animated:
      return 0.5 * (1.0 + std::cos(pi * u)) *
             std::pow(0.5 * (1.0 + std::cos(2.0 * pi * (u + WrapPhase(p.Phase)))), 4);
    default:
      return 1.0;
  }
}

bool CoveredRange(const std::vector<float>& img, double range[2])
{
  double lo = 1e300, hi = -1e300;
  for (float v : img)
  {
    if (v >= 0)
    {
      lo = std::min(lo, static_cast<double>(v));
      hi = std::max(hi, static_cast<double>(v));
    }
  }
  range[0] = lo;
  range[1] = hi;
  return hi >= lo;
}

void Stretch(std::vector<float>& img, const double range[2])
{
  const double d = range[1] - range[0];
  if (!(d >= 1e-6))
  {
    return;
  }
  for (float& v : img)
  {
    if (v >= 0)
    {
      v = static_cast<float>(std::min(1.0, std::max(0.0, (v - range[0]) / d)));
    }
  }
}

void HighPass(const std::vector<float>& img, int w, int h, std::vector<float>& out)
{
  out.assign(img.size(), -1.0f);
  for (int j = 0; j < h; ++j)
  {
    for (int i = 0; i < w; ++i)
    {
      const float v = img[static_cast<std::size_t>(j) * w + i];
      if (v < 0)
      {
        continue;
      }
      double neighbours = 0;
      bool complete = true;
      for (int dj = -1; dj <= 1 && complete; ++dj)
      {
        for (int di = -1; di <= 1 && complete; ++di)
        {
          const int ii = i + di, jj = j + dj;
          const float u = ii < 0 || jj < 0 || ii >= w || jj >= h
                            ? -1.0f
                            : img[static_cast<std::size_t>(jj) * w + ii];
          complete = u >= 0;
          neighbours += (di != 0 || dj != 0) ? u : 0.0;
        }
      }
      out[static_cast<std::size_t>(j) * w + i] =
        complete ? static_cast<float>(std::min(1.0, std::max(0.0, 9.0 * v - neighbours))) : v;
    }
  }
}

void AntiAlias(std::vector<float>& img, int w, int h, int passes)
{
  const float side = 0.141421356f, centre = 0.707106781f;
  std::vector<float> tmp(img.size());
  passes = std::min(std::max(passes, 0), MaxAntiAliasPasses);
  for (int k = 0; k < 2 * passes; ++k)
  {
    const bool vertical = k % 2 == 1;
    for (int j = 0; j < h; ++j)
    {
      for (int i = 0; i < w; ++i)
      {
        const std::size_t at = static_cast<std::size_t>(j) * w + i;
        const float v = img[at];
        tmp[at] = v;
        const int lo = vertical ? j - 1 : i - 1, hi = vertical ? j + 1 : i + 1;
        if (v < 0 || lo < 0 || hi >= (vertical ? h : w))
        {
          continue;
        }
        const float a = vertical ? img[at - w] : img[at - 1];
        const float b = vertical ? img[at + w] : img[at + 1];
        if (a >= 0 && b >= 0)
        {
          tmp[at] = side * a + centre * v + side * b;
        }
      }
    }
    img.swap(tmp);
  }
}

void ReferenceEnhancedLIC(const VectorImage& field, const float* noise, const LICParams& p,
  std::vector<float>& out, bool stretchFirst, double tail)
{
  std::vector<float> first, hp;
  ReferenceLIC(field, noise, p, first);
  if (stretchFirst)
  {
    StretchCovered(first, 0.0, 0.0, nullptr, tail);
  }
  HighPass(first, field.Width, field.Height, hp);
  LICParams second = p;
  second.Steps = EnhancedSecondPassSteps(p.Steps);
  if (second.Weights == Kernel::Animated)
  {
    second.Weights = Kernel::Hann; // the first pass's ripple alone moves the texture
  }
  ReferenceLIC(field, hp.data(), second, out);
}

std::vector<float> NoiseToFloat(const std::vector<std::uint8_t>& bytes)
{
  std::vector<float> out(bytes.size());
  for (std::size_t k = 0; k < bytes.size(); ++k)
  {
    out[k] = WhiteNoiseValue(bytes[k]);
  }
  return out;
}
}
