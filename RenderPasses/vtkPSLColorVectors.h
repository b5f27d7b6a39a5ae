// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file   vtkPSLColorVectors.h
 * @brief  The colours and the vectors of a LIC surface in one draw (private to the module).
 *
 * The projection stage draws a surface twice by default: its colours by the actor's own mapper
 * (vtkPSLProjectionStage::DrawColors()) and its image-space vectors by a vector mapper. On
 * llvmpipe a draw of a large surface costs per triangle, so the second draw of the same
 * triangles costs as much as the first (docs/paraview-scaling.md). VTK's surface LIC mapper
 * writes both from one draw of the prop's mapper; these helpers do the same for a surface whose
 * colouring a vtkOpenGLPolyDataMapper of the stage's triangles reproduces exactly:
 *
 * - WhyNotOneDraw(): empty when the actor qualifies, else why not (the stage then draws twice):
 *   a polydata mapper without clipping planes, per-block attributes or the user's shader
 *   replacements; an opaque surface property without textures, edges or a backface property;
 *   no scalar colouring, or colouring by point scalars that the LIC surface carries; no cell
 *   normals; nothing of the actor drawn outside the LIC (no lines, vertices or leaves without
 *   the vectors).
 * - ColorVectorInput(): the surface's VectorInput (triangles, "pslNormals", "pslVectors",
 *   "pslMask") with the LIC surface's own point arrays (its scalars, normals and texture
 *   coordinates, shared, not copied), made again when the surface is rebuilt.
 * - MirrorColoring(): the colouring settings of the actor's mapper (vtkMapper::ShallowCopy: the
 *   lookup table, scalar mode and array, colour mode, range, interpolation before mapping) and
 *   the actor's property and matrix, onto the one-draw mapper and actor.
 *
 * The one-draw mapper keeps VTK's colouring and lighting and appends the projection
 * (Shaders/psl_vectors_fs.glsl with PSL_WITH_COLORS 1) after them: the colour goes to the colour
 * target with the mask flag in its alpha, the vectors to the vector target.
 */
#ifndef vtkPSLColorVectors_h
#define vtkPSLColorVectors_h

#include "vtkPSLSurfaceGeometry.h"

#include <string>

class vtkActor;
class vtkPSLSurfaceInput;
class vtkPolyData;

namespace psl {
namespace onedraw {
/// Why `actor` cannot be drawn in one draw (see the file description); empty when it can.
std::string WhyNotOneDraw(vtkActor* actor, vtkPSLSurfaceInput* input);

/// The one-draw input of surface `g` built from the LIC surface `surface` (see above).
vtkPolyData* ColorVectorInput(vtkPSLSurfaceGeometry::Surface& g, vtkPolyData* surface);

/// Copy the colouring of `from` (its mapper's settings, property, matrix) onto `to`.
void MirrorColoring(vtkActor* from, vtkActor* to);
}
}

#endif
