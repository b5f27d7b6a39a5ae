// SPDX-License-Identifier: BSD-3-Clause
// Unit tests of the stripe layout, buffer zones, histogram inversion and time-based balancing.
#include <catch2/catch.hpp>

#include "psl_coverage.h"
#include "psl_stripes.h"

#include <cmath>
#include <limits>
#include <numeric>

using namespace psl;

namespace {
void RequireValid(const std::vector<int>& b, int height, int ranks, int minHeight)
{
  REQUIRE(static_cast<int>(b.size()) == ranks + 1);
  REQUIRE(b.front() == 0);
  REQUIRE(b.back() == height);
  for (int r = 0; r < ranks; ++r)
  {
    const int h = b[r + 1] - b[r];
    REQUIRE(h >= 0);
    if (height >= ranks * minHeight)
    {
      REQUIRE(h >= minHeight);
    }
  }
}

// cost of each stripe under a per-row cost function
std::vector<double> StripeCosts(const std::vector<int>& b, const std::vector<double>& rowCost)
{
  std::vector<double> t(b.size() - 1, 0.0);
  for (std::size_t r = 0; r + 1 < b.size(); ++r)
  {
    for (int y = b[r]; y < b[r + 1]; ++y)
    {
      t[r] += rowCost[y];
    }
  }
  return t;
}

// a teapot-like workload: nothing in the top and bottom quarter, a bump in the middle
std::vector<double> BumpCost(int height)
{
  std::vector<double> c(height, 0.0);
  for (int y = 0; y < height; ++y)
  {
    const double u = (y + 0.5) / height;
    c[y] = (u > 0.25 && u < 0.75) ? std::sin((u - 0.25) * 2 * 3.14159265358979) : 0.0;
  }
  return c;
}
}

TEST_CASE("buffer-zone size", "[stripes]")
{
  REQUIRE(BufferZoneRows(40, 0.25) == 11); // 10 rows + 1 of bilinear support
  REQUIRE(BufferZoneRows(40, 0.25, 1.0, 0.5) == 6);
  REQUIRE(BufferZoneRows(20, 0.5, 2.0) == 21);
  REQUIRE(BufferZoneRows(40, 0.25, 1.0, 0.0) == 0); // switched off
  REQUIRE(BufferZoneRows(0, 0.25) == 0);
  REQUIRE(BufferZoneRows(40, std::numeric_limits<double>::quiet_NaN()) == 0);
}

TEST_CASE("static stripes and projected rows", "[stripes]")
{
  const auto b = StaticBoundaries(800, 3);
  RequireValid(b, 800, 3, 1);
  REQUIRE(b[1] == 267);
  REQUIRE(b[2] == 533);
  // zones only towards existing neighbours
  REQUIRE(ProjectedRows(b, 0, 11).Begin == 0);
  REQUIRE(ProjectedRows(b, 0, 11).End == 267 + 11);
  REQUIRE(ProjectedRows(b, 1, 11).Begin == 267 - 11);
  REQUIRE(ProjectedRows(b, 1, 11).End == 533 + 11);
  REQUIRE(ProjectedRows(b, 2, 11).End == 800);
  REQUIRE(ProjectedRows(StaticBoundaries(800, 1), 0, 11).Size() == 800);
  REQUIRE(ProjectedRows(b, 5, 11).Empty());
}

TEST_CASE("minimum height and more ranks than rows", "[stripes]")
{
  auto b = StaticBoundaries(5, 8);
  RequireValid(b, 5, 8, 1);
  int nonEmpty = 0;
  for (int r = 0; r < 8; ++r)
  {
    nonEmpty += StripeRows(b, r).Empty() ? 0 : 1;
    REQUIRE((StripeRows(b, r).Empty() || StripeRows(b, r).Size() >= 1));
  }
  REQUIRE(nonEmpty == 5);
  b = StaticBoundaries(100, 8, 16);
  RequireValid(b, 100, 8, 16);
  for (int r = 0; r < 8; ++r)
  {
    REQUIRE((StripeRows(b, r).Empty() || StripeRows(b, r).Size() >= 16));
  }
  REQUIRE(StaticBoundaries(0, 3) == std::vector<int>({ 0, 0, 0, 0 }));
  // an empty stripe projects nothing
  REQUIRE(ProjectedRows(StaticBoundaries(5, 8), 7, 3).Empty());
}

TEST_CASE("pixel counting inverts the cumulative histogram", "[stripes]")
{
  std::vector<double> w(100, 0.0);
  for (int y = 40; y < 60; ++y)
  {
    w[y] = 1.0;
  }
  const auto b = BoundariesFromRowWeights(w, 4);
  RequireValid(b, 100, 4, 1);
  REQUIRE(b[1] == 45);
  REQUIRE(b[2] == 50);
  REQUIRE(b[3] == 55);
  // all-zero or NaN weights: static
  REQUIRE(BoundariesFromRowWeights(std::vector<double>(100, 0.0), 4) == StaticBoundaries(100, 4));
  std::vector<double> bad(100, 1.0);
  bad[3] = std::numeric_limits<double>::quiet_NaN();
  REQUIRE(BoundariesFromRowWeights(bad, 4) == StaticBoundaries(100, 4));
  // down-sampled histogram (1/5): same answer to within the down-sampling
  std::vector<double> low(20, 0.0);
  for (int k = 8; k < 12; ++k)
  {
    low[k] = 5.0;
  }
  const auto up = UpsampleRows(low, 100);
  REQUIRE(up[40] == Approx(1.0));
  REQUIRE(up[39] == 0.0);
  REQUIRE(BoundariesFromRowWeights(up, 4) == b);
  // balanced under the true workload
  const auto cost = BumpCost(800);
  const auto pb = BoundariesFromRowWeights(cost, 8);
  REQUIRE(BalanceEfficiency(StripeCosts(pb, cost)) > 0.97);
  REQUIRE(BalanceEfficiency(StripeCosts(StaticBoundaries(800, 8), cost)) < 0.6);
}

TEST_CASE("pixel counting with unequal shares", "[stripes]")
{
  const std::vector<double> w(100, 1.0);
  REQUIRE(BoundariesFromRowWeights(w, std::vector<double>{ 1, 1, 2 }) ==
          std::vector<int>({ 0, 25, 50, 100 }));
  REQUIRE(
    BoundariesFromRowWeights(w, std::vector<double>{ 0.5, 0.5 }) == BoundariesFromRowWeights(w, 2));
  // invalid shares: equal ones
  REQUIRE(
    BoundariesFromRowWeights(w, std::vector<double>{ -1, 1 }) == BoundariesFromRowWeights(w, 2));
  REQUIRE(
    BoundariesFromRowWeights(w, std::vector<double>{ 0, 0 }) == BoundariesFromRowWeights(w, 2));
}

TEST_CASE("time-based balancing converges without oscillating", "[stripes]")
{
  const int height = 800;
  const auto cost = BumpCost(height);
  for (int ranks : { 2, 3, 4, 8 })
  {
    auto b = StaticBoundaries(height, ranks);
    double prev = BalanceEfficiency(StripeCosts(b, cost));
    double eff = prev;
    int drops = 0;
    for (int it = 0; it < 12; ++it)
    {
      b = UpdateBoundariesFromTimes(b, StripeCosts(b, cost), 0.5);
      RequireValid(b, height, ranks, 1);
      eff = BalanceEfficiency(StripeCosts(b, cost));
      drops += eff < prev - 0.02 ? 1 : 0;
      prev = eff;
    }
    INFO("ranks " << ranks << " efficiency " << eff);
    REQUIRE(eff > 0.9);
    REQUIRE(drops == 0);
    // at the fixed point the boundaries stay put
    const auto again = UpdateBoundariesFromTimes(b, StripeCosts(b, cost), 0.5);
    for (int r = 0; r <= ranks; ++r)
    {
      REQUIRE(std::abs(again[r] - b[r]) <= 2);
    }
  }
  // bad times leave the boundaries alone
  const auto b = StaticBoundaries(100, 2);
  REQUIRE(UpdateBoundariesFromTimes(b, { 0.0, 0.0 }) == b);
  REQUIRE(UpdateBoundariesFromTimes(b, { 1.0 }) == b);
}

TEST_CASE("learned time-based balancing: converges, settles, follows a moving load", "[stripes]")
{
  const int height = 800;
  for (int ranks : { 2, 4, 8 })
  {
    TimeBalancer tb;
    auto b = StaticBoundaries(height, ranks);
    const auto cost = BumpCost(height);
    std::vector<double> eff;
    std::vector<std::vector<int>> history;
    for (int it = 0; it < 30; ++it)
    {
      auto t = StripeCosts(b, cost);
      t[0] += 0.02 * std::accumulate(cost.begin(), cost.end(), 0.0) / ranks; // the root's extra
      eff.push_back(BalanceEfficiency(t));
      history.push_back(b);
      b = tb.Update(b, t, 0.5);
      RequireValid(b, height, ranks, 1);
    }
    INFO("ranks " << ranks << " efficiency after 6 frames " << eff[6] << ", last " << eff.back());
    REQUIRE(eff[6] > 0.9);
    REQUIRE(eff.back() > 0.95);
    // settled: the boundaries of the last 10 frames move by at most 2 rows
    for (std::size_t f = history.size() - 10; f < history.size(); ++f)
    {
      for (int r = 0; r <= ranks; ++r)
      {
        REQUIRE(std::abs(history[f][r] - history.back()[r]) <= 2);
      }
    }
  }
  // a load that drifts by 2 rows a frame (temporal coherence) stays balanced
  TimeBalancer tb;
  auto b = StaticBoundaries(height, 8);
  auto bd = b; // the memoryless damped update, for comparison
  double worst = 1, worstDamped = 1;
  for (int it = 0; it < 60; ++it)
  {
    std::vector<double> cost(height, 0.01);
    for (int y = 0; y < height; ++y)
    {
      const double c = 250.0 + 2.0 * it;
      cost[y] += std::exp(-(y - c) * (y - c) / (2 * 80.0 * 80.0));
    }
    const auto t = StripeCosts(b, cost);
    const auto td = StripeCosts(bd, cost);
    if (it >= 10)
    {
      worst = std::min(worst, BalanceEfficiency(t));
      worstDamped = std::min(worstDamped, BalanceEfficiency(td));
    }
    b = tb.Update(b, t, 0.5);
    bd = UpdateBoundariesFromTimes(bd, td, 0.5);
  }
  INFO("worst efficiency under a drifting load " << worst << " (damped update: " << worstDamped
                                                 << ")");
  // the memory that makes it settle costs a little under a steady drift (0.84 against 0.88 for
  // the memoryless update at the time of writing)
  REQUIRE(worst > 0.8);
  // with each stripe's measured profile (here the true cost) one frame is enough
  {
    TimeBalancer tp;
    const auto cost = BumpCost(height);
    auto bp = StaticBoundaries(height, 8);
    std::vector<std::vector<double>> prof(8);
    for (int r = 0; r < 8; ++r)
    {
      prof[r].assign(cost.begin() + bp[r], cost.begin() + bp[r + 1]);
    }
    bp = tp.Update(bp, StripeCosts(bp, cost), prof, 1.0);
    REQUIRE(BalanceEfficiency(StripeCosts(bp, cost)) > 0.97);
  }
  // unusable input leaves the boundaries alone
  TimeBalancer bad;
  const auto s = StaticBoundaries(100, 2);
  REQUIRE(bad.Update(s, { 0.0, 0.0 }) == s);
  REQUIRE(bad.Update(s, { 1.0 }) == s);
  REQUIRE(bad.Update(s, { std::nan(""), -1.0 }) == s);
}

TEST_CASE("learned time-based balancing with fixed per-rank costs", "[stripes]")
{
  // each rank pays a cost that does not move with its stripe (its brick's projection): the
  // plain update mistakes it for row cost, the fixed-cost update balances the sum
  const int height = 800, ranks = 8;
  const auto cost = BumpCost(height);
  const double rowTotal = std::accumulate(cost.begin(), cost.end(), 0.0);
  std::vector<double> fixed(ranks);
  for (int r = 0; r < ranks; ++r)
  {
    fixed[r] = (r % 3 == 0 ? 0.6 : 0.1) * rowTotal / ranks; // unequal bricks
  }
  auto withFixed = [&](const std::vector<int>& b) {
    auto t = StripeCosts(b, cost);
    for (int r = 0; r < ranks; ++r)
    {
      t[r] += fixed[r];
    }
    return t;
  };
  TimeBalancer plain, tf;
  auto bp = StaticBoundaries(height, ranks), bf = bp;
  std::vector<double> effPlain, effFixed;
  for (int it = 0; it < 30; ++it)
  {
    const auto tp = withFixed(bp), tff = withFixed(bf);
    effPlain.push_back(BalanceEfficiency(tp));
    effFixed.push_back(BalanceEfficiency(tff));
    bp = plain.Update(bp, tp, 0.5);
    bf = tf.UpdateWithFixedCosts(bf, tff, {}, fixed, 0.5);
    RequireValid(bf, height, ranks, 1);
  }
  // the plain update learns the fixed costs as row costs of wherever the stripes were, which
  // takes many frames to undo (at the time of writing 0.79 against 0.95 after 3 frames)
  INFO("efficiency after 3 frames: plain " << effPlain[3] << ", with fixed costs " << effFixed[3]
                                           << "; after 30: " << effPlain.back() << ", "
                                           << effFixed.back());
  REQUIRE(effFixed[3] > 0.93);
  REQUIRE(effFixed[3] > effPlain[3] + 0.1);
  REQUIRE(effFixed.back() > 0.97);
  REQUIRE(tf.FixedCosts().size() == static_cast<std::size_t>(ranks));
  // a rank whose fixed cost alone exceeds the mean gets the minimum height
  {
    TimeBalancer big;
    std::vector<double> huge(ranks, 0.0);
    huge[2] = 2.0 * rowTotal;
    auto b = StaticBoundaries(height, ranks);
    for (int it = 0; it < 5; ++it)
    {
      auto t = StripeCosts(b, cost);
      t[2] += huge[2];
      b = big.UpdateWithFixedCosts(b, t, {}, huge, 1.0, 4);
    }
    REQUIRE(b[3] - b[2] == 4);
  }
  // a mis-sized fixed list is ignored (same as the plain update)
  TimeBalancer a, c;
  const auto s = StaticBoundaries(height, ranks);
  const auto t = StripeCosts(s, cost);
  REQUIRE(a.UpdateWithFixedCosts(s, t, {}, { 1.0 }, 0.5) == c.Update(s, t, 0.5));
}

TEST_CASE("block-aligned boundaries", "[stripes]")
{
  REQUIRE(AlignBoundaries({ 0, 13, 45, 46, 101 }, 4) == std::vector<int>({ 0, 12, 44, 48, 101 }));
  const auto a = AlignBoundaries({ 0, 1, 2, 3 }, 4);
  REQUIRE(a.front() == 0);
  REQUIRE(a.back() == 3);
  for (std::size_t r = 1; r < a.size(); ++r)
  {
    REQUIRE(a[r] >= a[r - 1]);
    REQUIRE(a[r] <= 3);
  }
  REQUIRE(AlignBoundaries({ 0, 7, 9 }, 1) == std::vector<int>({ 0, 7, 9 }));
  REQUIRE(AlignUp(11, 4) == 12);
  REQUIRE(AlignUp(12, 4) == 12);
  REQUIRE(AlignUp(0, 4) == 0);
  REQUIRE(AlignUp(5, 1) == 5);
}

TEST_CASE("balance efficiency", "[stripes]")
{
  REQUIRE(BalanceEfficiency({ 1, 1, 1 }) == Approx(1.0));
  REQUIRE(BalanceEfficiency({ 2, 0 }) == Approx(0.5));
  REQUIRE(BalanceEfficiency({}) == 1.0);
}

TEST_CASE("coverage rasteriser of pixel counting", "[stripes]")
{
  // identity model-to-clip: clip = model, the grid spans [-1, 1]^2
  const double id[16] = { 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1 };
  // a square over the left half of the grid's lower half, as two triangles
  const std::vector<float> pts = { -1, -1, 0, 0, -1, 0, 0, 0, 0, -1, 0, 0 };
  const std::vector<unsigned int> tris = { 0, 1, 2, 0, 2, 3 };
  std::vector<unsigned char> cov(16 * 8, 0);
  RasteriseCoverage(pts, tris, id, 16, 8, cov);
  int covered = 0;
  for (int y = 0; y < 8; ++y)
  {
    for (int x = 0; x < 16; ++x)
    {
      const bool expect = x < 8 && y < 4;
      REQUIRE((cov[y * 16 + x] != 0) == expect);
      covered += cov[y * 16 + x];
    }
  }
  REQUIRE(covered == 32);
  // either winding counts; triangles behind the eye or beyond the far plane do not
  std::vector<unsigned char> cov2(16 * 8, 0);
  RasteriseCoverage(pts, { 2, 1, 0 }, id, 16, 8, cov2);
  REQUIRE(std::accumulate(cov2.begin(), cov2.end(), 0) > 0);
  const double behind[16] = { 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, -1 };
  std::vector<unsigned char> cov3(16 * 8, 0);
  RasteriseCoverage(pts, tris, behind, 16, 8, cov3);
  REQUIRE(std::accumulate(cov3.begin(), cov3.end(), 0) == 0);
  // huge coordinates are skipped, bad indices ignored; a large (but sane) triangle covers all
  const std::vector<float> far = { -1e20f, -1e20f, 0, 1e20f, -1e20f, 0, 0, 1e20f, 0 };
  std::vector<unsigned char> cov4(16 * 8, 0);
  RasteriseCoverage(far, { 0, 1, 2, 0, 1, 7 }, id, 16, 8, cov4);
  REQUIRE(std::accumulate(cov4.begin(), cov4.end(), 0) == 0);
  const std::vector<float> big = { -100, -100, 0, 100, -100, 0, 0, 100, 0 };
  RasteriseCoverage(big, { 0, 1, 2 }, id, 16, 8, cov4);
  REQUIRE(std::accumulate(cov4.begin(), cov4.end(), 0) == 16 * 8);
}
