//VTK::System::Dec
//VTK::Output::Dec
// Projection stage, fragment shader. Per fragment:
//  1. the 3D vector: the interpolated point vector, or a sample of the 3D vector volume at the
//     fragment's world position (the hybrid physical/device space method);
//  2. its projection onto the tangent plane (v - (v.n) n);
//  3. its image-space velocity in pixels: the derivative of the window coordinates along v;
//  4. optional normalisation to unit length; non-finite values become zero.
// Output (gl_FragData, declared by VTK's shader cache): [0].xy the image-space vector (RG32F).
// (The lit surface colours are drawn by the props' own mappers: RenderSurfaceColors.)
//PSL::Defines
in vec3 posVC;
in vec3 posWC;
in vec3 normalVC;
in vec3 vectorVC;

uniform mat4 WCVC;
uniform mat4 VCDC;
uniform vec2 viewportSize;   // pixels of the full (unrestricted) viewport
uniform vec2 projScale;      // sub-rectangle scale applied in VCDC (1,1 when unrestricted)
uniform float maxMagnitude;  // clamp for unnormalised vectors (pixels per unit time)

#if PSL_VECTOR_VOLUME
uniform sampler3D volumeTex;
uniform vec3 volumeOrigin;
uniform vec3 volumeInvSpacing;
uniform vec3 volumeDims;
#endif


//PSL::ImageVelocity

bool finite3(vec3 v)
{
  return !(any(isnan(v)) || any(isinf(v)));
}

#if PSL_BRICKED
// Bricked vector field: this rank projects only the surface inside its brick, owned half-open
// (lo <= p < hi, and p <= hi on the axes where the brick touches the volume's upper face), so
// every fragment is projected by exactly one rank.
uniform vec3 ownLo;
uniform vec3 ownHi;
uniform vec3 ownLast;
bool owned(vec3 p)
{
  bvec3 aboveLo = greaterThanEqual(p, ownLo);
  bvec3 belowHi = lessThan(p, ownHi);
  bvec3 atHi = lessThanEqual(p, ownHi);
  for (int a = 0; a < 3; ++a)
  {
    if (!aboveLo[a] || !(belowHi[a] || (ownLast[a] > 0.5 && atHi[a])))
    {
      return false;
    }
  }
  return true;
}
#endif

void main()
{
#if PSL_BRICKED
  if (!owned(posWC))
  {
    discard;
  }
#endif
  vec3 n = normalVC;
  float nl = length(n);
  n = (nl > 0.0 && !isnan(nl) && !isinf(nl)) ? n / nl : vec3(0.0, 0.0, 1.0);

#if PSL_VECTOR_VOLUME
  vec3 ijk = (posWC - volumeOrigin) * volumeInvSpacing;
  vec3 v = vec3(0.0);
  if (all(greaterThanEqual(ijk, vec3(-1e-4))) && all(lessThanEqual(ijk, volumeDims - 1.0 + 1e-4)))
  {
    vec3 vWC = texture(volumeTex, (ijk + 0.5) / volumeDims).xyz;
    v = finite3(vWC) ? (WCVC * vec4(vWC, 0.0)).xyz : vec3(0.0);
  }
#else
  vec3 v = vectorVC;
#endif
  if (!finite3(v))
  {
    v = vec3(0.0);
  }
  vec2 d = pslImageVelocity(v, n, posVC, VCDC, viewportSize * projScale, PSL_NORMALIZE == 1,
    maxMagnitude);
  gl_FragData[0] = vec4(d, 0.0, 1.0);
}
