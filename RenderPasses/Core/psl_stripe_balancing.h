// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file psl_stripe_balancing.h
 * @brief The stripe heights of a parallel frame: static, time based or pixel counting, and the
 *        update of the balancers from the ranks' measured work (the root's; no MPI).
 *
 * vtkPSLStripeCompositer moves the data (the count's reduction, the boundaries' broadcast, the
 * reports' gather); this class decides. The cost model of a row is its covered pixels (the LIC)
 * plus RowCost per pixel of width (the rows a stripe projects, shades and reads back whatever
 * they cover). Pixel counting gives each rank an equal part of the counted work less its own
 * fixed cost, corrected by psl::PixelCountBalancer's integral controller; time-based balancing
 * learns a per-row cost from the stripes' measured times (psl::TimeBalancer).
 */
#ifndef psl_stripe_balancing_h
#define psl_stripe_balancing_h

#include "psl_pixel_balancer.h"
#include "psl_stripes.h"

#include <map>
#include <string>
#include <vector>

namespace psl {

class StripeBalancing
{
public:
  /// The weight of one pixel of a row against one covered pixel: projecting, shading, reading
  /// back and encoding a background pixel costs about 0.25% of the LIC of a covered one
  /// (docs/design.md).
  static constexpr double RowCost = 0.0025;

  /**
   * Pixel counting (root): the boundaries of `ranks` stripes of an image `height` rows of
   * `width` pixels from the covered pixels per row of a count `countWidth` pixels wide
   * (`rows`, bottom row first), with stripes at least `minHeight` rows high.
   */
  std::vector<int> PixelCountPlan(const std::vector<double>& rows, int countWidth, int width,
    int height, int ranks, int minHeight);

  /// Time based: whether the last Update() left a plan for `ranks` stripes, and that plan; on
  /// the other ranks, the plan as the root broadcast it (SetTimePlan(), empty for none).
  bool HasTimePlan(int ranks) const;
  const std::vector<int>& TimePlan() const { return this->Next; }
  void SetTimePlan(const std::vector<int>& plan) { this->Next = plan; }

  /**
   * Root, after a frame: the balancers learn from each rank's CPU seconds per stage (`cpu`) and,
   * time based, its covered pixels per owned row (`profiles`), over the stripes `boundaries`;
   * `pixelCounting` / `timeBased` say which mode the frame used. Returns each rank's work (the
   * sum of its stages before the gather: what balancing equalises).
   */
  std::vector<double> Update(bool pixelCounting, bool timeBased, const std::vector<int>& boundaries,
    const std::vector<std::map<std::string, double>*>& cpu,
    const std::vector<std::vector<double>>& profiles, int width, double damping, int minHeight);

  /// The largest correction pixel counting applies to a rank (pixels), for the stage plan.
  double LargestCorrection() const { return this->Pixels.LargestCorrection(); }

private:
  TimeBalancer Time;
  PixelCountBalancer Pixels;
  std::vector<int> Next;    // the time-based plan for the next frame
  double EstimatedWork = 0; // pixel counting: the last plan's whole work (pixels)
};

} // namespace psl

#endif
