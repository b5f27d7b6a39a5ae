// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file psl_stripes.h
 * @brief Sort-first image decomposition: horizontal stripes, buffer zones and load balancing.
 *
 * An image of H rows (row 0 at the bottom, OpenGL order) is split into one horizontal stripe per
 * rank, described by boundaries 0 = B[0] <= B[1] <= ... <= B[n] = H: rank r owns rows
 * [B[r], B[r+1]). A stripe may be empty (more ranks than rows, or a minimum height that cannot be
 * met by every rank); a non-empty stripe has at least MinHeight rows whenever H >= n * MinHeight.
 *
 * Three ways to choose the boundaries (the reference's section 2.3):
 * - static: equal heights;
 * - pixel counting: a per-row weight (covered pixels of a down-sampled, unshaded render) is
 *   accumulated and the cumulative histogram is inverted at n equal intervals;
 * - time based: the per-rank stage times of the last frame define a cost density per row
 *   (t_r / h_r over stripe r); its cumulative function is inverted at equal intervals and the
 *   boundaries move a fraction `damping` of the way there, so that they converge without
 *   oscillating under temporal coherence.
 *
 * Buffer zones: the LIC of a pixel reads the vector field up to NumberOfSteps * StepSize * vmax
 * pixels away (plus one texel of bilinear support), so a stripe is projected with that many extra
 * rows on each side that has a neighbour stripe.
 */
#ifndef psl_stripes_h
#define psl_stripes_h

#include <vector>

namespace psl {
/// Rows [Begin, End).
struct RowRange
{
  int Begin = 0;
  int End = 0;
  int Size() const { return End > Begin ? End - Begin : 0; }
  bool Empty() const { return End <= Begin; }
};

/**
 * Buffer-zone height in rows: ceil(steps * stepSize * vmax * scale) + 1 (the +1 is the bilinear
 * interpolation's support). 0 when scale <= 0, steps <= 0 or the product is not finite.
 * With normalised vectors vmax = 1.
 */
int BufferZoneRows(int steps, double stepSize, double vmax = 1.0, double scale = 1.0);

/// Rows rank r owns.
RowRange StripeRows(const std::vector<int>& boundaries, int rank);

/**
 * Rows rank r projects: its stripe grown by `zone` rows towards each neighbour that exists
 * (a neighbour is the nearest non-empty stripe below / above), clamped to the image.
 * Empty for an empty stripe.
 */
RowRange ProjectedRows(const std::vector<int>& boundaries, int rank, int zone);

/// Equal stripes (respecting minHeight, see the file comment).
std::vector<int> StaticBoundaries(int height, int ranks, int minHeight = 1);

/**
 * Pixel counting: invert the cumulative per-row weight at equal intervals. `rowWeight` has one
 * entry per image row (use UpsampleRows for a down-sampled histogram). Falls back to static
 * stripes when the total weight is zero or not finite.
 */
std::vector<int> BoundariesFromRowWeights(
  const std::vector<double>& rowWeight, int ranks, int minHeight = 1);

/**
 * Expand a histogram of `rowsLow` down-sampled rows to `height` rows: each full-resolution row
 * gets the weight of the down-sampled row it falls in, divided by the rows per down-sampled row.
 */
std::vector<double> UpsampleRows(const std::vector<double>& low, int height);

/**
 * Time-based update: from the current boundaries and each rank's last stage time (seconds,
 * non-negative; ranks with empty stripes are ignored), move the boundaries `damping` (0..1] of the
 * way to those that equalise the estimated cost. Returns the new boundaries.
 */
std::vector<int> UpdateBoundariesFromTimes(const std::vector<int>& boundaries,
  const std::vector<double>& times, double damping = 0.5, int minHeight = 1);

/// mean / max of the values (1 for an empty or all-zero list): the load-balance efficiency.
double BalanceEfficiency(const std::vector<double>& perRank);

/// Quantise real boundaries (non-decreasing, from 0 to height) and enforce minHeight.
std::vector<int> QuantiseBoundaries(const std::vector<double>& b, int height, int minHeight);
}

#endif
