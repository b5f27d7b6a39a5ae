// SPDX-License-Identifier: BSD-3-Clause
#include "vtkPSLSurfaceGeometry.h"

#include "vtkActor.h"
#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkDataArray.h"
#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkMatrix4x4.h"
#include "vtkObjectFactory.h"
#include "vtkOpenGLBufferObject.h"
#include "vtkOpenGLRenderWindow.h"
#include "vtkPSLSurfaceInput.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkPolyDataMapper.h"
#include "vtkProperty.h"
#include "vtkScalarsToColors.h"
#include "vtkTextureObject.h"
#include "vtk_glew.h"

#include "psl_bricks.h"

#include <algorithm>
#include <cmath>

namespace {
// Fan-triangulate polygons and unroll strips.
void Triangulate(vtkPolyData* pd, std::vector<unsigned int>& tris)
{
  vtkIdType npts;
  const vtkIdType* ids;
  vtkCellArray* polys = pd->GetPolys();
  for (polys->InitTraversal(); polys->GetNextCell(npts, ids);)
  {
    for (vtkIdType k = 1; k + 1 < npts; ++k)
    {
      tris.push_back(static_cast<unsigned int>(ids[0]));
      tris.push_back(static_cast<unsigned int>(ids[k]));
      tris.push_back(static_cast<unsigned int>(ids[k + 1]));
    }
  }
  vtkCellArray* strips = pd->GetStrips();
  for (strips->InitTraversal(); strips->GetNextCell(npts, ids);)
  {
    for (vtkIdType k = 0; k + 2 < npts; ++k)
    {
      const bool even = (k % 2) == 0;
      tris.push_back(static_cast<unsigned int>(ids[k]));
      tris.push_back(static_cast<unsigned int>(ids[even ? k + 1 : k + 2]));
      tris.push_back(static_cast<unsigned int>(ids[even ? k + 2 : k + 1]));
    }
  }
}

// Area-weighted vertex normals (used when the surface has none or they are not finite).
void ComputeNormals(
  const std::vector<float>& p, const std::vector<unsigned int>& tris, std::vector<float>& n)
{
  n.assign(p.size(), 0.0f);
  for (std::size_t t = 0; t + 2 < tris.size(); t += 3)
  {
    const float* a = &p[3 * tris[t]];
    const float* b = &p[3 * tris[t + 1]];
    const float* c = &p[3 * tris[t + 2]];
    const float e1[3] = { b[0] - a[0], b[1] - a[1], b[2] - a[2] };
    const float e2[3] = { c[0] - a[0], c[1] - a[1], c[2] - a[2] };
    const float f[3] = { e1[1] * e2[2] - e1[2] * e2[1], e1[2] * e2[0] - e1[0] * e2[2],
      e1[0] * e2[1] - e1[1] * e2[0] };
    if (!(std::isfinite(f[0]) && std::isfinite(f[1]) && std::isfinite(f[2])))
    {
      continue;
    }
    for (int v = 0; v < 3; ++v)
    {
      for (int d = 0; d < 3; ++d)
      {
        n[3 * tris[t + v] + d] += f[d];
      }
    }
  }
  for (std::size_t i = 0; i + 2 < n.size(); i += 3)
  {
    const float l = std::sqrt(n[i] * n[i] + n[i + 1] * n[i + 1] + n[i + 2] * n[i + 2]);
    if (l > 0 && std::isfinite(l))
    {
      n[i] /= l;
      n[i + 1] /= l;
      n[i + 2] /= l;
    }
    else
    {
      n[i] = 0;
      n[i + 1] = 0;
      n[i + 2] = 1;
    }
  }
}

// The triangles with their normals and vectors as a polydata (for a mapper).
vtkSmartPointer<vtkPolyData> VectorPolyData(const std::vector<float>& pts,
  const std::vector<unsigned int>& tris, const std::vector<float>& nrm,
  const std::vector<float>& vec)
{
  auto out = vtkSmartPointer<vtkPolyData>::New();
  vtkNew<vtkPoints> points;
  points->SetDataTypeToFloat();
  points->SetNumberOfPoints(static_cast<vtkIdType>(pts.size() / 3));
  std::copy(pts.begin(), pts.end(), static_cast<float*>(points->GetVoidPointer(0)));
  out->SetPoints(points);
  vtkNew<vtkCellArray> cells;
  cells->AllocateExact(
    static_cast<vtkIdType>(tris.size() / 3), static_cast<vtkIdType>(tris.size()));
  for (std::size_t t = 0; t + 2 < tris.size(); t += 3)
  {
    const vtkIdType ids[3] = { tris[t], tris[t + 1], tris[t + 2] };
    cells->InsertNextCell(3, ids);
  }
  out->SetPolys(cells);
  for (auto& a : { std::make_pair("pslNormals", &nrm), std::make_pair("pslVectors", &vec) })
  {
    vtkNew<vtkFloatArray> array;
    array->SetName(a.first);
    array->SetNumberOfComponents(3);
    array->SetNumberOfTuples(static_cast<vtkIdType>(a.second->size() / 3));
    std::copy(a.second->begin(), a.second->end(), array->GetPointer(0));
    out->GetPointData()->AddArray(array);
  }
  out->GetPointData()->SetActiveNormals("pslNormals");
  return out;
}

// The points, and the finite point normals of the input or computed ones; true: the input's.
bool HostArrays(vtkPolyData* pd, std::vector<float>& pts, std::vector<unsigned int>& tris,
  std::vector<float>& nrm)
{
  const vtkIdType np = pd->GetNumberOfPoints();
  pts.resize(3 * np);
  for (vtkIdType i = 0; i < np; ++i)
  {
    double p[3];
    pd->GetPoint(i, p);
    for (int c = 0; c < 3; ++c)
    {
      pts[3 * i + c] = static_cast<float>(p[c]);
    }
  }
  Triangulate(pd, tris);
  vtkDataArray* normals = pd->GetPointData()->GetNormals();
  bool normalsOk =
    normals && normals->GetNumberOfComponents() == 3 && normals->GetNumberOfTuples() == np;
  if (normalsOk)
  {
    nrm.resize(3 * np);
    for (vtkIdType i = 0; i < np && normalsOk; ++i)
    {
      for (int c = 0; c < 3; ++c)
      {
        nrm[3 * i + c] = static_cast<float>(normals->GetComponent(i, c));
        normalsOk = normalsOk && std::isfinite(nrm[3 * i + c]);
      }
    }
  }
  if (!normalsOk)
  {
    ComputeNormals(pts, tris, nrm);
  }
  return normalsOk;
}

vtkDataArray* PointVectors(vtkPolyData* pd, const std::string& name)
{
  return name.empty() ? pd->GetPointData()->GetVectors()
                      : pd->GetPointData()->GetArray(name.c_str());
}
}

vtkStandardNewMacro(vtkPSLSurfaceGeometry);

//------------------------------------------------------------------------------
vtkPSLSurfaceGeometry::Surface::Surface()
{
  this->Points->SetType(vtkOpenGLBufferObject::ArrayBuffer);
  this->Normals->SetType(vtkOpenGLBufferObject::ArrayBuffer);
  this->Vectors->SetType(vtkOpenGLBufferObject::ArrayBuffer);
  this->Indices->SetType(vtkOpenGLBufferObject::ElementArrayBuffer);
}
vtkPSLSurfaceGeometry::Surface::~Surface() = default;
vtkPSLSurfaceGeometry::Volume::Volume() = default;
vtkPSLSurfaceGeometry::Volume::~Volume() = default;

//------------------------------------------------------------------------------
void vtkPSLSurfaceGeometry::Surface::ComputeChunks(
  const std::vector<float>& pts, const std::vector<unsigned int>& tris)
{
  this->ChunkBounds.clear();
  const std::size_t nt = tris.size() / 3;
  for (std::size_t t0 = 0; t0 < nt; t0 += ChunkTriangles)
  {
    std::array<double, 6> b = { 1e300, -1e300, 1e300, -1e300, 1e300, -1e300 };
    const std::size_t t1 = std::min(nt, t0 + ChunkTriangles);
    for (std::size_t i = 3 * t0; i < 3 * t1; ++i)
    {
      for (int c = 0; c < 3; ++c)
      {
        const double v = pts[3 * tris[i] + c];
        b[2 * c] = std::min(b[2 * c], v);
        b[2 * c + 1] = std::max(b[2 * c + 1], v);
      }
    }
    this->ChunkBounds.push_back(b);
  }
}

//------------------------------------------------------------------------------
bool vtkPSLSurfaceGeometry::Surface::ChunkWorldBox(
  std::size_t k, const double m[16], const double b[6], double out[6]) const
{
  const std::array<double, 6>& c = this->ChunkBounds[k];
  double lo[3] = { 1e300, 1e300, 1e300 }, hi[3] = { -1e300, -1e300, -1e300 };
  for (int corner = 0; corner < 8; ++corner)
  {
    const double p[3] = { c[corner & 1], c[2 + ((corner >> 1) & 1)], c[4 + ((corner >> 2) & 1)] };
    for (int r = 0; r < 3; ++r)
    {
      const double v = m[4 * r] * p[0] + m[4 * r + 1] * p[1] + m[4 * r + 2] * p[2] + m[4 * r + 3];
      lo[r] = std::min(lo[r], v);
      hi[r] = std::max(hi[r], v);
    }
  }
  for (int r = 0; r < 3; ++r)
  {
    out[2 * r] = std::max(lo[r], b[2 * r]);
    out[2 * r + 1] = std::min(hi[r], b[2 * r + 1]);
    if (out[2 * r] > out[2 * r + 1] + 1e-6)
    {
      return false;
    }
  }
  return true;
}

//------------------------------------------------------------------------------
bool vtkPSLSurfaceGeometry::Surface::ChunkInBox(
  std::size_t k, const double m[16], const double b[6]) const
{
  double clipped[6];
  return this->ChunkWorldBox(k, m, b, clipped);
}

//------------------------------------------------------------------------------
bool vtkPSLSurfaceGeometry::Surface::ChunkVisible(std::size_t k, const double m[16]) const
{
  const std::array<double, 6>& b = this->ChunkBounds[k];
  double lo[2] = { 1e300, 1e300 }, hi[2] = { -1e300, -1e300 };
  for (int corner = 0; corner < 8; ++corner)
  {
    const double p[3] = { b[corner & 1], b[2 + ((corner >> 1) & 1)], b[4 + ((corner >> 2) & 1)] };
    double clip[4];
    for (int r = 0; r < 4; ++r)
    {
      clip[r] = m[4 * r] * p[0] + m[4 * r + 1] * p[1] + m[4 * r + 2] * p[2] + m[4 * r + 3];
    }
    if (!(clip[3] > 1e-12))
    {
      return true; // crosses the eye plane: keep it
    }
    for (int c = 0; c < 2; ++c)
    {
      lo[c] = std::min(lo[c], clip[c] / clip[3]);
      hi[c] = std::max(hi[c], clip[c] / clip[3]);
    }
  }
  const double slack = 1e-3;
  return hi[0] >= -1 - slack && lo[0] <= 1 + slack && hi[1] >= -1 - slack && lo[1] <= 1 + slack;
}

//------------------------------------------------------------------------------
void vtkPSLSurfaceGeometry::Surface::Release()
{
  this->Points->ReleaseGraphicsResources();
  this->Normals->ReleaseGraphicsResources();
  this->Vectors->ReleaseGraphicsResources();
  this->Indices->ReleaseGraphicsResources();
  this->IndexCount = 0;
  this->BuildTime = 0;
}

//------------------------------------------------------------------------------
vtkPSLSurfaceGeometry::vtkPSLSurfaceGeometry() = default;
vtkPSLSurfaceGeometry::~vtkPSLSurfaceGeometry() = default;

//------------------------------------------------------------------------------
vtkPSLSurfaceGeometry::Verdict vtkPSLSurfaceGeometry::Classify(
  vtkActor* actor, bool volumeMode, const std::string& vectorArray, std::string& why)
{
  why.clear();
  auto* mapper = vtkPolyDataMapper::SafeDownCast(actor->GetMapper());
  if (!mapper)
  {
    why = "its mapper is not a vtkPolyDataMapper";
    return Verdict::Unusable;
  }
  mapper->Update();
  vtkPolyData* pd = this->Input->SurfaceOf(actor);
  if (!pd)
  {
    why = "its mapper has no vtkPolyData (or composite of vtkPolyData) input";
    return Verdict::Unusable;
  }
  if (pd->GetNumberOfPoints() == 0)
  {
    why = "its surface is empty on this rank";
    return Verdict::Empty;
  }
  if (pd->GetNumberOfPolys() == 0 && pd->GetNumberOfStrips() == 0)
  {
    // LIC applies to polygons and strips only: lines and vertices are drawn by the delegate, as
    // the Surface representation draws them (not worth a warning)
    why = "it has no polygons (" + std::to_string(pd->GetNumberOfLines()) + " lines, " +
          std::to_string(pd->GetNumberOfVerts()) + " vertex cells)";
    return Verdict::NoPolygons;
  }
  if (volumeMode)
  {
    return Verdict::Lic;
  }
  vtkDataArray* vec = PointVectors(pd, vectorArray);
  if (!vec)
  {
    why = vectorArray.empty() ? std::string("it has no active point vectors")
                              : "it has no point array '" + vectorArray + "'";
    const bool cellArray = vectorArray.empty()
                             ? pd->GetCellData()->GetVectors() != nullptr
                             : pd->GetCellData()->GetArray(vectorArray.c_str()) != nullptr;
    if (cellArray)
    {
      why += " (it is cell data: surface LIC needs point vectors, e.g. through Cell Data to Point "
             "Data)";
    }
    return Verdict::Unusable;
  }
  if (vec->GetNumberOfComponents() != 3)
  {
    why = "its vector array '" + std::string(vec->GetName() ? vec->GetName() : "") + "' has " +
          std::to_string(vec->GetNumberOfComponents()) + " components, not 3";
    return Verdict::Unusable;
  }
  return Verdict::Lic;
}

//------------------------------------------------------------------------------
vtkPSLSurfaceGeometry::Surface& vtkPSLSurfaceGeometry::Build(
  vtkActor* actor, bool volumeMode, const std::string& vectorArray)
{
  auto* mapper = vtkPolyDataMapper::SafeDownCast(actor->GetMapper());
  vtkPolyData* pd = this->Input->SurfaceOf(actor);
  std::unique_ptr<Surface>& slot = this->Surfaces[actor];
  if (!slot)
  {
    slot.reset(new Surface);
  }
  Surface& g = *slot;
  const vtkMTimeType t =
    std::max<vtkMTimeType>({ pd->GetMTime(), mapper->GetMTime(), actor->GetProperty()->GetMTime(),
      mapper->GetLookupTable() ? mapper->GetLookupTable()->GetMTime() : vtkMTimeType(0) });
  const std::string arrayKey =
    (volumeMode ? std::string() : "vectors:" + vectorArray) + "|mask:" + this->MaskArrayName;
  if (g.BuildTime != 0 && g.BuildTime >= t && g.ArrayKey == arrayKey)
  {
    return g;
  }
  g.Release();
  std::vector<float> pts, nrm;
  std::vector<unsigned int> tris;
  g.NormalsFromInput = HostArrays(pd, pts, tris, nrm);
  const vtkIdType np = pd->GetNumberOfPoints();
  std::vector<float> vec(3 * np, 0.0f);
  if (!volumeMode)
  {
    vtkDataArray* v = PointVectors(pd, vectorArray);
    for (vtkIdType i = 0; i < np; ++i)
    {
      for (int c = 0; c < 3; ++c)
      {
        vec[3 * i + c] = static_cast<float>(v->GetComponent(i, c));
      }
    }
  }
  g.Points->Upload(pts, vtkOpenGLBufferObject::ArrayBuffer);
  g.Normals->Upload(nrm, vtkOpenGLBufferObject::ArrayBuffer);
  g.Vectors->Upload(vec, vtkOpenGLBufferObject::ArrayBuffer);
  g.Indices->Upload(tris, vtkOpenGLBufferObject::ElementArrayBuffer);
  g.IndexCount = static_cast<int>(tris.size());
  g.ComputeChunks(pts, tris);
  g.VectorInput = VectorPolyData(pts, tris, nrm, vec);
  g.MaskProblem.clear();
  if (!this->MaskArrayName.empty())
  {
    vtkDataArray* m = pd->GetPointData()->GetArray(this->MaskArrayName.c_str());
    if (!m)
    {
      g.MaskProblem = "it has no point array '" + this->MaskArrayName + "'";
    }
    else if (m->GetNumberOfComponents() != 1)
    {
      g.MaskProblem = "its mask array '" + this->MaskArrayName + "' has " +
                      std::to_string(m->GetNumberOfComponents()) + " components, not 1";
    }
    else
    {
      vtkNew<vtkFloatArray> mask;
      mask->SetName("pslMask");
      mask->SetNumberOfTuples(np);
      for (vtkIdType i = 0; i < np; ++i)
      {
        mask->SetValue(i, static_cast<float>(m->GetComponent(i, 0)));
      }
      g.VectorInput->GetPointData()->AddArray(mask);
    }
  }
  // host copies for the CPU pixel count of small surfaces
  if (tris.size() / 3 <= CpuCountMaxTriangles)
  {
    g.HostPoints = pts;
    g.HostTriangles = tris;
  }
  else
  {
    g.HostPoints.clear();
    g.HostTriangles.clear();
  }
  g.BuildTime = std::max<vtkMTimeType>(t, 1);
  g.ArrayKey = arrayKey;
  return g;
}

//------------------------------------------------------------------------------
vtkPSLSurfaceGeometry::Surface* vtkPSLSurfaceGeometry::Find(vtkProp* prop)
{
  auto it = this->Surfaces.find(prop);
  return it == this->Surfaces.end() ? nullptr : it->second.get();
}

//------------------------------------------------------------------------------
void vtkPSLSurfaceGeometry::Forget(vtkProp* prop)
{
  auto it = this->Surfaces.find(prop);
  if (it != this->Surfaces.end())
  {
    it->second->Release();
    this->Surfaces.erase(it);
  }
  this->Input->Forget(vtkActor::SafeDownCast(prop));
}

//------------------------------------------------------------------------------
void vtkPSLSurfaceGeometry::ForgetAll()
{
  for (auto& s : this->Surfaces)
  {
    s.second->Release();
  }
  this->Surfaces.clear();
}

//------------------------------------------------------------------------------
vtkPSLSurfaceGeometry::Volume& vtkPSLSurfaceGeometry::GetVolume(std::size_t i)
{
  while (this->Volumes.size() <= i)
  {
    this->Volumes.emplace_back(new Volume);
  }
  return *this->Volumes[i];
}

//------------------------------------------------------------------------------
double vtkPSLSurfaceGeometry::GetVolumeTextureBytes() const
{
  double bytes = 0;
  for (const auto& v : this->Volumes)
  {
    bytes += v->Valid ? v->Bytes : 0.0;
  }
  return bytes;
}

//------------------------------------------------------------------------------
void vtkPSLSurfaceGeometry::UploadVolumes(const std::vector<vtkImageData*>& volumes,
  const std::string& arrayName, vtkOpenGLRenderWindow* context)
{
  vtkOpenGLRenderWindow* renWin = context;
  for (std::size_t v = std::max<std::size_t>(volumes.size(), 1); v < this->Volumes.size(); ++v)
  {
    this->Volumes[v]->Tex->ReleaseGraphicsResources(renWin);
    this->Volumes[v]->Uploaded = nullptr;
    this->Volumes[v]->Valid = false;
    this->Volumes[v]->Bytes = 0;
  }
  for (std::size_t v = 0; v < volumes.size(); ++v)
  {
    vtkImageData* vol = volumes[v];
    Volume& vt = this->GetVolume(v);
    if (vt.Uploaded != vol || vt.UploadTime < vol->GetMTime())
    {
      vt.Valid = false;
      vt.Bytes = 0;
      vtkDataArray* arr = arrayName.empty() ? vol->GetPointData()->GetVectors()
                                            : vol->GetPointData()->GetArray(arrayName.c_str());
      int dims[3];
      vol->GetDimensions(dims);
      if (!arr || arr->GetNumberOfComponents() != 3 ||
          arr->GetNumberOfTuples() != static_cast<vtkIdType>(dims[0]) * dims[1] * dims[2])
      {
        vtkErrorMacro("The vector volume"
                      << (volumes.size() > 1 ? " brick " + std::to_string(v) : std::string())
                      << " has no usable 3-component point array"
                      << (arrayName.empty() ? "" : " '" + arrayName + "'")
                      << "; LIC surfaces are drawn with zero vectors there.");
      }
      else
      {
        std::vector<float> data(static_cast<std::size_t>(arr->GetNumberOfTuples()) * 3);
        for (vtkIdType k = 0; k < arr->GetNumberOfTuples(); ++k)
        {
          for (int c = 0; c < 3; ++c)
          {
            data[3 * k + c] = static_cast<float>(arr->GetComponent(k, c));
          }
        }
        vt.Tex->SetContext(renWin);
        vt.Tex->SetWrapS(vtkTextureObject::ClampToEdge);
        vt.Tex->SetWrapT(vtkTextureObject::ClampToEdge);
        vt.Tex->SetWrapR(vtkTextureObject::ClampToEdge);
        vt.Tex->SetMinificationFilter(vtkTextureObject::Linear);
        vt.Tex->SetMagnificationFilter(vtkTextureObject::Linear);
        glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
        vt.Valid = vt.Tex->Create3DFromRaw(dims[0], dims[1], dims[2], 3, VTK_FLOAT, data.data());
        vt.Bytes = vt.Valid ? 12.0 * dims[0] * dims[1] * dims[2] : 0.0;
        double* o = vol->GetOrigin();
        double* sp = vol->GetSpacing();
        int ext[6];
        vol->GetExtent(ext);
        for (int c = 0; c < 3; ++c)
        {
          vt.Origin[c] = o[c] + ext[2 * c] * sp[c];
          vt.InvSpacing[c] = sp[c] != 0 ? 1.0 / sp[c] : 0.0;
          vt.Dims[c] = dims[c];
        }
      }
      vt.Uploaded = vol;
      vt.UploadTime = vol->GetMTime();
    }
  }
}

//------------------------------------------------------------------------------
std::vector<double> vtkPSLSurfaceGeometry::DescribeBricks(const std::vector<vtkImageData*>& bricks)
{
  // extent, origin and spacing: 12 values a brick
  std::vector<double> desc(12 * bricks.size());
  for (std::size_t k = 0; k < bricks.size(); ++k)
  {
    int ext[6];
    bricks[k]->GetExtent(ext);
    const double* o = bricks[k]->GetOrigin();
    const double* sp = bricks[k]->GetSpacing();
    for (int a = 0; a < 6; ++a)
    {
      desc[12 * k + a] = ext[a];
    }
    for (int a = 0; a < 3; ++a)
    {
      desc[12 * k + 6 + a] = o[a];
      desc[12 * k + 9 + a] = sp[a];
    }
  }
  return desc;
}

//------------------------------------------------------------------------------
bool vtkPSLSurfaceGeometry::AssignBricks(const std::vector<vtkImageData*>& mine,
  const std::vector<psl::BrickGrid>& grids, std::size_t firstMine, psl::Extent& whole,
  std::string& error)
{
  std::vector<psl::Extent> global;
  if (!psl::ValidateBricks(grids, global, whole, error))
  {
    return false;
  }
  for (std::size_t k = 0; k < mine.size(); ++k)
  {
    Volume& vt = this->GetVolume(k);
    const psl::Extent& e = global[firstMine + k];
    for (int a = 0; a < 3; ++a)
    {
      vt.Last[a] = e.Hi[a] == whole.Hi[a];
    }
    psl::ExtentBounds(grids[firstMine + k].E, mine[k]->GetOrigin(), mine[k]->GetSpacing(), vt.Own);
  }
  return true;
}

//------------------------------------------------------------------------------
psl::RowRange vtkPSLSurfaceGeometry::RowsReached(const std::vector<vtkActor*>& actors,
  const double wcdc[16], int H, std::size_t bricks, bool volumeMode, const std::string& vectorArray,
  int W, psl::RowRange* columns)
{
  // the rows of the LIC surfaces' chunks inside each brick (each chunk's world box clipped to the
  // brick), much tighter than the bricks' own boxes; distributed surfaces (no brick): every chunk
  psl::RowRange reach;
  reach.Begin = H;
  reach.End = 0;
  psl::RowRange cols{ W, 0 };
  const bool distributed = bricks == 0;
  const double everywhere[6] = { -1e300, 1e300, -1e300, 1e300, -1e300, 1e300 };
  for (vtkActor* actor : actors)
  {
    Surface& g = this->Build(actor, volumeMode, vectorArray);
    const double* m = actor->GetMatrix()->GetData();
    for (std::size_t v = 0; v < (distributed ? 1 : bricks); ++v)
    {
      for (std::size_t k = 0; k < g.ChunkBounds.size(); ++k)
      {
        double box[6];
        if (!g.ChunkWorldBox(k, m, distributed ? everywhere : this->GetVolume(v).Own, box))
        {
          continue;
        }
        const psl::RowRange r = psl::RowsOfBox(box, wcdc, H);
        if (!r.Empty())
        {
          reach.Begin = std::min(reach.Begin, r.Begin);
          reach.End = std::max(reach.End, r.End);
          const psl::RowRange c = columns ? psl::ColumnsOfBox(box, wcdc, W) : psl::RowRange();
          if (!c.Empty())
          {
            cols.Begin = std::min(cols.Begin, c.Begin);
            cols.End = std::max(cols.End, c.End);
          }
        }
      }
    }
  }
  if (columns)
  {
    // (rows reached but no column: the whole width, conservatively)
    *columns = cols.End <= cols.Begin ? psl::RowRange{ 0, std::max(W, 0) } : cols;
  }
  return reach.End <= reach.Begin ? psl::RowRange() : reach;
}

//------------------------------------------------------------------------------
void vtkPSLSurfaceGeometry::ReleaseGraphicsResources(vtkWindow* w, bool contextLost)
{
  if (contextLost)
  {
    // no GL calls: the handles go with the dead context, and the objects, whose destructors would
    // make GL calls, are left to the exit (kept reachable, so that leak checkers do not report
    // them)
    static auto* leftSurfaces = new std::vector<std::unique_ptr<Surface>>();
    static auto* leftVolumes = new std::vector<std::unique_ptr<Volume>>();
    for (auto& s : this->Surfaces)
    {
      leftSurfaces->push_back(std::move(s.second));
    }
    this->Surfaces.clear();
    for (auto& v : this->Volumes)
    {
      leftVolumes->push_back(std::move(v));
    }
    this->Volumes.clear();
    this->Input->Clear();
    return;
  }
  for (auto& s : this->Surfaces)
  {
    for (vtkActor* a : { s.second->VectorActor.Get(), s.second->ColorVectorActor.Get() })
    {
      if (a)
      {
        a->GetMapper()->ReleaseGraphicsResources(w);
      }
    }
  }
  this->ForgetAll();
  this->Input->ReleaseGraphicsResources(w);
  this->Input->Clear();
  for (auto& v : this->Volumes)
  {
    v->Tex->ReleaseGraphicsResources(w);
    v->Uploaded = nullptr;
    v->UploadTime = 0;
    v->Valid = false;
  }
}

//------------------------------------------------------------------------------
void vtkPSLSurfaceGeometry::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Surfaces: " << this->Surfaces.size() << "\n";
  os << indent << "Volumes: " << this->Volumes.size() << " (" << this->GetVolumeTextureBytes()
     << " texture bytes)\n";
  os << indent << "Input:\n";
  this->Input->PrintSelf(os, indent.GetNextIndent());
}
