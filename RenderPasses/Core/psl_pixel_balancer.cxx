// SPDX-License-Identifier: BSD-3-Clause
#include "psl_pixel_balancer.h"

#include <algorithm>
#include <cmath>

namespace psl {

void PixelCountBalancer::Reset(int ranks)
{
  this->Correction.assign(static_cast<std::size_t>(std::max(ranks, 0)), 0.0);
  this->Fixed.clear();
}

std::vector<double> PixelCountBalancer::Shares(double countedPixels, int ranks)
{
  const std::size_t n = static_cast<std::size_t>(std::max(ranks, 0));
  if (this->Correction.size() != n)
  {
    this->Reset(ranks);
  }
  const bool withFixed = this->Fixed.size() == n;
  double work = countedPixels;
  for (std::size_t r = 0; withFixed && r < n; ++r)
  {
    work += this->Fixed[r];
  }
  std::vector<double> shares(n);
  for (std::size_t r = 0; r < n; ++r)
  {
    shares[r] = std::max(0.0,
      work / static_cast<double>(n) - (withFixed ? this->Fixed[r] : 0.0) - this->Correction[r]);
  }
  return shares;
}

bool PixelCountBalancer::Update(const std::vector<double>& times, const std::vector<double>& fixed,
  double licSeconds, double countedPixels)
{
  const std::size_t n = this->Correction.size();
  if (n == 0 || times.size() != n || fixed.size() != n || !(licSeconds > 0) ||
      !(countedPixels > 0) || !std::isfinite(licSeconds))
  {
    return false;
  }
  const double secondsPerPixel = licSeconds / countedPixels;
  double mean = 0;
  for (double t : times)
  {
    mean += t / static_cast<double>(n);
  }
  if (!std::isfinite(mean))
  {
    return false;
  }
  // The fixed costs are measured, not learned: the next shares take the new ones in full. The part
  // of a rank's imbalance that their change explains (the share it moves, less its mean) is
  // taken out of the integral's error, else the controller would correct it twice (overshoot).
  std::vector<double> previous = this->Fixed;
  previous.resize(n, 0.0);
  this->Fixed.assign(n, 0.0);
  double meanChange = 0;
  for (std::size_t r = 0; r < n; ++r)
  {
    this->Fixed[r] = std::isfinite(fixed[r]) ? std::max(0.0, fixed[r]) / secondsPerPixel : 0.0;
    meanChange += (this->Fixed[r] - previous[r]) / static_cast<double>(n);
  }
  double sum = 0;
  for (std::size_t r = 0; r < n; ++r)
  {
    const double explained = this->Fixed[r] - previous[r] - meanChange;
    this->Correction[r] += Gain * ((times[r] - mean) / secondsPerPixel - explained);
    sum += this->Correction[r];
  }
  // zero-sum (a correction moves work between ranks, it does not create any), then bounded
  const double bound = BoundFraction * countedPixels / static_cast<double>(n);
  for (double& c : this->Correction)
  {
    c = std::min(std::max(c - sum / static_cast<double>(n), -bound), bound);
  }
  return true;
}

double PixelCountBalancer::LargestCorrection() const
{
  double largest = 0;
  for (double c : this->Correction)
  {
    largest = std::max(largest, std::abs(c));
  }
  return largest;
}

} // namespace psl
