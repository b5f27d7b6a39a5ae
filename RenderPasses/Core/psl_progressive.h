// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file psl_progressive.h
 * @brief The progressive LIC of interactive frames: the quality that fits a frame budget.
 *
 * While the user drags the camera (ParaView's interactive, LOD renders), InteractiveLIC
 * PROGRESSIVE draws a cheaper LIC instead of dropping it: fewer integration steps, each longer
 * in proportion, so that the streaks keep their length (NumberOfSteps x StepSize pixels), in both
 * passes of the enhanced LIC when it is on, and no anti-aliasing. (The error report measured that
 * keeping the enhanced LIC's second pass pays: at 0.37x of the still LIC stage its image is within
 * 3.3/255 of the still frame's on average, where one pass at any step count stays 37/255 away.)
 * The fraction q of the steps kept is chosen from the budget B (a fraction of the last still
 * frame's time) with a cost model measured on the still frames: a still frame of T seconds of
 * which L in the LIC stage costs about T - L + q L P / S with q of the steps, where S and P are
 * the still and the progressive LIC's costs in single passes (1.5 with the enhanced LIC's
 * half-length second pass, plus 0.05 a pass of anti-aliasing for the still one); so
 * q = S (B T - (T - L)) / (P L), times a correction that each interactive frame's measured time
 * nudges towards the budget (the model leaves out what else changes, such as ParaView's LOD
 * geometry), clamped to [MinProgressiveFraction, 1]. The next still frame restores full quality.
 */
#ifndef psl_progressive_h
#define psl_progressive_h

#include "psl_frame_settings.h"

#include <string>

namespace psl {
/// What the still and the interactive frames measured (the root's; seconds).
struct ProgressiveModel
{
  double StillFrame = 0; ///< the last still frame
  double StillLIC = 0;   ///< ... its LIC stage
  double Correction = 1; ///< the measured interactive frames' correction of the model
  bool Valid = false;    ///< a still frame was measured
};

/// The quality of a progressive frame.
struct ProgressiveQuality
{
  int Steps = 0;        ///< integration steps each way
  double StepSize = 0;  ///< pixels (or units of time) a step: Steps x StepSize as the still's
  double Fraction = 1;  ///< of the still frame's steps
  double Predicted = 0; ///< the frame's predicted share of the still frame's time
  std::string Why;      ///< for the stage plan
};

constexpr double MinProgressiveFraction = 0.1;

/// The quality for the budget (a fraction of the still frame's time, clamped to [0.05, 1]).
ProgressiveQuality ChooseProgressive(
  const FrameSettings& still, const ProgressiveModel& m, double budget);

/// The settings of a progressive frame: `still` with q's steps and no anti-aliasing.
FrameSettings ProgressiveSettings(const FrameSettings& still, const ProgressiveQuality& q);

/// After a still frame of `frame` seconds (`lic` in the LIC stage).
void MeasuredStill(ProgressiveModel& m, double frame, double lic);

/// After a progressive frame of `frame` seconds for `budget`: the correction moves halfway (in
/// ratio) towards what would have met the budget, within [0.25, 4].
void MeasuredProgressive(ProgressiveModel& m, double frame, double budget);
}

#endif
