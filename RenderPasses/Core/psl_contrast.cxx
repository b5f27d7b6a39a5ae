// SPDX-License-Identifier: BSD-3-Clause
#include "psl_contrast.h"

#include <algorithm>
#include <cmath>

namespace psl {
namespace {
double Clamp01(double v)
{
  // non-finite (and NaN) -> 0
  if (!std::isfinite(v))
  {
    return 0.0;
  }
  return std::min(1.0, std::max(0.0, v));
}

double ClampFactor(double f)
{
  return std::isfinite(f) ? std::min(1.0, std::max(0.0, f)) : 0.0;
}

void ToHSL(double r, double g, double b, double hsl[3])
{
  r = Clamp01(r);
  g = Clamp01(g);
  b = Clamp01(b);
  const double mx = std::max(r, std::max(g, b));
  const double mn = std::min(r, std::min(g, b));
  const double d = mx - mn;
  const double l = 0.5 * (mx + mn);
  if (!(d > 0.0))
  {
    hsl[0] = 0.0;
    hsl[1] = 0.0;
    hsl[2] = l;
    return;
  }
  const double s = l < 0.5 ? d / (mx + mn) : d / (2.0 - mx - mn);
  // hue in sixths of the wheel: red 0, yellow 1, green 2, cyan 3, blue 4, magenta 5
  double h;
  if (mx == r)
  {
    h = (g - b) / d;
    if (h < 0.0)
    {
      h += 6.0;
    }
  }
  else if (mx == g)
  {
    h = (b - r) / d + 2.0;
  }
  else
  {
    h = (r - g) / d + 4.0;
  }
  h /= 6.0;
  if (h >= 1.0)
  {
    h -= 1.0;
  }
  hsl[0] = h;
  hsl[1] = std::min(1.0, s);
  hsl[2] = l;
}

// one channel of HSL -> RGB: t is the channel's hue (wrapped into [0, 1)), p and q the lowest and
// the highest channel value
double Channel(double p, double q, double t)
{
  t -= std::floor(t);
  if (t < 1.0 / 6.0)
  {
    return p + (q - p) * 6.0 * t;
  }
  if (t < 0.5)
  {
    return q;
  }
  if (t < 2.0 / 3.0)
  {
    return p + (q - p) * (2.0 / 3.0 - t) * 6.0;
  }
  return p;
}

void ToRGB(double h, double s, double l, double rgb[3])
{
  h = std::isfinite(h) ? h - std::floor(h) : 0.0;
  s = Clamp01(s);
  l = Clamp01(l);
  if (s == 0.0)
  {
    rgb[0] = rgb[1] = rgb[2] = l;
    return;
  }
  const double q = l < 0.5 ? l * (1.0 + s) : l + s - l * s;
  const double p = 2.0 * l - q;
  rgb[0] = Clamp01(Channel(p, q, h + 1.0 / 3.0));
  rgb[1] = Clamp01(Channel(p, q, h));
  rgb[2] = Clamp01(Channel(p, q, h - 1.0 / 3.0));
}
}

bool ContrastOnLIC(ContrastMode mode)
{
  return mode == ContrastMode::LIC || mode == ContrastMode::Both;
}

bool ContrastOnColor(ContrastMode mode)
{
  return mode == ContrastMode::Color || mode == ContrastMode::Both;
}

ContrastMode ContrastModeFromVTK(int vtkValue)
{
  switch (std::min(4, std::max(0, vtkValue)))
  {
    case 1:
      return ContrastMode::LIC;
    case 3:
      return ContrastMode::Color;
    case 4:
      return ContrastMode::Both;
    default: // 0, and 2, which VTK treats as no stretch
      return ContrastMode::Off;
  }
}

int ContrastModeToVTK(ContrastMode mode)
{
  switch (mode)
  {
    case ContrastMode::LIC:
      return 1;
    case ContrastMode::Color:
      return 3;
    case ContrastMode::Both:
      return 4;
    default:
      return 0;
  }
}

int ContrastHistogram::BinOf(float v)
{
  if (!std::isfinite(v))
  {
    return -1;
  }
  const double x = std::floor(static_cast<double>(v) * Bins);
  if (x <= 0.0)
  {
    return 0;
  }
  if (x >= Bins - 1)
  {
    return Bins - 1;
  }
  return static_cast<int>(x);
}

void ContrastHistogram::Add(float v)
{
  const int bin = BinOf(v);
  if (bin >= 0)
  {
    ++this->Count[bin];
    ++this->Total;
  }
}

void ContrastHistogram::Merge(const ContrastHistogram& other)
{
  for (int i = 0; i < Bins; ++i)
  {
    this->Count[i] += other.Count[i];
  }
  this->Total += other.Total;
}

void ContrastHistogram::Clear()
{
  this->Count.fill(0);
  this->Total = 0;
}

void ContrastHistogram::RecountTotal()
{
  std::uint64_t t = 0;
  for (const std::uint64_t c : this->Count)
  {
    t += c;
  }
  this->Total = t;
}

double HistogramMean(const ContrastHistogram& h)
{
  constexpr int B = ContrastHistogram::Bins;
  double total = 0.0, sum = 0.0;
  for (int i = 0; i < B; ++i)
  {
    const double c = static_cast<double>(h.Count[i]);
    total += c;
    sum += c * (i + 0.5) / B;
  }
  return total > 0.0 ? sum / total : 0.5;
}

ContrastBounds RobustBounds(
  const ContrastHistogram& h, double lowFactor, double highFactor, double tail)
{
  constexpr int B = ContrastHistogram::Bins;
  ContrastBounds out; // invalid: identity
  std::uint64_t total = 0;
  for (const std::uint64_t c : h.Count)
  {
    total += c;
  }
  if (total == 0)
  {
    return out;
  }
  if (!std::isfinite(tail))
  {
    tail = DefaultContrastTail;
  }
  tail = std::min(0.49, std::max(0.0, tail));
  // the same number of values, t, saturates at each end
  const double t = tail * static_cast<double>(total);

  // low quantile: walk up to the bin where the cumulative count reaches t, interpolate inside it
  int loBin = -1;
  double m = 0.0;
  double cum = 0.0;
  for (int i = 0; i < B; ++i)
  {
    const double c = static_cast<double>(h.Count[i]);
    if (c == 0.0)
    {
      continue;
    }
    if (cum + c >= t)
    {
      loBin = i;
      m = (i + (t - cum) / c) / B;
      break;
    }
    cum += c;
  }
  // high quantile: the same from the top down
  int hiBin = -1;
  double M = 1.0;
  cum = 0.0;
  for (int i = B - 1; i >= 0; --i)
  {
    const double c = static_cast<double>(h.Count[i]);
    if (c == 0.0)
    {
      continue;
    }
    if (cum + c >= t)
    {
      hiBin = i;
      M = (i + 1 - (t - cum) / c) / B;
      break;
    }
    cum += c;
  }
  if (loBin < 0 || hiBin < 0 || loBin >= hiBin || !(M - m >= MinContrastRange))
  {
    return out; // empty, constant (one bin) or too narrow
  }

  const double range = M - m;
  const double lo = m + ClampFactor(lowFactor) * range;
  const double hi = M - ClampFactor(highFactor) * range;
  if (!(hi - lo >= MinContrastRange))
  {
    return out;
  }
  out.Lo = lo;
  out.Hi = hi;
  out.Valid = true;
  return out;
}

float Stretch(float v, const ContrastBounds& b)
{
  if (!b.Valid || std::isnan(v))
  {
    return v;
  }
  const double s = (static_cast<double>(v) - b.Lo) / (b.Hi - b.Lo);
  return static_cast<float>(std::min(1.0, std::max(0.0, s)));
}

void LICHistogramOf(const float* lic, std::size_t n, ContrastHistogram& h)
{
  if (!lic)
  {
    return;
  }
  for (std::size_t k = 0; k < n; ++k)
  {
    if (lic[k] >= 0.0f) // false for NaN and for the -1 of uncovered pixels
    {
      h.Add(lic[k]);
    }
  }
}

void LICHistogramOf(
  const float* lic, const unsigned char* rgba, std::size_t n, ContrastHistogram& h)
{
  if (!rgba)
  {
    LICHistogramOf(lic, n, h);
    return;
  }
  if (!lic)
  {
    return;
  }
  for (std::size_t k = 0; k < n; ++k)
  {
    if (lic[k] >= 0.0f && rgba[4 * k + 3] >= 128)
    {
      h.Add(lic[k]);
    }
  }
}

void RGBToHSL(const float rgb[3], float hsl[3])
{
  double d[3];
  ToHSL(rgb[0], rgb[1], rgb[2], d);
  for (int c = 0; c < 3; ++c)
  {
    hsl[c] = static_cast<float>(d[c]);
  }
  if (hsl[0] >= 1.0f) // a hue just below 1 rounded up
  {
    hsl[0] = 0.0f;
  }
}

void HSLToRGB(const float hsl[3], float rgb[3])
{
  double d[3];
  ToRGB(hsl[0], hsl[1], hsl[2], d);
  for (int c = 0; c < 3; ++c)
  {
    rgb[c] = static_cast<float>(d[c]);
  }
}

float Lightness(const float rgb[3])
{
  const double r = Clamp01(rgb[0]);
  const double g = Clamp01(rgb[1]);
  const double b = Clamp01(rgb[2]);
  return static_cast<float>(0.5 * (std::max(r, std::max(g, b)) + std::min(r, std::min(g, b))));
}

void StretchLightness(float rgb[3], const ContrastBounds& b)
{
  if (!b.Valid)
  {
    return;
  }
  double hsl[3];
  ToHSL(rgb[0], rgb[1], rgb[2], hsl);
  const double l = (hsl[2] - b.Lo) / (b.Hi - b.Lo);
  double out[3];
  ToRGB(hsl[0], hsl[1], std::min(1.0, std::max(0.0, l)), out);
  for (int c = 0; c < 3; ++c)
  {
    rgb[c] = static_cast<float>(out[c]);
  }
}

void MapLICOntoLightness(float rgb[3], float lic, float bias)
{
  if (!std::isfinite(lic) || !std::isfinite(bias))
  {
    return;
  }
  const double b = std::min(1.0, std::max(-1.0, static_cast<double>(bias)));
  const double f = std::min(1.0, std::max(0.0, static_cast<double>(lic) + b));
  for (int c = 0; c < 3; ++c)
  {
    rgb[c] = static_cast<float>(f * rgb[c]);
  }
}
ContrastBounds StretchCovered(std::vector<float>& img, double lowFactor, double highFactor,
  const unsigned char* rgba, double tail)
{
  ContrastHistogram h;
  LICHistogramOf(img.data(), rgba, img.size(), h);
  const ContrastBounds b = RobustBounds(h, lowFactor, highFactor, tail);
  for (float& v : img)
  {
    if (v >= 0)
    {
      v = Stretch(v, b);
    }
  }
  return b;
}

namespace {
float ToLinear(float c)
{
  c = std::min(1.0f, std::max(0.0f, c));
  return c <= 0.04045f ? c / 12.92f : std::pow((c + 0.055f) / 1.055f, 2.4f);
}
float ToSRGB(float c)
{
  return c <= 0.0031308f ? 12.92f * c : 1.055f * std::pow(c, 1.0f / 2.4f) - 0.055f;
}
float LabF(float t)
{
  return t > 0.008856452f ? std::cbrt(t) : t / 0.12841855f + 0.13793103f;
}
float LabFInverse(float t)
{
  return t > 0.20689655f ? t * t * t : 0.12841855f * (t - 0.13793103f);
}
// CIELAB to linear RGB, unclamped (outside [0, 1] where the colour is out of the sRGB gamut).
void LabToLinear(const float lab[3], float lin[3])
{
  const float fy = (lab[0] + 16.0f) / 116.0f;
  const float x = 0.95047f * LabFInverse(fy + lab[1] / 500.0f);
  const float y = LabFInverse(fy);
  const float z = 1.08883f * LabFInverse(fy - lab[2] / 200.0f);
  lin[0] = 3.2404542f * x - 1.5371385f * y - 0.4985314f * z;
  lin[1] = -0.9692660f * x + 1.8760108f * y + 0.0415560f * z;
  lin[2] = 0.0556434f * x - 0.2040259f * y + 1.0572252f * z;
}
bool InGamut(const float lin[3])
{
  const float eps = 1e-4f;
  return lin[0] >= -eps && lin[0] <= 1 + eps && lin[1] >= -eps && lin[1] <= 1 + eps &&
         lin[2] >= -eps && lin[2] <= 1 + eps;
}
}

void RGBToLab(const float rgb[3], float lab[3])
{
  const float r = ToLinear(rgb[0]), g = ToLinear(rgb[1]), b = ToLinear(rgb[2]);
  const float x = (0.4124564f * r + 0.3575761f * g + 0.1804375f * b) / 0.95047f;
  const float y = 0.2126729f * r + 0.7151522f * g + 0.0721750f * b;
  const float z = (0.0193339f * r + 0.1191920f * g + 0.9503041f * b) / 1.08883f;
  const float fx = LabF(x), fy = LabF(y), fz = LabF(z);
  lab[0] = 116.0f * fy - 16.0f;
  lab[1] = 500.0f * (fx - fy);
  lab[2] = 200.0f * (fy - fz);
}

void LabToRGB(const float lab[3], float rgb[3])
{
  float lin[3];
  LabToLinear(lab, lin);
  for (int c = 0; c < 3; ++c)
  {
    rgb[c] = std::min(1.0f, std::max(0.0f, ToSRGB(std::min(1.0f, std::max(0.0f, lin[c])))));
  }
}

void LICOntoCIELightness(float rgb[3], float lic, float intensity, float center)
{
  if (!std::isfinite(lic) || !std::isfinite(intensity) || !std::isfinite(center))
  {
    return;
  }
  float lab[3];
  RGBToLab(rgb, lab);
  lab[0] = std::min(100.0f, std::max(0.0f, lab[0] + 100.0f * intensity * (lic - center)));
  float lin[3];
  LabToLinear(lab, lin);
  if (!InGamut(lin))
  {
    // the largest chroma scale in [0, 1] that stays in the gamut (a grey always does)
    float lo = 0.0f, hi = 1.0f;
    for (int k = 0; k < 12; ++k)
    {
      const float mid = 0.5f * (lo + hi);
      const float t[3] = { lab[0], lab[1] * mid, lab[2] * mid };
      LabToLinear(t, lin);
      (InGamut(lin) ? lo : hi) = mid;
    }
    lab[1] *= lo;
    lab[2] *= lo;
  }
  LabToRGB(lab, rgb);
}

void ShadeColor(float rgb[3], float lic, int colorMode, float intensity, float bias, float center)
{
  if (colorMode == 1)
  {
    MapLICOntoLightness(rgb, lic, bias);
  }
  else if (colorMode == 2)
  {
    LICOntoCIELightness(rgb, lic, intensity, center);
  }
  else
  {
    for (int c = 0; c < 3; ++c)
    {
      rgb[c] += intensity * (lic - rgb[c]);
    }
  }
  for (int c = 0; c < 3; ++c)
  {
    rgb[c] = std::min(1.0f, std::max(0.0f, rgb[c]));
  }
}

void BlendedLightnessHistogram(const float* lic, const unsigned char* rgba, std::size_t n,
  const ContrastBounds& licStretch, int colorMode, double intensity, double bias,
  ContrastHistogram& h, double center)
{
  for (std::size_t i = 0; i < n; ++i)
  {
    if (!(lic[i] >= 0) || rgba[4 * i + 3] < 128)
    {
      continue;
    }
    float o[3];
    for (int c = 0; c < 3; ++c)
    {
      o[c] = rgba[4 * i + c] / 255.0f;
    }
    ShadeColor(o, Stretch(lic[i], licStretch), colorMode, static_cast<float>(intensity),
      static_cast<float>(bias), static_cast<float>(center));
    h.Add(Lightness(o));
  }
}
}
