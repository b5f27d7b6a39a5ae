//PSL::Dec
// Projection stage by the actor's mapper, fragment shader replacements (vtkPSLProjectionStage).
// The mapper's lighting is replaced by what psl_projection_fs.glsl computes from point vectors:
// the interpolated vector's part in the tangent plane, its image-space velocity in pixels (the
// derivative of the window coordinates along it), normalised or clamped to pslMaxMagnitude;
// non-finite values become zero. Output: gl_FragData[0].xy (RG32F). With PSL_VECTOR_VOLUME 1
// the vector is sampled from the bound vector volume at the fragment's world position instead;
// with PSL_BRICKED 1 only the fragments inside this rank's brick are drawn (both defined by the
// stage before this part). With PSL_WITH_COLORS 1 (one draw, after VTK's colouring and
// lighting) the fragment's colour goes to gl_FragData[1].rgb, else (after DrawColors(), whose
// RGB the colour mask keeps) only the mask flag is written.
in vec3 pslVectorVC;
in vec3 pslNormalVC;
in vec3 pslPosVC;
in vec3 pslPosWC;
uniform mat4 pslWCVC;         // world to view (volume vectors are world vectors)
uniform mat4 pslVCDC;         // view to clip: the camera's projection of the whole viewport
uniform vec2 pslViewport;     // pixels of the whole viewport
uniform int pslNormalize;     // 1: unit length
uniform float pslMaxMagnitude; // clamp of unnormalised vectors (pixels per unit time)
uniform int pslMaskOnSurface;  // the mask flag (psl::MaskMagnitude, gl_FragData[1].a: 0 masked)
uniform float pslMaskThreshold;
uniform int pslMaskByArray;    // 1: the mask array's value is compared instead
uniform int pslFlatNormals;    // 1: no point normals: the triangle's own (as VTK's lighting)
in float pslMaskValue;
#if PSL_VECTOR_VOLUME
//PSL::VectorVolume
#endif
//PSL::ImageVelocity
bool pslFinite(vec3 v)
{
  return !(any(isnan(v)) || any(isinf(v)));
}
//PSL::Impl
#if PSL_WITH_COLORS
  vec4 pslColor = gl_FragData[0]; // VTK's colour and lighting of this fragment
#endif
  vec3 pslFaceN = cross(dFdx(pslPosVC), dFdy(pslPosVC)); // before any discard of this part
#if PSL_BRICKED
  if (!pslOwned(pslPosWC))
  {
    discard;
  }
#endif
  vec3 pslN = pslFlatNormals == 1 ? pslFaceN : pslNormalVC;
  float pslNl = length(pslN);
  pslN = (pslNl > 0.0 && pslFinite(pslN)) ? pslN / pslNl : vec3(0.0, 0.0, 1.0);
#if PSL_VECTOR_VOLUME
  vec3 pslV = (pslWCVC * vec4(pslVolumeVectorWC(pslPosWC), 0.0)).xyz;
#else
  vec3 pslV = pslVectorVC;
#endif
  pslV = pslFinite(pslV) ? pslV : vec3(0.0);
  vec2 pslD = pslImageVelocity(
    pslV, pslN, pslPosVC, pslVCDC, pslViewport, pslNormalize == 1, pslMaxMagnitude);
  gl_FragData[0] = vec4(pslD, 0.0, 1.0);
  vec3 pslT = pslV - dot(pslV, pslN) * pslN;
  float pslM = pslMaskByArray == 1 ? pslMaskValue
    : pslMaskOnSurface == 1        ? length(pslT.xy)
                                   : length(pslV);
#if PSL_WITH_COLORS
  gl_FragData[1] = vec4(pslColor.rgb, pslM > pslMaskThreshold ? 1.0 : 0.0);
#else
  gl_FragData[1] = vec4(0.0, 0.0, 0.0, pslM > pslMaskThreshold ? 1.0 : 0.0);
#endif
