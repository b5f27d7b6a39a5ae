// SPDX-License-Identifier: BSD-3-Clause
#include "psl_stripe_balancing.h"

#include <algorithm>

namespace psl {

std::vector<int> StripeBalancing::PixelCountPlan(
  const std::vector<double>& rows, int countWidth, int width, int height, int ranks, int minHeight)
{
  double total = 0;
  for (double v : rows)
  {
    total += v;
  }
  std::vector<double> weights = UpsampleRows(rows, height); // low-res pixels per row
  const double toFull = static_cast<double>(width) / std::max(1, countWidth); // as full-res
  const double perRow = total > 0 ? RowCost * width : 0.0;
  double fullTotal = 0;
  for (double& v : weights)
  {
    v = v * toFull + perRow;
    fullTotal += v;
  }
  // each rank's share: an equal part of the whole work (counted pixels plus the last frame's
  // fixed costs in pixels) less its own fixed cost, corrected by the integral controller
  const std::vector<double> shares = this->Pixels.Shares(fullTotal, ranks);
  this->EstimatedWork = fullTotal;
  return BoundariesFromRowWeights(weights, shares, std::max(1, minHeight));
}

bool StripeBalancing::HasTimePlan(int ranks) const
{
  return static_cast<int>(this->Next.size()) == ranks + 1;
}

std::vector<double> StripeBalancing::Update(bool pixelCounting, bool timeBased,
  const std::vector<int>& boundaries, const std::vector<std::map<std::string, double>*>& cpu,
  const std::vector<std::vector<double>>& measured, int width, double damping, int minHeight)
{
  const int n = static_cast<int>(cpu.size());
  std::vector<double> times(n, 0.0), fixed(n, 0.0);
  double lic = 0;
  for (int r = 0; r < n; ++r)
  {
    // a rank's own work before the gather (the root's includes the other props), so that
    // time-based balancing equalises the critical path up to the assembly
    std::map<std::string, double>& c = *cpu[r];
    for (const char* stage : { "count", "delegate", "noise", "brick", "projection", "colors", "lic",
           "shade", "readback", "encode" })
    {
      times[r] += c[stage];
    }
    // what a rank pays wherever its stripe is: its bricks' projection and pieces (bricked), the
    // root's pixel count and other props; both balancing modes hand these rows elsewhere
    fixed[r] = c["brick.project"] + c["brick.pack"] + (r == 0 ? c["count"] + c["delegate"] : 0.0);
    lic += c["lic"];
  }
  if (pixelCounting && n > 1)
  {
    // the LIC work the count predicted against what each rank measured (psl_pixel_balancer.h)
    this->Pixels.Update(times, fixed, lic, this->EstimatedWork);
  }
  this->Next.clear();
  if (timeBased)
  {
    // each stripe's time spread over its rows by its measured covered pixels (plus the small
    // per-row cost of a background row), so that the learned cost has the image's resolution
    std::vector<std::vector<double>> profiles = measured;
    for (auto& prof : profiles)
    {
      for (double& v : prof)
      {
        v += RowCost * width;
      }
    }
    this->Next = this->Time.UpdateWithFixedCosts(
      boundaries, times, profiles, fixed, damping, std::max(1, minHeight));
  }
  return times;
}

} // namespace psl
