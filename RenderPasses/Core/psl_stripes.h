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

/**
 * The rows beyond the shaded rows that each step of the LIC pipeline must compute, and the zone
 * of projected rows it needs, so that a stripe's pixels equal the whole image's. The steps, each
 * reading the previous one's output up to its reach:
 *   first LIC pass (reach BufferZoneRows(steps)) -> [enhanced: high-pass filter (1 row) ->
 *   second LIC pass (reach BufferZoneRows(EnhancedSecondPassSteps(steps)))] -> anti-aliasing
 *   (1 row a pass).
 * With scale <= 0 (buffer zones off) every margin is 0.
 */
struct LICMargins
{
  int FirstPass = 0;  ///< rows beyond the shaded rows where the first pass is computed
  int HighPass = 0;   ///< ... the high-pass filter (enhanced LIC)
  int SecondPass = 0; ///< ... the second pass (enhanced LIC), the input of the anti-aliasing
  int Halo = 0;       ///< rows beyond the owned rows of the first pass received from neighbours
  int Zone = 0;       ///< projected rows (vectors) needed beyond the shaded rows
};
/**
 * With `haloExchange` (enhanced LIC only) the first pass is computed on the owned rows alone and
 * the high-pass reads the Halo = HighPass + 1 rows beyond them from the ranks that own them
 * (PlanHalo()), so the zone is the larger of the first pass's reach and the halo instead of their
 * sum: Zone = max(BufferZoneRows(steps), Halo), FirstPass = 0. Without it (one process, or the
 * single-pass LIC) the first pass computes those rows itself: FirstPass = HighPass + 1,
 * Zone = FirstPass + BufferZoneRows(steps), Halo = 0.
 */
LICMargins LICPipelineMargins(int steps, double stepSize, double vmax, double scale, bool enhanced,
  int antiAliasPasses, bool haloExchange = false);

/// Rows a rank sends to or receives from one other rank.
struct RowTransfer
{
  int Peer = 0;
  RowRange Rows;
};

/// The first pass's rows a rank exchanges with the others (the enhanced LIC's halo).
struct HaloPlan
{
  std::vector<RowTransfer> Sends;    ///< its owned rows that other ranks' halos hold
  std::vector<RowTransfer> Receives; ///< its halo rows, each from the rank that owns them
};

/**
 * The halo exchange of rank `rank` for stripes `boundaries`: a rank with a non-empty stripe
 * needs the `halo` rows below its stripe (if any row lies below) and above it (if any lies
 * above), clamped to the image, from whichever ranks own them (several, where stripes are thinner
 * than the halo). Every rank derives the same transfers from the same boundaries, so the sends of
 * one are the receives of the others. Ascending by peer; nothing for halo <= 0.
 */
HaloPlan PlanHalo(const std::vector<int>& boundaries, int rank, int halo);

/// The halo of one rank's first pass in a frame: what it sends, what it receives.
struct HaloRows
{
  /// In: the owned rows' first-pass values, the stripe's width a row from its first owned row
  /// (null: the rank has none, its neighbours receive uncovered rows).
  const float* Own = nullptr;
  std::vector<RowTransfer> Received;    ///< out: the halo rows received
  std::vector<std::vector<float>> Data; ///< out: their values, the stripe's width a row
};

/// The steps each way of the enhanced LIC's second pass: half the first pass's, as the built-in.
inline int EnhancedSecondPassSteps(int steps)
{
  return steps / 2;
}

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
 * As above with unequal targets: rank r gets the fraction shares[r] of the total weight (shares
 * are normalised; invalid shares fall back to equal ones). Used to correct pixel counting with
 * measured per-rank costs.
 */
std::vector<int> BoundariesFromRowWeights(
  const std::vector<double>& rowWeight, const std::vector<double>& shares, int minHeight = 1);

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

/**
 * Time-based balancing with memory: a per-row cost density learned over frames. Each frame, the
 * time of each stripe, spread evenly over its rows, is blended into the density of those rows with
 * weight `rate` (rows measured for the first time take it as is), and the next boundaries invert
 * the cumulative density at equal intervals. Because the boundaries move from frame to frame, the
 * density gets finer than one value per stripe, which UpdateBoundariesFromTimes() cannot do; the
 * blending damps it, so that it settles instead of oscillating under temporal coherence.
 */
class TimeBalancer
{
public:
  /// Forget what was learned (also done automatically when the image height changes).
  void Reset();
  /**
   * Learn from the last frame (its boundaries and each rank's time in seconds; ranks with empty
   * stripes or unusable times are ignored) and return the next frame's boundaries.
   */
  std::vector<int> Update(const std::vector<int>& boundaries, const std::vector<double>& times,
    double rate = 0.5, int minHeight = 1);
  /**
   * As above, with a measured profile of each stripe: profiles[r] has one non-negative weight per
   * row of stripe r (e.g. its covered pixels in the last frame plus a small per-row cost), and the
   * stripe's time is spread over its rows in proportion to it instead of evenly. A profile of the
   * wrong length, or all zero, falls back to even spreading.
   */
  std::vector<int> Update(const std::vector<int>& boundaries, const std::vector<double>& times,
    const std::vector<std::vector<double>>& profiles, double rate = 0.5, int minHeight = 1);
  /**
   * As above, where part of each rank's time does not depend on its stripe: fixed[r] seconds of
   * times[r] (for example projecting the rank's own brick of a bricked field, or the root's other
   * props) stay with rank r wherever its stripe is. Only the rest is learned as per-row cost, and
   * the next boundaries give each rank rows worth (total / ranks - its fixed cost), so that fixed
   * plus row cost is equal across ranks (a rank whose fixed cost alone exceeds the mean gets a
   * stripe of minHeight). The fixed costs are measured, not learned: the last frame's are the
   * prediction (blending them over frames made them trail a rotating scene). An empty or
   * mis-sized `fixed` means none.
   */
  std::vector<int> UpdateWithFixedCosts(const std::vector<int>& boundaries,
    const std::vector<double>& times, const std::vector<std::vector<double>>& profiles,
    const std::vector<double>& fixed, double rate = 0.5, int minHeight = 1);
  /// The learned cost per row (seconds), empty before the first Update().
  const std::vector<double>& Density() const { return this->RowDensity; }
  /// The fixed cost per rank (seconds) of the last UpdateWithFixedCosts(), else empty.
  const std::vector<double>& FixedCosts() const { return this->Fixed; }

private:
  // Each rank's time less its fixed cost (which Fixed keeps), or the times as they are (Fixed
  // cleared) when `fixed` does not have one value a rank.
  std::vector<double> WithoutFixedCosts(
    const std::vector<double>& times, const std::vector<double>& fixed);
  // Blend `time` of the stripe [begin, end) into the rows' learned cost at `rate`, spread by
  // `profile` (one weight a row) or evenly.
  void LearnStripe(
    int begin, int end, double time, const std::vector<double>* profile, double rate);
  // The next frame's cost per row: the learned one, the mean where nothing was learned, plus a
  // small floor; empty while nothing has a positive cost.
  std::vector<double> PredictedDensity() const;

  std::vector<double> RowDensity;
  std::vector<unsigned char> Seen;
  std::vector<double> Fixed;
};

/**
 * Round the interior boundaries to multiples of `granularity` rows (the first and last stay 0 and
 * the height), keeping them non-decreasing. Rasterisers shade blocks of pixels (llvmpipe: 4x4), so
 * a stripe whose rows start or end inside a block pays for the whole block; with aligned boundaries
 * and buffer zones that are multiples of the granularity, every stripe's own rows start and end on
 * block rows of its render target.
 */
std::vector<int> AlignBoundaries(const std::vector<int>& boundaries, int granularity);

/// v rounded up to a multiple of granularity (v itself for granularity < 2).
int AlignUp(int v, int granularity);

/// mean / max of the values (1 for an empty or all-zero list): the load-balance efficiency.
double BalanceEfficiency(const std::vector<double>& perRank);

/// Quantise real boundaries (non-decreasing, from 0 to height) and enforce minHeight.
std::vector<int> QuantiseBoundaries(const std::vector<double>& b, int height, int minHeight);
}

#endif
