// SPDX-License-Identifier: BSD-3-Clause
// The projection stage on its own (no pass): a tilted plane under a perspective camera carries a
// vector field that is linear in world space (so the interpolation between vertices, and the
// trilinear sampling of a volume holding the same field, are exact). For every pixel centre the
// CPU casts the camera ray, intersects the plane and computes what the stage must write:
//  - coverage: the pixel is covered exactly when its centre is inside the plane (pixels within
//    1/1000 of the plane's edge, in its parameters, are left out);
//  - the window depth of the hit point (the stage's 32-bit float depth target);
//  - the image-space velocity: the derivative of the window coordinates along the vector's
//    tangential part, by central differences in double precision; unit length when normalised,
//    the full velocity otherwise.
// Checked: point vectors normalised and not normalised, the same field from a vector volume, and
// a stripe (rows 40..72 projected with 10-row zones) against the whole viewport. The colours that
// DrawColors() writes must equal the actor's own render in the window within 2/255. A reference
// rotated by 2 degrees must fail the direction bound (the check can fail).
// Bounds: depth within 1e-5; direction within 0.01 degrees on average and 0.1 at most (0.05 and
// 0.5 from the volume); unit length, or the velocity's length, within 1e-4 (relative).
#include "vtkActor.h"
#include "vtkCamera.h"
#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkLookupTable.h"
#include "vtkMatrix4x4.h"
#include "vtkNew.h"
#include "vtkOpenGLRenderWindow.h"
#include "vtkPSLProjectionStage.h"
#include "vtkPSLSurfaceGeometry.h"
#include "vtkPSLVectorMapper.h"
#include "vtkPlaneSource.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkPolyDataMapper.h"
#include "vtkProperty.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkSmartPointer.h"
#include "vtkUnsignedCharArray.h"

#include "psl_field.h"
#include "psl_mask.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <string>
#include <vector>

namespace {
const int W = 160, H = 128;
// the plane: origin and its two edge vectors
const double O[3] = { -1.0, -0.8, 0.0 }, A[3] = { 2.1, 0.25, 0.55 }, B[3] = { 0.15, 1.8, -0.35 };

double Dot(const double a[3], const double b[3])
{
  return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}

// the plane's parameters (s, t) of a point (p - O = s A + t B + r N)
void Params(const double p[3], double& s, double& t)
{
  const double d[3] = { p[0] - O[0], p[1] - O[1], p[2] - O[2] };
  const double aa = Dot(A, A), ab = Dot(A, B), bb = Dot(B, B), da = Dot(d, A), db = Dot(d, B);
  const double det = aa * bb - ab * ab;
  s = (da * bb - db * ab) / det;
  t = (db * aa - da * ab) / det;
}

void Normal(double n[3])
{
  n[0] = A[1] * B[2] - A[2] * B[1];
  n[1] = A[2] * B[0] - A[0] * B[2];
  n[2] = A[0] * B[1] - A[1] * B[0];
  const double l = std::sqrt(Dot(n, n));
  for (int c = 0; c < 3; ++c)
  {
    n[c] /= l;
  }
}

// The field, linear in world space: its tangential part (1 + 0.6 s) A + (0.4 + 0.5 t) B never
// vanishes on the plane, plus a normal part the stage must remove.
void Field(const double p[3], double v[3])
{
  double s = 0, t = 0, n[3];
  Params(p, s, t);
  Normal(n);
  for (int c = 0; c < 3; ++c)
  {
    v[c] = (1.0 + 0.6 * s) * A[c] + (0.4 + 0.5 * t) * B[c] + 0.8 * n[c];
  }
}

vtkNew<vtkFloatArray> FieldArray(vtkDataSet* ds)
{
  vtkNew<vtkFloatArray> v;
  v->SetName("V");
  v->SetNumberOfComponents(3);
  v->SetNumberOfTuples(ds->GetNumberOfPoints());
  for (vtkIdType i = 0; i < ds->GetNumberOfPoints(); ++i)
  {
    double p[3], f[3];
    ds->GetPoint(i, p);
    Field(p, f);
    v->SetTuple(i, f);
  }
  return v;
}

// What the stage must write at each pixel of the whole viewport.
struct Expected
{
  std::vector<int> Inside;     // 1 inside, 0 outside, -1 too close to the edge to say
  std::vector<double> Depth;   // window depth
  std::vector<double> Vectors; // 2 per pixel, not normalised
  std::vector<double> Mask[2]; // psl::MaskMagnitude: of the vector [0], on the surface [1]
  std::vector<double> S;       // the plane parameter s (the mask array "M")
};

void Window(const double P[16], const double p[3], double win[3])
{
  double c[4];
  for (int r = 0; r < 4; ++r)
  {
    c[r] = P[4 * r] * p[0] + P[4 * r + 1] * p[1] + P[4 * r + 2] * p[2] + P[4 * r + 3];
  }
  win[0] = 0.5 * (c[0] / c[3] + 1.0) * W;
  win[1] = 0.5 * (c[1] / c[3] + 1.0) * H;
  win[2] = 0.5 * (c[2] / c[3] + 1.0);
}

Expected Reference(vtkRenderer* ren)
{
  vtkCamera* cam = ren->GetActiveCamera();
  vtkNew<vtkMatrix4x4> P, inv;
  P->DeepCopy(cam->GetCompositeProjectionTransformMatrix(ren->GetTiledAspectRatio(), -1, 1));
  vtkMatrix4x4::Invert(P, inv);
  double n[3];
  Normal(n);
  Expected e;
  e.Inside.assign(W * H, 0);
  e.Depth.assign(W * H, 1.0);
  e.Vectors.assign(2 * W * H, 0.0);
  e.Mask[0].assign(W * H, 0.0);
  e.Mask[1].assign(W * H, 0.0);
  e.S.assign(W * H, 0.0);
  vtkMatrix4x4* view = cam->GetViewTransformMatrix();
  auto toView = [&](const double a[3], double out[3]) {
    for (int r = 0; r < 3; ++r)
    {
      out[r] = view->GetElement(r, 0) * a[0] + view->GetElement(r, 1) * a[1] +
               view->GetElement(r, 2) * a[2];
    }
  };
  for (int y = 0; y < H; ++y)
  {
    for (int x = 0; x < W; ++x)
    {
      double ends[2][3];
      for (int k = 0; k < 2; ++k)
      {
        double ndc[4] = { 2.0 * (x + 0.5) / W - 1.0, 2.0 * (y + 0.5) / H - 1.0, k ? 1.0 : -1.0,
          1.0 },
               w[4];
        inv->MultiplyPoint(ndc, w);
        for (int c = 0; c < 3; ++c)
        {
          ends[k][c] = w[c] / w[3];
        }
      }
      const double dir[3] = { ends[1][0] - ends[0][0], ends[1][1] - ends[0][1],
        ends[1][2] - ends[0][2] };
      const double toO[3] = { O[0] - ends[0][0], O[1] - ends[0][1], O[2] - ends[0][2] };
      const double u = Dot(n, toO) / Dot(n, dir);
      const double p[3] = { ends[0][0] + u * dir[0], ends[0][1] + u * dir[1],
        ends[0][2] + u * dir[2] };
      double s = 0, t = 0;
      Params(p, s, t);
      const double margin = 1e-3;
      const int i = y * W + x;
      const bool in = s > margin && s < 1 - margin && t > margin && t < 1 - margin;
      const bool out = s < -margin || s > 1 + margin || t < -margin || t > 1 + margin;
      e.Inside[i] = in ? 1 : (out ? 0 : -1);
      if (!in)
      {
        continue;
      }
      double v[3], win[3], a[3], b[3];
      Field(p, v);
      double vView[3], nView[3];
      toView(v, vView);
      toView(n, nView);
      e.Mask[0][i] = psl::MaskMagnitude(vView, nView, false);
      e.Mask[1][i] = psl::MaskMagnitude(vView, nView, true);
      e.S[i] = s;
      const double vn = Dot(v, n);
      const double h = 1e-5;
      for (int c = 0; c < 3; ++c)
      {
        const double vt = v[c] - vn * n[c];
        a[c] = p[c] + h * vt;
        b[c] = p[c] - h * vt;
      }
      Window(&P->Element[0][0], p, win);
      e.Depth[i] = win[2];
      double wa[3], wb[3];
      Window(&P->Element[0][0], a, wa);
      Window(&P->Element[0][0], b, wb);
      e.Vectors[2 * i] = (wa[0] - wb[0]) / (2 * h);
      e.Vectors[2 * i + 1] = (wa[1] - wb[1]) / (2 * h);
    }
  }
  return e;
}

// The projection of rows [pb, pe) read back.
struct Projected
{
  std::vector<float> Vectors, Depth;
  psl::ProjectedField Field;
  bool Ok = false;
  // the one draw: whether it read VTK's interpolated position and normal (vtkPSLVectorMapper)
  bool SharedPosition = false, SharedNormal = false;
};

using DrawPath = vtkPSLProjectionStage::Request::DrawPath;

Projected Project(vtkOpenGLRenderWindow* ctx, vtkRenderer* ren, vtkActor* actor,
  vtkImageData* volume, bool normalize, int pb, int pe, DrawPath path = DrawPath::Auto,
  int maskOnSurface = 1, double maskThreshold = 0.0, const char* maskArray = nullptr,
  bool oneDraw = false)
{
  Projected out;
  vtkNew<vtkPSLSurfaceGeometry> geometry;
  vtkNew<vtkPSLProjectionStage> stage;
  const int fh = pe - pb;
  std::string why, error;
  if (!stage->Allocate(ctx, W, fh, H) ||
      geometry->Classify(actor, volume != nullptr, "V", why) != vtkPSLSurfaceGeometry::Verdict::Lic)
  {
    std::cout << "could not set the stage up: " << why << "\n";
    return out;
  }
  std::vector<vtkActor*> actors{ actor };
  vtkPSLProjectionStage::Request r;
  r.Renderer = ren;
  r.Actors = &actors;
  r.Geometry = geometry;
  r.VectorArray = "V";
  r.VolumeMode = volume != nullptr;
  if (volume)
  {
    geometry->UploadVolumes({ volume }, "V", ctx);
    r.Volumes = 1;
  }
  r.Normalize = normalize;
  r.MaxMagnitude = 1e6;
  r.Width = W;
  r.Height = H;
  r.RowBegin = pb;
  r.RowEnd = pe;
  r.Path = path;
  r.MaskOnSurface = maskOnSurface != 0;
  r.MaskThreshold = maskThreshold;
  r.MaskByArray = maskArray != nullptr;
  geometry->SetMaskArray(maskArray ? maskArray : "");
  std::size_t triangles = 0;
  int props = 0;
  if (oneDraw)
  {
    // the colours in the vectors' draw, where the actor allows it
    const std::string whyNot = vtkPSLProjectionStage::WhyNotOneDraw(r);
    if (!whyNot.empty())
    {
      std::cout << "no one draw: " << whyNot << "\n";
      return out;
    }
    r.OneDraw = true;
  }
  else
  {
    stage->DrawColors(r); // (first: the projection writes the mask flag into the colours' alpha)
  }
  if (!stage->Project(r, triangles, props, error) || props != 1)
  {
    std::cout << "projection failed: " << error << "\n";
    return out;
  }
  vtkNew<vtkFloatArray> v, d;
  stage->ReadVectors(W, fh, v);
  stage->ReadDepth(W, fh, d);
  stage->ReadField(out.Field, W, fh);
  out.Vectors.assign(v->GetPointer(0), v->GetPointer(0) + v->GetNumberOfValues());
  out.Depth.assign(d->GetPointer(0), d->GetPointer(0) + d->GetNumberOfValues());
  out.Ok = out.Vectors.size() == 2u * W * fh && out.Depth.size() == 1u * W * fh;
  if (oneDraw)
  {
    vtkPSLSurfaceGeometry::Surface& g = geometry->Build(actor, r.VolumeMode, r.VectorArray);
    auto* m = g.ColorVectorActor ? vtkPSLVectorMapper::SafeDownCast(g.ColorVectorActor->GetMapper())
                                 : nullptr;
    out.SharedPosition = m && m->GetSharedPosition();
    out.SharedNormal = m && m->GetSharedNormal();
  }
  stage->ReleaseGraphicsResources(ctx, false);
  geometry->ReleaseGraphicsResources(ctx, false);
  return out;
}

// Compare rows [pb, pe) of a projection with the reference (rotated by `rotate` degrees).
struct Stats
{
  int Covered = 0, CoverageErrors = 0;
  double MaxDepth = 0, MeanAngle = 0, MaxAngle = 0, MaxRelMagnitude = 0;
};

Stats Compare(const Projected& g, const Expected& e, int pb, int pe, bool normalize, double rotate)
{
  Stats st;
  const double cr = std::cos(rotate * M_PI / 180), sr = std::sin(rotate * M_PI / 180);
  for (int y = pb; y < pe; ++y)
  {
    for (int x = 0; x < W; ++x)
    {
      const int i = y * W + x, k = (y - pb) * W + x;
      const bool covered = g.Depth[k] < 1.0f;
      if (e.Inside[i] < 0)
      {
        continue;
      }
      if (covered != (e.Inside[i] == 1))
      {
        ++st.CoverageErrors;
        continue;
      }
      if (!covered)
      {
        continue;
      }
      ++st.Covered;
      st.MaxDepth = std::max(st.MaxDepth, std::fabs(g.Depth[k] - e.Depth[i]));
      const double ex = cr * e.Vectors[2 * i] - sr * e.Vectors[2 * i + 1];
      const double ey = sr * e.Vectors[2 * i] + cr * e.Vectors[2 * i + 1];
      const double gx = g.Vectors[2 * k], gy = g.Vectors[2 * k + 1];
      const double el = std::hypot(ex, ey), gl = std::hypot(gx, gy);
      const double cosA = std::max(-1.0, std::min(1.0, (ex * gx + ey * gy) / (el * gl)));
      const double angle = gl > 0 ? std::acos(cosA) * 180 / M_PI : 180.0;
      st.MeanAngle += angle;
      st.MaxAngle = std::max(st.MaxAngle, angle);
      const double rel = normalize ? std::fabs(gl - 1.0) : std::fabs(gl - el) / el;
      st.MaxRelMagnitude = std::max(st.MaxRelMagnitude, rel);
    }
  }
  st.MeanAngle /= std::max(1, st.Covered);
  return st;
}

int Check(const char* name, const Stats& st, double meanAngle, double maxAngle, double maxRel)
{
  const bool ok = st.Covered > 4000 && st.CoverageErrors == 0 && st.MaxDepth <= 1e-5 &&
                  st.MeanAngle <= meanAngle && st.MaxAngle <= maxAngle &&
                  st.MaxRelMagnitude <= maxRel;
  std::printf("projection stage, %s: %d covered px, %d coverage errors, max depth error %.2g, "
              "direction error mean %.4f max %.4f deg, max magnitude error %.2g  %s\n",
    name, st.Covered, st.CoverageErrors, st.MaxDepth, st.MeanAngle, st.MaxAngle, st.MaxRelMagnitude,
    ok ? "PASS" : "FAIL");
  return ok ? 0 : 1;
}

// DrawColors() against the actor's own render in the window: covered pixels within 2/255.
int CheckColors(const Projected& g, vtkUnsignedCharArray* rgba)
{
  int covered = 0, within = 0;
  for (int i = 0; i < W * H; ++i)
  {
    if (g.Depth[i] >= 1.0f)
    {
      continue;
    }
    ++covered;
    int d = 0;
    for (int c = 0; c < 3; ++c)
    {
      d = std::max(d, std::abs(int(g.Field.Colors[4 * i + c]) - int(rgba->GetValue(4 * i + c))));
    }
    within += d <= 2 ? 1 : 0;
    if (d > 2 && std::getenv("PSL_DEBUG"))
    {
      std::printf("  px %d,%d: diff %d, depth %g, field %d %d %d vs window %d %d %d\n", i % W,
        i / W, d, g.Depth[i], g.Field.Colors[4 * i], g.Field.Colors[4 * i + 1],
        g.Field.Colors[4 * i + 2], rgba->GetValue(4 * i), rgba->GetValue(4 * i + 1),
        rgba->GetValue(4 * i + 2));
    }
  }
  const bool ok = covered > 4000 && within == covered;
  std::printf("projection stage, colours by the mapper vs the actor's own render: %d of %d covered "
              "px within 2/255  %s\n",
    within, covered, ok ? "PASS" : "FAIL");
  return ok ? 0 : 1;
}
}

// The mask flag (the colours' alpha) against psl::MaskMagnitude and masking by a point array;
// the number of failed checks.
int CheckMasks(vtkOpenGLRenderWindow* ctx, vtkRenderer* ren, vtkActor* actor, const Expected& e)
{
  int failures = 0;
  // the mask flag (the colours' alpha) against psl::MaskMagnitude: a threshold at the median of
  // the covered pixels' magnitudes masks about half of them, both ways of measuring, both paths
  for (int onSurface : { 1, 0 })
  {
    std::vector<double> m;
    for (int i = 0; i < W * H; ++i)
    {
      if (e.Inside[i] == 1)
      {
        m.push_back(e.Mask[onSurface][i]);
      }
    }
    std::nth_element(m.begin(), m.begin() + m.size() / 2, m.end());
    const double threshold = m[m.size() / 2];
    for (DrawPath path : { DrawPath::Mapper, DrawPath::Own })
    {
      const Projected pm =
        Project(ctx, ren, actor, nullptr, true, 0, H, path, onSurface, threshold);
      int checked = 0, masked = 0, wrong = 0;
      for (int i = 0; i < W * H && pm.Ok; ++i)
      {
        const double mi = e.Mask[onSurface][i];
        if (e.Inside[i] != 1 || std::abs(mi - threshold) <= 1e-3 * threshold)
        {
          continue; // (a magnitude at the threshold may go either way in float)
        }
        const bool flagged = pm.Field.Colors[4 * i + 3] < 128;
        masked += flagged ? 1 : 0;
        wrong += flagged != psl::Masked(mi, threshold) ? 1 : 0;
        ++checked;
      }
      const bool ok =
        pm.Ok && checked > 5000 && wrong == 0 && masked > checked / 3 && masked < 2 * checked / 3;
      std::printf("projection stage, mask flag (MaskOnSurface %d, threshold %.4g, %s): %d of %d "
                  "covered pixels masked, %d wrong  %s\n",
        onSurface, threshold, path == DrawPath::Own ? "own buffers" : "mapper", masked, checked,
        wrong, ok ? "PASS" : "FAIL");
      failures += ok ? 0 : 1;
    }
  }
  // masking by array: the plane parameter s as the point array "M" (linear, so interpolated
  // exactly), threshold 0.4: masked where s <= 0.4; a missing array masks by the vectors instead
  {
    const Projected pa =
      Project(ctx, ren, actor, nullptr, true, 0, H, DrawPath::Mapper, 1, 0.4, "M");
    const Projected none =
      Project(ctx, ren, actor, nullptr, true, 0, H, DrawPath::Mapper, 1, 0.4, "NoSuchArray");
    int checked = 0, masked = 0, wrong = 0, maskedWithout = 0;
    for (int i = 0; i < W * H && pa.Ok && none.Ok; ++i)
    {
      if (e.Inside[i] != 1 || std::abs(e.S[i] - 0.4) <= 2e-3)
      {
        continue;
      }
      const bool flagged = pa.Field.Colors[4 * i + 3] < 128;
      masked += flagged ? 1 : 0;
      wrong += flagged != psl::Masked(e.S[i], 0.4) ? 1 : 0;
      maskedWithout += none.Field.Colors[4 * i + 3] < 128 ? 1 : 0;
      ++checked;
    }
    const bool ok = checked > 5000 && wrong == 0 && masked > checked / 5 &&
                    masked < 3 * checked / 5 && maskedWithout == 0;
    std::printf(
      "projection stage, masking by the point array s <= 0.4: %d of %d covered pixels "
      "masked, %d wrong; a missing array: %d masked (by the vectors, all above 0.4)  %s\n",
      masked, checked, wrong, maskedWithout, ok ? "PASS" : "FAIL");
    failures += ok ? 0 : 1;
  }
  return failures;
}

// The colours and vectors in one draw (Request::OneDraw) against the reference, the actor's own
// render and the two-draw path's mask flags, with the property's colour and with scalars mapped
// through a lookup table; an actor with edges is refused. The number of failed checks.
int CheckOneDraw(vtkRenderWindow* win, vtkRenderer* ren, vtkActor* actor, vtkImageData* volume,
  const Expected& e, const Projected& twoDraws)
{
  auto* ctx = vtkOpenGLRenderWindow::SafeDownCast(win);
  int failures = 0;
  auto rendered = [&]() {
    win->Render();
    vtkSmartPointer<vtkUnsignedCharArray> rgba = vtkSmartPointer<vtkUnsignedCharArray>::New();
    win->GetRGBACharPixelData(0, 0, W - 1, H - 1, 0, rgba);
    ctx->MakeCurrent();
    return rgba;
  };
  const Projected one =
    Project(ctx, ren, actor, nullptr, true, 0, H, DrawPath::Auto, 1, 0.0, nullptr, true);
  if (!one.Ok)
  {
    return 1;
  }
  failures += Check("point vectors, one draw", Compare(one, e, 0, H, true, 0), 0.01, 0.1, 1e-4);
  // (the plane's point normals are the mapper's too: both of VTK's interpolants are read)
  const bool shared = one.SharedPosition && one.SharedNormal;
  std::printf("projection stage, one draw: VTK's interpolated position %s, normal %s  %s\n",
    one.SharedPosition ? "read" : "not read", one.SharedNormal ? "read" : "not read",
    shared ? "PASS" : "FAIL");
  failures += shared ? 0 : 1;
  failures += CheckColors(one, rendered());
  int maskDiffers = 0;
  for (std::size_t i = 3; i < one.Field.Colors.size(); i += 4)
  {
    maskDiffers += (one.Field.Colors[i] >= 128) != (twoDraws.Field.Colors[i] >= 128) ? 1 : 0;
  }
  std::printf("projection stage, one draw: mask flags differing from two draws: %d  %s\n",
    maskDiffers, maskDiffers == 0 ? "PASS" : "FAIL");
  failures += maskDiffers == 0 ? 0 : 1;
  const Projected vol =
    Project(ctx, ren, actor, volume, true, 0, H, DrawPath::Auto, 1, 0.0, nullptr, true);
  failures +=
    vol.Ok ? Check("vector volume, one draw", Compare(vol, e, 0, H, true, 0), 0.05, 0.5, 1e-4) : 1;
  const Projected stripe =
    Project(ctx, ren, actor, nullptr, true, 30, 82, DrawPath::Auto, 1, 0.0, nullptr, true);
  failures += stripe.Ok ? Check("stripe rows 30..82, one draw", Compare(stripe, e, 30, 82, true, 0),
                            0.01, 0.1, 1e-4)
                        : 1;
  // coloured by the point array "M" through a lookup table, interpolated before mapping
  auto* mapper = vtkPolyDataMapper::SafeDownCast(actor->GetMapper());
  vtkNew<vtkLookupTable> lut;
  lut->SetHueRange(0.66, 0.0);
  lut->Build();
  mapper->SetLookupTable(lut);
  mapper->ScalarVisibilityOn();
  mapper->SetScalarModeToUsePointFieldData();
  mapper->SelectColorArray("M");
  mapper->SetScalarRange(0.0, 1.0);
  mapper->InterpolateScalarsBeforeMappingOn();
  const vtkSmartPointer<vtkUnsignedCharArray> scalarsRendered = rendered();
  const Projected mapped =
    Project(ctx, ren, actor, nullptr, true, 0, H, DrawPath::Auto, 1, 0.0, nullptr, true);
  failures += mapped.Ok ? CheckColors(mapped, scalarsRendered) : 1;
  mapper->ScalarVisibilityOff();
  // an actor the one draw cannot reproduce
  actor->GetProperty()->EdgeVisibilityOn();
  const Projected refused =
    Project(ctx, ren, actor, nullptr, true, 0, H, DrawPath::Auto, 1, 0.0, nullptr, true);
  actor->GetProperty()->EdgeVisibilityOff();
  std::printf("projection stage, one draw refused for an actor with edges  %s\n",
    refused.Ok ? "FAIL" : "PASS");
  failures += refused.Ok ? 1 : 0;
  return failures;
}

// The test plane with its vector field "V" and the mask array "M" (the plane parameter s of each
// point).
vtkSmartPointer<vtkPolyData> TestPlane()
{
  vtkNew<vtkPlaneSource> plane;
  plane->SetOrigin(O[0], O[1], O[2]);
  plane->SetPoint1(O[0] + A[0], O[1] + A[1], O[2] + A[2]);
  plane->SetPoint2(O[0] + B[0], O[1] + B[1], O[2] + B[2]);
  plane->SetResolution(12, 9);
  plane->Update();
  vtkSmartPointer<vtkPolyData> pd = plane->GetOutput();
  pd->GetPointData()->AddArray(FieldArray(pd));
  vtkNew<vtkFloatArray> m;
  m->SetName("M");
  m->SetNumberOfTuples(pd->GetNumberOfPoints());
  for (vtkIdType i = 0; i < pd->GetNumberOfPoints(); ++i)
  {
    double p[3], s = 0, t = 0;
    pd->GetPoint(i, p);
    Params(p, s, t);
    m->SetValue(i, static_cast<float>(s));
  }
  pd->GetPointData()->AddArray(m);
  return pd;
}

int main()
{
  vtkSmartPointer<vtkPolyData> pd = TestPlane();
  vtkNew<vtkPolyDataMapper> mapper;
  mapper->SetInputData(pd);
  mapper->ScalarVisibilityOff();
  vtkNew<vtkActor> actor;
  actor->SetMapper(mapper);
  actor->GetProperty()->SetColor(0.9, 0.6, 0.3);
  // the same field in a volume around the plane
  vtkNew<vtkImageData> volume;
  volume->SetOrigin(-1.5, -1.2, -0.8);
  volume->SetSpacing(0.25, 0.25, 0.25);
  volume->SetDimensions(15, 14, 10);
  volume->GetPointData()->AddArray(FieldArray(volume));

  vtkNew<vtkRenderWindow> win;
  vtkNew<vtkRenderer> ren;
  win->AddRenderer(ren);
  win->SetSize(W, H);
  win->SetMultiSamples(0); // no blended edges in the window's own render
  ren->AddActor(actor);
  vtkCamera* cam = ren->GetActiveCamera();
  cam->SetPosition(0.6, -0.5, 3.6);
  cam->SetFocalPoint(0.05, 0.1, 0.0);
  cam->SetViewUp(0.1, 1.0, 0.0);
  cam->SetViewAngle(40);
  ren->ResetCameraClippingRange();
  win->Render(); // the actor's own render (and the renderer's light)
  vtkNew<vtkUnsignedCharArray> rendered;
  win->GetRGBACharPixelData(0, 0, W - 1, H - 1, 0, rendered);
  auto* ctx = vtkOpenGLRenderWindow::SafeDownCast(win);
  if (!ctx)
  {
    std::cout << "no OpenGL render window\n";
    return 1;
  }
  ctx->MakeCurrent();
  const Expected e = Reference(ren);
  int failures = 0;

  const Projected whole = Project(ctx, ren, actor, nullptr, true, 0, H);
  if (!whole.Ok)
  {
    return 1;
  }
  failures += Check("point vectors, normalised", Compare(whole, e, 0, H, true, 0), 0.01, 0.1, 1e-4);
  failures += CheckColors(whole, rendered);
  // (the own buffers' pass must keep the colours too)
  failures += CheckColors(Project(ctx, ren, actor, nullptr, true, 0, H, DrawPath::Own), rendered);
  const Stats rotated = Compare(whole, e, 0, H, true, 2.0);
  const bool fails = rotated.MeanAngle > 0.5;
  std::printf("projection stage, a reference rotated by 2 degrees: direction error mean %.3f deg "
              "(must exceed the bound)  %s\n",
    rotated.MeanAngle, fails ? "PASS" : "FAIL");
  failures += fails ? 0 : 1;

  const Projected raw = Project(ctx, ren, actor, nullptr, false, 0, H);
  failures += raw.Ok ? Check("point vectors, not normalised", Compare(raw, e, 0, H, false, 0), 0.01,
                         0.1, 1e-4)
                     : 1;
  const Projected vol = Project(ctx, ren, actor, volume, true, 0, H);
  failures +=
    vol.Ok ? Check("vector volume, normalised", Compare(vol, e, 0, H, true, 0), 0.05, 0.5, 1e-4)
           : 1;
  failures += CheckMasks(ctx, ren, actor, e);
  // the stage's own buffers and shader (the default for bricks only), against the same reference
  const Projected ownPoints = Project(ctx, ren, actor, nullptr, true, 0, H, DrawPath::Own);
  failures += ownPoints.Ok ? Check("point vectors, the stage's own buffers",
                               Compare(ownPoints, e, 0, H, true, 0), 0.01, 0.1, 1e-4)
                           : 1;
  const Projected ownVol = Project(ctx, ren, actor, volume, true, 0, H, DrawPath::Own);
  failures += ownVol.Ok ? Check("vector volume, the stage's own buffers",
                            Compare(ownVol, e, 0, H, true, 0), 0.05, 0.5, 1e-4)
                        : 1;
  failures += CheckOneDraw(win, ren, actor, volume, e, whole);
  const int pb = 30, pe = 82;
  const Projected stripe = Project(ctx, ren, actor, nullptr, true, pb, pe);
  failures += stripe.Ok ? Check("stripe rows 30..82 (40..72 and 10-row zones)",
                            Compare(stripe, e, pb, pe, true, 0), 0.01, 0.1, 1e-4)
                        : 1;
  return failures == 0 ? 0 : 1;
}
