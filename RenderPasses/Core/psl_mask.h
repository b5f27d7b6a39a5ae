// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file psl_mask.h
 * @brief Masking, as the built-in surface LIC's (MaskOnSurface, MaskThreshold, MaskColor,
 *        MaskIntensity): the specification of the projection's mask flag and of the shading of
 *        masked pixels.
 *
 * A pixel is masked where the magnitude of its vector is at most MaskThreshold (so that, with the
 * default 0, pixels without flow are masked). The magnitude is that of the vector's tangential
 * part in the screen plane (MaskOnSurface on: the view-space x and y of v - (v.n) n, n the unit
 * normal) or of the vector itself (off). A masked pixel gets no LIC: its colour is the lit
 * surface colour blended with MaskColor by MaskIntensity, rgb + I (MaskColor - rgb). Masking does
 * not stop the streamlines of other pixels.
 */
#ifndef psl_mask_h
#define psl_mask_h

#include <string>

namespace psl {
struct MaskParams
{
  bool OnSurface = true;               ///< the tangential vector's screen part, or the vector
  double Threshold = 0.0;              ///< masked where the magnitude <= this
  double Color[3] = { 0.5, 0.5, 0.5 }; ///< the mask colour, in [0, 1]
  double Intensity = 0.0;              ///< its weight, in [0, 1]
};

/// The magnitude the threshold is compared with; v and n in view coordinates.
double MaskMagnitude(const double v[3], const double n[3], bool onSurface);

/// Whether a pixel of that magnitude is masked (a non-finite magnitude is).
inline bool Masked(double magnitude, double threshold)
{
  return !(magnitude > threshold);
}

/// The colour of a masked pixel: rgb + Intensity (Color - rgb), clamped to [0, 1].
void MaskedColor(float rgb[3], const MaskParams& p);

/**
 * `p` with every value usable: a non-finite threshold becomes 0, the colour and the intensity are
 * clamped to [0, 1]; `warnings` gets a line for each value changed.
 */
MaskParams SanitizeMask(MaskParams p, std::string& warnings);
}

#endif
