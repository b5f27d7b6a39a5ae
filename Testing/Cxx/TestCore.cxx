// SPDX-License-Identifier: BSD-3-Clause
// Unit tests of the pure C++ core: noise, CPU reference LIC, image metrics.
#include <catch2/catch.hpp>

#include "psl_frame_settings.h"
#include "psl_image_metrics.h"
#include "psl_lic_reference.h"
#include "psl_mask.h"
#include "psl_noise.h"
#include "psl_progressive.h"
#include "psl_stripes.h"
#include "psl_tiles.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>
#include <vector>

using namespace psl;

namespace {
VectorImage UniformField(int w, int h, float vx, float vy)
{
  VectorImage f;
  f.Width = w;
  f.Height = h;
  f.Vectors.assign(2 * w * h, 0.0f);
  f.Covered.assign(w * h, 1);
  for (int k = 0; k < w * h; ++k)
  {
    f.Vectors[2 * k] = vx;
    f.Vectors[2 * k + 1] = vy;
  }
  return f;
}
}

TEST_CASE("generated noise: the built-in's controls, per global pixel", "[noise]")
{
  std::string warnings;
  NoiseParams p = SanitizeNoise(NoiseParams(), 400, 300, warnings);
  REQUIRE(warnings.empty());
  // anchored: a rank's rectangle holds the whole view's values; periodic in TextureSize
  std::vector<float> full, part;
  FillGeneratedNoise(full, 0, 0, 300, 200, p);
  FillGeneratedNoise(part, 37, 150, 20, 10, p);
  for (int j = 0; j < 10; ++j)
  {
    for (int i = 0; i < 20; ++i)
    {
      REQUIRE(part[j * 20 + i] == full[(j + 150) * 300 + i + 37]);
    }
  }
  REQUIRE(NoiseValue(5, 9, p) == NoiseValue(5 + 128, 9 - 256, p));
  // grains of 4x4 pixels; values in [Min, Max] on Levels levels
  p.GrainSize = 4;
  p.Levels = 5;
  p.Min = 0.2;
  p.Max = 0.6;
  int distinct = 0;
  std::vector<float> seen;
  for (int y = 0; y < 64; ++y)
  {
    for (int x = 0; x < 64; ++x)
    {
      const float v = NoiseValue(x, y, p);
      REQUIRE(v == NoiseValue(x - x % 4, y - y % 4, p));
      REQUIRE(v >= 0.2f - 1e-6f);
      REQUIRE(v <= 0.6f + 1e-6f);
      if (std::find(seen.begin(), seen.end(), v) == seen.end())
      {
        seen.push_back(v);
        ++distinct;
      }
    }
  }
  REQUIRE(distinct <= 5);
  REQUIRE(distinct >= 3);
  // impulse noise: about the probability's share of grains take a value, the rest the background
  p = NoiseParams();
  p.Type = 0;
  p.GrainSize = 1;
  p.ImpulseProbability = 0.1;
  p.ImpulseBackground = 0.0;
  p.Min = 0.5;
  p.Max = 1.0;
  int hits = 0;
  for (int y = 0; y < 100; ++y)
  {
    for (int x = 0; x < 100; ++x)
    {
      hits += NoiseValue(x, y, p) > 0.0f ? 1 : 0;
    }
  }
  REQUIRE(hits > 800);
  REQUIRE(hits < 1200);
  // Perlin: in [0, 1], smoother than white noise (neighbours closer)
  p = NoiseParams();
  p.Type = 2;
  p.GrainSize = 16;
  double dPerlin = 0, dWhite = 0;
  NoiseParams white = p;
  white.Type = 0;
  white.GrainSize = 1;
  for (int x = 0; x < 1000; ++x)
  {
    const float v = NoiseValue(x, 3, p);
    REQUIRE(v >= 0.0f);
    REQUIRE(v <= 1.0f);
    dPerlin += std::abs(NoiseValue(x + 1, 3, p) - v);
    dWhite += std::abs(NoiseValue(x + 1, 3, white) - NoiseValue(x, 3, white));
  }
  REQUIRE(dPerlin < 0.5 * dWhite);
  // bad values: clamped or replaced, with a warning each
  NoiseParams bad;
  bad.TextureSize = 0;
  bad.GrainSize = 1000000;
  bad.Min = std::numeric_limits<double>::quiet_NaN();
  bad.Levels = 0;
  bad.ImpulseProbability = 7;
  warnings.clear();
  const NoiseParams fixed = SanitizeNoise(bad, 200, 100, warnings);
  REQUIRE(fixed.TextureSize == 2);
  REQUIRE(fixed.GrainSize == 2);
  REQUIRE(fixed.Min == 0.0);
  REQUIRE(fixed.Levels == 1);
  REQUIRE(fixed.ImpulseProbability == 1.0);
  REQUIRE(warnings.find("NoiseTextureSize") != std::string::npos);
  REQUIRE(warnings.find("NoiseGrainSize") != std::string::npos);
  REQUIRE(warnings.find("MinNoiseValue") != std::string::npos);
  REQUIRE(warnings.find("NumberOfNoiseLevels") != std::string::npos);
  REQUIRE(warnings.find("ImpulseNoiseProbability") != std::string::npos);
  warnings.clear();
  bad = NoiseParams();
  bad.TextureSize = 4096;
  bad.GrainSize = 1000;
  REQUIRE(SanitizeNoise(bad, 200, 100, warnings).GrainSize == 200);
  REQUIRE(warnings.find("larger than the view") != std::string::npos);
}

TEST_CASE("noise is deterministic and anchored in screen space", "[noise]")
{
  std::vector<std::uint8_t> full, part;
  FillNoise(full, 0, 0, 64, 48, 7);
  FillNoise(part, 10, 20, 16, 8, 7);
  for (int j = 0; j < 8; ++j)
  {
    for (int i = 0; i < 16; ++i)
    {
      REQUIRE(part[j * 16 + i] == full[(j + 20) * 64 + i + 10]);
    }
  }
  std::vector<std::uint8_t> other;
  FillNoise(other, 0, 0, 64, 48, 8);
  REQUIRE(other != full);
  // roughly uniform: mean near 127.5, every quarter of the range used
  std::vector<std::uint8_t> big;
  FillNoise(big, 0, 0, 256, 256, 1);
  double mean = 0;
  int quarters[4] = { 0, 0, 0, 0 };
  for (auto b : big)
  {
    mean += b;
    quarters[b / 64]++;
  }
  mean /= big.size();
  REQUIRE(mean == Approx(127.5).margin(1.5));
  for (int q : quarters)
  {
    REQUIRE(q == Approx(big.size() / 4.0).epsilon(0.03));
  }
}

TEST_CASE("reference LIC of a uniform horizontal field averages the row", "[lic]")
{
  const int w = 64, h = 4;
  VectorImage f = UniformField(w, h, 1.0f, 0.0f);
  std::vector<std::uint8_t> nb;
  FillNoise(nb, 0, 0, w, h, 3);
  const std::vector<float> noise = NoiseToFloat(nb);
  for (Integrator m : { Integrator::Euler, Integrator::RK2, Integrator::RK4 })
  {
    LICParams p;
    p.Steps = 5;
    p.StepSize = 1.0;
    p.Method = m;
    std::vector<float> out;
    ReferenceLIC(f, noise.data(), p, out);
    const int i = 30, j = 2;
    double expect = 0;
    for (int k = -5; k <= 5; ++k)
    {
      expect += noise[j * w + i + k];
    }
    expect /= 11;
    REQUIRE(out[j * w + i] == Approx(expect).margin(1e-6));
    // near the left edge the streamline leaves the image: fewer samples, still an average
    double e2 = 0;
    for (int k = 0; k <= 7; ++k)
    {
      e2 += noise[j * w + k];
    }
    REQUIRE(out[j * w + 2] == Approx(e2 / 8).margin(1e-6));
  }
}

TEST_CASE("reference LIC: zero, NaN and Inf vectors give defined values", "[lic]")
{
  const int w = 16, h = 16;
  VectorImage f = UniformField(w, h, 0.0f, 0.0f);
  f.Vectors[2 * (5 * w + 5)] = std::numeric_limits<float>::quiet_NaN();
  f.Vectors[2 * (6 * w + 6) + 1] = std::numeric_limits<float>::infinity();
  f.Covered[0] = 0;
  std::vector<std::uint8_t> nb;
  FillNoise(nb, 0, 0, w, h, 1);
  const auto noise = NoiseToFloat(nb);
  LICParams p;
  std::vector<float> out;
  ReferenceLIC(f, noise.data(), p, out);
  REQUIRE(out[0] == -1.0f);
  for (int k = 1; k < w * h; ++k)
  {
    REQUIRE(std::isfinite(out[k]));
    REQUIRE(out[k] == Approx(noise[k]).margin(1e-6)); // streamline stays: the pixel's own noise
  }
}

TEST_CASE("integrators: RK4 follows a rotation far better than Euler", "[lic]")
{
  // image-space rigid rotation about the centre (32, 32): v = (-(y-32), x-32) / 10
  const int w = 64, h = 64;
  VectorImage f;
  f.Width = w;
  f.Height = h;
  f.Vectors.resize(2 * w * h);
  f.Covered.assign(w * h, 1);
  for (int j = 0; j < h; ++j)
  {
    for (int i = 0; i < w; ++i)
    {
      f.Vectors[2 * (j * w + i)] = -((j + 0.5f) - 32.0f) / 10.0f;
      f.Vectors[2 * (j * w + i) + 1] = ((i + 0.5f) - 32.0f) / 10.0f;
    }
  }
  auto radiusError = [&](Integrator m) {
    double p[2] = { 32.0 + 10.0, 32.0 };
    for (int s = 0; s < 40; ++s)
    {
      REQUIRE(Advance(f, m, 0.5, p));
    }
    return std::fabs(std::hypot(p[0] - 32.0, p[1] - 32.0) - 10.0);
  };
  const double eEuler = radiusError(Integrator::Euler);
  const double eRK2 = radiusError(Integrator::RK2);
  const double eRK4 = radiusError(Integrator::RK4);
  REQUIRE(eEuler > 0.1);
  REQUIRE(eRK2 < eEuler);
  REQUIRE(eRK4 < 1e-4);
}

TEST_CASE("Hann kernel weights the centre most", "[lic]")
{
  const int w = 64, h = 1;
  VectorImage f = UniformField(w, h, 1.0f, 0.0f);
  std::vector<float> noise(w, 0.0f);
  noise[32] = 1.0f;
  LICParams p;
  p.Steps = 4;
  p.StepSize = 1.0;
  p.Weights = Kernel::Hann;
  std::vector<float> out;
  ReferenceLIC(f, noise.data(), p, out);
  REQUIRE(out[32] > out[33]);
  REQUIRE(out[33] > out[35]);
  REQUIRE(out[36] > 0.0f);
  REQUIRE(out[37] == 0.0f);
}

TEST_CASE("parameter sanitising", "[lic]")
{
  LICParams p;
  p.Steps = -3;
  p.StepSize = -1;
  auto q = SanitizeParams(p, 0.25);
  REQUIRE(q.Steps == 0);
  REQUIRE(q.StepSize == 0.25);
  p.Steps = 100000;
  p.StepSize = std::numeric_limits<double>::quiet_NaN();
  q = SanitizeParams(p, 0.5);
  REQUIRE(q.Steps == MaxSteps);
  REQUIRE(q.StepSize == 0.5);
}

TEST_CASE("contrast stretch and high-pass", "[lic]")
{
  std::vector<float> img = { -1.0f, 0.2f, 0.4f, 0.6f };
  double r[2];
  REQUIRE(CoveredRange(img, r));
  REQUIRE(r[0] == Approx(0.2));
  REQUIRE(r[1] == Approx(0.6));
  Stretch(img, r);
  REQUIRE(img[0] == -1.0f);
  REQUIRE(img[1] == Approx(0.0));
  REQUIRE(img[3] == Approx(1.0));
  std::vector<float> flat(9, 0.5f), hp;
  HighPass(flat, 3, 3, hp);
  for (float v : hp)
  {
    REQUIRE(v == Approx(0.5));
  }
  std::vector<float> none = { -1.0f, -1.0f };
  REQUIRE_FALSE(CoveredRange(none, r));
  // the built-in's kernel: 9 v - the 8 neighbours, clamped; pixels with an uncovered neighbour or
  // on the image's edge keep their value
  std::vector<float> bump(16, 0.5f);
  bump[1 * 4 + 1] = 0.55f;
  bump[2 * 4 + 2] = 0.45f;
  bump[1 * 4 + 2] = 0.9f; // (2,1): 9 * 0.9 - (0.55 + 0.45 + 6 * 0.5) = 4.1 -> clamped to 1
  HighPass(bump, 4, 4, hp);
  REQUIRE(hp[1 * 4 + 1] == Approx(9 * 0.55 - (6 * 0.5 + 0.9 + 0.45)));
  REQUIRE(hp[2 * 4 + 2] == Approx(0.0)); // 4.05 - (6 * 0.5 + 0.55 + 0.9) < 0: clamped
  REQUIRE(hp[1 * 4 + 2] == Approx(1.0));
  REQUIRE(hp[0] == Approx(0.5)); // on the edge: unfiltered
  bump[2 * 4 + 3] = -1.0f;       // an uncovered neighbour of (2,2)
  HighPass(bump, 4, 4, hp);
  REQUIRE(hp[2 * 4 + 2] == Approx(0.45));
  REQUIRE(hp[2 * 4 + 3] == -1.0f);
}

TEST_CASE("anti-aliasing", "[lic]")
{
  // 5x5 of 0.5, one pass: the horizontal pass scales inner columns by 0.99, the vertical inner rows
  std::vector<float> img(25, 0.5f);
  AntiAlias(img, 5, 5, 1);
  const float s = 0.141421356f * 2 + 0.707106781f;
  REQUIRE(img[2 * 5 + 2] == Approx(0.5 * s * s));
  REQUIRE(img[2 * 5 + 0] == Approx(0.5 * s)); // left edge: only the vertical pass
  REQUIRE(img[0] == Approx(0.5));             // corner: neither
  // an uncovered neighbour keeps the pixel's value in that direction; uncovered pixels stay
  std::vector<float> hole(25, 0.5f);
  hole[2 * 5 + 3] = -1.0f;
  AntiAlias(hole, 5, 5, 1);
  REQUIRE(hole[2 * 5 + 3] == -1.0f);
  // horizontal kept; vertical filtered, over the horizontally filtered pixels above and below
  REQUIRE(hole[2 * 5 + 2] == Approx(2 * 0.141421356 * 0.5 * s + 0.707106781 * 0.5));
  // more passes smooth a step; the pass count is clamped
  std::vector<float> step(100), ref;
  for (int k = 0; k < 100; ++k)
  {
    step[k] = (k % 10) < 5 ? 0.0f : 1.0f;
  }
  ref = step;
  AntiAlias(step, 10, 10, 3);
  REQUIRE(step[4] > 0.05f);
  REQUIRE(step[5] < 0.95f);
  std::vector<float> many = ref, clamped = ref;
  AntiAlias(many, 10, 10, 1000);
  AntiAlias(clamped, 10, 10, MaxAntiAliasPasses);
  REQUIRE(many == clamped);
}

TEST_CASE("settings that cannot have an effect are named", "[settings]")
{
  psl::FrameSettings s;
  CHECK(psl::IneffectiveSettings(s).empty());
  s.EnhancedLIC = false;
  s.NoiseGrainSize = 8; // generated noise off
  REQUIRE(psl::IneffectiveSettings(s).size() == 1);
  CHECK(psl::IneffectiveSettings(s)[0].find("GenerateNoiseTexture") != std::string::npos);
  s.GenerateNoiseTexture = true;
  CHECK(psl::IneffectiveSettings(s).empty());
  s.MaxNoiseValue = 0.5;
  CHECK(psl::IneffectiveSettings(s).empty());
  s.EnhanceContrast = 1; // under the LIC stretch
  REQUIRE(psl::IneffectiveSettings(s).size() == 1);
  CHECK(psl::IneffectiveSettings(s)[0].find("contrast") != std::string::npos);
  s.EnhanceContrast = 0;
  CHECK(psl::IneffectiveSettings(s).empty());
  s.EnhancedLIC = true; // its first pass is not stretched (as the built-in): the range shows
  CHECK(psl::IneffectiveSettings(s).empty());
  s.RobustContrast = true; // ... unless asked to
  CHECK(psl::IneffectiveSettings(s).size() == 1);
  s.RobustContrast = false;
  s.EnhancedLIC = false;
  s.NoiseType = 2; // Perlin ignores the range
  REQUIRE(psl::IneffectiveSettings(s).size() == 1);
  CHECK(psl::IneffectiveSettings(s)[0].find("Perlin") != std::string::npos);
  psl::FrameSettings c;
  c.MapModeBias = 0.1;                       // blend
  c.LowColorContrastEnhancementFactor = 0.1; // colour stretch off
  CHECK(psl::IneffectiveSettings(c).size() == 2);
  c.ColorMode = 1;
  c.EnhanceContrast = 3; // ENHANCE_CONTRAST_COLOR
  CHECK(psl::IneffectiveSettings(c).empty());
  c.LICIntensity = 0.5; // multiply ignores it
  CHECK(psl::IneffectiveSettings(c).size() == 1);
}

TEST_CASE("masking: the magnitude, the flag, the colour, bad values", "[mask]")
{
  // a vector along the normal has no tangential part; a vector in the screen plane keeps it
  const double n[3] = { 0, 0, 1 }, along[3] = { 0, 0, 2 }, inPlane[3] = { 3, 4, 0 };
  CHECK(psl::MaskMagnitude(along, n, true) == Approx(0.0).margin(1e-12));
  CHECK(psl::MaskMagnitude(along, n, false) == Approx(2.0));
  CHECK(psl::MaskMagnitude(inPlane, n, true) == Approx(5.0));
  // a tilted surface: the tangential part's screen x and y only
  const double tilted[3] = { 0, 0.6, 0.8 }, v[3] = { 1, 0, 0 };
  CHECK(psl::MaskMagnitude(v, tilted, true) == Approx(1.0));
  CHECK(psl::Masked(0.0, 0.0)); // the default threshold masks pixels without flow
  CHECK_FALSE(psl::Masked(1e-9, 0.0));
  CHECK(psl::Masked(std::numeric_limits<double>::quiet_NaN(), 1.0));
  psl::MaskParams p;
  p.Intensity = 0.5;
  p.Color[0] = 1.0;
  p.Color[1] = 0.0;
  p.Color[2] = 0.0;
  float rgb[3] = { 0.2f, 0.4f, 0.6f };
  psl::MaskedColor(rgb, p);
  CHECK(rgb[0] == Approx(0.6));
  CHECK(rgb[1] == Approx(0.2));
  CHECK(rgb[2] == Approx(0.3));
  std::string warnings;
  psl::MaskParams bad;
  bad.Threshold = std::numeric_limits<double>::quiet_NaN();
  bad.Intensity = 3;
  bad.Color[1] = -1;
  const psl::MaskParams fixed = psl::SanitizeMask(bad, warnings);
  CHECK(fixed.Threshold == 0.0);
  CHECK(fixed.Intensity == 1.0);
  CHECK(fixed.Color[1] == 0.0);
  CHECK(warnings.find("MaskThreshold") != std::string::npos);
  CHECK(warnings.find("MaskIntensity") != std::string::npos);
  CHECK(warnings.find("MaskColor green") != std::string::npos);
}

TEST_CASE("LIC pipeline margins", "[stripes]")
{
  // single pass: the streamlines' reach only; anti-aliasing adds one row a pass
  LICMargins m = LICPipelineMargins(40, 0.25, 1.0, 1.0, false, 0);
  REQUIRE(m.Zone == BufferZoneRows(40, 0.25));
  REQUIRE(m.FirstPass == 0);
  m = LICPipelineMargins(40, 0.25, 1.0, 1.0, false, 3);
  REQUIRE(m.FirstPass == 3);
  REQUIRE(m.Zone == 3 + 11);
  // enhanced: the second pass's reach (20 steps: 6 rows) and the high-pass's row before the first
  m = LICPipelineMargins(40, 0.25, 1.0, 1.0, true, 2);
  REQUIRE(EnhancedSecondPassSteps(40) == 20);
  REQUIRE(m.SecondPass == 2);
  REQUIRE(m.HighPass == 2 + 6);
  REQUIRE(m.FirstPass == 2 + 6 + 1);
  REQUIRE(m.Zone == 2 + 6 + 1 + 11);
  // buffer zones off
  m = LICPipelineMargins(40, 0.25, 1.0, 0.0, true, 2);
  REQUIRE(m.Zone == 0);
  REQUIRE(m.FirstPass == 0);
  // halo exchange: the first pass on the owned rows only, the high-pass's rows from neighbours
  m = LICPipelineMargins(40, 0.25, 1.0, 1.0, true, 2, true);
  REQUIRE(m.FirstPass == 0);
  REQUIRE(m.HighPass == 2 + 6);
  REQUIRE(m.Halo == 2 + 6 + 1);
  REQUIRE(m.Zone == 11);
  m = LICPipelineMargins(40, 0.25, 1.0, 1.0, true, 0, true);
  REQUIRE(m.Halo == 7);
  REQUIRE(m.Zone == 11);
  // long second passes: the halo outgrows the first pass's reach
  m = LICPipelineMargins(4, 1.0, 1.0, 1.0, true, 3, true);
  REQUIRE(m.Halo == 3 + 3 + 1);
  REQUIRE(m.Zone == 7);
  // the single-pass LIC exchanges nothing
  m = LICPipelineMargins(40, 0.25, 1.0, 1.0, false, 2, true);
  REQUIRE(m.Halo == 0);
  REQUIRE(m.FirstPass == 2);
  REQUIRE(m.Zone == 2 + 11);
}

namespace {
// Every rank's halo rows, and who sends them, checked against the boundaries.
void CheckHalo(const std::vector<int>& b, int halo)
{
  const int n = static_cast<int>(b.size()) - 1, height = b.back();
  std::vector<HaloPlan> plans;
  for (int r = 0; r < n; ++r)
  {
    plans.push_back(PlanHalo(b, r, halo));
  }
  for (int r = 0; r < n; ++r)
  {
    const RowRange own = StripeRows(b, r);
    // the rows received: exactly the halo rows, each once, from the rank that owns it
    std::vector<int> got(static_cast<std::size_t>(height), 0);
    for (const RowTransfer& t : plans[r].Receives)
    {
      const RowRange theirs = StripeRows(b, t.Peer);
      REQUIRE(t.Peer != r);
      REQUIRE(t.Rows.Begin >= theirs.Begin);
      REQUIRE(t.Rows.End <= theirs.End);
      for (int y = t.Rows.Begin; y < t.Rows.End; ++y)
      {
        ++got[y];
      }
      // the matching send
      int matches = 0;
      for (const RowTransfer& s : plans[t.Peer].Sends)
      {
        matches += s.Peer == r && s.Rows.Begin == t.Rows.Begin && s.Rows.End == t.Rows.End;
      }
      REQUIRE(matches == 1);
    }
    for (int y = 0; y < height; ++y)
    {
      const bool wanted = !own.Empty() && ((y < own.Begin && y >= own.Begin - halo) ||
                                            (y >= own.End && y < own.End + halo));
      REQUIRE(got[y] == (wanted ? 1 : 0));
    }
    // every send is some receive of its peer
    for (const RowTransfer& s : plans[r].Sends)
    {
      int matches = 0;
      for (const RowTransfer& t : plans[s.Peer].Receives)
      {
        matches += t.Peer == r && s.Rows.Begin == t.Rows.Begin && s.Rows.End == t.Rows.End;
      }
      REQUIRE(matches == 1);
    }
  }
}
}

TEST_CASE("halo exchange plan", "[stripes]")
{
  CheckHalo({ 0, 100, 200, 300 }, 7);
  CheckHalo({ 0, 40, 44, 46, 60, 100 }, 7);     // stripes thinner than the halo: several senders
  CheckHalo({ 0, 0, 50, 50, 50, 100, 100 }, 9); // empty stripes send and receive nothing
  CheckHalo({ 0, 3 }, 7);                       // one rank
  CheckHalo({ 0, 1, 2, 3, 4, 5, 6, 7 }, 3);     // one row a rank
  // the two-stripe case by hand
  const HaloPlan p = PlanHalo({ 0, 100, 200 }, 0, 7);
  REQUIRE(p.Sends.size() == 1);
  REQUIRE(p.Sends[0].Peer == 1);
  REQUIRE(p.Sends[0].Rows.Begin == 93);
  REQUIRE(p.Sends[0].Rows.End == 100);
  REQUIRE(p.Receives.size() == 1);
  REQUIRE(p.Receives[0].Rows.Begin == 100);
  REQUIRE(p.Receives[0].Rows.End == 107);
  REQUIRE(PlanHalo({ 0, 100, 200 }, 0, 0).Receives.empty());
}

TEST_CASE("image metrics", "[metrics]")
{
  const int w = 10, h = 20;
  std::vector<float> a(w * h, 0.5f), b(w * h, 0.5f);
  std::vector<std::uint8_t> mask(w * h, 1);
  for (int i = 0; i < w; ++i)
  {
    b[12 * w + i] += 8.0f / 255.0f; // one bad row
  }
  ErrorStats s = CompareImages(a.data(), b.data(), mask.data(), w, h);
  REQUIRE(s.Count == static_cast<std::size_t>(w * h));
  REQUIRE(s.Max == Approx(8.0 / 255.0));
  REQUIRE(s.Mean == Approx(8.0 / 255.0 / 20.0));
  REQUIRE(s.FractionWithin == Approx(19.0 / 20.0));
  REQUIRE(s.WorstBandMean == Approx(8.0 / 255.0 / 8.0));
  REQUIRE(s.WorstBandRow >= 5);
  REQUIRE(s.WorstBandRow <= 12);
  mask[12 * w + 3] = 0;
  s = CompareImages(a.data(), b.data(), mask.data(), w, h);
  REQUIRE(s.Count == static_cast<std::size_t>(w * h - 1));
  std::vector<double> v = { 5, 1, 4, 2, 3 };
  REQUIRE(Percentile(v, 100) == 5);
  REQUIRE(Percentile(v, 50) == 3);
}

TEST_CASE("frame settings: one list, a round trip through doubles, comparison", "[settings]")
{
  psl::FrameSettings a;
  a.NumberOfSteps = 123;
  a.StepSize = 0.3125;
  a.EnhancedLIC = true;
  a.EnhanceContrast = 4;
  a.LoadBalancing = 2;
  a.MaxVectorMagnitude = 1e30;
  a.DistributedSurfaces = true;
  a.HighColorContrastEnhancementFactor = 0.25;
  std::vector<double> wire(psl::FrameSettings::Count + 2, -7.0);
  a.Write(wire.data() + 1);
  CHECK(wire.front() == -7.0); // writes exactly Count values
  CHECK(wire.back() == -7.0);
  psl::FrameSettings b;
  CHECK(b != a);
  b.Read(wire.data() + 1);
  CHECK(b == a);
  CHECK(b.NumberOfSteps == 123);
  CHECK(b.EnhancedLIC);
  CHECK(b.MaxVectorMagnitude == 1e30);
  b.LowLICContrastEnhancementFactor = 0.1;
  CHECK(b != a);
  // one double per entry of the list
  int entries = 0;
#define PSL_COUNT_ENTRY(type, name, value) ++entries;
  PSL_FRAME_SETTINGS(PSL_COUNT_ENTRY)
#undef PSL_COUNT_ENTRY
  CHECK(psl::FrameSettings::Count == entries);
  CHECK(entries >= 22);
}

TEST_CASE("the animated kernel: periodic in the phase, its peaks move backward", "[lic]")
{
  LICParams p;
  p.Steps = 19;
  p.Weights = Kernel::Animated;
  REQUIRE(WrapPhase(1.0) == 0.0);
  REQUIRE(WrapPhase(-2.75) == Approx(0.25));
  REQUIRE(WrapPhase(3.5) == Approx(0.5));
  REQUIRE(WrapPhase(std::nan("")) == 0.0);
  REQUIRE(WrapPhase(std::numeric_limits<double>::infinity()) == 0.0);
  LICParams q = p;
  for (int s = -p.Steps; s <= p.Steps; ++s)
  {
    // phase 1 is phase 0, and 0.3 + 7 is 0.3
    p.Phase = 0.0;
    q.Phase = 1.0;
    REQUIRE(KernelWeight(p, s) == Approx(KernelWeight(q, s)).margin(1e-12));
    p.Phase = 0.3;
    q.Phase = 7.3;
    REQUIRE(KernelWeight(p, s) == Approx(KernelWeight(q, s)).margin(1e-9));
    // never negative, never above the Hann window
    LICParams hann = p;
    hann.Weights = Kernel::Hann;
    REQUIRE(KernelWeight(p, s) >= 0.0);
    REQUIRE(KernelWeight(p, s) <= KernelWeight(hann, s) + 1e-12);
  }
  // phase 0 peaks at the centre; at phase 0.25 the ripple's peak sits a quarter period
  // (Steps + 1) / 4 = 5 samples backward
  p.Phase = 0.0;
  REQUIRE(KernelWeight(p, 0) == Approx(1.0));
  p.Phase = 0.25;
  auto rippleOnly = [&](int s) {
    LICParams hann = p;
    hann.Weights = Kernel::Hann;
    return KernelWeight(p, s) / KernelWeight(hann, s);
  };
  REQUIRE(rippleOnly(-5) == Approx(1.0));
  REQUIRE(rippleOnly(5) == Approx(0.0).margin(1e-12));
}

TEST_CASE("block shift: the motion of a texture between two images", "[metrics]")
{
  const int w = 64, h = 64;
  auto f = [](double x, double y) {
    return std::sin(0.7 * x + 0.3 * y) + std::cos(0.4 * x - 0.9 * y) +
           0.5 * std::sin(1.3 * x + 1.1 * y);
  };
  const double d[2] = { 2.3, -1.4 };
  std::vector<float> a(w * h), b(w * h), flat(w * h, 0.5f);
  for (int y = 0; y < h; ++y)
  {
    for (int x = 0; x < w; ++x)
    {
      a[y * w + x] = static_cast<float>(f(x, y));
      b[y * w + x] = static_cast<float>(f(x - d[0], y - d[1])); // a moved by d
    }
  }
  double e[2] = { 0, 0 };
  REQUIRE(BlockShift(a.data(), b.data(), w, h, 20, 20, 24, 5, e));
  REQUIRE(e[0] == Approx(d[0]).margin(0.2));
  REQUIRE(e[1] == Approx(d[1]).margin(0.2));
  // no motion
  REQUIRE(BlockShift(a.data(), a.data(), w, h, 20, 20, 24, 5, e));
  // (the parabola through an asymmetric correlation peak: a few hundredths of a pixel)
  REQUIRE(std::abs(e[0]) < 0.05);
  REQUIRE(std::abs(e[1]) < 0.05);
  // a motion beyond the search window, a flat block, a block too near the edge
  REQUIRE_FALSE(BlockShift(a.data(), b.data(), w, h, 20, 20, 24, 2, e));
  REQUIRE_FALSE(BlockShift(flat.data(), b.data(), w, h, 20, 20, 24, 5, e));
  REQUIRE_FALSE(BlockShift(a.data(), b.data(), w, h, 2, 20, 24, 5, e));
}

TEST_CASE("progressive LIC: the steps that fit the budget, streak length kept", "[progressive]")
{
  FrameSettings still; // 40 steps of 0.25, enhanced LIC on
  ProgressiveModel m;
  // no still frame yet: the budget's share of the steps
  ProgressiveQuality q = ChooseProgressive(still, m, 0.3);
  REQUIRE(q.Steps == 12);
  REQUIRE(q.Steps * q.StepSize == Approx(40 * 0.25));
  // a still frame of 200 ms, 180 in the LIC: 0.3 x 200 - 20 = 40 ms of LIC for both passes of q
  // of the steps, so q = 40 / 180
  MeasuredStill(m, 0.2, 0.18);
  q = ChooseProgressive(still, m, 0.3);
  REQUIRE(q.Fraction == Approx(40.0 / 180));
  REQUIRE(q.Steps == 9);
  REQUIRE(q.Steps * q.StepSize == Approx(10.0));
  REQUIRE(q.Predicted == Approx((0.02 + 0.18 * 9 / 40.0) / 0.2));
  const FrameSettings s = ProgressiveSettings(still, q);
  REQUIRE(s.NumberOfSteps == 9);
  REQUIRE(s.EnhancedLIC); // (both passes, fewer steps: what the error report measured pays)
  REQUIRE(s.AntiAlias == 0);
  REQUIRE(s.NoiseGeneratorSeed == still.NoiseGeneratorSeed);
  // the still frame's anti-aliasing is dropped: its cost is left to the steps
  FrameSettings smooth = still;
  smooth.AntiAlias = 4;
  REQUIRE(ChooseProgressive(smooth, m, 0.3).Fraction == Approx(40.0 / 180 * 1.7 / 1.5));
  // an interactive frame that took twice the budget: the correction moves halfway, sqrt(1/2)
  MeasuredProgressive(m, 0.12, 0.3);
  REQUIRE(m.Correction == Approx(std::sqrt(0.5)));
  REQUIRE(ChooseProgressive(still, m, 0.3).Fraction == Approx(std::sqrt(0.5) * 40 / 180));
  // the correction stays within [0.25, 4]; the fraction within [0.1, 1]
  for (int k = 0; k < 20; ++k)
  {
    MeasuredProgressive(m, 1.0, 0.3);
  }
  REQUIRE(m.Correction == Approx(0.25));
  REQUIRE(ChooseProgressive(still, m, 0.3).Fraction == Approx(MinProgressiveFraction));
  // a budget the rest of the frame already exceeds: the fewest steps; absurd budgets clamped
  ProgressiveModel heavy;
  MeasuredStill(heavy, 0.2, 0.02);
  REQUIRE(ChooseProgressive(still, heavy, 0.3).Fraction == Approx(MinProgressiveFraction));
  REQUIRE(ChooseProgressive(still, m, std::nan("")).Steps >= 1);
  REQUIRE(ChooseProgressive(still, ProgressiveModel(), 50.0).Fraction == 1.0);
  // bad measurements are ignored
  ProgressiveModel bad;
  MeasuredStill(bad, -1, 0.1);
  MeasuredStill(bad, std::nan(""), 0.1);
  REQUIRE_FALSE(bad.Valid);
}

TEST_CASE("a tile of a screenshot is placed in the whole image", "[tiles]")
{
  const int scale[2] = { 2, 2 };
  const double whole[4] = { 0, 0, 1, 1 };
  const double tile[4] = { 0.5, 0.0, 1.0, 0.5 };
  std::string why;
  psl::TileFrame t = psl::PlanTileFrame(scale, tile, whole, 400, 300, why);
  REQUIRE(why.empty());
  REQUIRE(t.Tiled);
  REQUIRE(t.FullSize[0] == 800);
  REQUIRE(t.FullSize[1] == 600);
  REQUIRE(t.Offset[0] == 400);
  REQUIRE(t.Offset[1] == 0);
  // the tiler's camera of this tile (window centre (1, -1), the angle's tangent halved) back
  const double wc[2] = { 1.0, -1.0 };
  double c[2];
  psl::UntiledWindowCenter(t, wc, c);
  REQUIRE(c[0] == Approx(0.0).margin(1e-12));
  REQUIRE(c[1] == Approx(0.0).margin(1e-12));
  REQUIRE(psl::UntiledViewAngle(t, 15.2615) == Approx(30.0).margin(1e-3));
  REQUIRE(psl::UntiledParallelScale(t, 2.5) == Approx(5.0));
  // an explicit projection: the tile's is the whole image's narrowed to the tile; back again
  const double wholeP[16] = { 1.2, 0, 0.1, 0, 0, 1.6, -0.2, 0, 0, 0, -1.1, -2.0, 0, 0, -1, 0 };
  double narrowed[16], back[16];
  for (int k = 0; k < 16; ++k)
  {
    narrowed[k] = wholeP[k];
  }
  for (int c = 0; c < 4; ++c) // tile (1, 0) of 2x2: x' = 2x - 1 w, y' = 2y + 1 w
  {
    narrowed[c] = 2 * wholeP[c] - 1 * wholeP[12 + c];
    narrowed[4 + c] = 2 * wholeP[4 + c] + 1 * wholeP[12 + c];
  }
  psl::UntiledProjection(t, narrowed, back);
  for (int k = 0; k < 16; ++k)
  {
    REQUIRE(back[k] == Approx(wholeP[k]).margin(1e-12));
  }
  // 4x4: tile (3, 1)
  const int s4[2] = { 4, 4 };
  const double t4[4] = { 0.75, 0.25, 1.0, 0.5 };
  t = psl::PlanTileFrame(s4, t4, whole, 100, 100, why);
  REQUIRE(t.Tiled);
  REQUIRE(t.Offset[0] == 300);
  REQUIRE(t.Offset[1] == 100);
  const double wc4[2] = { 3.0, -1.0 }; // 2i + 1 - s
  psl::UntiledWindowCenter(t, wc4, c);
  REQUIRE(c[0] == Approx(0.0).margin(1e-12));
  REQUIRE(c[1] == Approx(0.0).margin(1e-12));
}

TEST_CASE("tiles the pass cannot render as the whole image fall back, saying why", "[tiles]")
{
  const double whole[4] = { 0, 0, 1, 1 };
  const double tile[4] = { 0, 0, 0.5, 0.5 };
  std::string why;
  const int one[2] = { 1, 1 };
  const double all[4] = { 0, 0, 1, 1 };
  REQUIRE_FALSE(psl::PlanTileFrame(one, all, whole, 300, 200, why).Tiled);
  REQUIRE(why.empty());
  const int uneven[2] = { 2, 3 };
  REQUIRE_FALSE(psl::PlanTileFrame(uneven, tile, whole, 300, 200, why).Tiled);
  REQUIRE(why.find("2x3") != std::string::npos);
  const int two[2] = { 2, 2 };
  const double half[4] = { 0, 0, 0.5, 1 };
  REQUIRE_FALSE(psl::PlanTileFrame(two, tile, half, 300, 200, why).Tiled);
  REQUIRE(why.find("viewport") != std::string::npos);
  const double odd[4] = { 0.3, 0, 0.8, 0.5 };
  REQUIRE_FALSE(psl::PlanTileFrame(two, odd, whole, 300, 200, why).Tiled);
  REQUIRE(why.find("grid") != std::string::npos);
  const int big[2] = { 64, 64 };
  const double first[4] = { 0, 0, 1.0 / 64, 1.0 / 64 };
  const psl::TileFrame t = psl::PlanTileFrame(big, first, whole, 400, 400, why);
  REQUIRE_FALSE(t.Tiled);
  REQUIRE(why.find("larger") != std::string::npos);
  REQUIRE(t.FullSize[0] == 400); // the fallback: the tile on its own
}
