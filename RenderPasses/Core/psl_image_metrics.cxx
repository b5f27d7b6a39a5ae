// SPDX-License-Identifier: BSD-3-Clause
#include "psl_image_metrics.h"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace psl {
std::string ErrorStats::ToString() const
{
  std::ostringstream os;
  os << "n=" << this->Count << " mean=" << this->Mean * 255 << "/255 p99.9=" << this->P999 * 255
     << "/255 max=" << this->Max * 255 << "/255 within(" << this->Tolerance * 255
     << "/255)=" << this->FractionWithin * 100 << "% worst" << this->BandRows
     << "-row-band=" << this->WorstBandMean * 255 << "/255@row" << this->WorstBandRow
     << (this->NonFinite ? " NON-FINITE" : "");
  return os.str();
}

double Percentile(std::vector<double>& values, double p)
{
  if (values.empty())
  {
    return 0;
  }
  const double r = std::ceil(p / 100.0 * values.size());
  std::size_t k = r < 1 ? 0 : static_cast<std::size_t>(r) - 1;
  k = std::min(k, values.size() - 1);
  std::nth_element(values.begin(), values.begin() + k, values.end());
  return values[k];
}

ErrorStats CompareImages(const float* a, const float* b, const std::uint8_t* mask, int w, int h,
  int channels, double tolerance, int bandRows)
{
  ErrorStats st;
  st.Tolerance = tolerance;
  st.BandRows = bandRows;
  std::vector<double> diffs;
  std::vector<double> rowSum(h > 0 ? h : 0, 0.0);
  std::vector<std::size_t> rowCount(h > 0 ? h : 0, 0);
  std::size_t within = 0;
  for (int j = 0; j < h; ++j)
  {
    for (int i = 0; i < w; ++i)
    {
      const std::size_t p = static_cast<std::size_t>(j) * w + i;
      if (mask && !mask[p])
      {
        continue;
      }
      for (int c = 0; c < channels; ++c)
      {
        const double x = a[p * channels + c];
        const double y = b[p * channels + c];
        double d;
        if (!std::isfinite(x) || !std::isfinite(y))
        {
          st.NonFinite = true;
          d = 1e30;
        }
        else
        {
          d = std::fabs(x - y);
        }
        diffs.push_back(d);
        rowSum[j] += d;
        rowCount[j] += 1;
        within +=
          d <= tolerance + 1e-6 ? 1 : 0; // slack for float rounding of k/255, far below 1 LSB
        st.Max = std::max(st.Max, d);
      }
    }
  }
  st.Count = diffs.size();
  if (st.Count == 0)
  {
    st.FractionWithin = 1;
    return st;
  }
  double sum = 0;
  for (double d : diffs)
  {
    sum += d;
  }
  st.Mean = sum / st.Count;
  st.FractionWithin = static_cast<double>(within) / st.Count;
  st.P999 = Percentile(diffs, 99.9);
  const int rows = std::max(1, std::min(bandRows, h));
  for (int r = 0; r + rows <= h; ++r)
  {
    double s = 0;
    std::size_t n = 0;
    for (int j = r; j < r + rows; ++j)
    {
      s += rowSum[j];
      n += rowCount[j];
    }
    if (n > 0 && s / n > st.WorstBandMean)
    {
      st.WorstBandMean = s / n;
      st.WorstBandRow = r;
    }
  }
  return st;
}
}
