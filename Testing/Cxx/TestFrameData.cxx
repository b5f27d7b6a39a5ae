// SPDX-License-Identifier: BSD-3-Clause
// Unit tests of the data a parallel frame carries: the per-rank report's binary round trip and
// its rejection of truncated or corrupted buffers, the covered pixels of a LIC result, and the
// colour contrast's histogram of the blended colour.
#include <catch2/catch.hpp>

#include "psl_contrast.h"
#include "psl_field.h"
#include "psl_rank_report.h"
#include "psl_stage_plan.h"

#include <cmath>
#include <limits>
#include <string>
#include <vector>

using namespace psl;

namespace {
RankReport Sample()
{
  RankReport r;
  r.Rank = 3;
  r.OwnBegin = 100;
  r.OwnEnd = 180;
  r.ProjBegin = 84;
  r.ProjEnd = 196;
  r.CpuTimes = { { "lic", 0.125 }, { "projection", 1e-7 }, { "brick.pack", 3.5 } };
  r.WallTimes = { { "lic", 0.25 }, { "sync", std::numeric_limits<double>::infinity() } };
  r.Profile = { 0, 5, 800, -1 };
  r.BrickBytes = 12345;
  r.VolumeTextureBytes = 1.5e9;
  r.VolumeHostBytes = 2.5e9;
  r.PeakRSSBytes = 4e9;
  r.Error = "injected failure; second failure";
  r.ErrorEverywhere = true;
  r.Warnings = { "first", "", std::string(5000, 'x'), "with\nnewline and \0 byte" };
  r.LICProps = 2;
  r.EmptyLICProps = 1;
  return r;
}

bool Same(const RankReport& a, const RankReport& b)
{
  return a.Rank == b.Rank && a.OwnBegin == b.OwnBegin && a.OwnEnd == b.OwnEnd &&
         a.ProjBegin == b.ProjBegin && a.ProjEnd == b.ProjEnd && a.CpuTimes == b.CpuTimes &&
         a.WallTimes == b.WallTimes && a.Profile == b.Profile && a.BrickBytes == b.BrickBytes &&
         a.VolumeTextureBytes == b.VolumeTextureBytes && a.VolumeHostBytes == b.VolumeHostBytes &&
         a.PeakRSSBytes == b.PeakRSSBytes && a.Error == b.Error &&
         a.ErrorEverywhere == b.ErrorEverywhere && a.Warnings == b.Warnings &&
         a.LICProps == b.LICProps && a.EmptyLICProps == b.EmptyLICProps;
}
}

TEST_CASE("rank report: binary round trip keeps every field exactly")
{
  const RankReport a = Sample();
  const std::vector<std::uint8_t> bytes = a.Serialize();
  RankReport b;
  std::string error;
  REQUIRE(RankReport::Deserialize(bytes.data(), bytes.size(), b, error));
  CHECK(Same(a, b));
  // an empty report too
  const std::vector<std::uint8_t> empty = RankReport().Serialize();
  REQUIRE(RankReport::Deserialize(empty.data(), empty.size(), b, error));
  CHECK(Same(RankReport(), b));
}

TEST_CASE("rank report: every truncation and a corrupted count are rejected")
{
  const std::vector<std::uint8_t> bytes = Sample().Serialize();
  RankReport b;
  std::string error;
  for (std::size_t n = 0; n < bytes.size(); ++n)
  {
    CHECK_FALSE(RankReport::Deserialize(bytes.data(), n, b, error));
  }
  CHECK(!error.empty());
  std::vector<std::uint8_t> longer = bytes;
  longer.push_back(0);
  CHECK_FALSE(RankReport::Deserialize(longer.data(), longer.size(), b, error));
  // the first map's count (after magic, version and five ints) set to 2^31
  std::vector<std::uint8_t> bad = bytes;
  bad[4 + 4 + 20 + 3] = 0x80;
  CHECK_FALSE(RankReport::Deserialize(bad.data(), bad.size(), b, error));
  std::vector<std::uint8_t> version = bytes;
  version[4] = 99;
  CHECK_FALSE(RankReport::Deserialize(version.data(), version.size(), b, error));
  CHECK_FALSE(RankReport::Deserialize(nullptr, 0, b, error));
}

TEST_CASE("LIC coverage: per-row counts and the covered box")
{
  const int w = 5;
  // rows 0 and 3 empty, row 1 covers x 1..2, row 2 covers x 0 and 4 (NaN is not covered)
  const float nan = std::numeric_limits<float>::quiet_NaN();
  const std::vector<float> lic = { -1, -1, -1, -1, -1, -1, 0.5f, 0.0f, -1, nan, 1, -1, -1, -1, 0.2f,
    -1, -1, -1, -1, -1 };
  const LICCoverage c = CoverageOfLIC(lic.data(), w, 4, 10);
  CHECK(c.RowCounts == std::vector<int>({ 0, 2, 2, 0 }));
  CHECK(c.Box[0] == 0);
  CHECK(c.Box[1] == 11);
  CHECK(c.Box[2] == 5);
  CHECK(c.Box[3] == 13);
  const std::vector<float> none(10, -1.0f);
  const LICCoverage e = CoverageOfLIC(none.data(), 5, 2, 0);
  CHECK(e.RowCounts == std::vector<int>({ 0, 0 }));
  CHECK((e.Box[0] | e.Box[1] | e.Box[2] | e.Box[3]) == 0);
}

TEST_CASE("blended lightness histogram: what the shading writes, uncovered pixels skipped")
{
  // a grey 128 pixel with LIC 0.6 (stretch identity), intensity 0.5, bias 0.2: blend gives
  // c + 0.5 (0.6 - c); multiply (the built-in's map) c clamp(0.6 + 0.2, 0, 1) = 0.8 c
  const unsigned char rgba[8] = { 128, 128, 128, 255, 10, 20, 30, 255 };
  const float lic[2] = { 0.6f, -1.0f };
  ContrastBounds identity;
  const float c = 128 / 255.0f;
  for (int mode = 0; mode < 2; ++mode)
  {
    ContrastHistogram h;
    BlendedLightnessHistogram(lic, rgba, 2, identity, mode, 0.5, 0.2, h);
    h.RecountTotal();
    CHECK(h.Total == 1);
    ContrastHistogram expect;
    expect.Add(mode == 0 ? c + 0.5f * (0.6f - c) : 0.8f * c);
    CHECK(h.Count == expect.Count);
  }
}

TEST_CASE("stage plan: structured entries and their text")
{
  StagePlan plan;
  plan.Add("projection", StageStatus::Ran) << "ran (2 prop(s), " << 128 << " triangles)";
  plan.Add("lic", StageStatus::Skipped);
  plan.Add("stripe", StageStatus::Note) << "rows 0..10";
  plan.Add("lic", StageStatus::Failed) << "failed (shader)";
  REQUIRE(plan.Entries().size() == 4);
  CHECK(plan.Entries()[0].Text == "ran (2 prop(s), 128 triangles)");
  CHECK(plan.Entries()[1].Text == "skipped");
  REQUIRE(plan.Find("lic") != nullptr);
  CHECK(plan.Find("lic")->Status == StageStatus::Failed);
  CHECK(plan.Find("shade") == nullptr);
  CHECK(plan.Text() ==
        "projection: ran (2 prop(s), 128 triangles)\nlic: skipped\nstripe: rows 0..10\nlic: failed "
        "(shader)\n");
  StagePlan sub;
  sub.Add("shade", StageStatus::Ran);
  plan.Append(sub);
  CHECK(std::string(ToString(plan.Find("shade")->Status)) == "ran");
  plan.Clear();
  CHECK(plan.Entries().empty());
  CHECK(plan.Text().empty());
}
