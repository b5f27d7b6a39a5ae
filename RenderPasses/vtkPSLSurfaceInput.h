// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkPSLSurfaceInput
 * @brief   What of a LIC actor's input the surface LIC draws, and what it leaves to the mapper.
 *
 * Surface LIC applies to polygons and triangle strips that carry the vectors. An actor's mapper
 * may draw more: lines and vertices, and (for a composite input, ParaView's
 * vtkCompositePolyDataMapper2) blocks that lack the vector array. This class splits the input:
 *
 * - SurfaceOf(): the LIC surface: the vtkPolyData input, or the polydata leaves of a composite
 *   input that have the vectors, appended into one (all leaves when none has them, so that the
 *   pass can warn about the whole prop). Cached until the input changes.
 * - RemainderOf(): a shadow actor that draws the rest exactly as the Surface representation
 *   draws it: the lines and vertices of the LIC leaves and the leaves that lack the vectors,
 *   through a vtkCompositePolyDataMapper2 carrying a copy of the actor's mapper settings (lookup
 *   table, scalar mode and array, colour mode, interpolation, coincident topology) and the
 *   actor's own property and matrix. Null when nothing remains.
 * - BlocksLacking(): the flat indices of the leaves that lack the vectors, for the warning.
 *
 * With a vector volume (SetNeedsPointVectors(false)) every leaf is a LIC leaf.
 */
#ifndef vtkPSLSurfaceInput_h
#define vtkPSLSurfaceInput_h

#include "PSLRenderPassesModule.h" // for export macro
#include "vtkObject.h"

#include <memory> // for std::unique_ptr
#include <string> // for std::string

class vtkActor;
class vtkPolyData;
class vtkWindow;

class PSLRENDERPASSES_EXPORT vtkPSLSurfaceInput : public vtkObject
{
public:
  static vtkPSLSurfaceInput* New();
  vtkTypeMacro(vtkPSLSurfaceInput, vtkObject);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /**
   * Which leaves can be drawn with LIC: with `needsPointVectors`, those that have the point array
   * `name` (the active point vectors when empty); without, every leaf. Default: active point
   * vectors needed. A change invalidates the cached splits.
   */
  void SetVectorRequirement(bool needsPointVectors, const std::string& name);

  /**
   * The LIC surface of an actor (see the class description), or null if its mapper has no
   * vtkPolyData or composite-of-vtkPolyData input.
   */
  vtkPolyData* SurfaceOf(vtkActor* actor);

  /**
   * The shadow actor drawing what the LIC does not draw of `actor` (see the class description),
   * with the actor's current mapper settings, property and matrix; null when nothing remains.
   */
  vtkActor* RemainderOf(vtkActor* actor);

  /**
   * For a composite input of which some (not all) non-empty leaves lack the vectors: their flat
   * indices and the count, e.g. "blocks 2, 5 of 6"; empty otherwise.
   */
  std::string BlocksLacking(vtkActor* actor);

  /** Release the shadow actors' graphics resources (their mappers' buffers) for `w`. */
  void ReleaseGraphicsResources(vtkWindow* w);

  /** Forget the cached split of one actor, or of all. */
  void Forget(vtkActor* actor);
  void Clear();

protected:
  vtkPSLSurfaceInput();
  ~vtkPSLSurfaceInput() override;

private:
  vtkPSLSurfaceInput(const vtkPSLSurfaceInput&) = delete;
  void operator=(const vtkPSLSurfaceInput&) = delete;

  struct vtkInternals;
  std::unique_ptr<vtkInternals> Internals;
};

#endif
