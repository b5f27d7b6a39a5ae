// SPDX-License-Identifier: BSD-3-Clause
/**
 * The LIC settings that every rank of a parallel frame must share: one list, one serialisation.
 *
 * PSL_FRAME_SETTINGS(X) expands X(type, Name, default) once per setting. The names are the render
 * pass's property names (vtkParallelSurfaceLICPass::Set<Name>): the pass keeps its values in one
 * FrameSettings (its setters and getters read and write it), so the defaults here are the pass's
 * defaults, and the root's settings travel to the other ranks as FrameSettings::Count doubles
 * (Write / Read) in the frame's first broadcast. Adding a setting here adds it to the struct,
 * the pass's storage and PrintSelf, the broadcast and the comparison; the pass's header declares
 * its documented setter. Plugin/make_representation_xml.py --check compares the ParaView
 * properties' and the representation's defaults with the defaults here (and their ranges with
 * PSL_SETTING_RANGES below).
 *
 * Enumerations are stored as int: EnhanceContrast 0 is ENHANCE_CONTRAST_OFF (VTK's values: 1
 * LIC, 3 colour, 4 both), LoadBalancing 2 PIXEL_COUNTING, Integrator 1 RK2, Kernel 0 BOX
 * (2 ANIMATED, 3 ORIENTED), ColorMode 0 BLEND.
 */
#ifndef psl_frame_settings_h
#define psl_frame_settings_h

#include <string>
#include <vector>

#define PSL_LIC_SETTINGS(X)                                                                        \
  X(int, NumberOfSteps, 40)                                                                        \
  X(double, StepSize, 0.25)                                                                        \
  X(bool, EnhancedLIC, true)                                                                       \
  X(int, EnhanceContrast, 0)                                                                       \
  X(bool, NormalizeVectors, true)                                                                  \
  X(double, MaxVectorMagnitude, 1e4)                                                               \
  X(double, LowLICContrastEnhancementFactor, 0.0)                                                  \
  X(double, HighLICContrastEnhancementFactor, 0.0)                                                 \
  X(double, LowColorContrastEnhancementFactor, 0.0)                                                \
  X(double, HighColorContrastEnhancementFactor, 0.0)                                               \
  X(int, Integrator, 1)                                                                            \
  X(int, Kernel, 0)                                                                                \
  X(double, AnimationPhase, 0.0)                                                                   \
  X(int, ColorMode, 0)                                                                             \
  X(double, LICIntensity, 0.8)                                                                     \
  X(double, MapModeBias, 0.0)                                                                      \
  X(int, AntiAlias, 0)                                                                             \
  X(int, NoiseGeneratorSeed, 1)                                                                    \
  X(bool, GenerateNoiseTexture, false)                                                             \
  X(int, NoiseType, 1)                                                                             \
  X(int, NoiseTextureSize, 128)                                                                    \
  X(int, NoiseGrainSize, 2)                                                                        \
  X(double, MinNoiseValue, 0.0)                                                                    \
  X(double, MaxNoiseValue, 0.8)                                                                    \
  X(int, NumberOfNoiseLevels, 1024)                                                                \
  X(double, ImpulseNoiseProbability, 1.0)                                                          \
  X(double, ImpulseNoiseBackgroundValue, 0.0)                                                      \
  X(bool, MaskOnSurface, true)                                                                     \
  X(double, MaskThreshold, 0.0)                                                                    \
  X(double, MaskColorRed, 0.5)                                                                     \
  X(double, MaskColorGreen, 0.5)                                                                   \
  X(double, MaskColorBlue, 0.5)                                                                    \
  X(double, MaskIntensity, 0.0)                                                                    \
  X(int, Masking, 0)                                                                               \
  X(bool, RobustContrast, false)

/// The parallel frame's shared settings (vtkPSLParallelSettings::Set<Name>).
#define PSL_PARALLEL_FRAME_SETTINGS(X)                                                             \
  X(int, LoadBalancing, 2)                                                                         \
  X(double, BufferZoneScale, 1.0)                                                                  \
  X(int, MinimumStripeHeight, 8)                                                                   \
  X(int, PixelCountFactor, 8)                                                                      \
  X(bool, BrickedVectorField, false)                                                               \
  X(bool, DistributedSurfaces, false)

/// Every shared setting: the LIC's and the parallel frame's.
#define PSL_FRAME_SETTINGS(X) PSL_LIC_SETTINGS(X) PSL_PARALLEL_FRAME_SETTINGS(X)

/**
 * PSL_SETTING_RANGES(X) expands X(type, Name, min, max) once per shared setting that the render
 * pass or vtkPSLParallelSettings clamps on Set<Name> (PSL_LOCAL_SETTING_RANGES: the ranges of
 * their settings that are not shared): one table of the ranges, which the setters read
 * (psl::setting::Clamp, psl::range) and
 * Plugin/make_representation_xml.py --check compares with the ParaView properties' domains and
 * the representation's clamps. Enumerations give their values' range (Integrator 0..2 EULER..RK4,
 * Kernel 0..3 BOX..ORIENTED, EnhanceContrast 0..4 VTK's OFF..BOTH, ColorMode 0..2, LoadBalancing
 * 0..2, InteractiveLIC 0..2).
 */
#define PSL_SETTING_RANGES(X)                                                                      \
  X(int, NumberOfSteps, 0, 1000)                                                                   \
  X(int, Integrator, 0, 2)                                                                         \
  X(int, Kernel, 0, 3)                                                                             \
  X(int, EnhanceContrast, 0, 4)                                                                    \
  X(double, LowLICContrastEnhancementFactor, 0.0, 1.0)                                             \
  X(double, HighLICContrastEnhancementFactor, 0.0, 1.0)                                            \
  X(double, LowColorContrastEnhancementFactor, 0.0, 1.0)                                           \
  X(double, HighColorContrastEnhancementFactor, 0.0, 1.0)                                          \
  X(int, ColorMode, 0, 2)                                                                          \
  X(double, LICIntensity, 0.0, 1.0)                                                                \
  X(double, MapModeBias, -1.0, 1.0)                                                                \
  X(int, LoadBalancing, 0, 2)                                                                      \
  X(double, BufferZoneScale, 0.0, 16.0)                                                            \
  X(int, MinimumStripeHeight, 1, 4096)                                                             \
  X(int, PixelCountFactor, 1, 64)                                                                  \
  X(int, Masking, 0, 1)

/// The ranges of the settings that are not shared with the other ranks (the pass's and
/// vtkPSLParallelSettings' own).
#define PSL_LOCAL_SETTING_RANGES(X)                                                                \
  X(double, TimeBalanceDamping, 0.05, 1.0)                                                         \
  X(int, InteractiveLIC, 0, 2)                                                                     \
  X(double, InteractiveBudget, 0.05, 1.0)                                                          \
  X(int, SleepWhileWaiting, -1, 1)

namespace psl {

/// The ranges of PSL_SETTING_RANGES: range::<Name>Min and range::<Name>Max.
namespace range {
#define PSL_SETTING_RANGE_CONSTANTS(type, name, lo, hi)                                            \
  constexpr type name##Min = lo;                                                                   \
  constexpr type name##Max = hi;
PSL_SETTING_RANGES(PSL_SETTING_RANGE_CONSTANTS)
PSL_LOCAL_SETTING_RANGES(PSL_SETTING_RANGE_CONSTANTS)
#undef PSL_SETTING_RANGE_CONSTANTS
} // namespace range

/**
 * A tag per shared setting (setting::<Name>) and Clamp(setting::<Name>(), v): `v` clamped to the
 * setting's range in PSL_SETTING_RANGES, or `v` itself for a setting without one. The setters that
 * PSL_LIC_SETTINGS and PSL_PARALLEL_FRAME_SETTINGS generate call it.
 */
namespace setting {
#define PSL_SETTING_TAG(type, name, value)                                                         \
  struct name                                                                                      \
  {                                                                                                \
  };
PSL_FRAME_SETTINGS(PSL_SETTING_TAG)
#undef PSL_SETTING_TAG
template<class Tag, class T>
T Clamp(Tag, T v)
{
  return v;
}
#define PSL_SETTING_CLAMP(type, name, lo, hi)                                                      \
  inline type Clamp(name, type v)                                                                  \
  {                                                                                                \
    return v < range::name##Min ? range::name##Min                                                 \
                                : (v > range::name##Max ? range::name##Max : v);                   \
  }
PSL_SETTING_RANGES(PSL_SETTING_CLAMP)
#undef PSL_SETTING_CLAMP
} // namespace setting

/// The definitions of cls::Set<name> (clamped by setting::Clamp, Modified() on a change) and
/// cls::Get<name> for a setting kept in `store.name`: the accessors the tables generate.
#define PSL_SETTING_ACCESSORS(cls, store, type, name)                                              \
  void cls::Set##name(type v)                                                                      \
  {                                                                                                \
    v = psl::setting::Clamp(psl::setting::name(), v);                                              \
    if (store.name != v)                                                                           \
    {                                                                                              \
      store.name = v;                                                                              \
      this->Modified();                                                                            \
    }                                                                                              \
  }                                                                                                \
  type cls::Get##name()                                                                            \
  {                                                                                                \
    return store.name;                                                                             \
  }

struct LICMargins;

struct FrameSettings
{
#define PSL_FRAME_SETTING_FIELD(type, name, value) type name = value;
  PSL_FRAME_SETTINGS(PSL_FRAME_SETTING_FIELD)
#undef PSL_FRAME_SETTING_FIELD

  /// The number of doubles Write() writes and Read() reads.
  static const int Count;

  /// Write the settings as Count doubles (ints and bools exactly: |values| < 2^53).
  void Write(double* out) const;
  /// Read Count doubles written by Write().
  void Read(const double* in);

  bool operator==(const FrameSettings& o) const;
  bool operator!=(const FrameSettings& o) const
  {
    return !(*this == o);
  }
};

/**
 * The LIC pipeline's margins and buffer zone for `s` (psl::LICPipelineMargins, psl_stripes.h): the
 * sanitised steps (psl::SanitizeParams, StepSize 0.25 where it is not usable), vmax 1 with
 * normalised vectors and MaxVectorMagnitude otherwise, BufferZoneScale, EnhancedLIC and the
 * AntiAlias passes (clamped to [0, psl::MaxAntiAliasPasses]); `haloExchange`: the enhanced LIC's
 * first pass exchanges its halo rows with the neighbour stripes (parallel frames).
 */
LICMargins MarginsOf(const FrameSettings& s, bool haloExchange = false);

/// Whether the enhanced LIC's second pass runs: EnhancedLIC on and a kernel other than ORIENTED
/// (a symmetric second pass would smear the oriented LIC's streaks both ways).
bool EnhancedLICRuns(const FrameSettings& s);

/**
 * Whether the enhanced LIC stretches its first pass to the full range before the high-pass: with
 * a LIC contrast stretch (EnhanceContrast LIC or LIC and Color), as the built-in does, or always
 * with RobustContrast (ours: crisper, harsher streaks; the noise's value range then has no
 * effect).
 */
bool StretchesFirstPass(const FrameSettings& s);

/**
 * The share of the values that saturates at each end of the stretches (psl::RobustBounds):
 * 0, the range from the least to the greatest value, as the built-in; with RobustContrast the
 * 0.5% and 99.5% quantiles (DefaultContrastTail): a few outliers do not hold the stretch back.
 */
double ContrastTail(const FrameSettings& s);

/**
 * Whether the LIC is stretched to its range before the shading: EnhanceContrast LIC or LIC and
 * Color, and ColorMode Lightness (which moves the colour's lightness around the LIC's middle).
 */
bool StretchesLIC(const FrameSettings& s);

/**
 * The settings of `s` that differ from their defaults but cannot change this frame's image, one
 * sentence each: the generated noise's controls while GenerateNoiseTexture is off, the value
 * range, levels and impulse controls under NoiseType Perlin (not used) or the range under the
 * LIC contrast stretch or the enhanced LIC (whose first pass is stretched: a linear change of the
 * noise is undone by either), MapModeBias under
 * ColorMode Blend, LICIntensity under Multiply, and the contrast factors of a stretch that is
 * off. The pass warns about each and lists them in the stage plan.
 */
std::vector<std::string> IneffectiveSettings(const FrameSettings& s);

} // namespace psl

#endif
