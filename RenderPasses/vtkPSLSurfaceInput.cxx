// SPDX-License-Identifier: BSD-3-Clause
#include "vtkPSLSurfaceInput.h"

#include "vtkActor.h"
#include "vtkAppendPolyData.h"
#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkCompositeDataIterator.h"
#include "vtkCompositeDataSet.h"
#include "vtkCompositePolyDataMapper2.h"
#include "vtkDataArray.h"
#include "vtkFieldData.h"
#include "vtkMatrix4x4.h"
#include "vtkMultiBlockDataSet.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkPolyDataMapper.h"
#include "vtkProperty.h"
#include "vtkSmartPointer.h"
#include "vtkTexture.h"

#include <algorithm>
#include <map>
#include <sstream>
#include <vector>

namespace {
// The lines and vertices of a polydata (its points, point data and the cell data of those cells:
// vertices and lines come first in a vtkPolyData's cell order), or null if it has none.
vtkSmartPointer<vtkPolyData> LinesAndVerts(vtkPolyData* pd)
{
  const vtkIdType n = pd->GetNumberOfVerts() + pd->GetNumberOfLines();
  if (n == 0)
  {
    return nullptr;
  }
  auto out = vtkSmartPointer<vtkPolyData>::New();
  out->SetPoints(pd->GetPoints());
  out->SetVerts(pd->GetVerts());
  out->SetLines(pd->GetLines());
  out->GetPointData()->ShallowCopy(pd->GetPointData());
  out->GetFieldData()->ShallowCopy(pd->GetFieldData());
  vtkCellData* in = pd->GetCellData();
  vtkCellData* cd = out->GetCellData();
  cd->CopyAllocate(in, n);
  for (vtkIdType i = 0; i < n; ++i)
  {
    cd->CopyData(in, i, i);
  }
  return out;
}

bool HasPolygons(vtkPolyData* pd)
{
  return pd->GetNumberOfPolys() > 0 || pd->GetNumberOfStrips() > 0;
}
}

struct vtkPSLSurfaceInput::vtkInternals
{
  bool NeedsPointVectors = true;
  std::string ArrayName;

  struct Split
  {
    vtkDataObject* Source = nullptr;
    vtkMTimeType Time = 0;
    vtkSmartPointer<vtkPolyData> Surface;       // the LIC surface (null: the input itself)
    vtkSmartPointer<vtkMultiBlockDataSet> Rest; // what the LIC does not draw (null: nothing)
    std::string Lacking;                        // "blocks 2, 5 of 6", or empty
    vtkSmartPointer<vtkActor> Shadow;
    vtkSmartPointer<vtkCompositePolyDataMapper2> Mapper;
    vtkMTimeType MapperCopied = 0;
  };
  std::map<vtkActor*, Split> Splits;

  bool HasVectors(vtkPolyData* pd) const
  {
    if (!this->NeedsPointVectors)
    {
      return true;
    }
    vtkDataArray* v = this->ArrayName.empty()
                        ? pd->GetPointData()->GetVectors()
                        : pd->GetPointData()->GetArray(this->ArrayName.c_str());
    return v != nullptr;
  }

  // Split a composite input into LIC leaves (appended) and the rest.
  void SplitComposite(vtkCompositeDataSet* cd, Split& s) const
  {
    std::vector<vtkPolyData*> leaves;
    std::vector<unsigned int> ids;
    std::vector<bool> with;
    vtkSmartPointer<vtkCompositeDataIterator> it;
    it.TakeReference(cd->NewIterator());
    for (it->InitTraversal(); !it->IsDoneWithTraversal(); it->GoToNextItem())
    {
      auto* leaf = vtkPolyData::SafeDownCast(it->GetCurrentDataObject());
      if (leaf && leaf->GetNumberOfPoints() > 0)
      {
        leaves.push_back(leaf);
        ids.push_back(it->GetCurrentFlatIndex());
        with.push_back(this->HasVectors(leaf));
      }
    }
    const std::size_t withCount =
      static_cast<std::size_t>(std::count(with.begin(), with.end(), true));
    // none has the vectors: the whole prop is one LIC surface that the pass warns about
    const bool all = withCount == 0;
    vtkNew<vtkAppendPolyData> append;
    std::ostringstream lacking;
    int missing = 0;
    for (std::size_t k = 0; k < leaves.size(); ++k)
    {
      if (all || with[k])
      {
        append->AddInputData(leaves[k]);
        this->AddRest(s, LinesAndVerts(leaves[k]));
      }
      else
      {
        lacking << (missing++ ? ", " : "") << ids[k];
        this->AddRest(s, leaves[k]);
      }
    }
    s.Surface = vtkSmartPointer<vtkPolyData>::New();
    if (append->GetNumberOfInputConnections(0) > 0)
    {
      append->Update();
      s.Surface->ShallowCopy(append->GetOutput());
    }
    if (missing > 0)
    {
      s.Lacking = "blocks " + lacking.str() + " of " + std::to_string(leaves.size());
    }
  }

  static void AddRest(Split& s, vtkPolyData* pd)
  {
    if (!pd)
    {
      return;
    }
    if (!s.Rest)
    {
      s.Rest = vtkSmartPointer<vtkMultiBlockDataSet>::New();
    }
    s.Rest->SetBlock(s.Rest->GetNumberOfBlocks(), pd);
  }

  Split* Update(vtkActor* actor)
  {
    auto* mapper = vtkPolyDataMapper::SafeDownCast(actor->GetMapper());
    vtkDataObject* in = mapper ? mapper->GetInputDataObject(0, 0) : nullptr;
    auto* pd = vtkPolyData::SafeDownCast(in);
    auto* cd = vtkCompositeDataSet::SafeDownCast(in);
    if (!pd && !cd)
    {
      this->Splits.erase(actor);
      return nullptr;
    }
    Split& s = this->Splits[actor];
    if (s.Source == in && s.Time >= in->GetMTime())
    {
      return &s;
    }
    s.Source = in;
    s.Time = in->GetMTime();
    s.Surface = nullptr;
    s.Rest = nullptr;
    s.Lacking.clear();
    s.MapperCopied = 0;
    if (pd)
    {
      // a plain polydata: its lines and vertices, when it also has polygons (a polydata of only
      // lines or vertices is drawn by the delegate as it is)
      if (HasPolygons(pd))
      {
        AddRest(s, LinesAndVerts(pd));
      }
    }
    else
    {
      this->SplitComposite(cd, s);
    }
    return &s;
  }

  // The shadow actor of a split, its mapper settings copied from the actor's mapper when they
  // changed.
  vtkActor* Shadow(vtkActor* actor, Split& s)
  {
    auto* src = vtkPolyDataMapper::SafeDownCast(actor->GetMapper());
    if (!s.Mapper)
    {
      s.Mapper = vtkSmartPointer<vtkCompositePolyDataMapper2>::New();
      s.Shadow = vtkSmartPointer<vtkActor>::New();
      s.Shadow->SetMapper(s.Mapper);
    }
    if (s.MapperCopied < src->GetMTime() || s.MapperCopied < s.Time)
    {
      s.Mapper->ShallowCopy(src); // also takes the source's input connection: replaced below
      if (auto* cm = vtkCompositePolyDataMapper2::SafeDownCast(src))
      {
        s.Mapper->SetColorMissingArraysWithNanColor(cm->GetColorMissingArraysWithNanColor());
      }
      s.Mapper->SetNumberOfPieces(1);
      s.Mapper->SetPiece(0);
      s.Mapper->SetGhostLevel(0);
      s.Mapper->SetInputDataObject(0, s.Rest);
      s.MapperCopied = std::max(src->GetMTime(), s.Time);
    }
    s.Shadow->SetProperty(actor->GetProperty());
    if (actor->GetBackfaceProperty())
    {
      s.Shadow->SetBackfaceProperty(actor->GetBackfaceProperty());
    }
    s.Shadow->SetTexture(actor->GetTexture());
    s.Shadow->SetUserMatrix(actor->GetMatrix());
    s.Shadow->SetVisibility(actor->GetVisibility());
    return s.Shadow;
  }
};

vtkStandardNewMacro(vtkPSLSurfaceInput);

vtkPSLSurfaceInput::vtkPSLSurfaceInput()
  : Internals(new vtkInternals)
{}

vtkPSLSurfaceInput::~vtkPSLSurfaceInput() = default;

void vtkPSLSurfaceInput::SetVectorRequirement(bool needsPointVectors, const std::string& name)
{
  vtkInternals& I = *this->Internals;
  if (I.NeedsPointVectors != needsPointVectors || I.ArrayName != name)
  {
    I.NeedsPointVectors = needsPointVectors;
    I.ArrayName = name;
    for (auto& kv : I.Splits)
    {
      kv.second.Source = nullptr; // re-split on the next use, keep the shadow objects
    }
    this->Modified();
  }
}

vtkPolyData* vtkPSLSurfaceInput::SurfaceOf(vtkActor* actor)
{
  vtkInternals::Split* s = this->Internals->Update(actor);
  if (!s)
  {
    return nullptr;
  }
  return s->Surface ? s->Surface.GetPointer() : vtkPolyData::SafeDownCast(s->Source);
}

vtkActor* vtkPSLSurfaceInput::RemainderOf(vtkActor* actor)
{
  vtkInternals::Split* s = this->Internals->Update(actor);
  if (!s || !s->Rest)
  {
    return nullptr;
  }
  return this->Internals->Shadow(actor, *s);
}

std::string vtkPSLSurfaceInput::BlocksLacking(vtkActor* actor)
{
  vtkInternals::Split* s = this->Internals->Update(actor);
  return s ? s->Lacking : std::string();
}

void vtkPSLSurfaceInput::ReleaseGraphicsResources(vtkWindow* w)
{
  for (auto& kv : this->Internals->Splits)
  {
    if (kv.second.Shadow)
    {
      kv.second.Shadow->ReleaseGraphicsResources(w);
    }
  }
}

void vtkPSLSurfaceInput::Forget(vtkActor* actor)
{
  this->Internals->Splits.erase(actor);
}

void vtkPSLSurfaceInput::Clear()
{
  this->Internals->Splits.clear();
}

void vtkPSLSurfaceInput::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  const vtkInternals& I = *this->Internals;
  os << indent << "NeedsPointVectors: " << I.NeedsPointVectors << "\n";
  os << indent << "ArrayName: " << (I.ArrayName.empty() ? "(active vectors)" : I.ArrayName) << "\n";
  os << indent << "Actors: " << I.Splits.size() << "\n";
}
