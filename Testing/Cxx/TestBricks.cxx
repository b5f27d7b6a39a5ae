// SPDX-License-Identifier: BSD-3-Clause
// Bricking groundwork: brick extents with a shared sample layer, ownership of positions, the
// stripes a brick reaches, depth compositing of projected-field pieces.
#include <catch2/catch.hpp>

#include "psl_bricks.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <random>

using namespace psl;

namespace {
// Trilinear sample of a scalar field on an extent (index space position p).
double Trilinear(const std::vector<double>& f, const Extent& e, const double p[3])
{
  int i0[3];
  double t[3];
  for (int a = 0; a < 3; ++a)
  {
    const double q = std::min(std::max(p[a], double(e.Lo[a])), double(e.Hi[a]));
    i0[a] = std::min(static_cast<int>(std::floor(q)), std::max(e.Hi[a] - 1, e.Lo[a]));
    t[a] = q - i0[a];
  }
  auto at = [&](int i, int j, int k) {
    const int nx = e.Samples(0), ny = e.Samples(1);
    i = std::min(i, e.Hi[0]);
    j = std::min(j, e.Hi[1]);
    k = std::min(k, e.Hi[2]);
    return f[(static_cast<std::size_t>(k - e.Lo[2]) * ny + (j - e.Lo[1])) * nx + (i - e.Lo[0])];
  };
  double v = 0;
  for (int c = 0; c < 8; ++c)
  {
    const int dx = c & 1, dy = (c >> 1) & 1, dz = (c >> 2) & 1;
    const double w = (dx ? t[0] : 1 - t[0]) * (dy ? t[1] : 1 - t[1]) * (dz ? t[2] : 1 - t[2]);
    if (w != 0)
    {
      v += w * at(i0[0] + dx, i0[1] + dy, i0[2] + dz);
    }
  }
  return v;
}

std::vector<double> Crop(const std::vector<double>& f, const Extent& whole, const Extent& e)
{
  std::vector<double> out;
  for (int k = e.Lo[2]; k <= e.Hi[2]; ++k)
  {
    for (int j = e.Lo[1]; j <= e.Hi[1]; ++j)
    {
      for (int i = e.Lo[0]; i <= e.Hi[0]; ++i)
      {
        out.push_back(
          f[(static_cast<std::size_t>(k - whole.Lo[2]) * whole.Samples(1) + (j - whole.Lo[1])) *
              whole.Samples(0) +
            (i - whole.Lo[0])]);
      }
    }
  }
  return out;
}
}

TEST_CASE("bricks share one sample layer and split the cells", "[bricks]")
{
  Extent whole;
  whole.Hi[0] = whole.Hi[1] = whole.Hi[2] = 127;
  for (int pieces : { 1, 2, 3, 8, 12 })
  {
    const auto bricks = SplitExtent(whole, pieces);
    REQUIRE(static_cast<int>(bricks.size()) == pieces);
    // every cell (i, i+1) of every axis belongs to exactly one brick: count the cell volume
    long long cells = 0;
    for (const auto& b : bricks)
    {
      long long c = 1;
      for (int a = 0; a < 3; ++a)
      {
        REQUIRE(b.Lo[a] >= whole.Lo[a]);
        REQUIRE(b.Hi[a] <= whole.Hi[a]);
        c *= b.Hi[a] - b.Lo[a];
      }
      cells += c;
    }
    REQUIRE(cells == 127LL * 127 * 127);
    if (pieces == 8)
    {
      // memory per brick: an eighth of the field plus one layer per face
      for (const auto& b : bricks)
      {
        REQUIRE(b.Count() <= whole.Count() / 8 + 3LL * 65 * 65);
      }
    }
  }
  REQUIRE(SplitExtent(whole, 0).size() == 1);
  // an axis with fewer cells than pieces still gives valid (single-layer) bricks
  Extent thin;
  thin.Hi[0] = 2;
  for (const auto& b : SplitExtent(thin, 8))
  {
    REQUIRE(b.Hi[0] >= b.Lo[0]);
  }
}

TEST_CASE("sampling inside a brick equals sampling the whole field (no seam)", "[bricks]")
{
  Extent whole;
  whole.Hi[0] = 20;
  whole.Hi[1] = 15;
  whole.Hi[2] = 12;
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-1, 1);
  std::vector<double> f(static_cast<std::size_t>(whole.Count()));
  for (double& v : f)
  {
    v = u(rng);
  }
  const auto bricks = SplitExtent(whole, 8);
  const double origin[3] = { 0, 0, 0 }, spacing[3] = { 1, 1, 1 };
  std::uniform_real_distribution<double> ux(0, 20), uy(0, 15), uz(0, 12);
  for (int s = 0; s < 2000; ++s)
  {
    // random positions and positions exactly on brick faces
    double p[3] = { ux(rng), uy(rng), uz(rng) };
    if (s % 4 == 0)
    {
      p[s % 3] = bricks[s % bricks.size()].Hi[s % 3];
    }
    int owners = 0;
    for (std::size_t k = 0; k < bricks.size(); ++k)
    {
      double b[6];
      ExtentBounds(bricks[k], origin, spacing, b);
      const bool last[3] = { bricks[k].Hi[0] == whole.Hi[0], bricks[k].Hi[1] == whole.Hi[1],
        bricks[k].Hi[2] == whole.Hi[2] };
      if (Owns(b, last, p))
      {
        ++owners;
        const double v = Trilinear(Crop(f, whole, bricks[k]), bricks[k], p);
        REQUIRE(v == Approx(Trilinear(f, whole, p)).margin(1e-12));
      }
    }
    REQUIRE(owners == 1);
  }
}

TEST_CASE("rows a box reaches and the stripes it must send to", "[bricks]")
{
  // clip = world (an orthographic view of [-1, 1]^3)
  const double id[16] = { 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1 };
  const double box[6] = { -0.5, 0.5, -1.0, 0.0, -0.5, 0.5 };
  const RowRange r = RowsOfBox(box, id, 100);
  REQUIRE(r.Begin == 0);
  REQUIRE(r.End == 51);
  const double outside[6] = { -0.5, 0.5, 1.5, 2.0, -0.5, 0.5 };
  REQUIRE(RowsOfBox(outside, id, 100).Empty());
  const double behind[16] = { 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, -1 };
  const RowRange all = RowsOfBox(box, behind, 100);
  REQUIRE(all.Begin == 0);
  REQUIRE(all.End == 100);
  // the columns: x from -0.5 to 0.5 of 80 columns is 20..60, widened by one
  const RowRange c = ColumnsOfBox(box, id, 80);
  REQUIRE(c.Begin == 19);
  REQUIRE(c.End == 61);
  const double right[6] = { 1.5, 2.0, -0.5, 0.5, -0.5, 0.5 };
  REQUIRE(ColumnsOfBox(right, id, 80).Empty());
  REQUIRE(ColumnsOfBox(box, behind, 80).End == 80);
  const std::vector<int> b = { 0, 25, 50, 75, 100 };
  REQUIRE(StripesReached(r, b, 0) == std::vector<int>({ 0, 1, 2 }));
  RowRange low;
  low.Begin = 0;
  low.End = 20;
  REQUIRE(StripesReached(low, b, 0) == std::vector<int>({ 0 }));
  REQUIRE(StripesReached(low, b, 6) == std::vector<int>({ 0, 1 }));
  REQUIRE(StripesReached(RowRange(), b, 6).empty());
}

TEST_CASE("depth compositing of projected-field pieces", "[bricks]")
{
  const std::size_t n = 6;
  auto fresh = [&](std::vector<float>& d, std::vector<float>& p, std::vector<int>& r) {
    d.assign(n, 1.0f);
    p.assign(2 * n, 0.0f);
    r.assign(n, -1);
  };
  const float nan = std::nanf("");
  const float d1[n] = { 0.5f, 0.2f, 1.0f, 0.4f, nan, 0.3f };
  const float p1[2 * n] = { 1, 1, 2, 2, 3, 3, 4, 4, 5, 5, 6, 6 };
  const float d2[n] = { 0.4f, 0.3f, 0.6f, 0.4f, 0.1f, 1.0f };
  const float p2[2 * n] = { 10, 10, 20, 20, 30, 30, 40, 40, 50, 50, 60, 60 };
  std::vector<float> da, pa, db, pb;
  std::vector<int> ra, rb;
  fresh(da, pa, ra);
  fresh(db, pb, rb);
  DepthComposite(da.data(), pa.data(), ra.data(), n, d1, p1, 2, 1);
  DepthComposite(da.data(), pa.data(), ra.data(), n, d2, p2, 2, 2);
  DepthComposite(db.data(), pb.data(), rb.data(), n, d2, p2, 2, 2);
  DepthComposite(db.data(), pb.data(), rb.data(), n, d1, p1, 2, 1);
  // the same result whatever the order
  REQUIRE(da == db);
  REQUIRE(pa == pb);
  REQUIRE(ra == rb);
  // nearest wins; the tie at pixel 3 goes to the lower rank; NaN and 1 are uncovered
  REQUIRE(ra == std::vector<int>({ 2, 1, 2, 1, 2, 1 }));
  REQUIRE(pa[0] == 10);
  REQUIRE(pa[2] == 2);
  REQUIRE(pa[6] == 4);
  REQUIRE(pa[8] == 50);
  // malformed input: nothing taken
  REQUIRE(DepthComposite(da.data(), nullptr, ra.data(), n, d1, p1, 2, 0) == 0);
  // payloads are copied bitwise (packed RGBA8 bytes may form NaN patterns)
  std::vector<float> dd(1, 1.0f), pp(1, 0.0f);
  std::vector<int> rr(1, -1);
  const unsigned int bits = 0xffc00001u;
  float packed;
  std::memcpy(&packed, &bits, 4);
  const float d0 = 0.5f;
  REQUIRE(DepthComposite(dd.data(), pp.data(), rr.data(), 1, &d0, &packed, 1, 0) == 1);
  unsigned int back;
  std::memcpy(&back, pp.data(), 4);
  REQUIRE(back == bits);
}

TEST_CASE("validation of the bricks of all ranks", "[bricks]")
{
  Extent whole;
  whole.Hi[0] = whole.Hi[1] = whole.Hi[2] = 63;
  const double origin[3] = { -1, -1, -1 }, sp = 2.0 / 63;
  auto grids = [&](const std::vector<Extent>& es) {
    std::vector<BrickGrid> g(es.size());
    for (std::size_t i = 0; i < es.size(); ++i)
    {
      g[i].E = es[i];
      g[i].Rank = static_cast<int>(i);
      for (int a = 0; a < 3; ++a)
      {
        g[i].Origin[a] = origin[a];
        g[i].Spacing[a] = sp;
      }
    }
    return g;
  };
  std::vector<Extent> global;
  Extent u;
  std::string error;
  // SplitExtent's bricks tile the whole, for any number, including more bricks than cells
  for (int pieces : { 1, 2, 3, 8, 16, 200 })
  {
    auto g = grids(SplitExtent(whole, pieces));
    INFO(pieces << " bricks: " << error);
    REQUIRE(ValidateBricks(g, global, u, error));
    REQUIRE(global.size() == g.size());
    for (int a = 0; a < 3; ++a)
    {
      REQUIRE(u.Lo[a] == 0);
      REQUIRE(u.Hi[a] == 63);
    }
  }
  // a brick with its own origin (index 0 at its corner) lands at the same place
  {
    auto g = grids(SplitExtent(whole, 4));
    const Extent e = g[3].E;
    for (int a = 0; a < 3; ++a)
    {
      g[3].Origin[a] = origin[a] + e.Lo[a] * sp;
      g[3].E.Lo[a] = 0;
      g[3].E.Hi[a] = e.Hi[a] - e.Lo[a];
    }
    REQUIRE(ValidateBricks(g, global, u, error));
    for (int a = 0; a < 3; ++a)
    {
      REQUIRE(global[3].Lo[a] == e.Lo[a]);
      REQUIRE(global[3].Hi[a] == e.Hi[a]);
    }
  }
  // a 2D field (one sample layer thick) tiles too
  {
    Extent flat = whole;
    flat.Hi[2] = 0;
    REQUIRE(ValidateBricks(grids(SplitExtent(flat, 6)), global, u, error));
  }
  // overlap: two ranks both hold a layer of cells
  {
    auto es = SplitExtent(whole, 2);
    es[1].Lo[0] -= 1;
    REQUIRE_FALSE(ValidateBricks(grids(es), global, u, error));
    INFO(error);
    REQUIRE(error.find("rank 1") != std::string::npos);
    REQUIRE(error.find("overlaps the brick of rank 0") != std::string::npos);
    REQUIRE(global.empty());
  }
  // gap: a layer of cells in no brick
  {
    auto es = SplitExtent(whole, 2);
    es[1].Lo[0] += 1;
    REQUIRE_FALSE(ValidateBricks(grids(es), global, u, error));
    REQUIRE(error.find("uncovered") != std::string::npos);
  }
  // a missing brick
  {
    auto es = SplitExtent(whole, 4);
    es.pop_back();
    REQUIRE_FALSE(ValidateBricks(grids(es), global, u, error));
    REQUIRE(error.find("uncovered") != std::string::npos);
  }
  // different spacing, an origin off the grid, bad numbers, an empty extent
  {
    auto g = grids(SplitExtent(whole, 3));
    g[2].Spacing[1] *= 1.01;
    REQUIRE_FALSE(ValidateBricks(g, global, u, error));
    REQUIRE(error.find("rank 2") != std::string::npos);
    REQUIRE(error.find("spacing") != std::string::npos);
  }
  {
    auto g = grids(SplitExtent(whole, 3));
    g[1].Origin[0] += 0.3 * sp;
    REQUIRE_FALSE(ValidateBricks(g, global, u, error));
    REQUIRE(error.find("not on the grid") != std::string::npos);
  }
  {
    auto g = grids(SplitExtent(whole, 3));
    g[1].Spacing[2] = std::nan("");
    REQUIRE_FALSE(ValidateBricks(g, global, u, error));
    g = grids(SplitExtent(whole, 3));
    g[0].E.Hi[1] = g[0].E.Lo[1] - 1;
    REQUIRE_FALSE(ValidateBricks(g, global, u, error));
    REQUIRE(error.find("empty extent") != std::string::npos);
  }
  REQUIRE_FALSE(ValidateBricks({}, global, u, error));
  REQUIRE(error.find("no rank") != std::string::npos);
}
