// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file psl_image_metrics.h
 * @brief Error statistics between two images over a set of covered pixels.
 *
 * Used by the tests (GPU LIC against the CPU reference, multi-rank against single-rank images) and
 * by the benchmarks. Values are in the images' own units (e.g. intensities in [0,1]).
 */
#ifndef psl_image_metrics_h
#define psl_image_metrics_h

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace psl {
struct ErrorStats
{
  std::size_t Count = 0;     ///< number of pixels compared
  double Mean = 0;           ///< mean absolute difference
  double P999 = 0;           ///< 99.9th percentile of the absolute difference
  double Max = 0;            ///< maximum absolute difference
  double FractionWithin = 0; ///< fraction of compared pixels with |a-b| <= Tolerance
  double Tolerance = 0;
  double WorstBandMean = 0; ///< largest mean absolute difference of any band of BandRows rows
  int WorstBandRow = -1;    ///< first row of that band
  int BandRows = 8;
  bool NonFinite = false; ///< true if either image had a NaN or Inf in a compared pixel

  std::string ToString() const;
};

/**
 * Compare a and b (w*h values, `channels` per pixel; every channel is compared) over the pixels
 * where mask is nonzero (mask may be null: all pixels). Bands are the row ranges
 * [r, r + bandRows) for r = 0, 1, ... (sliding); a band's mean is taken over its masked pixels.
 */
ErrorStats CompareImages(const float* a, const float* b, const std::uint8_t* mask, int w, int h,
  int channels = 1, double tolerance = 1.0 / 255.0, int bandRows = 8);

/// The p-th percentile (0..100) of values, by nearest rank. values is reordered.
double Percentile(std::vector<double>& values, double p);

/**
 * How far the texture of a square block moved from image `a` to image `b` (w x h, one value per
 * pixel, row 0 at the bottom): the shift d maximising the normalised cross-correlation of
 * b(x) with a(x - d) over the block of `size` pixels with its lower-left corner at (x0, y0), for
 * integer shifts up to maxShift in x and y, refined to a fraction of a pixel by a parabola
 * through the peak and its neighbours in each direction. Returns false (d untouched) when the
 * block, grown by maxShift + 1, leaves the image, when either block is flat, or when the peak is
 * on the border of the search window (the motion is larger than maxShift). The analysis of
 * psl.animated (the texture of the animated LIC moves along the flow).
 */
bool BlockShift(const float* a, const float* b, int w, int h, int x0, int y0, int size,
  int maxShift, double d[2]);
}

#endif
