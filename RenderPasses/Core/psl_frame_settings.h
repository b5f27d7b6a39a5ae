// SPDX-License-Identifier: BSD-3-Clause
/**
 * The LIC settings that every rank of a parallel frame must share: one list, one serialisation.
 *
 * PSL_FRAME_SETTINGS(X) expands X(type, Name) once per setting. The names are the render pass's
 * property names (vtkParallelSurfaceLICPass::Set<Name>), so the pass copies its members in and out
 * with the same list, and the root's settings travel to the other ranks as FrameSettings::Count
 * doubles (Write / Read) in the frame's first broadcast. Adding a setting here adds it to the
 * struct, the broadcast, the comparison and the pass's copy, with nothing else to edit.
 */
#ifndef psl_frame_settings_h
#define psl_frame_settings_h

#define PSL_FRAME_SETTINGS(X)                                                                      \
  X(int, NumberOfSteps)                                                                            \
  X(double, StepSize)                                                                              \
  X(bool, EnhancedLIC)                                                                             \
  X(int, EnhanceContrast)                                                                          \
  X(int, LoadBalancing)                                                                            \
  X(double, BufferZoneScale)                                                                       \
  X(int, MinimumStripeHeight)                                                                      \
  X(int, PixelCountFactor)                                                                         \
  X(bool, NormalizeVectors)                                                                        \
  X(double, MaxVectorMagnitude)                                                                    \
  X(bool, BrickedVectorField)                                                                      \
  X(bool, DistributedSurfaces)                                                                     \
  X(double, LowLICContrastEnhancementFactor)                                                       \
  X(double, HighLICContrastEnhancementFactor)                                                      \
  X(double, LowColorContrastEnhancementFactor)                                                     \
  X(double, HighColorContrastEnhancementFactor)                                                    \
  X(int, Integrator)                                                                               \
  X(int, Kernel)                                                                                   \
  X(int, ColorMode)                                                                                \
  X(double, LICIntensity)                                                                          \
  X(unsigned int, NoiseSeed)

namespace psl {

struct FrameSettings
{
#define PSL_FRAME_SETTING_FIELD(type, name) type name{};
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

} // namespace psl

#endif
