//VTK::System::Dec
//VTK::Output::Dec
// LIC stage: single-pass bidirectional fixed-step streamline integration in image space.
// The specification is psl::ReferenceLIC (RenderPasses/Core/psl_lic_reference.h): same sampling,
// integrators, kernel and termination rules.
//PSL::Defines
// PSL_INTEGRATOR: 0 Euler, 1 RK2 (midpoint), 2 RK4.  PSL_KERNEL: 0 box, 1 Hann, 2 animated (the
// Hann window times a pulse train of phase `phase`), 3 oriented (a one-sided ramp, forward only;
// psl::KernelWeight).
// PSL_ENDPOINT: 0 the LIC; 1 or 2 (for the error report) the x or y displacement in pixels of the
// forward streamline's last position (after `steps` steps, or where it stopped).
#ifndef PSL_ENDPOINT
#define PSL_ENDPOINT 0
#endif
// The field: the vectors (rg) and the noise (b) packed texel for texel (psl_pack_fs.glsl), so that
// the fetch at a streamline's new position gives both its noise sample and the vector of its next
// step.
uniform sampler2D fieldTex;   // RGBA32F, GL_LINEAR, clamp to edge
uniform vec2 fieldSize;       // rows and columns of the vector field in use (w, stripe rows)
uniform vec2 invFieldSize;    // 1 / allocated size of the field texture (may be taller)
uniform vec2 fragOffset;      // field coordinates = gl_FragCoord.xy + fragOffset
uniform vec2 fieldOrigin;     // the field's origin in the whole viewport (0, the stripe's first row)
uniform int steps;
uniform float stepSize;
uniform float phase;          // the animated kernel's phase, in [0, 1)

const float stopEpsilon2 = 1e-12;

// Samples are clamped to the centres of the field's edge texels: exactly GL_CLAMP_TO_EDGE of a
// texture of fieldSize texels, whatever the allocated size of the texture.
vec2 inField(vec2 p)
{
  return clamp(p, vec2(0.5), fieldSize - vec2(0.5));
}

// The vector (rg) and the noise (b) at p (whole-viewport coordinates: streamlines are integrated
// there, with the same floats on every rank), interpolated bilinearly by the texture unit; the
// field's texel rows are a power of two, so the texture coordinate is exact.
vec4 F(vec2 p)
{
  return texture(fieldTex, inField(p - fieldOrigin) * invFieldSize);
}

vec2 V(vec2 p)
{
  return F(p).rg;
}

// The noise of a fetch. Uncovered texels of an enhanced-LIC input hold 0.
float N(vec4 f)
{
  return max(f.b, 0.0);
}

// The weight of sample s: s < 0 backward, s > 0 forward along the vectors.
float W(int s)
{
  const float pi = 3.14159265358979;
  float u = float(s) / float(steps + 1);
#if PSL_KERNEL == 1
  return 0.5 * (1.0 + cos(pi * u));
#elif PSL_KERNEL == 2
  // (the raised cosine's fourth power: narrower pulses, so that most of the weight moves with the
  // phase)
  float ripple = 0.5 * (1.0 + cos(2.0 * pi * (u + phase)));
  ripple *= ripple;
  return 0.5 * (1.0 + cos(pi * u)) * ripple * ripple;
#elif PSL_KERNEL == 3
  return s < 0 ? 0.0 : 1.0 - u;
#else
  return 1.0;
#endif
}

// One step from p, whose vector k1 is known (fetched with p's noise).
bool stepOnce(inout vec2 p, float h, vec2 k1)
{
  if (dot(k1, k1) < stopEpsilon2)
  {
    return false;
  }
#if PSL_INTEGRATOR == 0
  p += h * k1;
#elif PSL_INTEGRATOR == 1
  vec2 k2 = V(p + (0.5 * h) * k1);
  p += h * k2;
#else
  vec2 k2 = V(p + (0.5 * h) * k1);
  vec2 k3 = V(p + (0.5 * h) * k2);
  vec2 k4 = V(p + h * k3);
  p += (h / 6.0) * (k1 + 2.0 * k2 + 2.0 * k3 + k4);
#endif
  vec2 q = p - fieldOrigin;
  return all(greaterThanEqual(q, vec2(0.0))) && all(lessThan(q, fieldSize));
}

void main()
{
  vec2 p0 = gl_FragCoord.xy + fragOffset + fieldOrigin;
  vec4 f0 = F(p0);
  float w0 = W(0);
  float acc = w0 * N(f0);
  float wsum = w0;
  vec2 forwardEnd = p0;
#if PSL_KERNEL == 3
  const int firstDir = 1; // (the oriented kernel weighs the backward samples 0)
#else
  const int firstDir = 0;
#endif
  for (int dir = firstDir; dir < 2; ++dir)
  {
    vec2 p = p0;
    vec4 f = f0;
    float h = dir == 0 ? -stepSize : stepSize;
    int sign = dir == 0 ? -1 : 1;
    for (int s = 1; s <= steps; ++s)
    {
      if (!stepOnce(p, h, f.rg))
      {
        break;
      }
      f = F(p);
      float w = W(sign * s);
      acc += w * N(f);
      wsum += w;
    }
    forwardEnd = p;
  }
#if PSL_ENDPOINT == 1
  gl_FragData[0] = vec4(forwardEnd.x - p0.x, 0.0, 0.0, 1.0);
#elif PSL_ENDPOINT == 2
  gl_FragData[0] = vec4(forwardEnd.y - p0.y, 0.0, 0.0, 1.0);
#else
  // (the animated kernel can weigh every sample taken 0: the centre's noise then)
  gl_FragData[0] = vec4(wsum > 0.0 ? acc / wsum : N(f0), 0.0, 0.0, 1.0);
#endif
}
