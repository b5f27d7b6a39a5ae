// SPDX-License-Identifier: BSD-3-Clause
#include "psl_bricks.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <sstream>

namespace psl {
namespace {
void Split(const Extent& e, int pieces, std::vector<Extent>& out)
{
  if (pieces <= 1)
  {
    out.push_back(e);
    return;
  }
  int axis = 0;
  for (int a = 1; a < 3; ++a)
  {
    if (e.Hi[a] - e.Lo[a] > e.Hi[axis] - e.Lo[axis])
    {
      axis = a;
    }
  }
  const int cells = std::max(e.Hi[axis] - e.Lo[axis], 0);
  const int left = pieces / 2;
  // cells divided in proportion to the pieces on each side; the cut layer is shared
  const int cut = e.Lo[axis] + static_cast<int>(static_cast<long long>(cells) * left / pieces);
  Extent a = e, b = e;
  a.Hi[axis] = cut;
  b.Lo[axis] = cut;
  Split(a, left, out);
  Split(b, pieces - left, out);
}
}

namespace {
std::string ExtentString(const Extent& e)
{
  std::ostringstream o;
  o << e.Lo[0] << ".." << e.Hi[0] << " x " << e.Lo[1] << ".." << e.Hi[1] << " x " << e.Lo[2] << ".."
    << e.Hi[2];
  return o.str();
}
}

namespace {
// Brick g's extent on the grid of brick `ref` (its origin shifted by whole samples) into `e`;
// why not, or empty.
std::string OnGrid(const BrickGrid& g, const BrickGrid& ref, Extent& e)
{
  for (int a = 0; a < 3; ++a)
  {
    if (g.E.Hi[a] < g.E.Lo[a])
    {
      return "empty extent";
    }
    if (!std::isfinite(g.Origin[a]) || !std::isfinite(g.Spacing[a]) || !(g.Spacing[a] > 0))
    {
      return "origin and spacing must be finite, spacing positive";
    }
    if (std::abs(g.Spacing[a] - ref.Spacing[a]) > 1e-6 * ref.Spacing[a])
    {
      std::ostringstream o;
      o.precision(9);
      o << "spacing " << g.Spacing[0] << " " << g.Spacing[1] << " " << g.Spacing[2]
        << " differs from rank " << ref.Rank << "'s " << ref.Spacing[0] << " " << ref.Spacing[1]
        << " " << ref.Spacing[2];
      return o.str();
    }
    const double shift = (g.Origin[a] - ref.Origin[a]) / ref.Spacing[a];
    const double k = std::round(shift);
    if (std::abs(shift - k) > 1e-4 || std::abs(k) > 1e9)
    {
      std::ostringstream o;
      o.precision(9);
      o << "origin " << g.Origin[0] << " " << g.Origin[1] << " " << g.Origin[2]
        << " is not on the grid of rank " << ref.Rank << "'s brick (origin " << ref.Origin[0] << " "
        << ref.Origin[1] << " " << ref.Origin[2] << ")";
      return o.str();
    }
    e.Lo[a] = g.E.Lo[a] + static_cast<int>(k);
    e.Hi[a] = g.E.Hi[a] + static_cast<int>(k);
  }
  return std::string();
}

// The bounding extent of non-empty `extents`.
Extent Union(const std::vector<Extent>& extents)
{
  Extent whole = extents[0];
  for (const Extent& e : extents)
  {
    for (int a = 0; a < 3; ++a)
    {
      whole.Lo[a] = std::min(whole.Lo[a], e.Lo[a]);
      whole.Hi[a] = std::max(whole.Hi[a], e.Hi[a]);
    }
  }
  return whole;
}

// Whether the bricks' `global` extents tile `whole` without overlap or gap; else the index of the
// brick that overlaps an earlier one (`overlapped`: that one), or -1 for a gap, in `at`, and the
// cells left uncovered in `uncovered`.
bool Tiles(const std::vector<Extent>& global, const Extent& whole, int& at, int& overlapped,
  long double& uncovered, long double& total)
{
  // cells per axis: [Lo, Hi), or the single layer [Lo, Lo + 1) where the whole is one layer
  auto cells = [&](const Extent& e, int a, long long& lo, long long& hi) {
    lo = e.Lo[a];
    hi = whole.Hi[a] > whole.Lo[a] ? e.Hi[a] : e.Lo[a] + 1;
  };
  long double covered = 0;
  total = 1;
  for (int a = 0; a < 3; ++a)
  {
    long long lo, hi;
    cells(whole, a, lo, hi);
    total *= static_cast<long double>(hi - lo);
  }
  for (std::size_t i = 0; i < global.size(); ++i)
  {
    long double v = 1;
    for (int a = 0; a < 3; ++a)
    {
      long long lo, hi;
      cells(global[i], a, lo, hi);
      v *= static_cast<long double>(hi - lo);
    }
    covered += v;
    for (std::size_t j = 0; j < i; ++j)
    {
      bool overlap = true;
      for (int a = 0; a < 3 && overlap; ++a)
      {
        long long l1, h1, l2, h2;
        cells(global[i], a, l1, h1);
        cells(global[j], a, l2, h2);
        overlap = std::min(h1, h2) > std::max(l1, l2);
      }
      if (overlap)
      {
        at = static_cast<int>(i);
        overlapped = static_cast<int>(j);
        return false;
      }
    }
  }
  uncovered = total - covered;
  at = -1;
  return !(covered < total);
}
}

bool ValidateBricks(const std::vector<BrickGrid>& bricks, std::vector<Extent>& global,
  Extent& whole, std::string& error)
{
  global.clear();
  whole = Extent();
  error.clear();
  if (bricks.empty())
  {
    error = "no rank holds a brick of the vector field";
    return false;
  }
  auto fail = [&](const BrickGrid& g, const std::string& why) {
    std::ostringstream o;
    o << "vector field brick of rank " << g.Rank << " (extent " << ExtentString(g.E)
      << "): " << why;
    error = o.str();
    global.clear();
    return false;
  };
  for (const BrickGrid& g : bricks)
  {
    Extent e;
    const std::string why = OnGrid(g, bricks[0], e);
    if (!why.empty())
    {
      return fail(g, why);
    }
    global.push_back(e);
  }
  whole = Union(global);
  int at = -1, overlapped = -1;
  long double uncovered = 0, total = 0;
  if (Tiles(global, whole, at, overlapped, uncovered, total))
  {
    return true;
  }
  if (at >= 0)
  {
    std::ostringstream o;
    o << "overlaps the brick of rank " << bricks[overlapped].Rank << " (extent "
      << ExtentString(bricks[overlapped].E) << "); neighbouring bricks may share only their "
      << "face's sample layer";
    return fail(bricks[at], o.str());
  }
  std::ostringstream o;
  o << "the bricks leave " << static_cast<long long>(uncovered) << " of "
    << static_cast<long long>(total) << " cells of the whole extent " << ExtentString(whole)
    << " uncovered (a gap between bricks, or a missing brick)";
  error = o.str();
  global.clear();
  return false;
}

std::vector<Extent> SplitExtent(const Extent& whole, int pieces)
{
  std::vector<Extent> out;
  Split(whole, std::max(pieces, 1), out);
  return out;
}

void ExtentBounds(const Extent& e, const double origin[3], const double spacing[3], double b[6])
{
  for (int a = 0; a < 3; ++a)
  {
    const double p0 = origin[a] + spacing[a] * e.Lo[a];
    const double p1 = origin[a] + spacing[a] * e.Hi[a];
    b[2 * a] = std::min(p0, p1);
    b[2 * a + 1] = std::max(p0, p1);
  }
}

bool Owns(const double b[6], const bool lastOnAxis[3], const double p[3])
{
  for (int a = 0; a < 3; ++a)
  {
    if (!(p[a] >= b[2 * a]))
    {
      return false;
    }
    if (lastOnAxis[a] ? !(p[a] <= b[2 * a + 1]) : !(p[a] < b[2 * a + 1]))
    {
      return false;
    }
  }
  return true;
}

namespace {
// The range of the box's projected corners along clip axis `axis` (0: x, 1: y) of an image of
// `size` pixels on that axis.
RowRange RangeOfBox(const double bounds[6], const double m[16], int height, int axis)
{
  RowRange all;
  all.Begin = 0;
  all.End = std::max(height, 0);
  double lo = 1e300, hi = -1e300;
  for (int corner = 0; corner < 8; ++corner)
  {
    const double p[3] = { bounds[corner & 1], bounds[2 + ((corner >> 1) & 1)],
      bounds[4 + ((corner >> 2) & 1)] };
    const double* a = m + 4 * axis;
    const double y = a[0] * p[0] + a[1] * p[1] + a[2] * p[2] + a[3];
    const double w = m[12] * p[0] + m[13] * p[1] + m[14] * p[2] + m[15];
    if (!(w > 1e-12) || !std::isfinite(y))
    {
      return all; // crosses the eye plane: anything may be covered
    }
    const double row = (y / w + 1.0) * 0.5 * height;
    lo = std::min(lo, row);
    hi = std::max(hi, row);
  }
  RowRange r;
  r.Begin = static_cast<int>(std::max(0.0, std::floor(lo) - 1.0));
  r.End = static_cast<int>(std::min(static_cast<double>(height), std::ceil(hi) + 1.0));
  if (r.End <= r.Begin)
  {
    r.Begin = r.End = 0;
  }
  return r;
}
}

RowRange RowsOfBox(const double bounds[6], const double m[16], int height)
{
  return RangeOfBox(bounds, m, height, 1);
}

RowRange ColumnsOfBox(const double bounds[6], const double m[16], int width)
{
  return RangeOfBox(bounds, m, width, 0);
}

std::vector<int> StripesReached(const RowRange& rows, const std::vector<int>& boundaries, int zone)
{
  std::vector<int> out;
  const int n = static_cast<int>(boundaries.size()) - 1;
  for (int r = 0; r < n && !rows.Empty(); ++r)
  {
    const RowRange p = ProjectedRows(boundaries, r, zone);
    if (!p.Empty() && p.Begin < rows.End && rows.Begin < p.End)
    {
      out.push_back(r);
    }
  }
  return out;
}

std::size_t DepthComposite(float* dstDepth, float* dstPayload, int* dstRank, std::size_t n,
  const float* depth, const float* payload, int channels, int rank)
{
  if (!dstDepth || !dstRank || !depth || channels < 0 ||
      (channels > 0 && (!payload || !dstPayload)))
  {
    return 0;
  }
  std::size_t taken = 0;
  for (std::size_t i = 0; i < n; ++i)
  {
    const float d = depth[i];
    if (!(d < 1.0f) || !std::isfinite(d))
    {
      continue; // uncovered in the piece
    }
    const float cur = dstDepth[i];
    if (!(d < cur || (d == cur && (dstRank[i] < 0 || rank < dstRank[i]))))
    {
      continue;
    }
    dstDepth[i] = d;
    dstRank[i] = rank;
    std::memcpy(dstPayload + i * channels, payload + i * channels, sizeof(float) * channels);
    ++taken;
  }
  return taken;
}
}
