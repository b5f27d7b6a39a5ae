// SPDX-License-Identifier: BSD-3-Clause
// Unit tests of the robust contrast stretch: histograms and their merge, quantile bounds and the
// built-in's factors, stability under single pixels, HSL conversions and the colour modes.
#include <catch2/catch.hpp>

#include "psl_contrast.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <vector>

using namespace psl;

namespace {
constexpr double BinWidth = 1.0 / ContrastHistogram::Bins;

std::vector<float> RandomValues(std::size_t n, float lo, float hi, unsigned seed)
{
  std::mt19937 gen(seed);
  std::uniform_real_distribution<float> u(lo, hi);
  std::vector<float> v(n);
  for (float& x : v)
  {
    x = u(gen);
  }
  return v;
}

ContrastHistogram HistogramOf(const std::vector<float>& v)
{
  ContrastHistogram h;
  for (const float x : v)
  {
    h.Add(x);
  }
  return h;
}

bool SameCounts(const ContrastHistogram& a, const ContrastHistogram& b)
{
  return a.Count == b.Count && a.Total == b.Total;
}

// largest change of Stretch over all values but the one at index `skip`
double MaxStretchChange(
  const std::vector<float>& v, std::size_t skip, const ContrastBounds& a, const ContrastBounds& b)
{
  double worst = 0.0;
  for (std::size_t k = 0; k < v.size(); ++k)
  {
    if (k != skip)
    {
      worst = std::max(worst, std::fabs(double(Stretch(v[k], a)) - double(Stretch(v[k], b))));
    }
  }
  return worst;
}
}

TEST_CASE("contrast modes and VTK's values", "[contrast]")
{
  REQUIRE(!ContrastOnLIC(ContrastMode::Off));
  REQUIRE(!ContrastOnColor(ContrastMode::Off));
  REQUIRE(ContrastOnLIC(ContrastMode::LIC));
  REQUIRE(!ContrastOnColor(ContrastMode::LIC));
  REQUIRE(!ContrastOnLIC(ContrastMode::Color));
  REQUIRE(ContrastOnColor(ContrastMode::Color));
  REQUIRE(ContrastOnLIC(ContrastMode::Both));
  REQUIRE(ContrastOnColor(ContrastMode::Both));
  for (ContrastMode m :
    { ContrastMode::Off, ContrastMode::LIC, ContrastMode::Color, ContrastMode::Both })
  {
    REQUIRE(ContrastModeFromVTK(ContrastModeToVTK(m)) == m);
  }
  REQUIRE(ContrastModeToVTK(ContrastMode::Color) == 3);
  REQUIRE(ContrastModeToVTK(ContrastMode::Both) == 4);
  REQUIRE(ContrastModeFromVTK(2) == ContrastMode::Off);
  REQUIRE(ContrastModeFromVTK(-5) == ContrastMode::Off);
  REQUIRE(ContrastModeFromVTK(9) == ContrastMode::Both);
}

TEST_CASE("histogram bins, clamping and non-finite values", "[contrast]")
{
  ContrastHistogram h;
  h.Add(0.0f);
  h.Add(1.0f);
  h.Add(-0.5f);
  h.Add(2.0f);
  h.Add(0.5f);
  h.Add(std::numeric_limits<float>::quiet_NaN());
  h.Add(std::numeric_limits<float>::infinity());
  h.Add(-std::numeric_limits<float>::infinity());
  REQUIRE(h.Total == 5);
  REQUIRE(h.Count[0] == 2);
  REQUIRE(h.Count[ContrastHistogram::Bins - 1] == 2);
  REQUIRE(h.Count[ContrastHistogram::Bins / 2] == 1);
  REQUIRE(ContrastHistogram::BinOf(std::numeric_limits<float>::quiet_NaN()) == -1);

  // NaN does not change the bounds
  const std::vector<float> v = RandomValues(10000, 0.2f, 0.8f, 3);
  ContrastHistogram a = HistogramOf(v);
  const ContrastBounds b0 = RobustBounds(a, 0.0, 0.0);
  for (int k = 0; k < 100; ++k)
  {
    a.Add(std::numeric_limits<float>::quiet_NaN());
  }
  const ContrastBounds b1 = RobustBounds(a, 0.0, 0.0);
  REQUIRE(b1.Valid);
  REQUIRE(b1.Lo == b0.Lo);
  REQUIRE(b1.Hi == b0.Hi);

  h.Clear();
  REQUIRE(h.Total == 0);
  REQUIRE(std::all_of(h.Count.begin(), h.Count.end(), [](std::uint64_t c) { return c == 0; }));
}

TEST_CASE("histogram merge equals the histogram of the union", "[contrast]")
{
  const std::vector<float> a = RandomValues(5000, 0.0f, 1.0f, 11);
  const std::vector<float> b = RandomValues(7000, 0.1f, 0.6f, 12);
  std::vector<float> u = a;
  u.insert(u.end(), b.begin(), b.end());

  const ContrastHistogram ha = HistogramOf(a);
  const ContrastHistogram hb = HistogramOf(b);
  const ContrastHistogram hu = HistogramOf(u);
  ContrastHistogram merged = ha;
  merged.Merge(hb);
  REQUIRE(SameCounts(merged, hu));

  // what MPI_Allreduce(MPI_SUM) of Data() does: element-wise sums, then RecountTotal()
  ContrastHistogram summed;
  for (const ContrastHistogram* h : { &ha, &hb })
  {
    for (std::size_t i = 0; i < ContrastHistogram::Size(); ++i)
    {
      summed.Data()[i] += h->Data()[i];
    }
  }
  summed.RecountTotal();
  REQUIRE(SameCounts(summed, merged));
  const ContrastBounds bm = RobustBounds(merged, 0.1, 0.2);
  const ContrastBounds bs = RobustBounds(summed, 0.1, 0.2);
  REQUIRE(bm.Valid);
  REQUIRE(bs.Lo == bm.Lo);
  REQUIRE(bs.Hi == bm.Hi);

  // LICHistogramOf skips the -1 of uncovered pixels and accumulates
  std::vector<float> lic = a;
  lic.push_back(-1.0f);
  lic.push_back(-1.0f);
  lic.push_back(std::numeric_limits<float>::quiet_NaN());
  ContrastHistogram hl;
  LICHistogramOf(lic.data(), lic.size(), hl);
  REQUIRE(SameCounts(hl, ha));
  LICHistogramOf(b.data(), b.size(), hl);
  REQUIRE(SameCounts(hl, hu));
}

TEST_CASE("the LIC histogram leaves masked pixels out", "[contrast]")
{
  // alpha below 128 flags a masked pixel (the projection's mask flag); uncovered pixels (-1) and
  // NaN stay out as before; no colours: every covered pixel counts
  const std::vector<float> lic = { 0.1f, 0.9f, 0.5f, -1.0f, std::nanf(""), 0.7f };
  const std::vector<unsigned char> rgba = { 9, 9, 9, 255, 9, 9, 9, 0, 9, 9, 9, 127, 9, 9, 9, 0, 9,
    9, 9, 255, 9, 9, 9, 128 };
  ContrastHistogram masked, expected, all, allExpected;
  LICHistogramOf(lic.data(), rgba.data(), lic.size(), masked);
  expected.Add(0.1f);
  expected.Add(0.7f);
  REQUIRE(SameCounts(masked, expected));
  LICHistogramOf(lic.data(), nullptr, lic.size(), all);
  LICHistogramOf(lic.data(), lic.size(), allExpected);
  REQUIRE(SameCounts(all, allExpected));
  REQUIRE(all.Total == 4);
  // the specification's stretch: bounds from the unmasked pixels, applied to every covered one
  std::vector<float> img = lic;
  const ContrastBounds b = StretchCovered(img, 0.0, 0.0, rgba.data());
  REQUIRE(b.Valid);
  REQUIRE(b.Lo == Approx(0.1).margin(1.0 / ContrastHistogram::Bins));
  REQUIRE(b.Hi == Approx(0.7).margin(1.0 / ContrastHistogram::Bins));
  REQUIRE(img[1] == 1.0f); // masked, stretched and clamped all the same
  REQUIRE(img[3] == -1.0f);
}

TEST_CASE("robust bounds of a uniform ramp are its quantiles", "[contrast]")
{
  const int n = 100000;
  ContrastHistogram h;
  for (int k = 0; k < n; ++k)
  {
    h.Add(static_cast<float>((k + 0.5) / n));
  }
  for (double tail : { 0.005, 0.05, 0.2 })
  {
    const ContrastBounds b = RobustBounds(h, 0.0, 0.0, tail);
    REQUIRE(b.Valid);
    REQUIRE(std::fabs(b.Lo - tail) < BinWidth);
    REQUIRE(std::fabs(b.Hi - (1.0 - tail)) < BinWidth);
  }
  // a ramp over [0.25, 0.75]
  h.Clear();
  for (int k = 0; k < n; ++k)
  {
    h.Add(static_cast<float>(0.25 + 0.5 * (k + 0.5) / n));
  }
  const ContrastBounds b = RobustBounds(h, 0.0, 0.0, 0.1);
  REQUIRE(b.Valid);
  REQUIRE(std::fabs(b.Lo - 0.30) < BinWidth);
  REQUIRE(std::fabs(b.Hi - 0.70) < BinWidth);
  REQUIRE(Stretch(0.5f, b) == Approx(0.5).margin(2 * BinWidth / 0.4));
  REQUIRE(Stretch(0.1f, b) == 0.0f);
  REQUIRE(Stretch(0.9f, b) == 1.0f);
}

TEST_CASE("tail 0 gives the min and max within a bin", "[contrast]")
{
  const std::vector<float> v = RandomValues(20000, 0.2f, 0.7f, 5);
  const ContrastHistogram h = HistogramOf(v);
  const double mn = *std::min_element(v.begin(), v.end());
  const double mx = *std::max_element(v.begin(), v.end());
  const ContrastBounds b = RobustBounds(h, 0.0, 0.0, 0.0);
  REQUIRE(b.Valid);
  REQUIRE(b.Lo <= mn);
  REQUIRE(mn - b.Lo < BinWidth);
  REQUIRE(b.Hi >= mx);
  REQUIRE(b.Hi - mx < BinWidth);
}

TEST_CASE("factors follow m + f (M - m) and M - f (M - m)", "[contrast]")
{
  const std::vector<float> v = RandomValues(50000, 0.1f, 0.9f, 7);
  const ContrastHistogram h = HistogramOf(v);
  const ContrastBounds r = RobustBounds(h, 0.0, 0.0);
  REQUIRE(r.Valid);
  const double range = r.Hi - r.Lo;
  const double fs[][2] = { { 0.1, 0.2 }, { 0.0, 0.5 }, { 0.3, 0.0 }, { 0.45, 0.45 } };
  for (const auto& f : fs)
  {
    const ContrastBounds b = RobustBounds(h, f[0], f[1]);
    REQUIRE(b.Valid);
    REQUIRE(b.Lo == Approx(r.Lo + f[0] * range).margin(1e-12));
    REQUIRE(b.Hi == Approx(r.Hi - f[1] * range).margin(1e-12));
  }
  // factors are clamped to [0, 1]
  const ContrastBounds neg = RobustBounds(h, -0.5, -2.0);
  REQUIRE(neg.Valid);
  REQUIRE(neg.Lo == r.Lo);
  REQUIRE(neg.Hi == r.Hi);
  const ContrastBounds nan = RobustBounds(h, std::nan(""), 0.0);
  REQUIRE(nan.Lo == r.Lo);
  // m' >= M': identity
  REQUIRE(!RobustBounds(h, 0.6, 0.5).Valid);
  REQUIRE(!RobustBounds(h, 0.5, 0.5).Valid);
  REQUIRE(!RobustBounds(h, 2.0, 0.0).Valid);
  // a ramp with tail 0: m ~ 0, M ~ 1
  ContrastHistogram ramp;
  for (int k = 0; k < 10000; ++k)
  {
    ramp.Add(static_cast<float>((k + 0.5) / 10000));
  }
  const ContrastBounds b = RobustBounds(ramp, 0.1, 0.2, 0.0);
  REQUIRE(std::fabs(b.Lo - 0.1) < BinWidth);
  REQUIRE(std::fabs(b.Hi - 0.8) < BinWidth);
}

TEST_CASE("one pixel moved or removed does not change the stretch of the others", "[contrast]")
{
  const int w = 400;
  const int n = w * w;
  // values in [0.3, 0.7], so that a min/max stretch would jump when one pixel goes to 0 or 1
  const std::vector<float> v = RandomValues(n, 0.3f, 0.7f, 2024);
  const std::size_t kMin = std::min_element(v.begin(), v.end()) - v.begin();
  const std::size_t kMax = std::max_element(v.begin(), v.end()) - v.begin();
  const std::size_t kMid = n / 2 + 17;
  const double tol = 0.5 / 255.0;

  for (const double f : { 0.0, 0.1 })
  {
    const ContrastBounds b0 = RobustBounds(HistogramOf(v), f, f);
    REQUIRE(b0.Valid);
    for (const std::size_t k : { kMin, kMax, kMid })
    {
      for (const float to : { 1.0f, 0.0f })
      {
        std::vector<float> moved = v;
        moved[k] = to;
        const ContrastBounds b1 = RobustBounds(HistogramOf(moved), f, f);
        REQUIRE(b1.Valid);
        REQUIRE(MaxStretchChange(v, k, b0, b1) < tol);
      }
      std::vector<float> removed = v;
      removed.erase(removed.begin() + k);
      const ContrastBounds b2 = RobustBounds(HistogramOf(removed), f, f);
      REQUIRE(b2.Valid);
      REQUIRE(MaxStretchChange(v, k, b0, b2) < tol);
    }
  }

  // the min/max stretch (tail 0) fails the same test: the test tells them apart
  const ContrastBounds m0 = RobustBounds(HistogramOf(v), 0.0, 0.0, 0.0);
  std::vector<float> moved = v;
  moved[kMid] = 1.0f;
  const ContrastBounds m1 = RobustBounds(HistogramOf(moved), 0.0, 0.0, 0.0);
  REQUIRE(MaxStretchChange(v, kMid, m0, m1) > 10 * tol);
}

TEST_CASE("empty and constant images give identity bounds", "[contrast]")
{
  ContrastHistogram h;
  REQUIRE(!RobustBounds(h, 0.0, 0.0).Valid);
  REQUIRE(!RobustBounds(h, 0.0, 0.0, 0.0).Valid);
  // only uncovered pixels
  const std::vector<float> uncovered(100, -1.0f);
  LICHistogramOf(uncovered.data(), uncovered.size(), h);
  REQUIRE(h.Total == 0);
  REQUIRE(!RobustBounds(h, 0.0, 0.0).Valid);
  // only NaN
  h.Add(std::numeric_limits<float>::quiet_NaN());
  REQUIRE(!RobustBounds(h, 0.0, 0.0).Valid);
  for (const float c : { 0.0f, 0.37f, 1.0f })
  {
    ContrastHistogram k;
    for (int i = 0; i < 160000; ++i)
    {
      k.Add(c);
    }
    REQUIRE(!RobustBounds(k, 0.0, 0.0).Valid);
    REQUIRE(!RobustBounds(k, 0.0, 0.0, 0.0).Valid);
  }
  // identity
  const ContrastBounds id;
  REQUIRE(!id.Valid);
  REQUIRE(Stretch(0.3f, id) == 0.3f);
  REQUIRE(Stretch(1.7f, id) == 1.7f);
  REQUIRE(std::isnan(Stretch(std::numeric_limits<float>::quiet_NaN(), id)));
  ContrastBounds b;
  b.Lo = 0.25;
  b.Hi = 0.75;
  b.Valid = true;
  REQUIRE(Stretch(0.5f, b) == 0.5f);
  REQUIRE(Stretch(0.0f, b) == 0.0f);
  REQUIRE(Stretch(0.875f, b) == 1.0f);
  REQUIRE(Stretch(0.375f, b) == 0.25f);
}

TEST_CASE("HSL round trip and known colours", "[contrast]")
{
  const int steps = 20;
  double worst = 0.0;
  for (int i = 0; i <= steps; ++i)
  {
    for (int j = 0; j <= steps; ++j)
    {
      for (int k = 0; k <= steps; ++k)
      {
        const float rgb[3] = { float(i) / steps, float(j) / steps, float(k) / steps };
        float hsl[3], back[3];
        RGBToHSL(rgb, hsl);
        REQUIRE(hsl[0] >= 0.0f);
        REQUIRE(hsl[0] < 1.0f);
        REQUIRE(hsl[1] >= 0.0f);
        REQUIRE(hsl[1] <= 1.0f);
        REQUIRE(hsl[2] == Approx(Lightness(rgb)).margin(1e-7));
        HSLToRGB(hsl, back);
        for (int c = 0; c < 3; ++c)
        {
          worst = std::max(worst, std::fabs(double(back[c]) - rgb[c]));
        }
      }
    }
  }
  REQUIRE(worst <= 1e-6);

  const float red[3] = { 1, 0, 0 }, blue[3] = { 0, 0, 1 }, grey[3] = { 0.4f, 0.4f, 0.4f };
  const float dark[3] = { 0.2f, 0.4f, 0.2f };
  float hsl[3];
  RGBToHSL(red, hsl);
  REQUIRE(hsl[0] == Approx(0.0).margin(1e-7));
  REQUIRE(hsl[1] == Approx(1.0));
  REQUIRE(hsl[2] == Approx(0.5));
  RGBToHSL(blue, hsl);
  REQUIRE(hsl[0] == Approx(2.0 / 3.0));
  RGBToHSL(grey, hsl);
  REQUIRE(hsl[1] == 0.0f);
  REQUIRE(hsl[2] == Approx(0.4));
  RGBToHSL(dark, hsl); // green hue, L 0.3, S 0.2 / 0.6
  REQUIRE(hsl[0] == Approx(1.0 / 3.0));
  REQUIRE(hsl[1] == Approx(1.0 / 3.0));
  REQUIRE(hsl[2] == Approx(0.3));
}

TEST_CASE("stretching the lightness", "[contrast]")
{
  const ContrastBounds invalid;
  ContrastBounds unit;
  unit.Lo = 0.0;
  unit.Hi = 1.0;
  unit.Valid = true;
  const int steps = 10;
  for (int i = 0; i <= steps; ++i)
  {
    for (int j = 0; j <= steps; ++j)
    {
      for (int k = 0; k <= steps; ++k)
      {
        const float rgb[3] = { float(i) / steps, float(j) / steps, float(k) / steps };
        float a[3] = { rgb[0], rgb[1], rgb[2] };
        StretchLightness(a, invalid);
        REQUIRE((a[0] == rgb[0] && a[1] == rgb[1] && a[2] == rgb[2]));
        float b[3] = { rgb[0], rgb[1], rgb[2] };
        StretchLightness(b, unit);
        for (int c = 0; c < 3; ++c)
        {
          REQUIRE(std::fabs(b[c] - rgb[c]) <= 1e-6);
        }
      }
    }
  }

  ContrastBounds b;
  b.Lo = 0.25;
  b.Hi = 0.75;
  b.Valid = true;
  float grey[3] = { 0.5f, 0.5f, 0.5f };
  StretchLightness(grey, b);
  REQUIRE(grey[0] == Approx(0.5));
  float darkGrey[3] = { 0.2f, 0.2f, 0.2f };
  StretchLightness(darkGrey, b);
  REQUIRE(darkGrey[1] == 0.0f);
  // a green of L 0.3, S 1/3: L -> 0.1, hue and saturation kept
  float green[3] = { 0.2f, 0.4f, 0.2f };
  float before[3], after[3];
  RGBToHSL(green, before);
  StretchLightness(green, b);
  RGBToHSL(green, after);
  REQUIRE(after[0] == Approx(before[0]).margin(1e-6));
  REQUIRE(after[1] == Approx(before[1]).margin(1e-6));
  REQUIRE(after[2] == Approx(0.1).margin(1e-6));
  REQUIRE(green[0] == Approx(0.1 * (1 - 1.0 / 3.0)).margin(1e-6)); // L (1 - S)
  REQUIRE(green[1] == Approx(0.1 * (1 + 1.0 / 3.0)).margin(1e-6)); // L (1 + S)
}

TEST_CASE("LIC mapped onto the colour (ColorMode Multiply)", "[contrast]")
{
  const auto map = [](float r, float g, float b, float lic, float bias) {
    std::array<float, 3> c = { r, g, b };
    MapLICOntoLightness(c.data(), lic, bias);
    return c;
  };
  const auto near = [](const std::array<float, 3>& c, double r, double g, double b) {
    return std::fabs(c[0] - r) < 1e-6 && std::fabs(c[1] - g) < 1e-6 && std::fabs(c[2] - b) < 1e-6;
  };
  REQUIRE(near(map(0.8f, 0.4f, 0.2f, 0.5f, 0.0f), 0.4, 0.2, 0.1));
  REQUIRE(near(map(0.8f, 0.4f, 0.2f, 0.5f, 0.25f), 0.6, 0.3, 0.15));
  REQUIRE(near(map(0.8f, 0.4f, 0.2f, 0.9f, 0.5f), 0.8, 0.4, 0.2));  // factor clamped to 1
  REQUIRE(near(map(0.8f, 0.4f, 0.2f, 0.1f, -0.5f), 0.0, 0.0, 0.0)); // factor clamped to 0
  REQUIRE(near(map(0.8f, 0.4f, 0.2f, 0.5f, 3.0f), 0.8, 0.4, 0.2));  // bias clamped to 1
  REQUIRE(near(map(0.8f, 0.4f, 0.2f, 1.0f, -3.0f), 0.0, 0.0, 0.0)); // bias clamped to -1
  REQUIRE(near(map(1.0f, 1.0f, 1.0f, 0.3f, 0.0f), 0.3, 0.3, 0.3));
  REQUIRE(near(map(0.8f, 0.4f, 0.2f, std::nanf(""), 0.0f), 0.8, 0.4, 0.2));

  // the lightness is multiplied by the factor, the hue kept
  const float c0[3] = { 0.8f, 0.4f, 0.2f };
  const std::array<float, 3> c1 = map(0.8f, 0.4f, 0.2f, 0.6f, 0.1f);
  float h0[3], h1[3];
  RGBToHSL(c0, h0);
  RGBToHSL(c1.data(), h1);
  REQUIRE(h1[2] == Approx(0.7 * h0[2]).margin(1e-6));
  REQUIRE(h1[0] == Approx(h0[0]).margin(1e-6));
}

TEST_CASE("CIELAB round trip and known colours", "[contrast]")
{
  float lab[3], rgb[3];
  const float white[3] = { 1, 1, 1 }, black[3] = { 0, 0, 0 }, red[3] = { 1, 0, 0 };
  RGBToLab(white, lab);
  REQUIRE(lab[0] == Approx(100).margin(1e-2));
  REQUIRE(std::fabs(lab[1]) < 1e-2);
  REQUIRE(std::fabs(lab[2]) < 1e-2);
  RGBToLab(black, lab);
  REQUIRE(lab[0] == Approx(0).margin(1e-3));
  RGBToLab(red, lab); // sRGB red: L* 53.24, a* 80.09, b* 67.20
  REQUIRE(lab[0] == Approx(53.24).margin(0.05));
  REQUIRE(lab[1] == Approx(80.09).margin(0.05));
  REQUIRE(lab[2] == Approx(67.20).margin(0.05));
  for (float r : { 0.0f, 0.2f, 0.55f, 1.0f })
  {
    for (float g : { 0.0f, 0.4f, 0.9f })
    {
      for (float b : { 0.1f, 0.7f })
      {
        const float c[3] = { r, g, b };
        RGBToLab(c, lab);
        LabToRGB(lab, rgb);
        for (int k = 0; k < 3; ++k)
        {
          REQUIRE(rgb[k] == Approx(c[k]).margin(1e-4));
        }
      }
    }
  }
}

TEST_CASE("LIC onto the CIELAB lightness (ColorMode Lightness)", "[contrast]")
{
  const auto shade = [](const float c[3], float lic, float intensity, float lab[3]) {
    float o[3] = { c[0], c[1], c[2] };
    ShadeColor(o, lic, 2, intensity, 0.0f);
    RGBToLab(o, lab);
  };
  // a colour inside the gamut at every lightness reached: hue and chroma kept, lightness moved
  const float muted[3] = { 0.45f, 0.5f, 0.6f };
  float lab0[3], lab[3];
  RGBToLab(muted, lab0);
  shade(muted, 0.7f, 0.8f, lab);
  REQUIRE(lab[0] == Approx(lab0[0] + 100 * 0.8 * 0.2).margin(0.2));
  REQUIRE(lab[1] == Approx(lab0[1]).margin(0.3));
  REQUIRE(lab[2] == Approx(lab0[2]).margin(0.3));
  shade(muted, 0.5f, 0.8f, lab); // the LIC's mean: the colour itself
  REQUIRE(lab[0] == Approx(lab0[0]).margin(0.2));
  shade(muted, 0.9f, 0.0f, lab); // intensity 0: the colour itself
  REQUIRE(lab[0] == Approx(lab0[0]).margin(0.2));
  REQUIRE(lab[1] == Approx(lab0[1]).margin(0.3));

  // a saturated colour pushed out of the gamut: the hue kept, the chroma reduced, not the lightness
  const float red[3] = { 0.9f, 0.1f, 0.1f };
  RGBToLab(red, lab0);
  shade(red, 1.0f, 0.8f, lab);
  const double h0 = std::atan2(lab0[2], lab0[1]), h1 = std::atan2(lab[2], lab[1]);
  REQUIRE(lab[0] == Approx(std::min(100.0, lab0[0] + 40.0)).margin(0.5));
  REQUIRE(std::fabs(h1 - h0) < 0.05);
  REQUIRE(std::hypot(lab[1], lab[2]) < std::hypot(lab0[1], lab0[2]));
  // a grey stays grey; non-finite input leaves the colour alone
  const float grey[3] = { 0.5f, 0.5f, 0.5f };
  shade(grey, 0.0f, 1.0f, lab);
  REQUIRE(std::hypot(lab[1], lab[2]) < 0.05);
  float o[3] = { 0.3f, 0.6f, 0.2f };
  LICOntoCIELightness(o, std::nanf(""), 0.8f);
  REQUIRE(o[0] == 0.3f);
  REQUIRE(o[1] == 0.6f);
}
