// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file psl_contrast.h
 * @brief Robust, parallel-friendly contrast stretch of LIC images and of HSL lightness.
 *
 * ParaView's built-in Surface LIC (VTK's vtkSurfaceLICInterface, vtkLineIntegralConvolution2D)
 * stretches the LIC intensity, and optionally the HSL lightness of the final colour, with
 *
 *   m' = m + Low * (M - m),  M' = M - High * (M - m),  v' = clamp((v - m') / (M' - m'), 0, 1)
 *
 * where [m, M] is the minimum and maximum over all valid fragments (an MPI min/max reduction in
 * parallel) and Low, High are the Low/High{LIC,Color}ContrastEnhancementFactor properties,
 * clamped to [0, 1] by their setters. Because m and M are extremes, one pixel decides the whole
 * image's mapping: a pixel that appears, disappears or changes (a rank boundary, a pixel at the
 * silhouette, one outlier streamline) makes every other pixel flicker.
 *
 * Here m and M are quantiles instead: the `tail` and `1 - tail` quantiles of a fixed-bin histogram
 * of the values. A histogram is a flat array of integer counts, so an MPI_Allreduce(MPI_SUM) of
 * the counts merges the histograms of all ranks, exactly (integer sums are associative) and in one
 * collective of fixed size whatever the image size. The quantiles interpolate linearly inside a
 * bin, so they are continuous in the counts: one pixel added, removed or moved changes m and M by
 * at most about (1 + tail) / c bin widths, c being the count of the bin the quantile falls in
 * (c - 1 for a removal from that bin); only where the quantile crosses a run of empty bins (a gap
 * in the values) does it jump, as any quantile must. With tail = 0 the quantiles are the lower edge
 * of the lowest and the upper edge of the highest non-empty bin: the built-in min/max up to one
 * bin (1/1024).
 *
 * Colour ("Color" in EnhanceContrast) works as in the built-in: the colour is converted to HSL,
 * its lightness L is stretched with the bounds of the lightness histogram, and converted back
 * (hue and saturation unchanged).
 */
#ifndef psl_contrast_h
#define psl_contrast_h

#include <array>
#include <cstddef>
#include <cstdint>
#include <vector>

namespace psl {
/**
 * What the contrast stretch applies to; the meaning of ParaView's EnhanceContrast property
 * ("Off", "LIC Only", "Color Only", "LIC and Color"). Note the numbering differs from VTK's
 * (ENHANCE_CONTRAST_OFF 0, _LIC 1, _COLOR 3, _BOTH 4, which ParaView's XML uses as values): use
 * ContrastModeFromVTK / ContrastModeToVTK where a VTK/ParaView value is read or written.
 */
enum class ContrastMode : int
{
  Off = 0,   ///< no stretch
  LIC = 1,   ///< "LIC Only": stretch the LIC intensity
  Color = 2, ///< "Color Only": stretch the HSL lightness of the final colour
  Both = 3   ///< "LIC and Color"
};

/// True for LIC and Both.
bool ContrastOnLIC(ContrastMode mode);
/// True for Color and Both.
bool ContrastOnColor(ContrastMode mode);
/// VTK's value to ContrastMode: 0 Off, 1 LIC, 3 Color, 4 Both; as in VTK, other values are clamped
/// into [0, 4] and 2 (no VTK mode) enables no stretch, so it reads as Off.
ContrastMode ContrastModeFromVTK(int vtkValue);
/// ContrastMode to VTK's value (0, 1, 3, 4).
int ContrastModeToVTK(ContrastMode mode);

/**
 * Histogram of values in [0, 1] with Bins equal bins: value v goes to bin floor(v * Bins), 1.0
 * to the last bin; values below 0 or above 1 are clamped into the end bins; NaN and +-Inf are
 * ignored.
 *
 * Parallel merge: Data() is the flat array of Size() counts (std::uint64_t, never overflowing in
 * practice). Summing it element-wise over ranks, e.g.
 *   MPI_Allreduce(MPI_IN_PLACE, h.Data(), int(h.Size()), MPI_UINT64_T, MPI_SUM, comm);
 * gives exactly Merge() of all ranks' histograms. Total is not part of that array: call
 * RecountTotal() after the reduction (RobustBounds() does not read Total, it sums the counts).
 */
struct ContrastHistogram
{
  static constexpr int Bins = 1024;
  std::array<std::uint64_t, Bins> Count{}; ///< values per bin
  std::uint64_t Total = 0;                 ///< sum of Count (values added)

  /// Count one value (see the struct comment for out-of-range and non-finite values).
  void Add(float v);
  /// Add other's counts to these (the histogram of the union of both sets of values).
  void Merge(const ContrastHistogram& other);
  /// Empty the histogram.
  void Clear();
  /// Set Total to the sum of Count (after summing Data() element-wise, e.g. an MPI reduction).
  void RecountTotal();
  /// The bin value v goes to, or -1 for a non-finite v.
  static int BinOf(float v);

  std::uint64_t* Data() { return Count.data(); }
  const std::uint64_t* Data() const { return Count.data(); }
  static constexpr std::size_t Size() { return static_cast<std::size_t>(Bins); }
};

/// The stretch [Lo, Hi] -> [0, 1]. Valid = false means identity (no stretch).
struct ContrastBounds
{
  double Lo = 0.0;
  double Hi = 1.0;
  bool Valid = false;
};

/// Default tail: the 0.5% darkest and brightest values saturate.
constexpr double DefaultContrastTail = 0.005;
/// A robust range (or a range after the factors) narrower than this gives Valid = false.
constexpr double MinContrastRange = 1e-6;

/**
 * Bounds of the stretch from a histogram.
 *
 * 1. Robust range [m, M]: the `tail` and `1 - tail` quantiles of the histogram (counts are taken
 *    as spread uniformly over their bin, so the quantile interpolates linearly inside a bin; the
 *    high quantile is computed from the top down, symmetrically). `tail` is clamped to [0, 0.49];
 *    a non-finite tail uses DefaultContrastTail. tail = 0 gives min/max up to a bin.
 * 2. The built-in's factors: m' = m + lowFactor * (M - m), M' = M - highFactor * (M - m), each
 *    factor clamped to [0, 1] (non-finite: 0) as ParaView's setters do.
 *
 * Valid = false (identity) when the histogram is empty, when both quantiles fall in the same bin
 * (a constant image: its range is not resolved by the histogram), when M - m < MinContrastRange,
 * or when m' >= M' - MinContrastRange (lowFactor + highFactor >= 1; the built-in divides by zero
 * or a negative range there).
 */
ContrastBounds RobustBounds(const ContrastHistogram& h, double lowFactor, double highFactor,
  double tail = DefaultContrastTail);

/// The mean of a histogram's values (its bins' centres weighted by their counts); 1/2 if empty.
double HistogramMean(const ContrastHistogram& h);

/// clamp((v - Lo) / (Hi - Lo), 0, 1); v itself when !b.Valid. NaN stays NaN.
float Stretch(float v, const ContrastBounds& b);

/**
 * Histogram of a LIC image: adds the n values of `lic` to h (h is not cleared, so tiles or
 * stripes can be accumulated), skipping negative values (the LIC target marks uncovered pixels
 * with -1) and non-finite ones.
 */
void LICHistogramOf(const float* lic, std::size_t n, ContrastHistogram& h);

/**
 * The same, leaving out the masked pixels too (`rgba`: the RGBA8 surface colours, whose alpha
 * below 128 flags a masked pixel), as the built-in leaves masked fragments out of its stretches:
 * a masked pixel shows no LIC. With rgba null, LICHistogramOf(lic, n, h).
 */
void LICHistogramOf(
  const float* lic, const unsigned char* rgba, std::size_t n, ContrastHistogram& h);

/**
 * The specification of the pass's LIC contrast stretch on one image (the CPU reference): the
 * robust bounds of the histogram of its covered (non-negative) values with the given factors,
 * applied to every covered value (uncovered ones are left as they are); `tail` as RobustBounds'.
 * Returns the bounds.
 * With `rgba` (the surface colours, see LICHistogramOf()), masked pixels are left out of the
 * histogram (and stretched all the same).
 */
ContrastBounds StretchCovered(std::vector<float>& img, double lowFactor, double highFactor,
  const unsigned char* rgba = nullptr, double tail = DefaultContrastTail);

/**
 * RGB -> HSL, all components in [0, 1] (H in [0, 1), a fraction of the colour wheel; red 0,
 * green 1/3, blue 2/3). Standard formulas (as VTK's surface LIC shaders): L = (max + min) / 2,
 * S = (max - min) / (max + min) for L < 0.5, (max - min) / (2 - max - min) otherwise, H and S 0
 * for a grey. Inputs are clamped to [0, 1] (non-finite: 0). Computed in double; HSLToRGB of the
 * result gives the input back within 1e-6.
 */
void RGBToHSL(const float rgb[3], float hsl[3]);
/// HSL -> RGB, the inverse of RGBToHSL (H taken modulo 1, S and L clamped to [0, 1]).
void HSLToRGB(const float hsl[3], float rgb[3]);
/// HSL lightness (max + min) / 2 of a colour (clamped to [0, 1] first, like RGBToHSL).
float Lightness(const float rgb[3]);

/**
 * "Color" contrast: convert to HSL, replace L by Stretch(L, b), convert back. Hue and saturation
 * are kept. Leaves rgb bit-for-bit unchanged when !b.Valid.
 */
void StretchLightness(float rgb[3], const ContrastBounds& b);

/**
 * ParaView's ColorMode "Multiply" (VTK COLOR_MODE_MAP, shader vtkSurfaceLICInterface_SC.glsl):
 * the scalar colour is multiplied by f = clamp(lic + bias, 0, 1):
 *   rgb' = f * rgb,
 * which scales the HSL lightness the same way (L' = f * L, as max and min scale with f) and
 * keeps the hue. `bias` is MapModeBias, clamped to [-1, 1] as its setter does (default 0: the
 * LIC alone modulates the colour; > 0 brightens, < 0 darkens). Uncovered pixels (lic < 0) are
 * the caller's to skip; a non-finite lic or bias leaves rgb unchanged.
 */
void MapLICOntoLightness(float rgb[3], float lic, float bias);

/**
 * sRGB (D65, each channel clamped to [0, 1]) to CIELAB: L* in [0, 100], a*, b*; and back
 * (LabToRGB clamps the result to [0, 1]). Computed in float, as the shading's GLSL does.
 */
void RGBToLab(const float rgb[3], float lab[3]);
void LabToRGB(const float lab[3], float rgb[3]);

/**
 * ColorMode 2 "Lightness" (ours, beyond the built-in): the LIC modulates only the CIELAB lightness
 * of the surface colour, keeping its hue and chroma, so that the colour map stays readable:
 *   L' = clamp(L + 100 intensity (lic - center), 0, 100), a* and b* kept,
 * and where (L', a*, b*) lies outside the sRGB gamut the chroma is reduced (hue and L' kept) to
 * the gamut's edge (bisection). The pass stretches the LIC to its range for this mode
 * (psl::StretchesLIC) and passes the stretched LIC's mean as `center`, so that the mean lightness
 * over the streaks is the colour's own; intensity 1 swings the lightness by +-50 units about it.
 */
void LICOntoCIELightness(float rgb[3], float lic, float intensity, float center = 0.5f);

/**
 * What the shading writes for a covered pixel (the specification of psl_shade_fs.glsl, the
 * built-in's vtkSurfaceLICInterface_SC.glsl): the lit surface colour `rgb` and the stretched LIC
 * value `lic` in [0, 1] combined by `colorMode`:
 *  - 0 Blend: rgb + intensity (lic - rgb) (LICIntensity: 0 the surface, 1 the LIC grey);
 *  - 1 Multiply: MapLICOntoLightness(rgb, lic, bias) (MapModeBias; LICIntensity is not used,
 *    as in the built-in);
 *  - 2 Lightness: LICOntoCIELightness(rgb, lic, intensity, center);
 * each channel clamped to [0, 1].
 */
void ShadeColor(
  float rgb[3], float lic, int colorMode, float intensity, float bias, float center = 0.5f);

/**
 * The colour contrast's histogram: adds to h the HSL lightness of what the shading writes at each
 * of n pixels: ShadeColor() of the RGBA8 surface colour `rgba` and the stretched LIC value `lic`
 * (Stretch(lic, licStretch); pixels with lic < 0 or NaN are uncovered and skipped, and masked
 * pixels, alpha below 128, are left out as the built-in leaves them out).
 */
void BlendedLightnessHistogram(const float* lic, const unsigned char* rgba, std::size_t n,
  const ContrastBounds& licStretch, int colorMode, double intensity, double bias,
  ContrastHistogram& h, double center = 0.5);
}

#endif
