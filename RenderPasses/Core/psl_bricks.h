// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file psl_bricks.h
 * @brief Object-space bricking of a vector volume (groundwork of the bricking issue): brick
 * extents with a shared sample layer, which rank owns a world position, which stripes a brick can
 * reach on screen, and the depth compositing of projected-field pieces.
 *
 * A volume of point samples with index extent [Lo, Hi] (inclusive, per axis) is split into bricks
 * by recursive bisection along the longest axis. Neighbouring bricks share the sample layer of
 * their common face (brick A's Hi equals brick B's Lo on that axis), so trilinear sampling at any
 * position inside a brick reads only that brick's samples and equals sampling the whole volume:
 * no seam along brick faces. Positions are owned half-open: a brick owns [lo, hi) of its world
 * bounds on each axis, except the last brick of an axis, which also owns hi; so every position of
 * the volume has exactly one owner and every surface fragment is projected by exactly one rank.
 */
#ifndef psl_bricks_h
#define psl_bricks_h

#include "psl_stripes.h"

#include <cstdint>
#include <string>
#include <vector>

namespace psl {
/// Point-index extent, inclusive on both ends per axis (VTK's convention).
struct Extent
{
  int Lo[3] = { 0, 0, 0 };
  int Hi[3] = { 0, 0, 0 };
  /// Number of samples along an axis (0 if empty).
  int Samples(int axis) const { return Hi[axis] >= Lo[axis] ? Hi[axis] - Lo[axis] + 1 : 0; }
  /// Total number of samples.
  long long Count() const { return static_cast<long long>(Samples(0)) * Samples(1) * Samples(2); }
};

/**
 * Split `whole` into `pieces` bricks (recursive bisection of the longest axis, cells divided in
 * proportion to the pieces on each side). Adjacent bricks share their face's sample layer. An axis
 * with fewer cells than pieces gives some bricks of zero cells (a single layer); pieces < 1 gives
 * one brick.
 */
std::vector<Extent> SplitExtent(const Extent& whole, int pieces);

/// A brick as a rank declares it: its extent on its own origin/spacing grid, and the rank.
struct BrickGrid
{
  Extent E;
  double Origin[3] = { 0, 0, 0 };
  double Spacing[3] = { 1, 1, 1 };
  int Rank = 0;
};

/**
 * Check that `bricks` (every brick of every rank) tile one grid. Bricks may carry their own
 * origin (a brick read from its own file often starts at index 0), so each is first moved into the
 * index space of the first brick: the spacings must agree (relative 1e-6) and every origin must lie
 * on the first brick's grid (within 1e-4 of a sample). Then the bricks must cover their union box
 * exactly once: no two bricks share a cell, and no cell is in no brick (an axis on which the
 * whole is a single sample layer counts as one cell thick). A brick with no cells on an axis (a
 * single shared layer) is allowed. The whole is the union, so a brick missing at the volume's
 * edge is indistinguishable from a smaller volume. On success returns true and fills `global` (each
 * brick's extent in the first brick's index space) and `whole` (their union). Otherwise returns
 * false and `error` says which rank's brick is wrong and how.
 */
bool ValidateBricks(const std::vector<BrickGrid>& bricks, std::vector<Extent>& global,
  Extent& whole, std::string& error);

/// World bounds (xmin, xmax, ymin, ymax, zmin, zmax) of an extent on an origin/spacing grid.
void ExtentBounds(const Extent& e, const double origin[3], const double spacing[3], double b[6]);

/**
 * Whether brick `b` (world bounds) owns position p: lo <= p < hi on each axis, with p <= hi for
 * the axes where `lastOnAxis` is set (the brick touches the volume's upper face there).
 */
bool Owns(const double b[6], const bool lastOnAxis[3], const double p[3]);

/**
 * Rows of a height-row image that the world box `bounds` can cover through the world-to-clip
 * matrix m (row-major 4x4, OpenGL conventions): the range of the projected corners, widened by
 * one row, clamped to the image. The whole image if a corner is behind the eye; empty if the box
 * projects entirely outside the image.
 */
RowRange RowsOfBox(const double bounds[6], const double m[16], int height);

/// As RowsOfBox() for the columns of a width-column image (the range is [Begin, End) columns).
RowRange ColumnsOfBox(const double bounds[6], const double m[16], int width);

/**
 * The ranks whose projected rows (stripe plus buffer zones, see ProjectedRows) intersect `rows`:
 * the stripes a brick must send a piece of its projected field to.
 */
std::vector<int> StripesReached(const RowRange& rows, const std::vector<int>& boundaries, int zone);

/**
 * Sort-last depth compositing of one piece of a projected field into a destination of n pixels:
 * where the piece's depth is smaller (nearer), its depth and its `channels` payload floats
 * (copied bitwise: a payload may hold packed bytes) replace the destination's; equal depths keep
 * the piece from the lower `rank` (deterministic whatever the arrival order). `dstRank` holds, per
 * pixel, the rank its value came from (start with -1 and depth 1). Depths that are not finite or
 * >= 1 are uncovered. Returns the number of pixels taken from the piece.
 */
std::size_t DepthComposite(float* dstDepth, float* dstPayload, int* dstRank, std::size_t n,
  const float* depth, const float* payload, int channels, int rank);
}

#endif
