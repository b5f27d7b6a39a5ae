#include "vtkPSLFlowSource.h"

#include "vtkDoubleArray.h"
#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkSMPTools.h"
#include "vtkSmartPointer.h"
#include "vtkStreamingDemandDrivenPipeline.h"

#include "Core/psl_flowfields.h"

#include <algorithm>
#include <cmath>

vtkStandardNewMacro(vtkPSLFlowSource);

namespace {

// Evaluates the field on the points of `ext`, writing the vectors (and, if mag is non-null, the
// magnitudes) in VTK's x-fastest point order.
template<typename T>
struct FlowSampler
{
  psl::FlowField Field;
  psl::FlowParams Params;
  int Extent[6];
  double Origin[3];
  double Spacing[3];
  T* Vectors;
  T* Magnitudes; // may be null

  // Evaluates the k-slices [kBegin, kEnd) of the extent (k relative to Extent[4]).
  void operator()(vtkIdType kBegin, vtkIdType kEnd) const
  {
    const vtkIdType nx = this->Extent[1] - this->Extent[0] + 1;
    const vtkIdType ny = this->Extent[3] - this->Extent[2] + 1;
    for (vtkIdType kk = kBegin; kk < kEnd; ++kk)
    {
      const int k = this->Extent[4] + static_cast<int>(kk);
      for (vtkIdType jj = 0; jj < ny; ++jj)
      {
        const int j = this->Extent[2] + static_cast<int>(jj);
        vtkIdType index = (kk * ny + jj) * nx;
        for (vtkIdType ii = 0; ii < nx; ++ii, ++index)
        {
          const int i = this->Extent[0] + static_cast<int>(ii);
          const double c[3] = { this->Origin[0] + i * this->Spacing[0],
            this->Origin[1] + j * this->Spacing[1], this->Origin[2] + k * this->Spacing[2] };
          double q[3];
          psl::MapFromCanonicalCube(this->Field, c, q);
          double v[3];
          psl::EvaluateFlow(this->Field, q, v, this->Params);
          T* out = this->Vectors + 3 * index;
          out[0] = static_cast<T>(v[0]);
          out[1] = static_cast<T>(v[1]);
          out[2] = static_cast<T>(v[2]);
          if (this->Magnitudes)
          {
            this->Magnitudes[index] =
              static_cast<T>(std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]));
          }
        }
      }
    }
  }
};

template<typename ArrayT>
void Sample(psl::FlowField field, const psl::FlowParams& params, const int ext[6],
  const double origin[3], const double spacing[3], ArrayT* vectors, ArrayT* magnitudes)
{
  using T = typename ArrayT::ValueType;
  FlowSampler<T> sampler;
  sampler.Field = field;
  sampler.Params = params;
  std::copy(ext, ext + 6, sampler.Extent);
  std::copy(origin, origin + 3, sampler.Origin);
  std::copy(spacing, spacing + 3, sampler.Spacing);
  sampler.Vectors = vectors->GetPointer(0);
  sampler.Magnitudes = magnitudes ? magnitudes->GetPointer(0) : nullptr;
  vtkSMPTools::For(0, static_cast<vtkIdType>(ext[5] - ext[4] + 1), sampler);
}

} // namespace

//------------------------------------------------------------------------------
vtkPSLFlowSource::vtkPSLFlowSource()
  : FieldType(TORNADO)
  , WholeExtent{ 0, 127, 0, 127, 0, 127 }
  , Origin{ -1.0, -1.0, -1.0 }
  , Spacing{ 2.0 / 127.0, 2.0 / 127.0, 2.0 / 127.0 }
  , Time(0.0)
  , GenerateMagnitude(0)
  , VectorArrayName(nullptr)
  , OutputScalarType(VTK_FLOAT)
{
  this->SetNumberOfInputPorts(0);
  this->SetVectorArrayName("Velocity");
}

//------------------------------------------------------------------------------
vtkPSLFlowSource::~vtkPSLFlowSource()
{
  this->SetVectorArrayName(nullptr);
}

//------------------------------------------------------------------------------
void vtkPSLFlowSource::SetOutputScalarTypeToFloat()
{
  this->SetOutputScalarType(VTK_FLOAT);
}

//------------------------------------------------------------------------------
void vtkPSLFlowSource::SetOutputScalarTypeToDouble()
{
  this->SetOutputScalarType(VTK_DOUBLE);
}

//------------------------------------------------------------------------------
int vtkPSLFlowSource::RequestInformation(
  vtkInformation*, vtkInformationVector**, vtkInformationVector* outputVector)
{
  const int* we = this->WholeExtent;
  if (we[0] > we[1] || we[2] > we[3] || we[4] > we[5])
  {
    vtkErrorMacro("Invalid WholeExtent (" << we[0] << ", " << we[1] << ", " << we[2] << ", "
                                          << we[3] << ", " << we[4] << ", " << we[5] << ").");
    return 0;
  }
  vtkInformation* outInfo = outputVector->GetInformationObject(0);
  outInfo->Set(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT(), this->WholeExtent, 6);
  outInfo->Set(vtkDataObject::ORIGIN(), this->Origin, 3);
  outInfo->Set(vtkDataObject::SPACING(), this->Spacing, 3);
  outInfo->Set(vtkAlgorithm::CAN_PRODUCE_SUB_EXTENT(), 1);
  return 1;
}

//------------------------------------------------------------------------------
int vtkPSLFlowSource::RequestData(
  vtkInformation*, vtkInformationVector**, vtkInformationVector* outputVector)
{
  vtkInformation* outInfo = outputVector->GetInformationObject(0);
  vtkImageData* output = vtkImageData::GetData(outInfo);
  if (!output)
  {
    vtkErrorMacro("No vtkImageData output.");
    return 0;
  }
  if (!psl::IsValidFlowField(this->FieldType))
  {
    vtkErrorMacro("Invalid FieldType " << this->FieldType << ".");
    return 0;
  }
  if (this->OutputScalarType != VTK_FLOAT && this->OutputScalarType != VTK_DOUBLE)
  {
    vtkErrorMacro(
      "OutputScalarType must be VTK_FLOAT or VTK_DOUBLE, not " << this->OutputScalarType << ".");
    return 0;
  }

  // The requested extent, clipped to the whole extent.
  int ext[6];
  std::copy(this->WholeExtent, this->WholeExtent + 6, ext);
  if (outInfo->Has(vtkStreamingDemandDrivenPipeline::UPDATE_EXTENT()))
  {
    outInfo->Get(vtkStreamingDemandDrivenPipeline::UPDATE_EXTENT(), ext);
  }
  bool empty = false;
  for (int a = 0; a < 3; ++a)
  {
    ext[2 * a] = std::max(ext[2 * a], this->WholeExtent[2 * a]);
    ext[2 * a + 1] = std::min(ext[2 * a + 1], this->WholeExtent[2 * a + 1]);
    empty = empty || ext[2 * a] > ext[2 * a + 1];
  }

  output->Initialize();
  output->SetOrigin(this->Origin);
  output->SetSpacing(this->Spacing);
  if (empty)
  {
    // Nothing requested: an empty image (VTK's empty extent convention).
    output->SetExtent(0, -1, 0, -1, 0, -1);
    return 1;
  }
  output->SetExtent(ext);

  const vtkIdType numPoints = static_cast<vtkIdType>(ext[1] - ext[0] + 1) *
                              static_cast<vtkIdType>(ext[3] - ext[2] + 1) *
                              static_cast<vtkIdType>(ext[5] - ext[4] + 1);

  psl::FlowParams params;
  params.Time = this->Time;
  const psl::FlowField field = static_cast<psl::FlowField>(this->FieldType);
  const char* name =
    (this->VectorArrayName && *this->VectorArrayName) ? this->VectorArrayName : "Velocity";

  vtkSmartPointer<vtkDataArray> vectors;
  vtkSmartPointer<vtkDataArray> magnitudes;
  if (this->OutputScalarType == VTK_DOUBLE)
  {
    auto v = vtkSmartPointer<vtkDoubleArray>::New();
    v->SetNumberOfComponents(3);
    v->SetNumberOfTuples(numPoints);
    vtkSmartPointer<vtkDoubleArray> m;
    if (this->GenerateMagnitude)
    {
      m = vtkSmartPointer<vtkDoubleArray>::New();
      m->SetNumberOfTuples(numPoints);
    }
    Sample(field, params, ext, this->Origin, this->Spacing, v.Get(), m.Get());
    vectors = v;
    magnitudes = m;
  }
  else
  {
    auto v = vtkSmartPointer<vtkFloatArray>::New();
    v->SetNumberOfComponents(3);
    v->SetNumberOfTuples(numPoints);
    vtkSmartPointer<vtkFloatArray> m;
    if (this->GenerateMagnitude)
    {
      m = vtkSmartPointer<vtkFloatArray>::New();
      m->SetNumberOfTuples(numPoints);
    }
    Sample(field, params, ext, this->Origin, this->Spacing, v.Get(), m.Get());
    vectors = v;
    magnitudes = m;
  }

  vectors->SetName(name);
  output->GetPointData()->SetVectors(vectors);
  if (magnitudes)
  {
    magnitudes->SetName("Magnitude");
    output->GetPointData()->SetScalars(magnitudes);
  }
  return 1;
}

//------------------------------------------------------------------------------
void vtkPSLFlowSource::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  const char* fieldName = psl::IsValidFlowField(this->FieldType)
                            ? psl::FlowFieldName(static_cast<psl::FlowField>(this->FieldType))
                            : "(invalid)";
  os << indent << "FieldType: " << this->FieldType << " (" << fieldName << ")\n";
  os << indent << "WholeExtent: (" << this->WholeExtent[0] << ", " << this->WholeExtent[1] << ", "
     << this->WholeExtent[2] << ", " << this->WholeExtent[3] << ", " << this->WholeExtent[4] << ", "
     << this->WholeExtent[5] << ")\n";
  os << indent << "Origin: (" << this->Origin[0] << ", " << this->Origin[1] << ", "
     << this->Origin[2] << ")\n";
  os << indent << "Spacing: (" << this->Spacing[0] << ", " << this->Spacing[1] << ", "
     << this->Spacing[2] << ")\n";
  os << indent << "Time: " << this->Time << "\n";
  os << indent << "GenerateMagnitude: " << (this->GenerateMagnitude ? "On" : "Off") << "\n";
  os << indent << "VectorArrayName: " << (this->VectorArrayName ? this->VectorArrayName : "(none)")
     << "\n";
  os << indent << "OutputScalarType: " << vtkImageScalarTypeNameMacro(this->OutputScalarType)
     << "\n";
}
