// SPDX-License-Identifier: BSD-3-Clause
#include "psl_stripes.h"

#include <algorithm>
#include <cmath>
#include <numeric>

namespace psl {
int BufferZoneRows(int steps, double stepSize, double vmax, double scale)
{
  const double s = steps * stepSize * vmax * scale;
  if (!(s > 0) || !std::isfinite(s))
  {
    return 0;
  }
  return static_cast<int>(std::ceil(std::min(s, 1e7))) + 1;
}

LICMargins LICPipelineMargins(int steps, double stepSize, double vmax, double scale, bool enhanced,
  int antiAliasPasses, bool haloExchange)
{
  LICMargins m;
  if (!(scale > 0))
  {
    return m;
  }
  const int aa = std::max(0, antiAliasPasses);
  const int first = BufferZoneRows(steps, stepSize, vmax, scale);
  if (enhanced)
  {
    const int second = BufferZoneRows(EnhancedSecondPassSteps(steps), stepSize, vmax, scale);
    m.SecondPass = aa;
    m.HighPass = aa + second;
    if (haloExchange)
    {
      m.Halo = m.HighPass + 1;
      m.Zone = std::max(first, m.Halo);
      return m;
    }
    m.FirstPass = m.HighPass + 1;
  }
  else
  {
    m.FirstPass = aa;
  }
  m.Zone = m.FirstPass + first;
  return m;
}

RowRange StripeRows(const std::vector<int>& b, int rank)
{
  RowRange r;
  if (rank < 0 || rank + 1 >= static_cast<int>(b.size()))
  {
    return r;
  }
  r.Begin = b[rank];
  r.End = b[rank + 1];
  return r;
}

RowRange ProjectedRows(const std::vector<int>& b, int rank, int zone)
{
  RowRange r = StripeRows(b, rank);
  if (r.Empty() || b.empty())
  {
    return RowRange();
  }
  const int height = b.back();
  const bool below = r.Begin > 0; // some non-empty stripe owns rows below
  const bool above = r.End < height;
  if (below)
  {
    r.Begin = std::max(0, r.Begin - zone);
  }
  if (above)
  {
    r.End = std::min(height, r.End + zone);
  }
  return r;
}

namespace {
// The rows of `need` that rank t owns.
RowRange Intersect(const RowRange& a, const RowRange& b)
{
  RowRange r{ std::max(a.Begin, b.Begin), std::min(a.End, b.End) };
  return r.Empty() ? RowRange() : r;
}

// The halo rows of rank r: below and above its stripe, where rows exist.
void HaloNeeds(const std::vector<int>& b, int r, int halo, RowRange out[2])
{
  const RowRange own = StripeRows(b, r);
  out[0] = out[1] = RowRange();
  if (own.Empty() || halo <= 0)
  {
    return;
  }
  out[0] = { std::max(0, own.Begin - halo), own.Begin };
  out[1] = { own.End, std::min(b.back(), own.End + halo) };
}
}

HaloPlan PlanHalo(const std::vector<int>& b, int rank, int halo)
{
  HaloPlan plan;
  const int n = static_cast<int>(b.size()) - 1;
  if (n < 1 || rank < 0 || rank >= n || halo <= 0)
  {
    return plan;
  }
  const RowRange own = StripeRows(b, rank);
  RowRange mine[2];
  HaloNeeds(b, rank, halo, mine);
  for (int t = 0; t < n; ++t)
  {
    if (t == rank)
    {
      continue;
    }
    RowRange theirs[2];
    HaloNeeds(b, t, halo, theirs);
    const RowRange tOwn = StripeRows(b, t);
    for (int k = 0; k < 2; ++k)
    {
      const RowRange send = Intersect(own, theirs[k]);
      if (!send.Empty())
      {
        plan.Sends.push_back({ t, send });
      }
      const RowRange recv = Intersect(tOwn, mine[k]);
      if (!recv.Empty())
      {
        plan.Receives.push_back({ t, recv });
      }
    }
  }
  return plan;
}

std::vector<int> QuantiseBoundaries(const std::vector<double>& bd, int height, int minHeight)
{
  const int n = static_cast<int>(bd.size()) - 1;
  std::vector<int> b(n + 1, 0);
  if (n < 1)
  {
    return { 0, std::max(height, 0) };
  }
  height = std::max(height, 0);
  minHeight = std::max(minHeight, 1);
  // How many ranks can get a stripe of minHeight rows?
  const int usable = std::max(1, std::min(n, height / minHeight));
  if (usable < n)
  {
    // Fewer usable stripes than ranks: the first `usable` ranks share the image equally (keeping
    // the requested proportions is meaningless at this size), the others get empty stripes.
    for (int r = 0; r <= n; ++r)
    {
      b[r] = r >= usable ? height : static_cast<int>((static_cast<long long>(height) * r) / usable);
    }
    return b;
  }
  for (int r = 0; r <= n; ++r)
  {
    double v = bd[r];
    if (!std::isfinite(v))
    {
      v = static_cast<double>(height) * r / n;
    }
    b[r] = static_cast<int>(std::lround(std::min(std::max(v, 0.0), static_cast<double>(height))));
  }
  b[0] = 0;
  b[n] = height;
  for (int r = 1; r <= n; ++r)
  {
    b[r] = std::max(b[r], b[r - 1] + minHeight);
  }
  b[n] = height;
  for (int r = n - 1; r >= 1; --r)
  {
    b[r] = std::min(b[r], b[r + 1] - minHeight);
  }
  return b;
}

std::vector<int> StaticBoundaries(int height, int ranks, int minHeight)
{
  ranks = std::max(ranks, 1);
  std::vector<double> bd(ranks + 1);
  for (int r = 0; r <= ranks; ++r)
  {
    bd[r] = static_cast<double>(height) * r / ranks;
  }
  return QuantiseBoundaries(bd, height, minHeight);
}

namespace {
// Invert a cumulative function given per-row costs: boundary r at the (fractional) row where the
// cumulative cost reaches r/n of the total.
// Invert the cumulative cost at the cumulative shares (fractions of the total; equal when empty).
std::vector<double> InvertCumulative(
  const std::vector<double>& cost, int ranks, const std::vector<double>& shares = {})
{
  const int height = static_cast<int>(cost.size());
  double total = 0;
  for (double c : cost)
  {
    total += c;
  }
  std::vector<double> bd(ranks + 1);
  bd[0] = 0;
  bd[ranks] = height;
  int row = 0;
  double acc = 0; // cumulative cost of rows [0, row)
  double cum = 0; // cumulative share of the ranks below r
  for (int r = 1; r < ranks; ++r)
  {
    cum += shares.empty() ? 1.0 / ranks : shares[r - 1];
    const double target = total * cum;
    while (row < height && acc + cost[row] < target)
    {
      acc += cost[row];
      ++row;
    }
    const double frac = row < height && cost[row] > 0 ? (target - acc) / cost[row] : 0.0;
    bd[r] = std::min(static_cast<double>(height), row + std::min(std::max(frac, 0.0), 1.0));
  }
  return bd;
}

bool UsableWeights(const std::vector<double>& w, double& total)
{
  total = 0;
  for (double v : w)
  {
    if (!(v >= 0) || !std::isfinite(v))
    {
      return false;
    }
    total += v;
  }
  return total > 0 && std::isfinite(total);
}
}

std::vector<int> BoundariesFromRowWeights(
  const std::vector<double>& rowWeight, int ranks, int minHeight)
{
  ranks = std::max(ranks, 1);
  const int height = static_cast<int>(rowWeight.size());
  double total;
  if (!UsableWeights(rowWeight, total))
  {
    return StaticBoundaries(height, ranks, minHeight);
  }
  return QuantiseBoundaries(InvertCumulative(rowWeight, ranks), height, minHeight);
}

std::vector<int> BoundariesFromRowWeights(
  const std::vector<double>& rowWeight, const std::vector<double>& shares, int minHeight)
{
  const int ranks = std::max(static_cast<int>(shares.size()), 1);
  const int height = static_cast<int>(rowWeight.size());
  double total, sum = 0;
  bool ok = UsableWeights(rowWeight, total) && !shares.empty();
  for (double v : shares)
  {
    ok = ok && v >= 0 && std::isfinite(v);
    sum += v;
  }
  if (!ok || !(sum > 0))
  {
    return BoundariesFromRowWeights(rowWeight, ranks, minHeight);
  }
  std::vector<double> normalised(shares);
  for (double& v : normalised)
  {
    v /= sum;
  }
  return QuantiseBoundaries(InvertCumulative(rowWeight, ranks, normalised), height, minHeight);
}

std::vector<double> UpsampleRows(const std::vector<double>& low, int height)
{
  std::vector<double> out(std::max(height, 0), 0.0);
  const int n = static_cast<int>(low.size());
  if (n == 0 || height <= 0)
  {
    return out;
  }
  const double rowsPer = static_cast<double>(height) / n;
  for (int y = 0; y < height; ++y)
  {
    const int k = std::min(n - 1, static_cast<int>((y + 0.5) / rowsPer));
    out[y] = low[k] / rowsPer;
  }
  return out;
}

std::vector<int> UpdateBoundariesFromTimes(
  const std::vector<int>& b, const std::vector<double>& times, double damping, int minHeight)
{
  const int n = static_cast<int>(b.size()) - 1;
  if (n < 1 || static_cast<int>(times.size()) != n)
  {
    return b;
  }
  const int height = b.back();
  damping = std::min(std::max(std::isfinite(damping) ? damping : 0.5, 0.0), 1.0);
  // cost density per row from the last frame; rows of stripes without a usable time get the
  // mean density so they neither attract nor repel
  std::vector<double> density(height, -1.0);
  double sumT = 0, sumRows = 0;
  for (int r = 0; r < n; ++r)
  {
    const int h = b[r + 1] - b[r];
    if (h > 0 && times[r] >= 0 && std::isfinite(times[r]))
    {
      for (int y = b[r]; y < b[r + 1]; ++y)
      {
        density[y] = times[r] / h;
      }
      sumT += times[r];
      sumRows += h;
    }
  }
  if (!(sumT > 0))
  {
    return b;
  }
  const double mean = sumT / sumRows;
  for (double& d : density)
  {
    // a small floor keeps empty regions from collapsing every stripe onto the busy rows
    d = (d < 0 ? mean : d) + 1e-3 * mean;
  }
  const std::vector<double> target = InvertCumulative(density, n);
  std::vector<double> bd(n + 1);
  for (int r = 0; r <= n; ++r)
  {
    bd[r] = b[r] + damping * (target[r] - b[r]);
  }
  return QuantiseBoundaries(bd, height, minHeight);
}

void TimeBalancer::Reset()
{
  this->RowDensity.clear();
  this->Seen.clear();
}

std::vector<int> TimeBalancer::Update(
  const std::vector<int>& b, const std::vector<double>& times, double rate, int minHeight)
{
  return this->Update(b, times, {}, rate, minHeight);
}

std::vector<int> TimeBalancer::Update(const std::vector<int>& b, const std::vector<double>& times,
  const std::vector<std::vector<double>>& profiles, double rate, int minHeight)
{
  return this->UpdateWithFixedCosts(b, times, profiles, {}, rate, minHeight);
}

std::vector<double> TimeBalancer::WithoutFixedCosts(
  const std::vector<double>& rankTimes, const std::vector<double>& fixed)
{
  std::vector<double> times(rankTimes);
  if (fixed.size() != rankTimes.size())
  {
    this->Fixed.clear();
    return times;
  }
  this->Fixed.assign(times.size(), 0.0);
  for (std::size_t k = 0; k < times.size(); ++k)
  {
    const double f = fixed[k] >= 0 && std::isfinite(fixed[k]) ? fixed[k] : 0.0;
    if (std::isfinite(times[k]) && times[k] >= 0)
    {
      times[k] = std::max(times[k] - f, 0.0);
    }
    this->Fixed[k] = f;
  }
  return times;
}

void TimeBalancer::LearnStripe(
  int begin, int end, double time, const std::vector<double>* profile, double rate)
{
  const int h = end - begin;
  // the stripe's time spread over its rows: by the measured profile, or evenly
  double psum = 0;
  for (int k = 0; profile && k < h; ++k)
  {
    const double v = (*profile)[k];
    psum += v >= 0 && std::isfinite(v) ? v : 0.0;
  }
  if (!(psum > 0))
  {
    profile = nullptr;
  }
  for (int y = begin; y < end; ++y)
  {
    double d = time / h;
    if (profile)
    {
      const double v = (*profile)[y - begin];
      d = time * (v >= 0 && std::isfinite(v) ? v : 0.0) / psum;
    }
    this->RowDensity[y] = this->Seen[y] ? (1.0 - rate) * this->RowDensity[y] + rate * d : d;
    this->Seen[y] = 1;
  }
}

std::vector<double> TimeBalancer::PredictedDensity() const
{
  const std::size_t height = this->RowDensity.size();
  double sum = 0;
  int seen = 0;
  for (std::size_t y = 0; y < height; ++y)
  {
    sum += this->Seen[y] ? this->RowDensity[y] : 0.0;
    seen += this->Seen[y] ? 1 : 0;
  }
  if (!(sum > 0) || seen == 0)
  {
    return {};
  }
  const double mean = sum / seen;
  std::vector<double> density(height);
  for (std::size_t y = 0; y < height; ++y)
  {
    // unseen rows get the mean; a small floor keeps empty regions from collapsing every stripe
    // onto the busy rows
    density[y] = (this->Seen[y] ? this->RowDensity[y] : mean) + 1e-3 * mean;
  }
  return density;
}

std::vector<int> TimeBalancer::UpdateWithFixedCosts(const std::vector<int>& b,
  const std::vector<double>& rankTimes, const std::vector<std::vector<double>>& profiles,
  const std::vector<double>& fixed, double rate, int minHeight)
{
  const int n = static_cast<int>(b.size()) - 1;
  if (n < 1 || static_cast<int>(rankTimes.size()) != n || b.back() <= 0)
  {
    return b;
  }
  // the fixed part of each rank's time (the last frame's); the rest is the stripe's row cost
  const std::vector<double> times = this->WithoutFixedCosts(rankTimes, fixed);
  const int height = b.back();
  if (static_cast<int>(this->RowDensity.size()) != height)
  {
    this->RowDensity.assign(height, 0.0);
    this->Seen.assign(height, 0);
  }
  rate = std::min(std::max(std::isfinite(rate) ? rate : 0.5, 0.01), 1.0);
  for (int r = 0; r < n; ++r)
  {
    const int h = b[r + 1] - b[r];
    if (h <= 0 || !(times[r] >= 0) || !std::isfinite(times[r]) || b[r] < 0 || b[r + 1] > height)
    {
      continue;
    }
    const bool profiled =
      r < static_cast<int>(profiles.size()) && static_cast<int>(profiles[r].size()) == h;
    this->LearnStripe(b[r], b[r + 1], times[r], profiled ? &profiles[r] : nullptr, rate);
  }
  const std::vector<double> density = this->PredictedDensity();
  if (density.empty())
  {
    return b;
  }
  if (this->Fixed.empty())
  {
    return QuantiseBoundaries(InvertCumulative(density, n), height, minHeight);
  }
  // rows worth (total / n - fixed) to each rank
  double total = 0;
  for (double v : density)
  {
    total += v;
  }
  for (double v : this->Fixed)
  {
    total += v;
  }
  std::vector<double> shares(n);
  for (int k = 0; k < n; ++k)
  {
    shares[k] = std::max(total / n - this->Fixed[k], 0.0);
  }
  return BoundariesFromRowWeights(density, shares, minHeight);
}

std::vector<int> AlignBoundaries(const std::vector<int>& b, int g)
{
  if (g < 2 || b.size() < 3)
  {
    return b;
  }
  std::vector<int> out(b);
  const int height = b.back();
  for (std::size_t r = 1; r + 1 < b.size(); ++r)
  {
    const int v = ((b[r] + g / 2) / g) * g;
    out[r] = std::min(std::max(v, out[r - 1]), height);
  }
  return out;
}

int AlignUp(int v, int g)
{
  return g < 2 || v <= 0 ? v : ((v + g - 1) / g) * g;
}

double BalanceEfficiency(const std::vector<double>& v)
{
  if (v.empty())
  {
    return 1.0;
  }
  double sum = 0, mx = 0;
  for (double x : v)
  {
    sum += x;
    mx = std::max(mx, x);
  }
  return mx > 0 ? sum / v.size() / mx : 1.0;
}
}
