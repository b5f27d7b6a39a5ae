// Catch2 (v2) unit tests for the pure C++ parts of the Filters module: the teapot tessellation
// (Filters/Core/psl_teapot.*) and the analytic flow fields (Filters/Core/psl_flowfields.*).
//
// The Catch2 main is provided by another translation unit (CATCH_CONFIG_MAIN). This file needs
// Filters/Core on the include path and Filters/Core/psl_teapot.cxx and psl_flowfields.cxx compiled
// into (or linked to) the test executable.
#include <catch2/catch.hpp>

#include "psl_flowfields.h"
#include "psl_teapot.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <map>
#include <set>
#include <string>
#include <utility>
#include <vector>

namespace {

using Vec = std::array<double, 3>;

constexpr double Pi = 3.14159265358979323846;

Vec Sub(const Vec& a, const Vec& b)
{
  return { a[0] - b[0], a[1] - b[1], a[2] - b[2] };
}
double Dot(const Vec& a, const Vec& b)
{
  return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}
Vec Cross(const Vec& a, const Vec& b)
{
  return { a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0] };
}

Vec Point(const psl::TriMesh& m, unsigned v)
{
  return { m.points[3 * v], m.points[3 * v + 1], m.points[3 * v + 2] };
}
Vec Normal(const psl::TriMesh& m, unsigned v)
{
  return { m.normals[3 * v], m.normals[3 * v + 1], m.normals[3 * v + 2] };
}

// The sheets of the teapot, by patch index (see psl_teapot.h).
enum class Part
{
  Shell,
  Lid,
  Handle,
  Spout
};
Part PartOf(int patch)
{
  if (patch < 12 || patch >= psl::TeapotFirstBottomPatch)
  {
    return Part::Shell;
  }
  if (patch < 16)
  {
    return Part::Handle;
  }
  if (patch < 20)
  {
    return Part::Spout;
  }
  return Part::Lid;
}

// Signed volume enclosed by the triangles of one part, measured from origin o:
// sum over triangles of (a - o) . ((b - o) x (c - o)) / 6. Positive for an outward-oriented
// closed surface; for an open sheet whose holes are planar and whose hole planes all contain o,
// the missing caps contribute nothing, so the sum is still the enclosed volume.
double SignedVolume(const psl::TriMesh& m, Part part, const Vec& o)
{
  double vol = 0.0;
  for (std::size_t t = 0; t < m.NumberOfTriangles(); ++t)
  {
    if (PartOf(m.patchIds[t]) != part)
    {
      continue;
    }
    const Vec a = Sub(Point(m, m.tris[3 * t]), o);
    const Vec b = Sub(Point(m, m.tris[3 * t + 1]), o);
    const Vec c = Sub(Point(m, m.tris[3 * t + 2]), o);
    vol += Dot(a, Cross(b, c)) / 6.0;
  }
  return vol;
}

// Index of the mesh vertex nearest to p.
unsigned Nearest(const psl::TriMesh& m, const Vec& p)
{
  unsigned best = 0;
  double bestD = 1e300;
  for (unsigned v = 0; v < m.NumberOfPoints(); ++v)
  {
    const Vec d = Sub(Point(m, v), p);
    if (Dot(d, d) < bestD)
    {
      bestD = Dot(d, d);
      best = v;
    }
  }
  return best;
}

} // namespace

// ---------------------------------------------------------------------------------------------
// Teapot: the control data
// ---------------------------------------------------------------------------------------------

TEST_CASE("Teapot data: indices are in range and only the four spare points are unused", "[teapot]")
{
  const auto& patches = psl::TeapotPatches();
  std::set<int> used;
  for (int p = 0; p < psl::TeapotNumberOfPatches; ++p)
  {
    for (int k = 0; k < 16; ++k)
    {
      REQUIRE(patches[p][k] >= 0);
      REQUIRE(patches[p][k] < psl::TeapotNumberOfControlPoints);
      used.insert(patches[p][k]);
    }
  }
  // Points 205, 206, 216 and 223 (1-based) are not referenced by any patch.
  CHECK(used.size() == 302);
  for (int spare : { 204, 205, 215, 222 })
  {
    CHECK(used.count(spare) == 0);
  }
}

TEST_CASE("Teapot data: mirror symmetric about y = 0", "[teapot]")
{
  const auto& cp = psl::TeapotControlPoints();
  for (int i = 0; i < psl::TeapotNumberOfControlPoints; ++i)
  {
    bool found = false;
    for (int j = 0; j < psl::TeapotNumberOfControlPoints && !found; ++j)
    {
      found = cp[j][0] == cp[i][0] && cp[j][1] == -cp[i][1] && cp[j][2] == cp[i][2];
    }
    INFO("control point " << i + 1);
    CHECK(found);
  }
}

TEST_CASE("Teapot data: surfaces of revolution repeat every quarter turn", "[teapot]")
{
  // Rim (0-3), upper body (4-7), lower body (8-11), knob (20-23), lid (24-27), bottom (28-31):
  // patch k+1 is patch k turned by a quarter about z, control point by control point.
  const auto& patches = psl::TeapotPatches();
  const auto& cp = psl::TeapotControlPoints();
  for (int first : { 0, 4, 8, 20, 24, 28 })
  {
    for (int k = first; k < first + 3; ++k)
    {
      bool minus = true; // (x, y) -> (y, -x)
      bool plus = true;  // (x, y) -> (-y, x)
      for (int i = 0; i < 16; ++i)
      {
        const double* a = cp[patches[k][i]];
        const double* b = cp[patches[k + 1][i]];
        minus = minus && b[0] == a[1] && b[1] == -a[0] && b[2] == a[2];
        plus = plus && b[0] == -a[1] && b[1] == a[0] && b[2] == a[2];
      }
      INFO("patches " << k << " and " << k + 1);
      CHECK((minus || plus));
    }
  }
}

TEST_CASE("Teapot data: handle and spout halves are mirror images", "[teapot]")
{
  // Patch k+1 is patch k mirrored in y with the rows reversed along u.
  const auto& patches = psl::TeapotPatches();
  const auto& cp = psl::TeapotControlPoints();
  for (int k : { 12, 14, 16, 18 })
  {
    for (int row = 0; row < 4; ++row)
    {
      for (int col = 0; col < 4; ++col)
      {
        const double* a = cp[patches[k][4 * row + col]];
        const double* b = cp[patches[k + 1][4 * row + 3 - col]];
        INFO("patch " << k << " row " << row << " col " << col);
        CHECK(b[0] == a[0]);
        CHECK(b[1] == -a[1]);
        CHECK(b[2] == a[2]);
      }
    }
  }
}

// ---------------------------------------------------------------------------------------------
// Teapot: the tessellation
// ---------------------------------------------------------------------------------------------

TEST_CASE("Teapot: triangle and vertex counts", "[teapot]")
{
  for (int r : { 1, 2, 3, 4, 8, 13 })
  {
    const std::size_t R = static_cast<std::size_t>(r);
    INFO("resolution " << r);
    // 2 r^2 triangles per patch, minus one per quad on the collapsed edge of the 8 pole patches
    // (4 knob patches, 4 bottom patches).
    const psl::TriMesh full = psl::TessellateTeapot(r, true);
    CHECK(full.NumberOfTriangles() == 64 * R * R - 8 * R);
    CHECK(full.NumberOfTriangles() == psl::TeapotTriangleCount(r, true));
    CHECK(full.patchIds.size() == full.NumberOfTriangles());
    // Welded vertices: shell 16 r^2 + 1, lid 8 r^2 + 1, handle and spout 2 r (2 r + 1) each.
    CHECK(full.NumberOfPoints() == 32 * R * R + 4 * R + 2);
    CHECK(full.normals.size() == full.points.size());

    const psl::TriMesh open = psl::TessellateTeapot(r, false);
    CHECK(open.NumberOfTriangles() == 56 * R * R - 4 * R);
    CHECK(open.NumberOfTriangles() == psl::TeapotTriangleCount(r, false));
    CHECK(open.NumberOfPoints() == 28 * R * R + 8 * R + 1);

    // Per patch: 2 r^2, or 2 r^2 - r for the pole patches.
    std::vector<std::size_t> perPatch(psl::TeapotNumberOfPatches, 0);
    for (int p : full.patchIds)
    {
      REQUIRE(p >= 0);
      REQUIRE(p < psl::TeapotNumberOfPatches);
      ++perPatch[p];
    }
    for (int p = 0; p < psl::TeapotNumberOfPatches; ++p)
    {
      const bool pole = (p >= 20 && p < 24) || p >= 28;
      CHECK(perPatch[p] == 2 * R * R - (pole ? R : 0));
    }
  }
  // Resolutions below one are clamped to one.
  CHECK(psl::TessellateTeapot(0).NumberOfTriangles() == psl::TeapotTriangleCount(1));
  CHECK(psl::TessellateTeapot(-5).NumberOfTriangles() == 56);
}

TEST_CASE("Teapot: all normals are unit length and finite", "[teapot]")
{
  for (int r : { 1, 2, 5, 8, 16 })
  {
    for (bool bottom : { true, false })
    {
      const psl::TriMesh m = psl::TessellateTeapot(r, bottom);
      INFO("resolution " << r << " bottom " << bottom);
      REQUIRE(m.normals.size() == m.points.size());
      std::size_t bad = 0;
      for (std::size_t v = 0; v < m.NumberOfPoints(); ++v)
      {
        const Vec n = Normal(m, static_cast<unsigned>(v));
        const double len = std::sqrt(Dot(n, n));
        if (!std::isfinite(n[0]) || !std::isfinite(n[1]) || !std::isfinite(n[2]) ||
            std::fabs(len - 1.0) > 1e-5)
        {
          ++bad;
        }
      }
      CHECK(bad == 0);
      for (std::size_t i = 0; i < m.points.size(); ++i)
      {
        REQUIRE(std::isfinite(m.points[i]));
      }
    }
  }
}

TEST_CASE(
  "Teapot: welded, manifold, consistently oriented, boundary only at the openings", "[teapot]")
{
  // At resolution 1 the handle and spout tubes collapse to flat double sheets, so start at 2.
  for (int r : { 2, 3, 8 })
  {
    for (bool bottom : { true, false })
    {
      const psl::TriMesh m = psl::TessellateTeapot(r, bottom);
      INFO("resolution " << r << " bottom " << bottom);
      std::map<std::pair<unsigned, unsigned>, int> directed;
      std::map<std::pair<unsigned, unsigned>, int> undirected;
      for (std::size_t t = 0; t < m.NumberOfTriangles(); ++t)
      {
        for (int e = 0; e < 3; ++e)
        {
          const unsigned a = m.tris[3 * t + e];
          const unsigned b = m.tris[3 * t + (e + 1) % 3];
          REQUIRE(a != b);
          ++directed[{ a, b }];
          ++undirected[{ std::min(a, b), std::max(a, b) }];
        }
      }
      std::size_t boundary = 0, nonManifold = 0, repeated = 0;
      for (const auto& e : undirected)
      {
        boundary += e.second == 1 ? 1 : 0;
        nonManifold += e.second > 2 ? 1 : 0;
      }
      for (const auto& e : directed)
      {
        repeated += e.second > 1 ? 1 : 0;
      }
      CHECK(nonManifold == 0);
      CHECK(repeated == 0); // every shared edge is traversed once in each direction
      // Openings: the rim's inner edge (4 r), the lid's edge (4 r), both handle ends (2 x 2 r),
      // both spout ends (2 x 2 r) and, without the bottom, the body's lower edge (4 r).
      CHECK(boundary == static_cast<std::size_t>((bottom ? 16 : 20) * r));
    }
  }
}

TEST_CASE("Teapot: normals are outward and agree with the triangle winding", "[teapot]")
{
  const psl::TriMesh m = psl::TessellateTeapot(8, true);

  // Each part encloses a positive volume. The origins lie on the planes of the part's openings
  // (shell and lid: z = 2.4; spout: x = 1.7 and z = 2.4; handle: the line where the planes of
  // its two end cross-sections meet), so the missing caps contribute nothing.
  const double shell = SignedVolume(m, Part::Shell, { 0.0, 0.0, 2.4 });
  const double lid = SignedVolume(m, Part::Lid, { 0.0, 0.0, 2.4 });
  const double spout = SignedVolume(m, Part::Spout, { 1.7, 0.0, 2.4 });
  const double handle = SignedVolume(m, Part::Handle, { -2.0 - 0.3 / 7.0, 0.0, 0.9 + 0.9 / 7.0 });
  CHECK(shell > 20.0); // roughly a squat solid of radius ~1.9 and height 2.4
  CHECK(shell < 30.0);
  CHECK(lid > 0.0);
  CHECK(spout > 0.0);
  CHECK(handle > 0.0);

  // Vertex normals agree with the winding of every triangle that uses them.
  std::size_t disagree = 0;
  for (std::size_t t = 0; t < m.NumberOfTriangles(); ++t)
  {
    const unsigned* tri = &m.tris[3 * t];
    const Vec a = Point(m, tri[0]);
    const Vec f = Cross(Sub(Point(m, tri[1]), a), Sub(Point(m, tri[2]), a));
    for (int k = 0; k < 3; ++k)
    {
      disagree += Dot(f, Normal(m, tri[k])) <= 0.0 ? 1 : 0;
    }
  }
  CHECK(disagree == 0);

  // Known normals: poles, the widest point of the body, the outermost point of the handle.
  const struct
  {
    Vec p, n;
  } known[] = {
    { { 0.0, 0.0, 3.15 }, { 0.0, 0.0, 1.0 } },
    { { 0.0, 0.0, 0.0 }, { 0.0, 0.0, -1.0 } },
    { { 2.0, 0.0, 0.9 }, { 1.0, 0.0, 0.0 } },
    { { 0.0, -2.0, 0.9 }, { 0.0, -1.0, 0.0 } },
    { { -3.0, 0.0, 1.8 }, { -1.0, 0.0, 0.0 } },
  };
  for (const auto& k : known)
  {
    const unsigned v = Nearest(m, k.p);
    const Vec d = Sub(Point(m, v), k.p);
    REQUIRE(Dot(d, d) < 1e-10);
    INFO("at " << k.p[0] << " " << k.p[1] << " " << k.p[2]);
    CHECK(Dot(Normal(m, v), k.n) > 1.0 - 1e-6);
  }
}

TEST_CASE("Teapot: bounds", "[teapot]")
{
  double b[6];
  const psl::TriMesh m = psl::TessellateTeapot(8, true);
  psl::TeapotBounds(m, b);
  CHECK(b[0] == Approx(-3.0).margin(1e-6)); // handle
  CHECK(b[1] > 3.4);                        // spout tip, inside a patch: resolution dependent
  CHECK(b[1] < 3.44);
  CHECK(b[2] == Approx(-2.0).margin(1e-6));
  CHECK(b[3] == Approx(2.0).margin(1e-6));
  CHECK(b[4] == Approx(0.0).margin(1e-6));  // bottom centre
  CHECK(b[5] == Approx(3.15).margin(1e-6)); // knob tip

  psl::TeapotBounds(psl::TessellateTeapot(8, false), b);
  CHECK(b[4] == Approx(0.15).margin(1e-6)); // the body's lower edge

  psl::TeapotBounds(psl::TriMesh{}, b);
  CHECK(b[0] > b[1]);
}

// ---------------------------------------------------------------------------------------------
// Flow fields
// ---------------------------------------------------------------------------------------------

namespace {

// Classic RK4 of the steady field f from p over time t in n steps.
Vec IntegrateRK4(psl::FlowField f, const Vec& p0, double t, int n, const psl::FlowParams& params)
{
  const double h = t / n;
  Vec p = p0;
  auto eval = [&](const Vec& q) {
    Vec v;
    psl::EvaluateFlow(f, q.data(), v.data(), params);
    return v;
  };
  auto axpy = [](const Vec& x, double a, const Vec& y) {
    return Vec{ x[0] + a * y[0], x[1] + a * y[1], x[2] + a * y[2] };
  };
  for (int i = 0; i < n; ++i)
  {
    const Vec k1 = eval(p);
    const Vec k2 = eval(axpy(p, 0.5 * h, k1));
    const Vec k3 = eval(axpy(p, 0.5 * h, k2));
    const Vec k4 = eval(axpy(p, h, k3));
    for (int c = 0; c < 3; ++c)
    {
      p[c] += h / 6.0 * (k1[c] + 2.0 * k2[c] + 2.0 * k3[c] + k4[c]);
    }
  }
  return p;
}

Vec Eval(psl::FlowField f, const Vec& p, const psl::FlowParams& params = {})
{
  Vec v;
  psl::EvaluateFlow(f, p.data(), v.data(), params);
  return v;
}

} // namespace

TEST_CASE("Flow: exact flow maps agree with a fine RK4 integration", "[flow]")
{
  psl::FlowParams shifted;
  shifted.Center[0] = 0.25;
  shifted.Center[1] = -0.5;
  shifted.Center[2] = 0.125;
  shifted.Omega = -1.7;
  shifted.SaddleRate = 0.6;
  shifted.SinkRate = 0.45;

  const Vec seeds[] = { { 0.5, 0.25, -0.75 }, { -0.9, 0.8, 0.3 }, { 0.0, 0.0, 1.0 },
    { 1.0, -1.0, 0.0 } };
  for (psl::FlowField f :
    { psl::FlowField::RigidRotation, psl::FlowField::Saddle, psl::FlowField::SpiralSink })
  {
    for (const psl::FlowParams& params : { psl::FlowParams{}, shifted })
    {
      for (const Vec& p0 : seeds)
      {
        for (double t : { 0.5, 2.0, -1.5 })
        {
          Vec exact;
          REQUIRE(psl::ExactFlowMap(f, p0.data(), t, exact.data(), params));
          const Vec rk = IntegrateRK4(f, p0, t, 4000, params);
          INFO(psl::FlowFieldName(f)
               << " t " << t << " from " << p0[0] << " " << p0[1] << " " << p0[2]);
          for (int c = 0; c < 3; ++c)
          {
            CHECK(rk[c] == Approx(exact[c]).margin(1e-6));
          }
        }
      }
    }
  }
  // Time zero is the identity.
  Vec p;
  const Vec q{ 0.3, -0.2, 0.7 };
  REQUIRE(psl::ExactFlowMap(psl::FlowField::SpiralSink, q.data(), 0.0, p.data(), {}));
  CHECK(p[0] == Approx(q[0]));
  CHECK(p[1] == Approx(q[1]));
  CHECK(p[2] == Approx(q[2]));
}

TEST_CASE("Flow: fields without a closed-form flow map say so", "[flow]")
{
  const double p0[3] = { 0.5, 0.5, 0.5 };
  double p[3] = { 7.0, 7.0, 7.0 };
  CHECK_FALSE(psl::ExactFlowMap(psl::FlowField::Tornado, p0, 1.0, p, {}));
  CHECK_FALSE(psl::ExactFlowMap(psl::FlowField::ABC, p0, 1.0, p, {}));
  CHECK(p[0] == 7.0); // untouched
}

TEST_CASE("Flow: values at known points", "[flow]")
{
  using psl::FlowField;
  Vec v = Eval(FlowField::Saddle, { 1.0, 2.0, 3.0 });
  CHECK(v[0] == Approx(1.0));
  CHECK(v[1] == Approx(-2.0));
  CHECK(v[2] == Approx(0.0).margin(1e-15));

  v = Eval(FlowField::RigidRotation, { 1.0, 0.0, 0.5 });
  CHECK(v[0] == Approx(0.0).margin(1e-15));
  CHECK(v[1] == Approx(1.0));
  CHECK(v[2] == Approx(0.0).margin(1e-15));
  v = Eval(FlowField::RigidRotation, { 0.0, 2.0, -1.0 });
  CHECK(v[0] == Approx(-2.0));
  CHECK(v[1] == Approx(0.0).margin(1e-15));

  v = Eval(FlowField::SpiralSink, { 1.0, 0.0, 0.0 });
  CHECK(v[0] == Approx(-0.2));
  CHECK(v[1] == Approx(1.0));
  CHECK(v[2] == Approx(0.0).margin(1e-15));
  v = Eval(FlowField::SpiralSink, { 0.0, 1.0, 1.0 });
  CHECK(v[0] == Approx(-1.0));
  CHECK(v[1] == Approx(-0.2));
  CHECK(v[2] == Approx(-0.2));

  // The critical points sit at the centre.
  for (FlowField f : { FlowField::RigidRotation, FlowField::Saddle, FlowField::SpiralSink })
  {
    v = Eval(f, { 0.0, 0.0, 0.0 });
    CHECK(std::sqrt(Dot(v, v)) == Approx(0.0).margin(1e-15));
  }
  psl::FlowParams moved;
  moved.Center[0] = 0.5;
  moved.Center[1] = -0.25;
  v = Eval(FlowField::Saddle, { 0.5, -0.25, 0.9 }, moved);
  CHECK(std::sqrt(Dot(v, v)) == Approx(0.0).margin(1e-15));

  // ABC at the origin: (C, A, B).
  v = Eval(FlowField::ABC, { 0.0, 0.0, 0.0 });
  CHECK(v[0] == Approx(1.0));
  CHECK(v[1] == Approx(std::sqrt(3.0)));
  CHECK(v[2] == Approx(std::sqrt(2.0)));
}

TEST_CASE("Flow: ABC is a divergence-free Beltrami field (curl v = v)", "[flow]")
{
  const double h = 1e-5;
  const Vec pts[] = { { 0.3, 1.1, 4.2 }, { 5.0, 2.5, 0.7 }, { 3.14, 3.14, 3.14 } };
  for (const Vec& p : pts)
  {
    double J[3][3]; // J[i][j] = d v_i / d x_j
    for (int j = 0; j < 3; ++j)
    {
      Vec a = p, b = p;
      a[j] += h;
      b[j] -= h;
      const Vec va = Eval(psl::FlowField::ABC, a);
      const Vec vb = Eval(psl::FlowField::ABC, b);
      for (int i = 0; i < 3; ++i)
      {
        J[i][j] = (va[i] - vb[i]) / (2.0 * h);
      }
    }
    const Vec v = Eval(psl::FlowField::ABC, p);
    CHECK(J[0][0] + J[1][1] + J[2][2] == Approx(0.0).margin(1e-7));
    CHECK(J[2][1] - J[1][2] == Approx(v[0]).margin(1e-7));
    CHECK(J[0][2] - J[2][0] == Approx(v[1]).margin(1e-7));
    CHECK(J[1][0] - J[0][1] == Approx(v[2]).margin(1e-7));
  }
}

TEST_CASE("Flow: the tornado is finite everywhere on a grid", "[flow]")
{
  const int n = 48;
  for (double time : { 0.0, 10.0, 123.0 })
  {
    psl::FlowParams params;
    params.Time = time;
    std::size_t bad = 0;
    double maxMag = 0.0;
    // Sample the domain [0,1]^3 and a margin around it.
    for (int k = 0; k < n; ++k)
    {
      for (int j = 0; j < n; ++j)
      {
        for (int i = 0; i < n; ++i)
        {
          const Vec p{ -0.25 + 1.5 * i / (n - 1), -0.25 + 1.5 * j / (n - 1),
            -0.25 + 1.5 * k / (n - 1) };
          const Vec v = Eval(psl::FlowField::Tornado, p, params);
          if (!std::isfinite(v[0]) || !std::isfinite(v[1]) || !std::isfinite(v[2]))
          {
            ++bad;
          }
          if (p[0] >= 0 && p[0] <= 1 && p[1] >= 0 && p[1] <= 1 && p[2] >= 0 && p[2] <= 1)
          {
            maxMag = std::max(maxMag, std::sqrt(Dot(v, v)));
          }
        }
      }
    }
    INFO("time " << time);
    CHECK(bad == 0);
    CHECK(maxMag > 0.0);
    CHECK(maxMag < 100.0);
  }
  // Also at the funnel centre itself, where the distance to the axis is zero.
  const double z = 0.5;
  const Vec centre{ 0.5 + 0.1 * std::sin(10.0 * z), 0.5 + 0.1 * std::cos(3.0 * z), z };
  const Vec v = Eval(psl::FlowField::Tornado, centre);
  CHECK(std::isfinite(v[0]));
  CHECK(std::isfinite(v[1]));
  CHECK(std::isfinite(v[2]));
}

TEST_CASE("Flow: the tornado swirls about the moving funnel centre", "[flow]")
{
  // Close to the centre (xc, yc) of a slice, the tangential part k (dy, -dx) dominates the
  // radial 0.1 (dx, dy): the flow turns clockwise seen from +z.
  const double z = 0.3;
  const double xc = 0.5 + 0.1 * std::sin(10.0 * z);
  const double yc = 0.5 + 0.1 * std::cos(3.0 * z);
  const Vec p{ xc + 0.05, yc, z };
  const Vec v = Eval(psl::FlowField::Tornado, p);
  CHECK(v[1] < 0.0);
  CHECK(std::fabs(v[1]) > std::fabs(v[0]));
}

TEST_CASE("Flow: natural domains and the canonical cube map", "[flow]")
{
  using psl::FlowField;
  double lo[3], hi[3], q[3];
  const double cmin[3] = { -1.0, -1.0, -1.0 };
  const double cmax[3] = { 1.0, 1.0, 1.0 };
  const double cmid[3] = { 0.0, 0.0, 0.0 };

  psl::NaturalDomain(FlowField::Tornado, lo, hi);
  CHECK(lo[0] == 0.0);
  CHECK(hi[2] == 1.0);
  psl::MapFromCanonicalCube(FlowField::Tornado, cmid, q);
  CHECK(q[1] == Approx(0.5));

  psl::NaturalDomain(FlowField::ABC, lo, hi);
  CHECK(hi[1] == Approx(2.0 * Pi));
  psl::MapFromCanonicalCube(FlowField::ABC, cmin, q);
  CHECK(q[0] == Approx(0.0).margin(1e-15));
  psl::MapFromCanonicalCube(FlowField::ABC, cmax, q);
  CHECK(q[2] == Approx(2.0 * Pi));

  for (FlowField f : { FlowField::RigidRotation, FlowField::Saddle, FlowField::SpiralSink })
  {
    psl::NaturalDomain(f, lo, hi);
    CHECK(lo[0] == -1.0);
    CHECK(hi[0] == 1.0);
    const double c[3] = { 0.25, -0.5, 0.75 };
    psl::MapFromCanonicalCube(f, c, q);
    CHECK(q[0] == Approx(0.25));
    CHECK(q[1] == Approx(-0.5));
    CHECK(q[2] == Approx(0.75));
  }

  CHECK(psl::IsValidFlowField(0));
  CHECK(psl::IsValidFlowField(psl::FlowFieldCount - 1));
  CHECK_FALSE(psl::IsValidFlowField(psl::FlowFieldCount));
  CHECK_FALSE(psl::IsValidFlowField(-1));
  CHECK(std::string(psl::FlowFieldName(FlowField::SpiralSink)) == "SpiralSink");
}
