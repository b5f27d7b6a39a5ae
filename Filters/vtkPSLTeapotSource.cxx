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
#include "vtkStreamingDemandDrivenPipeline.h"

#include "Core/psl_teapot.h"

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

  int piece = 0;
  int numPieces = 1;
  if (outInfo->Has(vtkStreamingDemandDrivenPipeline::UPDATE_PIECE_NUMBER()))
  {
    piece = outInfo->Get(vtkStreamingDemandDrivenPipeline::UPDATE_PIECE_NUMBER());
  }
  if (outInfo->Has(vtkStreamingDemandDrivenPipeline::UPDATE_NUMBER_OF_PIECES()))
  {
    numPieces = outInfo->Get(vtkStreamingDemandDrivenPipeline::UPDATE_NUMBER_OF_PIECES());
  }
  if (numPieces < 1)
  {
    numPieces = 1;
  }
  if (piece < 0 || piece >= numPieces)
  {
    output->Initialize();
    return 1;
  }

  const psl::TriMesh mesh = psl::TessellateTeapot(this->Resolution, this->IncludeBottom != 0);
  const int numPatches =
    this->IncludeBottom ? psl::TeapotNumberOfPatches : psl::TeapotFirstBottomPatch;

  // Patch p belongs to piece floor(p * numPieces / numPatches): contiguous blocks of patches.
  auto pieceOfPatch = [&](int p) {
    return static_cast<int>((static_cast<long long>(p) * numPieces) / numPatches);
  };

  // Keep this piece's triangles and the vertices they use (renumbered in order of first use).
  const std::size_t numTris = mesh.NumberOfTriangles();
  std::vector<vtkIdType> localId(mesh.NumberOfPoints(), -1);
  std::vector<unsigned> used;
  used.reserve(numPieces == 1 ? mesh.NumberOfPoints() : mesh.NumberOfPoints() / numPieces + 64);
  vtkIdType numLocalTris = 0;
  for (std::size_t t = 0; t < numTris; ++t)
  {
    if (pieceOfPatch(mesh.patchIds[t]) != piece)
    {
      continue;
    }
    ++numLocalTris;
    for (int k = 0; k < 3; ++k)
    {
      const unsigned v = mesh.tris[3 * t + k];
      if (localId[v] < 0)
      {
        localId[v] = static_cast<vtkIdType>(used.size());
        used.push_back(v);
      }
    }
  }

  const double s = this->Scale;
  const bool mirrored = s < 0.0;
  const float normalSign = mirrored ? -1.0f : 1.0f;

  vtkNew<vtkPoints> points;
  points->SetDataTypeToFloat();
  points->SetNumberOfPoints(static_cast<vtkIdType>(used.size()));
  vtkNew<vtkFloatArray> normals;
  normals->SetName("Normals");
  normals->SetNumberOfComponents(3);
  normals->SetNumberOfTuples(static_cast<vtkIdType>(used.size()));
  float* pts = static_cast<vtkFloatArray*>(points->GetData())->GetPointer(0);
  float* nrm = normals->GetPointer(0);
  for (std::size_t i = 0; i < used.size(); ++i)
  {
    const unsigned v = used[i];
    for (int c = 0; c < 3; ++c)
    {
      pts[3 * i + c] = static_cast<float>(this->Center[c] + s * mesh.points[3 * v + c]);
      nrm[3 * i + c] = normalSign * mesh.normals[3 * v + c];
    }
  }

  vtkNew<vtkIdTypeArray> offsets;
  offsets->SetNumberOfTuples(numLocalTris + 1);
  vtkNew<vtkIdTypeArray> connectivity;
  connectivity->SetNumberOfTuples(3 * numLocalTris);
  vtkIdType* off = offsets->GetPointer(0);
  vtkIdType* conn = connectivity->GetPointer(0);
  vtkIdType cell = 0;
  for (std::size_t t = 0; t < numTris; ++t)
  {
    if (pieceOfPatch(mesh.patchIds[t]) != piece)
    {
      continue;
    }
    const unsigned* tri = &mesh.tris[3 * t];
    off[cell] = 3 * cell;
    conn[3 * cell + 0] = localId[tri[0]];
    // A mirroring scale reverses the handedness: swap two vertices to stay counter-clockwise.
    conn[3 * cell + 1] = localId[mirrored ? tri[2] : tri[1]];
    conn[3 * cell + 2] = localId[mirrored ? tri[1] : tri[2]];
    ++cell;
  }
  off[cell] = 3 * cell;
  vtkNew<vtkCellArray> polys;
  polys->SetData(offsets, connectivity);

  output->Initialize();
  output->SetPoints(points);
  output->SetPolys(polys);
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
