// SPDX-License-Identifier: BSD-3-Clause
#include "vtkPSLColorVectors.h"

#include "vtkActor.h"
#include "vtkCellData.h"
#include "vtkCompositeDataDisplayAttributes.h"
#include "vtkCompositeDataIterator.h"
#include "vtkCompositeDataSet.h"
#include "vtkCompositePolyDataMapper2.h"
#include "vtkDataSet.h"
#include "vtkNew.h"
#include "vtkPSLSurfaceInput.h"
#include "vtkPlaneCollection.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkPolyDataMapper.h"
#include "vtkProperty.h"
#include "vtkShaderProperty.h"
#include "vtkSmartPointer.h"

namespace {
// The non-empty leaves of a composite input (1 for a dataset).
int LeafCount(vtkDataObject* data)
{
  auto* cd = vtkCompositeDataSet::SafeDownCast(data);
  if (!cd)
  {
    return 1;
  }
  int n = 0;
  vtkSmartPointer<vtkCompositeDataIterator> it;
  it.TakeReference(cd->NewIterator());
  for (it->InitTraversal(); !it->IsDoneWithTraversal(); it->GoToNextItem())
  {
    auto* ds = vtkDataSet::SafeDownCast(it->GetCurrentDataObject());
    n += ds && ds->GetNumberOfPoints() > 0 ? 1 : 0;
  }
  return n;
}

// Why the actor's mapper does something the one-draw mapper would not copy; empty: nothing.
std::string MapperProblem(vtkActor* actor, vtkPolyDataMapper* mapper)
{
  if (mapper->GetClippingPlanes() && mapper->GetClippingPlanes()->GetNumberOfItems() > 0)
  {
    return "the mapper has clipping planes";
  }
  if (auto* cm = vtkCompositePolyDataMapper2::SafeDownCast(mapper))
  {
    vtkCompositeDataDisplayAttributes* a = cm->GetCompositeDataDisplayAttributes();
    bool hidden = false; // (ParaView lists every block as visible)
    if (a)
    {
      a->VisitVisibilities([&hidden](vtkDataObject*, bool visible) {
        hidden = !visible;
        return hidden;
      });
    }
    if (a && (hidden || a->HasBlockColors() || a->HasBlockOpacities() || a->HasBlockMaterials()))
    {
      return "the mapper has per-block colours, opacities, materials or hidden blocks";
    }
  }
  vtkShaderProperty* sp = actor->GetShaderProperty();
  if (sp && (sp->GetNumberOfShaderReplacements() > 0 || sp->HasVertexShaderCode() ||
              sp->HasFragmentShaderCode() || sp->HasGeometryShaderCode()))
  {
    return "the actor has its own shader code";
  }
  return std::string();
}

// Why the actor's look is not an opaque lit surface of the mapper's colours; empty: it is.
std::string PropertyProblem(vtkActor* actor)
{
  vtkProperty* p = actor->GetProperty();
  if (actor->GetTexture() || p->GetNumberOfTextures() > 0)
  {
    return "the actor has textures";
  }
  if (actor->GetBackfaceProperty())
  {
    return "the actor has a backface property";
  }
  if (p->GetRepresentation() != VTK_SURFACE || p->GetEdgeVisibility() || p->GetVertexVisibility())
  {
    return "the property draws edges, wireframe or points";
  }
  if (p->GetOpacity() < 1.0 || actor->GetForceTranslucent())
  {
    return "the surface is translucent";
  }
  return std::string();
}

// Why the mapper's colours would not come from the LIC surface's point data; empty: they do.
std::string ScalarProblem(vtkPolyDataMapper* mapper, vtkPolyData* surface)
{
  if (surface->GetCellData()->GetNormals())
  {
    return "the surface has cell normals";
  }
  if (!mapper->GetScalarVisibility())
  {
    return std::string();
  }
  const int mode = mapper->GetScalarMode();
  const bool byName = mapper->GetArrayAccessMode() == VTK_GET_ARRAY_BY_NAME;
  if (mode != VTK_SCALAR_MODE_DEFAULT && mode != VTK_SCALAR_MODE_USE_POINT_DATA && !byName)
  {
    return "the mapper selects its colour array by index";
  }
  int cellFlag = 0;
  vtkDataArray* scalars = vtkAbstractMapper::GetScalars(surface, mode, mapper->GetArrayAccessMode(),
    mapper->GetArrayId(), mapper->GetArrayName(), cellFlag);
  if (!scalars)
  {
    // nothing to colour by: the property's colour, unless the actor's mapper finds the array on
    // some leaves of a composite input (appended without it) or paints the leaves without it
    auto* cm = vtkCompositePolyDataMapper2::SafeDownCast(mapper);
    return LeafCount(mapper->GetInputDataObject(0, 0)) <= 1 &&
               !(cm && cm->GetColorMissingArraysWithNanColor())
             ? std::string()
             : "its colour array is not a point array of the LIC surface";
  }
  return cellFlag == 0 ? std::string() : "it is coloured by cell or field data";
}
}

namespace psl {
namespace onedraw {
//------------------------------------------------------------------------------
std::string WhyNotOneDraw(vtkActor* actor, vtkPSLSurfaceInput* input)
{
  auto* mapper = vtkPolyDataMapper::SafeDownCast(actor->GetMapper());
  vtkPolyData* surface = mapper ? input->SurfaceOf(actor) : nullptr;
  if (!surface)
  {
    return "no polydata mapper";
  }
  std::string why = MapperProblem(actor, mapper);
  why = why.empty() ? PropertyProblem(actor) : why;
  why = why.empty() ? ScalarProblem(mapper, surface) : why;
  if (why.empty() && input->RemainderOf(actor))
  {
    why = "lines, vertices or leaves without the vectors are drawn besides the LIC";
  }
  return why;
}

//------------------------------------------------------------------------------
vtkPolyData* ColorVectorInput(vtkPSLSurfaceGeometry::Surface& g, vtkPolyData* surface)
{
  if (!g.ColorVectorInput || g.ColorVectorInputTime != g.BuildTime)
  {
    vtkNew<vtkPolyData> pd;
    pd->SetPoints(g.VectorInput->GetPoints());
    pd->SetPolys(g.VectorInput->GetPolys());
    // the surface's arrays with their attributes (scalars, normals, texture coordinates) as the
    // actor's mapper sees them, then the stage's own (the same points, in the same order)
    pd->GetPointData()->PassData(surface->GetPointData());
    vtkPointData* own = g.VectorInput->GetPointData();
    for (int i = 0; i < own->GetNumberOfArrays(); ++i)
    {
      pd->GetPointData()->AddArray(own->GetAbstractArray(i));
    }
    g.ColorVectorInput = pd;
    g.ColorVectorInputTime = g.BuildTime;
  }
  return g.ColorVectorInput;
}

//------------------------------------------------------------------------------
void MirrorColoring(vtkActor* from, vtkActor* to)
{
  auto* src = vtkMapper::SafeDownCast(from->GetMapper());
  auto* dst = vtkMapper::SafeDownCast(to->GetMapper());
  // vtkMapper's part only: vtkPolyDataMapper::ShallowCopy would take the source's input
  dst->vtkMapper::ShallowCopy(src);
  to->SetProperty(from->GetProperty());
  to->SetUserMatrix(from->GetMatrix());
}
}
}
