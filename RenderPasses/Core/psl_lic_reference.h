// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file psl_lic_reference.h
 * @brief CPU reference line integral convolution (double precision).
 *
 * This is the specification of the GPU LIC stage (Shaders/psl_lic_fs.glsl): the same image-space
 * vector field, the same integrators, kernel, noise lookup and termination rules, computed in
 * double precision. Tests compare the GPU result against it.
 *
 * Conventions (shared with the shader):
 * - The field is a w x h image of 2D vectors in pixels per unit "time", row 0 at the bottom.
 *   Pixel (i, j) has its centre at (i + 0.5, j + 0.5).
 * - Vectors are interpolated bilinearly between texel centres, clamped at the image edges
 *   (GL_LINEAR with GL_CLAMP_TO_EDGE). Non-finite components read as zero.
 * - A streamline starts at the pixel centre and is integrated `Steps` times in each direction with
 *   step `StepSize` (pixels). Before each step, if the squared length of the vector at the current
 *   position is below StopEpsilon2 the streamline stops (critical point, zero field, background).
 *   After each step, if the position left the image the streamline stops.
 * - The noise is interpolated bilinearly between texel centres like the vectors (a continuous
 *   function of the position, so float and double streamlines read nearly the same values);
 *   negative texels (uncovered pixels of an enhanced-LIC input) read as 0.
 * - Kernel weight of sample s (s = 0 at the centre, -1..-Steps backward and 1..Steps forward
 *   along the vectors), KernelWeight(): box: 1; Hann: 0.5 * (1 + cos(pi * s / (Steps + 1)));
 *   animated (after Forssell and Cohen's phase-shifted ripple filter under a Hann window, one
 *   period each way): Hann(s) * (0.5 * (1 + cos(2 pi (s / (Steps + 1) + Phase))))^4. The fourth
 *   power narrows the ripple into pulses, so that the phase-independent part of the weights (the
 *   still streaks under the moving ones) is 0.27 of the kernel instead of 0.5. The pulses sit at
 *   s = (n - Phase) (Steps + 1): as the phase grows they move backward along the streamline, so
 *   the texture moves forward, by (Steps + 1) StepSize pixels per unit of phase with normalised
 *   vectors (a uniform speed) and that many units of time otherwise (a speed that follows the
 *   vector magnitude); the Hann window fades each pulse in and out. Phase 1 is phase 0.
 *   Oriented (Wegenkittl, Groeller and Purgathofer's OLIC): 1 - s / (Steps + 1) forward, 0
 *   backward; convolved with sparse droplets (DropletNoise()), each droplet draws a streak that
 *   brightens downstream up to its sharp head at the droplet, so the still image shows which way
 *   the flow goes.
 * - The intensity is sum(weight * noise) / sum(weight) over the samples actually taken, so a
 *   pixel always gets a defined value in [0, 1].
 */
#ifndef psl_lic_reference_h
#define psl_lic_reference_h

#include <cstdint>
#include <vector>

namespace psl {
enum class Integrator : int
{
  Euler = 0,
  RK2 = 1, ///< explicit midpoint
  RK4 = 2  ///< classical Runge-Kutta
};

enum class Kernel : int
{
  Box = 0,
  Hann = 1,
  Animated = 2, ///< the Hann window times a phase-shifted ripple (LICParams::Phase)
  Oriented = 3  ///< one-sided ramp, forward only (oriented LIC, on sparse droplet noise)
};

/// Squared vector length (pixels^2) below which a streamline stops. Shared with the shader.
constexpr double StopEpsilon2 = 1e-12;

struct LICParams
{
  int Steps = 20;        ///< integration steps in each direction
  double StepSize = 0.5; ///< pixels
  Integrator Method = Integrator::RK4;
  Kernel Weights = Kernel::Box;
  double Phase = 0.0; ///< the animated kernel's phase (any real number, taken modulo 1)
};

/// The kernel's weight of sample s (see the file description; s < 0: backward).
double KernelWeight(const LICParams& p, int s);

/// A phase taken modulo 1, in [0, 1) (a non-finite phase: 0).
double WrapPhase(double phase);

/// An image-space vector field and its coverage mask (nonzero = covered by LIC geometry).
struct VectorImage
{
  int Width = 0;
  int Height = 0;
  std::vector<float> Vectors;        ///< 2 floats per pixel, row-major, row 0 at the bottom
  std::vector<std::uint8_t> Covered; ///< 1 byte per pixel
};

/// Clamp an integer step count and a step size to what the LIC stage accepts.
/// Steps are clamped to [0, MaxSteps]; a step size that is not finite or <= 0 becomes `fallback`.
constexpr int MaxSteps = 1000;
LICParams SanitizeParams(LICParams p, double fallbackStep = 0.5);

/**
 * Line integral convolution of `noise` (w*h values in [0,1]) along `field`.
 * `out` is resized to w*h; covered pixels get the intensity, uncovered pixels get -1.
 */
void ReferenceLIC(
  const VectorImage& field, const float* noise, const LICParams& params, std::vector<float>& out);

/**
 * One integration step of the LIC stage from p (pixels) with signed step h: returns false if the
 * streamline stops (zero vector at p, or the new position left the image). Exposed for tests and
 * the error reports.
 */
bool Advance(const VectorImage& field, Integrator method, double h, double p[2]);

/// Min and max of the covered (value >= 0) pixels of an image. Returns false if none is covered.
bool CoveredRange(const std::vector<float>& img, double range[2]);

/// Contrast stretch of covered pixels to [0,1] with the given range (no-op if the range is < 1e-6).
void Stretch(std::vector<float>& img, const double range[2]);

/**
 * High-pass (sharpening) filter used as input of the enhanced second LIC pass, the built-in's
 * 3x3 kernel [-1 -1 -1; -1 9 -1; -1 -1 -1] (the identity plus 8 times the difference to the
 * neighbours' mean): hp = clamp(9 v - sum of the 8 neighbours, 0, 1). A pixel with a neighbour
 * that is uncovered or outside the image keeps its value (unfiltered), as the built-in keeps
 * pixels next to masked ones. Uncovered pixels stay -1.
 */
void HighPass(const std::vector<float>& img, int w, int h, std::vector<float>& out);

/// The largest number of anti-aliasing passes (larger values are clamped, with a warning).
constexpr int MaxAntiAliasPasses = 16;

/**
 * Anti-aliasing of a LIC image (the specification of AntiAlias, the built-in's): `passes` times
 * (clamped to [0, MaxAntiAliasPasses]) a horizontal then a vertical 3-tap filter with weights
 * (0.141421356, 0.707106781, 0.141421356) (their sum 0.99: each pass darkens by 1%, as the
 * built-in). A pixel whose taps include an uncovered pixel or leave the image keeps its value.
 * Uncovered pixels (< 0) stay.
 */
void AntiAlias(std::vector<float>& img, int w, int h, int passes);

/**
 * The enhanced LIC of `noise` along `field` (the specification of EnhancedLIC): the first pass
 * (ReferenceLIC with `p`), stretched to its robust range of covered pixels without factors
 * (StretchCovered(.., 0, 0), with `tail`: psl::ContrastTail) when `stretchFirst`
 * (psl::StretchesFirstPass), high-pass filtered
 * (HighPass), then convolved again along the same
 * field with EnhancedSecondPassSteps(p.Steps) steps each way. Uncovered pixels get -1.
 */
void ReferenceEnhancedLIC(const VectorImage& field, const float* noise, const LICParams& p,
  std::vector<float>& out, bool stretchFirst = true, double tail = 0.005);

/// White-noise bytes to their values (psl::WhiteNoiseValue), the LIC's input.
std::vector<float> NoiseToFloat(const std::vector<std::uint8_t>& bytes);
}

#endif
