// SPDX-License-Identifier: BSD-3-Clause
// Unit tests of pixel counting's balancer: shares, fixed costs, the integral controller's
// convergence, zero sum and bound, and bad measurements; the stripe balancing that uses it.
#include <catch2/catch.hpp>

#include "psl_pixel_balancer.h"
#include "psl_stripe_balancing.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <numeric>
#include <string>
#include <vector>

using namespace psl;

namespace {
// A plant: rank r spends share * cost[r] + fixed[r] seconds, while the count assumes equal cost
// per pixel. The LIC time is the pixel part.
struct Plant
{
  std::vector<double> Cost, Fixed;
  std::vector<double> Times(const std::vector<double>& shares, double& lic) const
  {
    std::vector<double> t(shares.size());
    lic = 0;
    for (std::size_t r = 0; r < shares.size(); ++r)
    {
      t[r] = shares[r] * this->Cost[r] + this->Fixed[r];
      lic += shares[r] * this->Cost[r];
    }
    return t;
  }
};

double Imbalance(const std::vector<double>& t)
{
  const double mx = *std::max_element(t.begin(), t.end());
  const double mean = std::accumulate(t.begin(), t.end(), 0.0) / t.size();
  return mx / mean - 1.0;
}
}

TEST_CASE("pixel balancer: equal shares without measurements", "[pixelbalancer]")
{
  PixelCountBalancer b;
  const std::vector<double> s = b.Shares(1000.0, 4);
  REQUIRE(s.size() == 4);
  for (double v : s)
  {
    CHECK(v == Approx(250.0));
  }
  CHECK(b.LargestCorrection() == 0.0);
}

TEST_CASE("pixel balancer: converges without overshoot on a biased plant", "[pixelbalancer]")
{
  // rank 0's pixels cost 1.5x (what the count does not see), rank 2 has a fixed cost
  const Plant plant{ { 1.5e-6, 1e-6, 1e-6 }, { 0.0, 0.0, 0.05 } };
  const double counted = 300000;
  PixelCountBalancer b;
  double previous = 1e300;
  double lic = 0;
  std::vector<double> t;
  for (int frame = 0; frame < 30; ++frame)
  {
    const std::vector<double> s = b.Shares(counted, 3);
    CHECK(std::accumulate(s.begin(), s.end(), 0.0) == Approx(counted).epsilon(1e-9));
    t = plant.Times(s, lic);
    const double imb = Imbalance(t);
    CHECK(imb <= previous + 1e-12); // monotone: no oscillation
    previous = imb;
    std::vector<double> fixed(plant.Fixed);
    REQUIRE(b.Update(t, fixed, lic, counted));
    const std::vector<double>& c = b.Corrections();
    CHECK(std::abs(std::accumulate(c.begin(), c.end(), 0.0)) < 1e-6 * counted); // zero-sum
  }
  CHECK(Imbalance(t) < 0.01);
}

TEST_CASE("pixel balancer: a rank's correction stays within the bound", "[pixelbalancer]")
{
  PixelCountBalancer b;
  const double counted = 1000;
  b.Shares(counted, 2);
  // one absurd measurement: rank 0 took 1000 s
  REQUIRE(b.Update({ 1000.0, 0.1 }, { 0.0, 0.0 }, 0.2, counted));
  const double bound = PixelCountBalancer::BoundFraction * counted / 2;
  CHECK(b.LargestCorrection() <= bound + 1e-9);
  const std::vector<double> s = b.Shares(counted, 2);
  CHECK(s[0] >= 500.0 - bound - 1e-9); // rank 0 keeps at least half its equal share
}

TEST_CASE("pixel balancer: bad measurements are ignored", "[pixelbalancer]")
{
  PixelCountBalancer b;
  b.Shares(1000, 3);
  CHECK_FALSE(b.Update({ 1.0, 2.0 }, { 0.0, 0.0, 0.0 }, 1.0, 1000));      // wrong size
  CHECK_FALSE(b.Update({ 1.0, 2.0, 3.0 }, { 0.0, 0.0, 0.0 }, 0.0, 1000)); // no LIC time
  CHECK_FALSE(b.Update({ 1.0, 2.0, NAN }, { 0.0, 0.0, 0.0 }, 1.0, 1000)); // NaN time
  CHECK(b.LargestCorrection() == 0.0);
  // a changed rank count starts afresh
  b.Update({ 1.0, 2.0, 3.0 }, { 0.0, 0.0, 0.0 }, 1.0, 1000);
  CHECK(b.LargestCorrection() > 0.0);
  const std::vector<double> s = b.Shares(1000, 4);
  CHECK(s.size() == 4);
  CHECK(b.LargestCorrection() == 0.0);
}

TEST_CASE("stripe balancing: pixel counting splits the covered rows evenly", "[stripebalancing]")
{
  // 100 rows, coverage only in rows 60..99 of a count as wide as the image: 2 ranks share the
  // covered rows (plus the small per-row cost), so the boundary lies inside them
  StripeBalancing b;
  std::vector<double> rows(100, 0.0);
  for (int y = 60; y < 100; ++y)
  {
    rows[y] = 100.0;
  }
  const std::vector<int> plan = b.PixelCountPlan(rows, 100, 100, 100, 2, 1);
  REQUIRE(plan.size() == 3);
  CHECK(plan.front() == 0);
  CHECK(plan.back() == 100);
  CHECK(plan[1] > 70);
  CHECK(plan[1] < 84);
  CHECK_FALSE(b.HasTimePlan(2));
}

TEST_CASE("stripe balancing: time based moves rows from the slower rank", "[stripebalancing]")
{
  // two equal stripes; rank 1's LIC took three times rank 0's on the same coverage: the next
  // plan gives rank 1 fewer rows; each rank's work is the sum of its stages
  StripeBalancing b;
  std::map<std::string, double> c0 = { { "lic", 1.0 }, { "shade", 0.1 } };
  std::map<std::string, double> c1 = { { "lic", 3.0 }, { "shade", 0.1 } };
  const std::vector<std::vector<double>> profiles(2, std::vector<double>(50, 100.0));
  const std::vector<double> work =
    b.Update(false, true, { 0, 50, 100 }, { &c0, &c1 }, profiles, 100, 1.0, 1);
  REQUIRE(work.size() == 2);
  CHECK(work[0] == Approx(1.1));
  CHECK(work[1] == Approx(3.1));
  REQUIRE(b.HasTimePlan(2));
  CHECK(b.TimePlan()[1] > 50);
  CHECK_FALSE(b.HasTimePlan(3));
  // a pixel-counting frame leaves no time plan behind
  b.Update(true, false, { 0, 50, 100 }, { &c0, &c1 }, profiles, 100, 1.0, 1);
  CHECK_FALSE(b.HasTimePlan(2));
}
