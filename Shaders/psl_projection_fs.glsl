//VTK::System::Dec
//VTK::Output::Dec
// Projection stage, fragment shader. Per fragment:
//  1. the 3D vector: the interpolated point vector, or a sample of the 3D vector volume at the
//     fragment's world position (the hybrid physical/device space method);
//  2. its projection onto the tangent plane (v - (v.n) n; n: the interpolated point normal, or
//     the triangle's own where the surface has none, as VTK's mappers light it);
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
uniform int pslMaskOnSurface; // the mask flag (psl::MaskMagnitude, gl_FragData[1].a: 0 masked)
uniform float pslMaskThreshold;
uniform int flatNormals; // 1: the surface has no point normals: the triangle's own (as VTK's mapper)

#if PSL_VECTOR_VOLUME
//PSL::VectorVolume
#endif

//PSL::ImageVelocity

bool finite3(vec3 v)
{
  return !(any(isnan(v)) || any(isinf(v)));
}

void main()
{
  // the triangle's normal from the derivatives of the position (before any discard)
  vec3 faceN = cross(dFdx(posVC), dFdy(posVC));
#if PSL_BRICKED
  if (!pslOwned(posWC))
  {
    discard;
  }
#endif
  vec3 n = flatNormals == 1 ? faceN : normalVC;
  float nl = length(n);
  n = (nl > 0.0 && !isnan(nl) && !isinf(nl)) ? n / nl : vec3(0.0, 0.0, 1.0);

#if PSL_VECTOR_VOLUME
  vec3 v = (WCVC * vec4(pslVolumeVectorWC(posWC), 0.0)).xyz;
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
  vec3 t = v - dot(v, n) * n;
  float m = pslMaskOnSurface == 1 ? length(t.xy) : length(v);
  gl_FragData[1] = vec4(0.0, 0.0, 0.0, m > pslMaskThreshold ? 1.0 : 0.0);
}
