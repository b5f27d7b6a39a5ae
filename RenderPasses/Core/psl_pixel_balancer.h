// SPDX-License-Identifier: BSD-3-Clause
/**
 * Pixel-counting load balancing: each rank's share of a frame's counted pixels.
 *
 * Pixel counting predicts the LIC work of a stripe from its covered pixels (a coarse CPU or GPU
 * count, psl_coverage.h). What the count does not see (the root's other props and its count,
 * buffer-zone projection, per-pixel costs that vary across the image, a rank's own pieces) is
 * corrected from measurement:
 *
 * - fixed costs: each rank's stripe-independent time (its pieces' projection and packing, the
 *   root's count and other props) measured in the last frame and converted to pixels; a rank gets
 *   an equal part of (counted pixels + all fixed pixels) less its own fixed pixels;
 * - an integral controller: each frame, every rank's correction grows by Gain times its measured
 *   time's difference from the mean, in pixels, less the part that the change of the fixed costs
 *   already moves (without that, a new fixed cost was corrected twice: once as a fixed cost, once
 *   by the integral, an overshoot of the first frames). The corrections sum to zero and each stays
 * within BoundFraction of an equal share, so one bad measurement moves at most a bounded part of
 * the image.
 *
 * Times are converted to pixels with the frame's LIC cost of a counted pixel (the summed LIC time
 * over the counted pixels), so the controller's gain does not depend on the resolution or the
 * integrator. Gain 0.5 corrects half the measured imbalance a frame: with the plant "time =
 * share x cost + fixed" it settles geometrically (a factor 0.5 a frame) without overshoot;
 * 1 would correct it in one frame from exact measurements but amplifies measurement noise.
 */
#ifndef psl_pixel_balancer_h
#define psl_pixel_balancer_h

#include <vector>

namespace psl {

class PixelCountBalancer
{
public:
  /// Fraction of a rank's measured imbalance (time above the mean) corrected each frame.
  static constexpr double Gain = 0.5;
  /// Bound on each rank's correction, as a fraction of an equal share of the counted pixels.
  static constexpr double BoundFraction = 0.5;

  /// Forget the corrections and fixed costs (also done when the number of ranks changes).
  void Reset(int ranks);

  /**
   * The pixels each of `ranks` ranks should get of `countedPixels` (the frame's weighted count):
   * an equal part of the counted plus the fixed pixels, less the rank's fixed pixels and its
   * correction, never negative.
   */
  std::vector<double> Shares(double countedPixels, int ranks);

  /**
   * Learn from a frame that gave out `countedPixels`: each rank's time `times` (seconds), its
   * stripe-independent part `fixed` (seconds), and the ranks' summed LIC time `licSeconds`.
   * Ignored (returns false) when the sizes do not match the shares' or there is no LIC time.
   */
  bool Update(const std::vector<double>& times, const std::vector<double>& fixed, double licSeconds,
    double countedPixels);

  /// The largest |correction| in pixels (for the stage plan).
  double LargestCorrection() const;
  /// Each rank's correction in pixels (the integral term).
  const std::vector<double>& Corrections() const { return this->Correction; }
  /// Each rank's fixed cost in pixels from the last Update(), empty before it.
  const std::vector<double>& FixedPixels() const { return this->Fixed; }

private:
  std::vector<double> Correction;
  std::vector<double> Fixed;
};

} // namespace psl

#endif
