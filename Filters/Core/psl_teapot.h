// psl_teapot.h: the Utah (Newell) teapot, tessellated from its bicubic Bezier patches.
//
// Pure C++17, no VTK. Part of the ParallelSurfaceLIC::Filters module (private header).
//
// Geometry and conventions
// ------------------------
// The control points are the classic public-domain Newell data set (32 bicubic patches, 306
// control points; 1-based patch indices in the data, 0-based in the arrays). The coordinates are
// kept exactly as typed in that data set:
//
//   * +Z is up: Z is the teapot's main rotation axis (rim, body, lid and bottom are surfaces of
//     revolution about the Z axis). The bottom centre is at the origin (z = 0), the lid knob tip is
//     at z = 3.15.
//   * The spout points towards +X, the handle towards -X; the teapot is mirror-symmetric about the
//     plane y = 0.
//   * Bounds with the bottom: x in [-3, ~3.43], y in [-2, 2], z in [0, 3.15]. Without the bottom
//     the lowest point is z = 0.15 (the body's lower edge). The extreme spout x depends slightly
//     on the resolution because it lies inside a patch.
//
// The Newell data is not a closed surface: the lid (outer radius 1.3) does not touch the rim
// (inner radius 1.4), the spout is open at both ends and the handle's ends penetrate the body.
// TessellateTeapot() therefore produces four separate sheets ("parts"): the shell (rim, body and,
// optionally, bottom), the lid (knob and lid), the handle and the spout. Vertices are welded along
// the patch seams inside each part only (the handle's end corner coincides with a body control
// point, but the two parts are deliberately not welded there, so each part keeps its own normal).
//
// Triangle count
// --------------
// Every patch is sampled on a (r+1) x (r+1) grid (r = resolution) and each grid quad is split into
// two triangles. Eight patches (the four knob patches of the lid and the four bottom patches) have
// one control-point row collapsed to a single point (the lid pole and the bottom centre); the
// triangles that degenerate there are dropped, one per quad along the collapsed edge. The result:
//
//   with the bottom:    2 * 32 * r^2 - 8 * r triangles
//   without the bottom: 2 * 28 * r^2 - 4 * r triangles
//
// Orientation and normals
// -----------------------
// All triangles are wound counter-clockwise when seen from outside (the right-hand normal of each
// triangle points outward), and every vertex carries a unit, finite, outward normal. Normals are
// analytic: the normalised cross product of the patch partial derivatives dP/du x dP/dv, flipped
// per patch where the data's parametrisation is inward. Where the cross product degenerates (the
// poles), the derivative is taken at a parameter nudged slightly into the patch; if that fails too
// the averaged adjacent face normal is used. Normals of welded seam vertices are the normalised
// average of the contributing patch normals, so the shading is smooth across the seams. "Outward"
// for the open sheets means the side that faces away from the teapot's interior (for the lid: up;
// for the handle and spout tubes: away from the tube's centre line).
#ifndef psl_teapot_h
#define psl_teapot_h

#include <cstddef>
#include <vector>

namespace psl {

/// An indexed triangle mesh with per-vertex normals.
struct TriMesh
{
  std::vector<float> points;  ///< xyz per vertex (3 * numberOfVertices floats)
  std::vector<float> normals; ///< unit outward normal per vertex (3 * numberOfVertices floats)
  std::vector<unsigned> tris; ///< 3 vertex indices per triangle, counter-clockwise from outside
  std::vector<int> patchIds;  ///< 0-based source patch (0..31) of each triangle

  std::size_t NumberOfPoints() const { return this->points.size() / 3; }
  std::size_t NumberOfTriangles() const { return this->tris.size() / 3; }
};

/// Number of Bezier patches in the Newell data set.
constexpr int TeapotNumberOfPatches = 32;
/// Number of control points in the Newell data set.
constexpr int TeapotNumberOfControlPoints = 306;
/// The first of the four bottom patches (0-based); patches TeapotFirstBottomPatch..31 are the
/// bottom, the others are rim (0-3), body (4-11), handle (12-15), spout (16-19), lid (20-27).
constexpr int TeapotFirstBottomPatch = 28;

/// The patch table: 16 0-based control point indices per patch, row-major (4 rows of 4); within a
/// row the parameter u varies, from row to row the parameter v.
const int (&TeapotPatches())[TeapotNumberOfPatches][16];
/// The control points, xyz, as typed in the classic data set (+Z up).
const double (&TeapotControlPoints())[TeapotNumberOfControlPoints][3];

/// Expected number of triangles TessellateTeapot() produces (see the header comment).
std::size_t TeapotTriangleCount(int resolution, bool includeBottom = true);

/**
 * Tessellate the teapot.
 *
 * @param resolution  quads per patch edge (values below 1 are treated as 1).
 * @param includeBottom  include the four bottom patches (absent from the original 28-patch data).
 * @return the welded, outward-oriented triangle mesh with unit vertex normals, in the data set's
 *   coordinates (+Z up, bottom centre at the origin).
 */
TriMesh TessellateTeapot(int resolution, bool includeBottom = true);

/// Axis-aligned bounds of the mesh's points: {xmin, xmax, ymin, ymax, zmin, zmax}. An empty mesh
/// gives the VTK "uninitialised" bounds {1, -1, 1, -1, 1, -1}.
void TeapotBounds(const TriMesh& mesh, double b[6]);

} // namespace psl

#endif // psl_teapot_h
