#!/usr/bin/python3
"""The plugin's settings in one file: the render pass's settings (CORE: list, type, name,
default, range, doc) and the ParaView properties (PROPS: type, name, default, domain, label,
doc; their representation side in CXX). It writes:
- RenderPasses/Core/psl_settings_table.h: the X-macro lists from which the render pass and
  vtkPSLParallelSettings generate their accessors (clamped to the ranges) and initial values, and
  psl::FrameSettings its fields and serialisation (psl_frame_settings.h);
- docs/pass-api.md's settings table (between its markers);
- Plugin/Representation.xml: the "Parallel Surface LIC" representation proxy and its extensions
  of ParaView's geometry, unstructured-grid, uniform-grid and structured-grid representations (one
  template, so the four stay identical);
- Plugin/Representation/vtkPSLRepresentationSettings.h: the X-macro list from which
  vtkPSLRepresentation declares its members, setters and getters and hands them to the pass.
Run after editing the tables:
  /usr/bin/python3 Plugin/make_representation_xml.py          (write all four)
  /usr/bin/python3 Plugin/make_representation_xml.py --check  (exit 1 if one is out of date)
Both also stop when a property's default differs between PROPS, the representation's member
(CXX) and the pass's setting (CORE), or a range between PROPS' domains, the representation's
clamps and CORE's."""
import os
import re
import sys

# The render pass's settings: (list, C++ type, Name, default, (min, max) or None, doc). The lists:
# "lic", the LIC's settings of vtkParallelSurfaceLICPass (Set<Name>) that every rank of a frame
# shares; "parallel", the parallel frame's shared settings (vtkPSLParallelSettings::Set<Name>);
# "pass" and "parallel-own", the two classes' settings that each rank keeps for itself. A setting
# with a range is clamped to it on Set<Name>. Enumerations are stored as int with VTK's values
# where VTK has the setting. The docs are one line each (docs/pass-api.md's generated table); the
# classes' headers and docs/pass-api.md say more.
CORE = [
    ("lic", "int", "NumberOfSteps", "40", ("0", "1000"),
     "integration steps in each direction along a streamline"),
    ("lic", "double", "StepSize", "0.25", None,
     "integration step in pixels (not positive and finite: 0.25, with a warning)"),
    ("lic", "bool", "EnhancedLIC", "true", None,
     "a second pass of half the steps over the high-pass filtered first one"),
    ("lic", "int", "EnhanceContrast", "0", ("0", "4"),
     "ContrastModes, VTK's: ENHANCE_CONTRAST_OFF 0, _LIC 1, _COLOR 3, _BOTH 4"),
    ("lic", "bool", "NormalizeVectors", "true", None,
     "integrate the unit image-space direction (off: the velocity, clamped)"),
    ("lic", "double", "MaxVectorMagnitude", "1e4", None,
     "clamp of the projected velocity with NormalizeVectors off"),
    ("lic", "double", "LowLICContrastEnhancementFactor", "0.0", ("0.0", "1.0"),
     "share of the LIC's range trimmed from its bottom before the stretch"),
    ("lic", "double", "HighLICContrastEnhancementFactor", "0.0", ("0.0", "1.0"),
     "share of the LIC's range trimmed from its top before the stretch"),
    ("lic", "double", "LowColorContrastEnhancementFactor", "0.0", ("0.0", "1.0"),
     "share of the lightness's range trimmed from its bottom before the colour stretch"),
    ("lic", "double", "HighColorContrastEnhancementFactor", "0.0", ("0.0", "1.0"),
     "share of the lightness's range trimmed from its top before the colour stretch"),
    ("lic", "int", "Integrator", "1", ("0", "2"), "IntegratorType: EULER 0, RK2 1, RK4 2"),
    ("lic", "int", "Kernel", "0", ("0", "3"), "KernelType: BOX 0, HANN 1, ANIMATED 2, ORIENTED 3"),
    ("lic", "double", "AnimationPhase", "0.0", None,
     "the ANIMATED kernel's phase, taken modulo 1"),
    ("lic", "int", "ColorMode", "0", ("0", "2"), "ColorModeType: BLEND 0, MULTIPLY 1, LIGHTNESS 2"),
    ("lic", "double", "LICIntensity", "0.8", ("0.0", "1.0"),
     "weight of the LIC against the surface colour (BLEND, LIGHTNESS)"),
    ("lic", "double", "MapModeBias", "0.0", ("-1.0", "1.0"),
     "MULTIPLY: added to the LIC before it scales the colour"),
    ("lic", "int", "AntiAlias", "0", None,
     "smoothing passes over the LIC (more than 16: 16, with a warning)"),
    ("lic", "int", "NoiseGeneratorSeed", "1", None, "seed of the screen-anchored white noise"),
    ("lic", "bool", "GenerateNoiseTexture", "false", None,
     "the built-in's generated noise (the settings below) instead of the white noise"),
    ("lic", "int", "NoiseType", "1", None, "generated noise: 0 uniform, 1 Gaussian, 2 Perlin"),
    ("lic", "int", "NoiseTextureSize", "128", None,
     "generated noise: the pattern's period in pixels (2..4096 at render time)"),
    ("lic", "int", "NoiseGrainSize", "2", None, "generated noise: pixels per grain"),
    ("lic", "double", "MinNoiseValue", "0.0", None, "generated noise: the lowest value"),
    ("lic", "double", "MaxNoiseValue", "0.8", None, "generated noise: the highest value"),
    ("lic", "int", "NumberOfNoiseLevels", "1024", None,
     "generated noise: the values between the lowest and the highest"),
    ("lic", "double", "ImpulseNoiseProbability", "1.0", None,
     "generated noise: the probability that a grain takes a value"),
    ("lic", "double", "ImpulseNoiseBackgroundValue", "0.0", None,
     "generated noise: the value of the grains without one"),
    ("lic", "bool", "MaskOnSurface", "true", None,
     "mask by the vector's screen part along the surface (off: the vector)"),
    ("lic", "double", "MaskThreshold", "0.0", None,
     "pixels whose compared value is at most this get no LIC"),
    ("lic", "double", "MaskColorRed", "0.5", None, "the mask colour's red"),
    ("lic", "double", "MaskColorGreen", "0.5", None, "the mask colour's green"),
    ("lic", "double", "MaskColorBlue", "0.5", None, "the mask colour's blue"),
    ("lic", "double", "MaskIntensity", "0.0", None, "weight of the mask colour on masked pixels"),
    ("lic", "int", "Masking", "0", ("0", "1"),
     "what MaskThreshold is compared with: 0 the vectors, 1 the array MaskArrayName"),
    ("lic", "bool", "RobustContrast", "false", None,
     "ours: the first pass always stretched, every stretch over the 0.5%..99.5% range"),
    ("pass", "bool", "InteractiveRender", "false", None,
     "this frame is an interactive (LOD) one (the caller's, alike on every rank)"),
    ("pass", "bool", "UseLICForLOD", "false", None,
     "the built-in's control: on turns INTERACTIVE_PLAIN into the still LIC"),
    ("pass", "int", "InteractiveLIC", "1", ("0", "2"),
     "InteractiveLICMode: INTERACTIVE_STILL 0, _PLAIN 1, _PROGRESSIVE 2"),
    ("pass", "double", "InteractiveBudget", "0.3", ("0.05", "1.0"),
     "PROGRESSIVE: the interactive frame's time as a share of the last still frame's"),
    ("pass", "bool", "MeasureStageTimes", "false", None,
     "every stage ends with glFinish(), so that its time is its own work"),
    ("parallel", "int", "LoadBalancing", "2", ("0", "2"),
     "LoadBalancingType: STATIC_STRIPES 0, TIME_BASED 1, PIXEL_COUNTING 2"),
    ("parallel", "double", "BufferZoneScale", "1.0", ("0.0", "16.0"),
     "scale of the rows each rank projects beyond its stripe (0 shows the seams)"),
    ("parallel", "int", "MinimumStripeHeight", "8", ("1", "4096"), "smallest stripe, in rows"),
    ("parallel", "int", "PixelCountFactor", "8", ("1", "64"),
     "pixel counting renders the coverage at 1/factor per dimension"),
    ("parallel", "bool", "BrickedVectorField", "false", None,
     "each rank holds a brick of the vector volume (sort-last exchange of the field)"),
    ("parallel", "bool", "DistributedSurfaces", "false", None,
     "each rank holds its own pieces of the surfaces (sort-last exchange of the field)"),
    ("parallel-own", "bool", "StripeCompositing", "true", None,
     "off: every rank renders the whole view of what it holds (no stripes)"),
    ("parallel-own", "double", "TimeBalanceDamping", "0.75", ("0.05", "1.0"),
     "time-based balancing: weight of the last frame in the learned per-row cost"),
    ("parallel-own", "bool", "CompressStripes", "true", None,
     "send only covered pixels, LZ4-compressed and checksummed"),
    ("parallel-own", "int", "SleepWhileWaiting", "-1", ("-1", "1"),
     "nap instead of spinning before collectives: 1 on, 0 off, -1 on oversubscribed hosts"),
    ("parallel-own", "bool", "OtherPropsOnEveryRank", "false", None,
     "the other props are drawn on every rank (not only the root)"),
]

# (xml type, name, command, default, domain, label, documentation); names shared with the
# built-in Surface LIC representation are linked to its properties (same value, same Python name).
SHARED = ["SelectInputVectors", "NumberOfSteps", "StepSize", "NormalizeVectors", "ColorMode",
          "LICIntensity", "EnhanceContrast", "LowLICContrastEnhancementFactor",
          "HighLICContrastEnhancementFactor", "LowColorContrastEnhancementFactor",
          "HighColorContrastEnhancementFactor", "EnhancedLIC", "NoiseGeneratorSeed", "MapModeBias",
          "AntiAlias", "GenerateNoiseTexture", "NoiseType", "NoiseTextureSize", "NoiseGrainSize",
          "MinNoiseValue", "MaxNoiseValue", "NumberOfNoiseLevels", "ImpulseNoiseProbability",
          "ImpulseNoiseBackgroundValue", "UseLICForLOD", "MaskOnSurface", "MaskThreshold",
          "MaskColor", "MaskIntensity"]

PROPS = [
    ("Int", "NumberOfSteps", "SetNumberOfSteps", "40", '<IntRangeDomain name="range" min="0" max="1000" />',
     "Number Of Steps", "Integration steps in each direction along a streamline (0 to 1000). More steps give longer streaks, a wider buffer zone between stripes, and cost LIC time in proportion. Default 40."),
    ("Double", "StepSize", "SetStepSize", "0.25", '<DoubleRangeDomain name="range" min="0.01" max="10" />',
     "Step Size", "Integration step in pixels (with normalised vectors). Default 0.25."),
    ("Int", "NormalizeVectors", "SetNormalizeVectors", "1", '<BooleanDomain name="bool" />',
     "Normalize Vectors", "Integrate the unit image-space direction (streak length independent of the flow's speed). Off: the projected velocity, clamped to Max Vector Magnitude. Default on."),
    ("Int", "ColorMode", "SetLICColorMode", "0", '<EnumerationDomain name="enum"><Entry text="Blend" value="0" /><Entry text="Multiply" value="1" /><Entry text="Lightness" value="2" /></EnumerationDomain>',
     "Color Mode", "How the LIC is combined with the surface colour: Blend mixes the colour with the LIC grey by LIC Intensity; Multiply scales the colour by the LIC plus Map Mode Bias, clamped to [0, 1] (LIC Intensity is not used), both as the built-in; Lightness (ours) moves only the colour's CIELAB lightness by LIC Intensity, keeping its hue and chroma, so that the colour map stays readable. Default Blend."),
    ("Double", "MapModeBias", "SetMapModeBias", "0", '<DoubleRangeDomain name="range" min="-1" max="1" />',
     "Map Mode Bias", "Color Mode Multiply: added to the LIC before it scales the colour (positive brightens, negative darkens; the built-in offers -0.25 to 0.25). Default 0."),
    ("Double", "LICIntensity", "SetLICIntensity", "0.8", '<DoubleRangeDomain name="range" min="0" max="1" />',
     "LIC Intensity", "Weight of the LIC against the surface colour (0 to 1). Default 0.8."),
    ("Int", "LICIntegrator", "SetIntegrator", "1", '<EnumerationDomain name="enum"><Entry text="Euler" value="0" /><Entry text="RK2" value="1" /><Entry text="RK4" value="2" /></EnumerationDomain>',
     "Integrator", "Streamline integrator. Default RK2: at the default step size as close to a converged LIC as RK4, at 2/3 of its time; Euler is the cheapest, RK4 the most accurate per step."),
    ("Int", "LICKernel", "SetKernel", "0", '<EnumerationDomain name="enum"><Entry text="Box" value="0" /><Entry text="Hann" value="1" /></EnumerationDomain>',
     "Convolution Kernel", "Weights of the noise samples along a streamline. Default Box."),
    ("Int", "OrientedLIC", "SetOrientedLIC", "0", '<BooleanDomain name="bool" />',
     "Oriented LIC (Direction Cue)", "A still image that shows which way the flow goes (Wegenkittl, Groeller and Purgathofer's oriented LIC): sparse droplets convolved with a one-sided ramp, so that each draws a streak brightening downstream up to its head. Over its own droplets unless Generate Noise Texture is on (then the generated noise: make it sparse with Impulse Noise Probability). Forward integration only (about half the LIC time); the enhanced LIC's second pass is not run for it. Replaces the Convolution Kernel and Animate LIC while on. Default off."),
    ("Int", "AnimateLIC", "SetAnimateLIC", "0", '<BooleanDomain name="bool" />',
     "Animate LIC", "Animated LIC (after Forssell and Cohen): the streaks' texture moves along the flow as the phase advances, at a uniform speed with Normalize Vectors on and at a speed that follows the vector magnitude otherwise; (Number Of Steps + 1) x Step Size pixels (or units of time) per cycle. The phase is Animation Phase plus the view time divided by Animation Period, so an animation (Save Animation) moves the streaks and loops seamlessly over a whole number of periods. Replaces the Convolution Kernel while on. Default off."),
    ("Double", "AnimationPhase", "SetAnimationPhase", "0", '<DoubleRangeDomain name="range" />',
     "Animation Phase", "The animated LIC's phase (any real number, taken modulo 1: phase 1 is phase 0), added to the view time's share. Only the animated LIC reads it. Default 0."),
    ("Double", "AnimationPeriod", "SetAnimationPeriod", "1", '<DoubleRangeDomain name="range" min="0" />',
     "Animation Period", "The view time of one cycle of the animated LIC (0: the phase does not follow the time). For a loop of N frames, animate the view time over [0, (N - 1) / N] in N frames (or over [0, 1] with a period of N / (N - 1)). Default 1."),
    ("Double", "MaxVectorMagnitude", "SetMaxVectorMagnitude", "10000", '<DoubleRangeDomain name="range" min="0" />',
     "Max Vector Magnitude", "Clamp of the projected velocity (pixels per unit time) when Normalize Vectors is off; it also sizes the buffer zones then. Default 10000."),
    ("Int", "EnhanceContrast", "SetEnhanceContrast", "0", '<EnumerationDomain name="enum"><Entry text="Off" value="0" /><Entry text="LIC Only" value="1" /><Entry text="Color Only" value="3" /><Entry text="LIC and Color" value="4" /></EnumerationDomain>',
     "Enhance Contrast", "Stretch the LIC (LIC Only), the HSL lightness of the final colour (Color Only), or both, to the full range: the robust range (0.5% to 99.5% quantiles) of a histogram of every rank's covered pixels, trimmed by the Low/High factors. The built-in's modes, values and default (the link from the built-in's property carries only changes of its value, so the defaults must agree). Default Off."),
    ("Double", "LowLICContrastEnhancementFactor", "SetLowLICContrastEnhancementFactor", "0", '<DoubleRangeDomain name="range" min="0" max="1" />',
     "Low LIC Contrast Enhancement Factor", "Fraction of the LIC's robust range trimmed from its bottom before the stretch (0 to 1). Default 0."),
    ("Double", "HighLICContrastEnhancementFactor", "SetHighLICContrastEnhancementFactor", "0", '<DoubleRangeDomain name="range" min="0" max="1" />',
     "High LIC Contrast Enhancement Factor", "Fraction of the LIC's robust range trimmed from its top before the stretch (0 to 1). Default 0."),
    ("Double", "LowColorContrastEnhancementFactor", "SetLowColorContrastEnhancementFactor", "0", '<DoubleRangeDomain name="range" min="0" max="1" />',
     "Low Color Contrast Enhancement Factor", "Fraction of the lightness's robust range trimmed from its bottom before the colour stretch (0 to 1). Default 0."),
    ("Double", "HighColorContrastEnhancementFactor", "SetHighColorContrastEnhancementFactor", "0", '<DoubleRangeDomain name="range" min="0" max="1" />',
     "High Color Contrast Enhancement Factor", "Fraction of the lightness's robust range trimmed from its top before the colour stretch (0 to 1). Default 0."),
    ("Int", "EnhancedLIC", "SetEnhancedLIC", "1", '<BooleanDomain name="bool" />',
     "Enhanced (2-Pass) LIC", "A second LIC pass (half the steps) over the high-pass filtered first one, for crisper streaks, as the built-in's; seam-free across ranks. Default on, as the built-in's (it costs about 1.5x the LIC stage)."),
    ("Int", "RobustContrast", "SetRobustContrast", "0", '<BooleanDomain name="bool" />',
     "Robust Contrast", "Ours: the crisper, harsher look of this plugin before December 2026: the enhanced LIC's first pass always stretched to the full range, and every contrast stretch over the robust range (0.5% of the values saturating at each end; the noise's value range then has no visible effect). Off: as the built-in, which stretches the first pass only under Enhance Contrast LIC Only or LIC and Color, and its stretches from the least to the greatest value. Default off."),
    ("Int", "AntiAlias", "SetAntiAlias", "0", '<IntRangeDomain name="range" min="0" max="5" />',
     "Anti-Alias", "Smoothing passes over the LIC (a 3-tap filter each way, as the built-in's; each darkens by 1%), before the contrast stretch; seam-free across ranks (the buffer zones grow by a row a pass). More than 16 are clamped, with a warning. Default 0."),
    ("Int", "GenerateNoiseTexture", "SetGenerateNoiseTexture", "0", '<BooleanDomain name="bool" />',
     "Generate Noise Texture", "Off: the LIC convolves screen-anchored white noise (Noise Generator Seed). On: the noise the following controls describe, as the built-in's generator, evaluated per screen pixel so that it is the same on every rank. Default off."),
    ("Int", "NoiseType", "SetNoiseType", "1", '<EnumerationDomain name="enum"><Entry text="Uniform" value="0" /><Entry text="Gaussian" value="1" /><Entry text="Perlin" value="2" /></EnumerationDomain>',
     "Noise Type", "Generated noise: uniform, Gaussian, or Perlin (octaves of Gaussian grains up to Noise Grain Size; the value range, levels and impulse controls do not apply). Default Gaussian."),
    ("Int", "NoiseTextureSize", "SetNoiseTextureSize", "128", '<IntRangeDomain name="range" min="2" max="4096" />',
     "Noise Texture Size", "Generated noise: the period of the pattern in pixels (the built-in tiles a texture of this size over the screen); 2 to 4096, clamped with a warning. Default 128."),
    ("Int", "NoiseGrainSize", "SetNoiseGrainSize", "2", '<IntRangeDomain name="range" min="1" max="4096" />',
     "Noise Grain Size", "Generated noise: pixels per grain (a block with one value); at most the texture size and the view, clamped with a warning. Default 2."),
    ("Double", "MinNoiseValue", "SetMinNoiseValue", "0", '<DoubleRangeDomain name="range" min="0" max="1" />',
     "Min Noise Value", "Generated noise: the lowest value. Default 0."),
    ("Double", "MaxNoiseValue", "SetMaxNoiseValue", "0.8", '<DoubleRangeDomain name="range" min="0" max="1" />',
     "Max Noise Value", "Generated noise: the highest value. Default 0.8."),
    ("Int", "NumberOfNoiseLevels", "SetNumberOfNoiseLevels", "1024", '<IntRangeDomain name="range" min="1" max="4096" />',
     "Number Of Noise Levels", "Generated noise: the number of values between the min and the max. Default 1024."),
    ("Double", "ImpulseNoiseProbability", "SetImpulseNoiseProbability", "1", '<DoubleRangeDomain name="range" min="0" max="1" />',
     "Impulse Noise Probability", "Generated noise: the probability that a grain takes a value (otherwise the background value): below 1, sparse impulse noise. Default 1."),
    ("Double", "ImpulseNoiseBackgroundValue", "SetImpulseNoiseBackgroundValue", "0", '<DoubleRangeDomain name="range" min="0" max="1" />',
     "Impulse Noise Background Value", "Generated noise: the value of the grains without an impulse. Default 0."),
    ("Int", "NoiseGeneratorSeed", "SetNoiseGeneratorSeed", "1", '<IntRangeDomain name="range" min="0" />',
     "Noise Generator Seed", "Seed of the white noise that the LIC convolves. Default 1."),
    ("Int", "MaskOnSurface", "SetMaskOnSurface", "1", '<BooleanDomain name="bool" />',
     "Mask On Surface", "Masking, as the built-in's: compare the threshold with the magnitude of the vector's part along the surface in the screen plane (on) or of the vector itself (off). Default on."),
    ("Double", "MaskThreshold", "SetMaskThreshold", "0", '<DoubleRangeDomain name="range" min="0" />',
     "Mask Threshold", "Pixels whose vector magnitude is at most this get no LIC and are drawn in the mask colour (blended by Mask Intensity); with 0, the pixels without flow. In the data's units. Default 0."),
    ("Double", "MaskColor", "SetMaskColor", "0.5 0.5 0.5", '<DoubleRangeDomain name="range" min="0" max="1" />',
     "Mask Color", "The colour of masked pixels, blended with the surface colour by Mask Intensity. Default grey (0.5 0.5 0.5)."),
    ("Double", "MaskIntensity", "SetMaskIntensity", "0", '<DoubleRangeDomain name="range" min="0" max="1" />',
     "Mask Intensity", "The weight of the mask colour on masked pixels (0: the plain surface colour). Default 0."),
    ("Int", "PSLMasking", "SetMasking", "0", '<EnumerationDomain name="enum"><Entry text="Vector Magnitude" value="0" /><Entry text="Mask Array" value="1" /></EnumerationDomain>',
     "Masking", "What Mask Threshold is compared with: the vector magnitude (the built-in's masking, see Mask On Surface) or the value of the Mask Array. Default Vector Magnitude."),
    ("Int", "UseLICForLOD", "SetUseLICForLOD", "0", '<BooleanDomain name="bool" />',
     "Use LIC For LOD", "Interactive (LOD) renders, as the built-in's: off draws the LIC surfaces plain (their colours and lighting, no LIC) while the camera moves; on draws the LIC in them too. Default off."),
    ("Int", "InteractiveLIC", "SetInteractiveLIC", "1", '<EnumerationDomain name="enum"><Entry text="Off (full LIC)" value="0" /><Entry text="Plain surface" value="1" /><Entry text="Progressive" value="2" /></EnumerationDomain>',
     "Interactive LIC", "What interactive (LOD) renders draw while the camera moves: Off, the full still LIC; Plain surface, the surfaces without LIC (the built-in with Use LIC For LOD off; Use LIC For LOD on turns this into Off); Progressive, a cheaper LIC within Interactive LIC Budget of the last still frame (fewer, longer steps so the streaks keep their length, in both passes of the enhanced LIC; no anti-aliasing). A still render restores full quality. ParaView makes LOD renders only for data above the view's LOD Threshold. Default Plain surface."),
    ("Double", "InteractiveLICBudget", "SetInteractiveLICBudget", "0.3", '<DoubleRangeDomain name="range" min="0.05" max="1" />',
     "Interactive LIC Budget", "Progressive interactive LIC: the interactive frame's time as a fraction of the last still frame's (0.05 to 1). The quality follows from a cost model measured on the still frames and corrected by each interactive frame. Default 0.3."),
    ("Int", "LoadBalancing", "SetLoadBalancing", "2", '<EnumerationDomain name="enum"><Entry text="Static stripes" value="0" /><Entry text="Time based" value="1" /><Entry text="Pixel counting" value="2" /></EnumerationDomain>',
     "Load Balancing", "How the horizontal stripes of the ranks are sized: equal heights; from the last frame's measured per-rank times; or from a down-sampled count of covered pixels per row (each rank counts its own pieces, the root sums). Default Pixel counting."),
    ("Double", "BufferZoneScale", "SetBufferZoneScale", "1", '<DoubleRangeDomain name="range" min="0" max="16" />',
     "Buffer Zone Scale", "Scale of the rows each rank projects beyond its stripe (Number Of Steps x Step Size x scale + 1), so that streaks cross stripe borders without a seam. 0 shows the seams. Default 1."),
    ("Int", "PixelCountFactor", "SetPixelCountFactor", "8", '<IntRangeDomain name="range" min="1" max="64" />',
     "Pixel Count Down-sampling", "Pixel counting renders the coverage at 1/factor of the viewport per dimension. Default 8 (the balance does not depend on it from 2 to 10; its cost falls with it)."),
    ("Int", "MinimumStripeHeight", "SetMinimumStripeHeight", "8", '<IntRangeDomain name="range" min="1" max="4096" />',
     "Minimum Stripe Height", "Smallest stripe a rank gets, in rows. Default 8."),
    ("Double", "TimeBalanceDamping", "SetTimeBalanceDamping", "0.75", '<DoubleRangeDomain name="range" min="0.05" max="1" />',
     "Time Balance Damping", "Time-based balancing: weight of the last frame in the learned per-row cost (1: the last frame only). Default 0.75 (converges faster than 0.5, balances at least as well)."),
    ("Int", "CompressStripes", "SetCompressStripes", "1", '<BooleanDomain name="bool" />',
     "Compress Stripes", "Send only covered pixels, LZ4-compressed and checksummed, between ranks. Default on."),
    ("Int", "StripeCompositing", "SetStripeCompositing", "1", '<BooleanDomain name="bool" />',
     "Stripe Compositing", "Off: no stripes; every rank renders the LIC of the surface it holds over the whole view (with Replicated delivery, the one-rank image on every rank: a reference to compare with). Default on."),
    ("Int", "SurfaceDelivery", "SetDelivery", "0", '<EnumerationDomain name="enum"><Entry text="Distributed" value="0" /><Entry text="Replicated" value="1" /></EnumerationDomain>',
     "Surface Delivery", "Distributed: every rank keeps its own piece of the surface; the projected vectors are depth-composited into the stripes (seam-free across data partitions). Replicated: every rank receives the whole surface and projects only its stripe (cheaper for small surfaces). Default Distributed."),
    ("Int", "LogFrames", "SetLogFrames", "0", '<BooleanDomain name="bool" />',
     "Log Frames", "Log each frame's stage plan (the balancing chosen, which stages ran and why) and every rank's work, on the root (ParaView's log, level INFO). Default off."),
]

# The representation's C++ side of each property of PROPS (by name): (C++ type, member, default,
# setter clamp (lo, hi) or None, how ConfigurePass() hands it to the pass: the pass's setter for
# the plain copy, or None where the representation converts it by hand).
CXX = {
    "NumberOfSteps": ("int", "NumberOfSteps", "40", ("0", "1000"), "SetNumberOfSteps"),
    "StepSize": ("double", "StepSize", "0.25", None, "SetStepSize"),
    "NormalizeVectors": ("int", "NormalizeVectors", "1", None, None),
    "ColorMode": ("int", "LICColorMode", "0", ("0", "2"), "SetColorMode"),
    "LICIntensity": ("double", "LICIntensity", "0.8", ("0.0", "1.0"), "SetLICIntensity"),
    "MapModeBias": ("double", "MapModeBias", "0.0", ("-1.0", "1.0"), "SetMapModeBias"),
    "LICIntegrator": ("int", "Integrator", "1", ("0", "2"), "SetIntegrator"),
    "LICKernel": ("int", "Kernel", "0", ("0", "1"), None),
    "AnimateLIC": ("int", "AnimateLIC", "0", None, None),
    "OrientedLIC": ("int", "OrientedLIC", "0", None, None),
    "AnimationPhase": ("double", "AnimationPhase", "0.0", None, None),
    "AnimationPeriod": ("double", "AnimationPeriod", "1.0", None, None),
    "MaxVectorMagnitude": ("double", "MaxVectorMagnitude", "1e4", None, "SetMaxVectorMagnitude"),
    "EnhanceContrast": ("int", "EnhanceContrast", "0", None, None),
    "LowLICContrastEnhancementFactor": ("double", "LowLICContrastEnhancementFactor", "0.0",
                                        ("0.0", "1.0"), "SetLowLICContrastEnhancementFactor"),
    "HighLICContrastEnhancementFactor": ("double", "HighLICContrastEnhancementFactor", "0.0",
                                         ("0.0", "1.0"), "SetHighLICContrastEnhancementFactor"),
    "LowColorContrastEnhancementFactor": ("double", "LowColorContrastEnhancementFactor", "0.0",
                                          ("0.0", "1.0"), "SetLowColorContrastEnhancementFactor"),
    "HighColorContrastEnhancementFactor": ("double", "HighColorContrastEnhancementFactor", "0.0",
                                           ("0.0", "1.0"), "SetHighColorContrastEnhancementFactor"),
    "EnhancedLIC": ("int", "EnhancedLIC", "1", None, None),
    "RobustContrast": ("int", "RobustContrast", "0", None, "SetRobustContrast"),
    "AntiAlias": ("int", "AntiAlias", "0", None, "SetAntiAlias"),
    "GenerateNoiseTexture": ("int", "GenerateNoiseTexture", "0", None, "SetGenerateNoiseTexture"),
    "NoiseType": ("int", "NoiseType", "1", None, "SetNoiseType"),
    "NoiseTextureSize": ("int", "NoiseTextureSize", "128", None, "SetNoiseTextureSize"),
    "NoiseGrainSize": ("int", "NoiseGrainSize", "2", None, "SetNoiseGrainSize"),
    "MinNoiseValue": ("double", "MinNoiseValue", "0.0", None, "SetMinNoiseValue"),
    "MaxNoiseValue": ("double", "MaxNoiseValue", "0.8", None, "SetMaxNoiseValue"),
    "NumberOfNoiseLevels": ("int", "NumberOfNoiseLevels", "1024", None, "SetNumberOfNoiseLevels"),
    "ImpulseNoiseProbability": ("double", "ImpulseNoiseProbability", "1.0", None, "SetImpulseNoiseProbability"),
    "ImpulseNoiseBackgroundValue": ("double", "ImpulseNoiseBackgroundValue", "0.0", None, "SetImpulseNoiseBackgroundValue"),
    "NoiseGeneratorSeed": ("int", "NoiseGeneratorSeed", "1", None, "SetNoiseGeneratorSeed"),
    "LoadBalancing": ("int", "LoadBalancing", "2", ("0", "2"), "SetLoadBalancing"),
    "BufferZoneScale": ("double", "BufferZoneScale", "1.0", ("0.0", "16.0"), "SetBufferZoneScale"),
    "PixelCountFactor": ("int", "PixelCountFactor", "8", ("1", "64"), "SetPixelCountFactor"),
    "MinimumStripeHeight": ("int", "MinimumStripeHeight", "8", ("1", "4096"),
                            "SetMinimumStripeHeight"),
    "TimeBalanceDamping": ("double", "TimeBalanceDamping", "0.75", ("0.05", "1.0"),
                           "SetTimeBalanceDamping"),
    "CompressStripes": ("int", "CompressStripes", "1", None, None),
    "StripeCompositing": ("int", "StripeCompositing", "1", None, None),
    "SurfaceDelivery": None,  # vtkPSLRepresentation::SetDelivery (it re-delivers the data)
    "LogFrames": ("int", "LogFrames", "0", None, None),
    "UseLICForLOD": ("int", "UseLICForLOD", "0", None, None),
    "InteractiveLIC": ("int", "InteractiveLIC", "1", ("0", "2"), "SetInteractiveLIC"),
    "InteractiveLICBudget": ("double", "InteractiveLICBudget", "0.3", ("0.05", "1.0"),
                             "SetInteractiveBudget"),
    "MaskOnSurface": ("int", "MaskOnSurface", "1", None, "SetMaskOnSurface"),
    "MaskThreshold": ("double", "MaskThreshold", "0.0", None, "SetMaskThreshold"),
    "MaskColor": None,  # vtkPSLRepresentation::SetMaskColor (three values)
    "MaskIntensity": ("double", "MaskIntensity", "0.0", None, "SetMaskIntensity"),
    "PSLMasking": ("int", "Masking", "0", None, "SetMasking"),
}

GROUPS = [
    ("Parallel Surface LIC: Integrator", ["SelectInputVectors", "NumberOfSteps", "StepSize",
      "NormalizeVectors", "LICIntegrator", "LICKernel", "MaxVectorMagnitude"]),
    ("Parallel Surface LIC: Rendering", ["ColorMode", "LICIntensity", "MapModeBias", "EnhanceContrast",
      "LowLICContrastEnhancementFactor", "HighLICContrastEnhancementFactor",
      "LowColorContrastEnhancementFactor", "HighColorContrastEnhancementFactor",
      "EnhancedLIC", "RobustContrast", "AntiAlias", "NoiseGeneratorSeed", "UseLICForLOD",
      "InteractiveLIC",
      "InteractiveLICBudget", "MaskOnSurface",
      "MaskThreshold", "MaskColor", "MaskIntensity", "PSLMasking", "PSLSelectMaskArray"]),
    ("Parallel Surface LIC: Direction", ["OrientedLIC", "AnimateLIC", "AnimationPhase",
      "AnimationPeriod"]),
    ("Parallel Surface LIC: Noise", ["GenerateNoiseTexture", "NoiseType", "NoiseTextureSize", "NoiseGrainSize", "MinNoiseValue", "MaxNoiseValue", "NumberOfNoiseLevels", "ImpulseNoiseProbability", "ImpulseNoiseBackgroundValue"]),
    ("Parallel Surface LIC: Parallel", ["SurfaceDelivery", "LoadBalancing", "BufferZoneScale",
      "PixelCountFactor", "MinimumStripeHeight", "TimeBalanceDamping", "CompressStripes",
      "StripeCompositing"]),
    ("Parallel Surface LIC: Diagnostics", ["LogFrames", "LastStagePlan", "LastWarning", "LastFrameSummary"]),
]
ADVANCED = {"LICKernel", "MaxVectorMagnitude", "NoiseGeneratorSeed", "PixelCountFactor",
            "MinimumStripeHeight", "TimeBalanceDamping", "CompressStripes", "EnhancedLIC",
            "StripeCompositing"}


def prop_xml(p):
    kind, name, cmd, default, domain, label, doc = p
    adv = ' panel_visibility="advanced"' if name in ADVANCED else ""
    return f'''      <{kind}VectorProperty name="{name}" label="{label}" command="{cmd}"
        number_of_elements="{len(default.split())}" default_values="{default}"{adv}>
        {domain}
        <Documentation>{doc}</Documentation>
      </{kind}VectorProperty>
'''


def exposed_name(name):
    # shared names are exposed by the built-in Surface LIC already: ours get a prefix in the
    # panel (the Python name of the built-in one sets both)
    return "PSL" + name if name in SHARED else name


def extension(base):
    groups = ""
    for label, names in GROUPS:
        props = "".join(f'          <Property name="{n}" exposed_name="{exposed_name(n)}" />\n'
                        if n in SHARED else f'          <Property name="{n}" />\n' for n in names)
        groups += f'''        <PropertyGroup label="{label}">
{props}          <Hints>
            <PropertyWidgetDecorator type="GenericDecorator" mode="visibility"
              property="Representation" value="Parallel Surface LIC" />
          </Hints>
        </PropertyGroup>
'''
    return f'''    <Extension name="{base}">
      <RepresentationType subproxy="ParallelSurfaceLICRepresentation" subtype="Surface"
        text="Parallel Surface LIC" />
      <SubProxy>
        <Proxy name="ParallelSurfaceLICRepresentation" proxygroup="representations"
          proxyname="ParallelSurfaceLICRepresentation" />
        <ShareProperties subproxy="SurfaceRepresentation">
          <Exception name="Input" />
          <Exception name="Visibility" />
        </ShareProperties>
        <ShareProperties subproxy="SurfaceLICRepresentation">
          <Exception name="Input" />
          <Exception name="Visibility" />
        </ShareProperties>
        <ExposedProperties>
{groups}        </ExposedProperties>
      </SubProxy>
    </Extension>
'''


def settings_header():
    """The X-macro lists of vtkPSLRepresentationSettings.h."""
    def row(t, m, d, clamp=None):
        c = ", %s, %s" % clamp if clamp else ""
        return "  X(%s, %s, %s%s)" % (t, m, d, c)
    clamped, plain, forwarded = [], [], []
    for p in PROPS:
        cx = CXX[p[1]]
        if cx is None:
            continue
        t, m, d, clamp, setter = cx
        (clamped if clamp else plain).append(row(t, m, d, clamp))
        if setter:
            # the parallel frame's settings are the pass's vtkPSLParallelSettings'
            owner = "GetParallelSettings()->" if setter[3:] in PARALLEL else ""
            forwarded.append("  X(%s, %s%s)" % (m, owner, setter))
    def macro(name, rows, doc):
        body = " \\\n".join(rows)
        return "// %s\n#define %s(X) \\\n%s\n" % (doc, name, body)
    return ("// SPDX-License-Identifier: BSD-3-Clause\n"
            "// Generated by Plugin/make_representation_xml.py from its property table (the one of\n"
            "// Representation.xml): edit that, not this.\n"
            "#ifndef vtkPSLRepresentationSettings_h\n#define vtkPSLRepresentationSettings_h\n\n"
            "// clang-format off\n"
            + macro("PSL_REPRESENTATION_CLAMPED", clamped,
                    "X(type, member, default, lo, hi): a setting whose setter clamps to [lo, hi]")
            + "\n"
            + macro("PSL_REPRESENTATION_PLAIN", plain, "X(type, member, default): any value")
            + "\n"
            + macro("PSL_REPRESENTATION_FORWARDED", forwarded,
                    "X(member, pass setter): handed to vtkParallelSurfaceLICPass as is")
            + "// clang-format on\n\n#endif\n")


def write_or_check(path, text, check):
    old = open(path).read() if os.path.exists(path) else None
    if check:
        if old != text:
            print("out of date:", path, "(run Plugin/make_representation_xml.py)")
            return False
        return True
    open(path, "w").write(text)
    print("wrote", path)
    return True


def number(text):
    """A C++ literal of the tables as a number: true/false, 1u, 1e4, 1 << 20."""
    text = text.strip().rstrip("uU")
    words = {"true": 1.0, "false": 0.0}
    if text in words:
        return words[text]
    if re.fullmatch(r"\d+ << \d+", text):
        base, shift = text.split("<<")
        return float(int(base) << int(shift))
    return float(text)


# The settings of vtkPSLParallelSettings (the pass's GetParallelSettings()) rather than the pass's.
PARALLEL = {n for lst, _, n, _, _, _ in CORE if lst.startswith("parallel")}


def pass_defaults():
    """The render pass's (and its parallel settings') defaults, from CORE."""
    return {n: number(d) for _, _, n, d, _, _ in CORE}


def pass_ranges():
    """The ranges the pass and its parallel settings clamp their settings to, from CORE."""
    return {n: (number(r[0]), number(r[1])) for _, _, n, _, r, _ in CORE if r}


def core_header():
    """RenderPasses/Core/psl_settings_table.h: CORE as the X-macro lists of the C++ side."""
    def macro(name, rows, doc):
        return "/// %s\n#define %s(X) \\\n%s\n" % (doc, name, " \\\n".join(rows))
    lists = {lst: ["  X(%s, %s, %s)" % (t, n, d) for l, t, n, d, _, _ in CORE if l == lst]
             for lst in ("lic", "parallel", "pass", "parallel-own")}
    shared = ("lic", "parallel")
    ranges = {key: ["  X(%s, %s, %s, %s)" % (t, n, r[0], r[1]) for l, t, n, _, r, _ in CORE
                    if r and (l in shared) == (key == "shared")] for key in ("shared", "own")}
    parts = [
        ("PSL_LIC_SETTINGS", lists["lic"],
         "X(type, Name, default): the LIC's settings (vtkParallelSurfaceLICPass), shared"),
        ("PSL_PARALLEL_FRAME_SETTINGS", lists["parallel"],
         "X(type, Name, default): the parallel frame's (vtkPSLParallelSettings), shared"),
        ("PSL_PASS_OWN_SETTINGS", lists["pass"],
         "X(type, Name, default): vtkParallelSurfaceLICPass's own (not shared)"),
        ("PSL_PARALLEL_OWN_SETTINGS", lists["parallel-own"],
         "X(type, Name, default): vtkPSLParallelSettings' own (not shared)"),
        ("PSL_SETTING_RANGES", ranges["shared"],
         "X(type, Name, min, max): the ranges of the shared settings (clamped on Set)"),
        ("PSL_LOCAL_SETTING_RANGES", ranges["own"],
         "X(type, Name, min, max): the ranges of the classes' own settings"),
    ]
    return ("// SPDX-License-Identifier: BSD-3-Clause\n"
            "// Generated by Plugin/make_representation_xml.py from its settings table (CORE):\n"
            "// edit that, not this. Read by psl_frame_settings.h.\n"
            "#ifndef psl_settings_table_h\n#define psl_settings_table_h\n\n"
            "// clang-format off\n"
            + "\n".join(macro(*p) for p in parts)
            + "// clang-format on\n\n#endif\n")


def settings_doc():
    """The table of docs/pass-api.md (between its two markers): CORE with its docs."""
    owner = {"lic": "pass", "pass": "pass (own)", "parallel": "parallel settings",
             "parallel-own": "parallel settings (own)"}
    rows = ["| setting | of | type | default | range | what it does |", "|---|---|---|---|---|---|"]
    for lst, t, n, d, r, doc in CORE:
        rng = "%s .. %s" % r if r else ""
        rows.append("| `%s` | %s | %s | %s | %s | %s |" % (n, owner[lst], t, d, rng, doc))
    return "\n".join(rows) + "\n"


DOC_BEGIN = "<!-- the settings table: generated by Plugin/make_representation_xml.py (CORE) -->\n"
DOC_END = "<!-- end of the generated table -->\n"


def with_settings_doc(path):
    """docs/pass-api.md with the generated table between its markers."""
    text = open(path).read()
    a, b = text.index(DOC_BEGIN) + len(DOC_BEGIN), text.index(DOC_END)
    return text[:a] + settings_doc() + text[b:]


def ranges_agree():
    """CORE's ranges against the other places that state a range:
    every pass default lies in its range; a representation member handed to a pass setting clamps
    to that setting's range; a ParaView property's range or enumeration domain for such a member
    is that range (or, for an enumeration, inside it)."""
    defaults, ranges = pass_defaults(), pass_ranges()
    ok = True
    for name, (lo, hi) in ranges.items():
        if name in defaults and not lo <= defaults[name] <= hi:
            print(f"default of {name} {defaults[name]:g} outside its range [{lo:g}, {hi:g}]")
            ok = False
    for kind, name, cmd, default, domain, *_ in PROPS:
        cxx = CXX.get(name)
        if not cxx or not cxx[4] or cxx[4][3:] not in ranges:
            continue
        target = cxx[4][3:]
        lo, hi = ranges[target]
        if cxx[3] and (number(cxx[3][0]), number(cxx[3][1])) != (lo, hi):
            print(f"the representation clamps {cxx[1]} to [{cxx[3][0]}, {cxx[3][1]}], the pass "
                  f"{target} to [{lo:g}, {hi:g}]")
            ok = False
        bounds = dict(re.findall(r'(min|max)="([^"]+)"', domain))
        if "RangeDomain" in domain and bounds and (
                number(bounds.get("min", "nan")) != lo or number(bounds.get("max", "nan")) != hi):
            print(f"the XML domain of {name} is [{bounds.get('min')}, {bounds.get('max')}], the "
                  f"pass clamps {target} to [{lo:g}, {hi:g}]")
            ok = False
        values = [number(v) for v in re.findall(r'<Entry text="[^"]*" value="([^"]+)"', domain)]
        if any(not lo <= v <= hi for v in values):
            print(f"the XML enumeration of {name} has values outside [{lo:g}, {hi:g}]")
            ok = False
    return ok


def defaults_agree():
    """Each property's default is the same in the XML table, in the representation's member and
    in the pass (CORE) where the representation hands it to a pass setting."""
    passes = pass_defaults()
    ok = True
    for kind, name, cmd, default, *_ in PROPS:
        cxx = CXX.get(name)
        if cxx is None:
            continue
        ctype, member, cdefault, clamp, setter = cxx
        target = setter[3:] if setter else member
        found = [("representation member " + member, float(cdefault))]
        if target in passes:
            found.append(("pass setting " + target, passes[target]))
        for where, value in found:
            if value != float(default):
                print(f"default of {name}: {default} in the XML table, {value:g} in the {where}")
                ok = False
    return ok


def main():
    check = "--check" in sys.argv[1:]
    if not (defaults_agree() & ranges_agree()):
        sys.exit(1)
    vectors = '''      <StringVectorProperty name="SelectInputVectors" label="Vectors" command="SelectInputVectors"
        number_of_elements="5" element_types="0 0 0 0 2">
        <ArrayListDomain name="array_list" attribute_type="Vectors" input_domain_name="input_array_point_3">
          <RequiredProperties>
            <Property name="Input" function="Input" />
          </RequiredProperties>
        </ArrayListDomain>
        <Documentation>The point vector array (3 components) whose flow the LIC shows. For a surface inside a 3D vector volume, first resample the volume's vectors onto the surface (Resample With Dataset).</Documentation>
      </StringVectorProperty>
'''
    mask_array = '''      <StringVectorProperty name="PSLSelectMaskArray" label="Mask Array" command="SelectMaskArray"
        number_of_elements="5" element_types="0 0 0 0 2" panel_visibility="advanced">
        <ArrayListDomain name="array_list" attribute_type="Scalars">
          <RequiredProperties>
            <Property name="Input" function="Input" />
          </RequiredProperties>
        </ArrayListDomain>
        <Documentation>With Masking "Mask Array" (PSLMasking; "Masking" and "SelectMaskArray" are the 3D Glyphs representation's names): the point array (one component) whose value is compared with Mask Threshold; a surface without it is masked by its vectors, with a warning.</Documentation>
      </StringVectorProperty>
'''
    info = '''      <StringVectorProperty name="LastStagePlan" label="Last Stage Plan" command="GetLastStagePlan"
        information_only="1" panel_visibility="advanced">
        <SimpleStringInformationHelper />
        <Documentation>The last frame's stage plan on the root: the balancing chosen, and every stage, ran or skipped and why.</Documentation>
      </StringVectorProperty>
      <StringVectorProperty name="LastWarning" label="Last Warning" command="GetLastWarning"
        information_only="1" panel_visibility="advanced">
        <SimpleStringInformationHelper />
        <Documentation>The last frame's input warnings, every rank's (each line names its rank): props or blocks drawn without LIC and why; empty when there were none.</Documentation>
      </StringVectorProperty>
      <StringVectorProperty name="LastFrameSummary" label="Last Frame Summary" command="GetLastFrameSummary"
        information_only="1" panel_visibility="advanced">
        <SimpleStringInformationHelper />
        <Documentation>The last parallel frame: ranks, each rank's work in ms, each rank's CPU time per stage in ms (bracketed by glFinish only with Log Frames on; otherwise GPU work may be counted in a later stage), the frame's error if any.</Documentation>
      </StringVectorProperty>
'''
    body = "".join(prop_xml(p) for p in PROPS)
    xml = f'''<!-- Generated by Plugin/make_representation_xml.py: edit that, not this. -->
<ServerManagerConfiguration>
  <ProxyGroup name="representations">
    <RepresentationProxy name="ParallelSurfaceLICRepresentation" class="vtkPSLRepresentation"
      processes="client|dataserver|renderserver" base_proxygroup="representations"
      base_proxyname="SurfaceRepresentation">
      <Documentation short_help="Surface LIC in parallel, seam-free across ranks.">
        Line integral convolution of a surface's point vectors, rendered by the plugin's
        vtkParallelSurfaceLICPass: sort-first stripes with buffer zones across the rendering
        ranks, the projected vectors of distributed pieces depth-composited into the stripes.
      </Documentation>
{vectors}{mask_array}{body}{info}    </RepresentationProxy>
'''
    for base in ("GeometryRepresentation", "UnstructuredGridRepresentation",
                 "UniformGridRepresentation", "StructuredGridRepresentation"):
        xml += extension(base)
    xml += "  </ProxyGroup>\n</ServerManagerConfiguration>\n"
    here = os.path.dirname(os.path.abspath(__file__))
    ok = write_or_check(os.path.join(here, "Representation.xml"), xml, check)
    ok = write_or_check(os.path.join(here, "..", "RenderPasses", "Core", "psl_settings_table.h"),
                        core_header(), check) and ok
    doc = os.path.join(here, "..", "docs", "pass-api.md")
    ok = write_or_check(doc, with_settings_doc(doc), check) and ok
    ok = write_or_check(os.path.join(here, "Representation", "vtkPSLRepresentationSettings.h"),
                        settings_header(), check) and ok
    sys.exit(0 if ok else 1)


if __name__ == "__main__":
    main()
