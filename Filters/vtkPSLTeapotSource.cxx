#include "vtkPSLTeapotSource.h"

#include "vtkCellArray.h"
#include "vtkFloatArray.h"
#include "vtkIdTypeArray.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSmartPointer.h"
#include "vtkStreamingDemandDrivenPipeline.h"

#include "Core/psl_teapot.h"

#include <algorithm>
#include <vector>

vtkStandardNewMacro(vtkPSLTeapotSource);

//------------------------------------------------------------------------------
vtkPSLTeapotSource::vtkPSLTeapotSource()
  : Resolution(8)
  , IncludeBottom(1)
  , Center{ 0.0, 0.0, 0.0 }
  , Scale(1.0)
{
  this->SetNumberOfInputPorts(0);
}

//------------------------------------------------------------------------------
int vtkPSLTeapotSource::RequestInformation(
  vtkInformation*, vtkInformationVector**, vtkInformationVector* outputVector)
{
  vtkInformation* outInfo = outputVector->GetInformationObject(0);
  outInfo->Set(vtkAlgorithm::CAN_HANDLE_PIECE_REQUEST(), 1);
  return 1;
}

namespace {
// The requested piece (false: none of the pieces, the output is empty).
bool RequestedPiece(vtkInformation* outInfo, int& piece, int& numPieces)
{
  piece = 0;
  numPieces = 1;
  if (outInfo->Has(vtkStreamingDemandDrivenPipeline::UPDATE_PIECE_NUMBER()))
  {
    piece = outInfo->Get(vtkStreamingDemandDrivenPipeline::UPDATE_PIECE_NUMBER());
  }
  if (outInfo->Has(vtkStreamingDemandDrivenPipeline::UPDATE_NUMBER_OF_PIECES()))
  {
    numPieces =
      std::max(1, outInfo->Get(vtkStreamingDemandDrivenPipeline::UPDATE_NUMBER_OF_PIECES()));
  }
  return piece >= 0 && piece < numPieces;
}

// A piece's triangles and the vertices they use (renumbered in order of first use). Patch p
// belongs to piece floor(p * numPieces / numPatches): contiguous blocks of patches.
struct PieceSelection
{
  std::vector<bool> Triangle;     // per mesh triangle: in the piece
  std::vector<vtkIdType> LocalId; // per mesh vertex: its id in the piece, -1 if unused
  std::vector<unsigned> Used;     // the piece's vertices (mesh ids) in order
  vtkIdType NumberOfTriangles = 0;
};

PieceSelection SelectPiece(const psl::TriMesh& mesh, int piece, int numPieces, int numPatches)
{
  PieceSelection sel;
  const std::size_t numTris = mesh.NumberOfTriangles();
  sel.Triangle.assign(numTris, false);
  sel.LocalId.assign(mesh.NumberOfPoints(), -1);
  sel.Used.reserve(numPieces == 1 ? mesh.NumberOfPoints() : mesh.NumberOfPoints() / numPieces + 64);
  for (std::size_t t = 0; t < numTris; ++t)
  {
    const long long owner = (static_cast<long long>(mesh.patchIds[t]) * numPieces) / numPatches;
    if (owner != piece)
    {
      continue;
    }
    sel.Triangle[t] = true;
    ++sel.NumberOfTriangles;
    for (int k = 0; k < 3; ++k)
    {
      const unsigned v = mesh.tris[3 * t + k];
      if (sel.LocalId[v] < 0)
      {
        sel.LocalId[v] = static_cast<vtkIdType>(sel.Used.size());
        sel.Used.push_back(v);
      }
    }
  }
  return sel;
}

// The piece's triangles; a mirroring scale reverses the handedness, so two vertices are swapped
// to stay counter-clockwise.
vtkSmartPointer<vtkCellArray> PieceTriangles(
  const psl::TriMesh& mesh, const PieceSelection& sel, bool mirrored)
{
  vtkNew<vtkIdTypeArray> offsets;
  offsets->SetNumberOfTuples(sel.NumberOfTriangles + 1);
  vtkNew<vtkIdTypeArray> connectivity;
  connectivity->SetNumberOfTuples(3 * sel.NumberOfTriangles);
  vtkIdType* off = offsets->GetPointer(0);
  vtkIdType* conn = connectivity->GetPointer(0);
  vtkIdType cell = 0;
  for (std::size_t t = 0; t < sel.Triangle.size(); ++t)
  {
    if (!sel.Triangle[t])
    {
      continue;
    }
    const unsigned* tri = &mesh.tris[3 * t];
    off[cell] = 3 * cell;
    conn[3 * cell + 0] = sel.LocalId[tri[0]];
    conn[3 * cell + 1] = sel.LocalId[mirrored ? tri[2] : tri[1]];
    conn[3 * cell + 2] = sel.LocalId[mirrored ? tri[1] : tri[2]];
    ++cell;
  }
  off[cell] = 3 * cell;
  auto polys = vtkSmartPointer<vtkCellArray>::New();
  polys->SetData(offsets, connectivity);
  return polys;
}
}

//------------------------------------------------------------------------------
int vtkPSLTeapotSource::RequestData(
  vtkInformation*, vtkInformationVector**, vtkInformationVector* outputVector)
{
  vtkInformation* outInfo = outputVector->GetInformationObject(0);
  vtkPolyData* output = vtkPolyData::GetData(outInfo);
  if (!output)
  {
    vtkErrorMacro("No vtkPolyData output.");
    return 0;
  }
  int piece = 0, numPieces = 1;
  if (!RequestedPiece(outInfo, piece, numPieces))
  {
    output->Initialize();
    return 1;
  }
  const psl::TriMesh mesh = psl::TessellateTeapot(this->Resolution, this->IncludeBottom != 0);
  const int numPatches =
    this->IncludeBottom ? psl::TeapotNumberOfPatches : psl::TeapotFirstBottomPatch;
  const PieceSelection sel = SelectPiece(mesh, piece, numPieces, numPatches);

  const double s = this->Scale;
  const bool mirrored = s < 0.0;
  const float normalSign = mirrored ? -1.0f : 1.0f;
  vtkNew<vtkPoints> points;
  points->SetDataTypeToFloat();
  points->SetNumberOfPoints(static_cast<vtkIdType>(sel.Used.size()));
  vtkNew<vtkFloatArray> normals;
  normals->SetName("Normals");
  normals->SetNumberOfComponents(3);
  normals->SetNumberOfTuples(static_cast<vtkIdType>(sel.Used.size()));
  float* pts = static_cast<vtkFloatArray*>(points->GetData())->GetPointer(0);
  float* nrm = normals->GetPointer(0);
  for (std::size_t i = 0; i < sel.Used.size(); ++i)
  {
    const unsigned v = sel.Used[i];
    for (int c = 0; c < 3; ++c)
    {
      pts[3 * i + c] = static_cast<float>(this->Center[c] + s * mesh.points[3 * v + c]);
      nrm[3 * i + c] = normalSign * mesh.normals[3 * v + c];
    }
  }
  output->Initialize();
  output->SetPoints(points);
  output->SetPolys(PieceTriangles(mesh, sel, mirrored));
  output->GetPointData()->SetNormals(normals);
  return 1;
}

//------------------------------------------------------------------------------
void vtkPSLTeapotSource::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Resolution: " << this->Resolution << "\n";
  os << indent << "IncludeBottom: " << (this->IncludeBottom ? "On" : "Off") << "\n";
  os << indent << "Center: (" << this->Center[0] << ", " << this->Center[1] << ", "
     << this->Center[2] << ")\n";
  os << indent << "Scale: " << this->Scale << "\n";
}
