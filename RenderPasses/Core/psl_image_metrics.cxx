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

namespace {
// The normalised cross-correlation of b over the block with a shifted by (dx, dy).
double BlockNCC(const float* a, const float* b, int w, int x0, int y0, int size, int dx, int dy)
{
  double sa = 0, sb = 0, saa = 0, sbb = 0, sab = 0;
  const double n = static_cast<double>(size) * size;
  for (int y = y0; y < y0 + size; ++y)
  {
    for (int x = x0; x < x0 + size; ++x)
    {
      const double vb = b[static_cast<std::size_t>(y) * w + x];
      const double va = a[static_cast<std::size_t>(y - dy) * w + (x - dx)];
      sa += va;
      sb += vb;
      saa += va * va;
      sbb += vb * vb;
      sab += va * vb;
    }
  }
  const double va = saa - sa * sa / n, vb = sbb - sb * sb / n;
  if (!(va > 1e-12) || !(vb > 1e-12))
  {
    return std::nan("");
  }
  return (sab - sa * sb / n) / std::sqrt(va * vb);
}

// The vertex offset of the parabola through (-1, l), (0, c), (1, r), in [-0.5, 0.5].
double ParabolaPeak(double l, double c, double r)
{
  const double den = l - 2 * c + r;
  if (!(den < 0))
  {
    return 0.0;
  }
  return std::max(-0.5, std::min(0.5, 0.5 * (l - r) / den));
}
}

bool BlockShift(
  const float* a, const float* b, int w, int h, int x0, int y0, int size, int maxShift, double d[2])
{
  const int m = maxShift + 1;
  if (size < 2 || maxShift < 1 || x0 - m < 0 || y0 - m < 0 || x0 + size + m > w ||
      y0 + size + m > h)
  {
    return false;
  }
  const int n = 2 * m + 1; // the correlations of the shifts -m .. m (one beyond the search)
  std::vector<double> c(static_cast<std::size_t>(n) * n);
  for (int dy = -m; dy <= m; ++dy)
  {
    for (int dx = -m; dx <= m; ++dx)
    {
      c[static_cast<std::size_t>(dy + m) * n + (dx + m)] = BlockNCC(a, b, w, x0, y0, size, dx, dy);
    }
  }
  auto at = [&](int dx, int dy) { return c[static_cast<std::size_t>(dy + m) * n + (dx + m)]; };
  int bx = 0, by = 0;
  double best = -2;
  for (int dy = -maxShift; dy <= maxShift; ++dy)
  {
    for (int dx = -maxShift; dx <= maxShift; ++dx)
    {
      const double v = at(dx, dy);
      if (!std::isfinite(v))
      {
        return false;
      }
      if (v > best)
      {
        best = v;
        bx = dx;
        by = dy;
      }
    }
  }
  if (std::abs(bx) == maxShift || std::abs(by) == maxShift)
  {
    return false;
  }
  d[0] = bx + ParabolaPeak(at(bx - 1, by), best, at(bx + 1, by));
  d[1] = by + ParabolaPeak(at(bx, by - 1), best, at(bx, by + 1));
  return true;
}
}
