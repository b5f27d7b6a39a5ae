// SPDX-License-Identifier: BSD-3-Clause
#include "psl_noise.h"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace psl {
std::uint32_t HashPixel(std::int32_t x, std::int32_t y, std::uint32_t seed)
{
  std::uint32_t h = static_cast<std::uint32_t>(x) * 0x8da6b343u;
  h ^= static_cast<std::uint32_t>(y) * 0xd8163841u;
  h ^= seed * 0xcb1ab31fu;
  // avalanche
  h ^= h >> 16;
  h *= 0x7feb352du;
  h ^= h >> 15;
  h *= 0x846ca68bu;
  h ^= h >> 16;
  return h;
}

void FillNoise(std::vector<std::uint8_t>& out, int x0, int y0, int w, int h, std::uint32_t seed)
{
  out.resize(static_cast<std::size_t>(w > 0 ? w : 0) * static_cast<std::size_t>(h > 0 ? h : 0));
  std::size_t k = 0;
  for (int j = 0; j < h; ++j)
  {
    for (int i = 0; i < w; ++i)
    {
      out[k++] = NoiseByte(x0 + i, y0 + j, seed);
    }
  }
}

bool NoiseParams::operator==(const NoiseParams& o) const
{
  return Type == o.Type && TextureSize == o.TextureSize && GrainSize == o.GrainSize &&
         Min == o.Min && Max == o.Max && Levels == o.Levels &&
         ImpulseProbability == o.ImpulseProbability && ImpulseBackground == o.ImpulseBackground &&
         Seed == o.Seed;
}

namespace {
template<typename T>
void Clamp(T& v, T lo, T hi, T fallback, const char* name, std::string& warnings)
{
  const T old = v;
  if (!std::isfinite(static_cast<double>(v)))
  {
    v = fallback;
  }
  v = std::min(hi, std::max(lo, v));
  if (!(v == old))
  {
    std::ostringstream os;
    os << name << " " << old << " is outside [" << lo << ", " << hi << "]; using " << v << ".\n";
    warnings += os.str();
  }
}

// A uniform value in [0, 1) of grain cell (cx, cy) for stream k.
double Uniform(std::int32_t cx, std::int32_t cy, std::uint32_t seed, std::uint32_t k)
{
  return (HashPixel(cx, cy, seed * 0x9e3779b9u + k) >> 8) * (1.0 / 16777216.0);
}

// Gaussian-like value in [0, 1] (Irwin-Hall of 4 uniforms) of a cell.
double Gaussian(std::int32_t cx, std::int32_t cy, std::uint32_t seed, std::uint32_t k)
{
  double s = 0;
  for (std::uint32_t u = 0; u < 4; ++u)
  {
    s += Uniform(cx, cy, seed, 4 * k + u + 1);
  }
  return s / 4.0;
}

std::int32_t Wrap(std::int32_t v, std::int32_t n)
{
  const std::int32_t m = v % n;
  return m < 0 ? m + n : m;
}
}

NoiseParams SanitizeNoise(NoiseParams p, int w, int h, std::string& warnings)
{
  const NoiseParams d;
  Clamp(p.Type, 0, 2, d.Type, "NoiseType", warnings);
  Clamp(p.TextureSize, 2, 4096, d.TextureSize, "NoiseTextureSize", warnings);
  const int view = std::max(1, std::max(w, h));
  if (p.GrainSize > view && p.GrainSize <= p.TextureSize)
  {
    std::ostringstream os;
    os << "NoiseGrainSize " << p.GrainSize << " is larger than the view (" << w << "x" << h
       << "): one grain covers it and the LIC shows no streaks; using " << view << ".\n";
    warnings += os.str();
    p.GrainSize = view;
  }
  Clamp(p.GrainSize, 1, std::min(p.TextureSize, view), d.GrainSize, "NoiseGrainSize", warnings);
  Clamp(p.Min, 0.0, 1.0, d.Min, "MinNoiseValue", warnings);
  Clamp(p.Max, 0.0, 1.0, d.Max, "MaxNoiseValue", warnings);
  if (p.Min > p.Max)
  {
    warnings += "MinNoiseValue is above MaxNoiseValue; swapped.\n";
    std::swap(p.Min, p.Max);
  }
  Clamp(p.Levels, 1, 4096, d.Levels, "NumberOfNoiseLevels", warnings);
  Clamp(p.ImpulseProbability, 0.0, 1.0, d.ImpulseProbability, "ImpulseNoiseProbability", warnings);
  Clamp(
    p.ImpulseBackground, 0.0, 1.0, d.ImpulseBackground, "ImpulseNoiseBackgroundValue", warnings);
  return p;
}

float NoiseValue(std::int32_t x, std::int32_t y, const NoiseParams& p)
{
  const std::int32_t xx = Wrap(x, p.TextureSize), yy = Wrap(y, p.TextureSize);
  if (p.Type == 2)
  {
    int octaves = 0;
    while ((2 << octaves) <= p.GrainSize)
    {
      ++octaves;
    }
    octaves = std::max(octaves, 1);
    double sum = 0, weights = 0;
    for (int k = 0; k < octaves; ++k)
    {
      const std::int32_t g = 1 << k;
      const double wk = 0.1 + 0.9 / static_cast<double>(1 << (octaves - 1 - k));
      sum += wk * Gaussian(xx / g, yy / g, p.Seed, static_cast<std::uint32_t>(k));
      weights += wk;
    }
    return static_cast<float>(sum / weights);
  }
  const std::int32_t cx = xx / p.GrainSize, cy = yy / p.GrainSize;
  if (Uniform(cx, cy, p.Seed, 0) >= p.ImpulseProbability)
  {
    return static_cast<float>(p.ImpulseBackground);
  }
  const double u = p.Type == 0 ? Uniform(cx, cy, p.Seed, 1) : Gaussian(cx, cy, p.Seed, 1);
  const int l = std::min(static_cast<int>(u * p.Levels), p.Levels - 1);
  const double f = p.Levels > 1 ? static_cast<double>(l) / (p.Levels - 1) : 1.0;
  return static_cast<float>(p.Min + f * (p.Max - p.Min));
}

void FillGeneratedNoise(std::vector<float>& out, int x0, int y0, int w, int h, const NoiseParams& p)
{
  out.resize(static_cast<std::size_t>(std::max(w, 0)) * static_cast<std::size_t>(std::max(h, 0)));
  std::size_t k = 0;
  for (int j = 0; j < h; ++j)
  {
    for (int i = 0; i < w; ++i)
    {
      out[k++] = NoiseValue(x0 + i, y0 + j, p);
    }
  }
}

NoiseParams DropletNoise(std::uint32_t seed)
{
  // uniform, a period of 4096, grains of 2, values 1 .. 1 in one level, 8% of the grains on 0
  return NoiseParams{ 0, 4096, 2, 1.0, 1.0, 1, 0.08, 0.0, seed };
}
}
