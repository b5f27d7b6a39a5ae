// SPDX-License-Identifier: BSD-3-Clause
/**
 * The LIC settings that every rank of a parallel frame must share: one list, one serialisation.
 *
 * The lists come from the plugin's one settings table (Plugin/make_representation_xml.py, CORE),
 * written to psl_settings_table.h: PSL_LIC_SETTINGS(X) and PSL_PARALLEL_FRAME_SETTINGS(X) expand
 * X(type, Name, default) once per shared setting, PSL_SETTING_RANGES(X) and
 * PSL_LOCAL_SETTING_RANGES(X) X(type, Name, min, max) once per clamped setting. The names are the
 * render pass's and vtkPSLParallelSettings' property names (Set<Name>): they keep their values in
 * one FrameSettings (their generated setters clamp with setting::Clamp and read and write it), so
 * the defaults there are theirs, and the root's settings travel to the other ranks as
 * FrameSettings::Count doubles (Write / Read) in the frame's first broadcast. Adding a setting to
 * the table adds it to the struct, the classes' storage and PrintSelf, the broadcast and the
 * comparison; the class's header declares its documented setter. The same table's ParaView
 * properties are checked against it (defaults and ranges).
 *
 * Enumerations are stored as int, with VTK's values where VTK has the setting (the table lists
 * them).
 */
#ifndef psl_frame_settings_h
#define psl_frame_settings_h

#include "psl_settings_table.h" // the lists, generated

#include <string>
#include <vector>

/// Every shared setting: the LIC's and the parallel frame's.
#define PSL_FRAME_SETTINGS(X) PSL_LIC_SETTINGS(X) PSL_PARALLEL_FRAME_SETTINGS(X)

namespace psl {

/// The ranges of PSL_SETTING_RANGES and PSL_LOCAL_SETTING_RANGES: range::<Name>Min and Max.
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
