//PSL::Dec
// Projection stage by the actor's mapper, vertex shader replacements (vtkPSLProjectionStage):
// the position, normal and point vector in view coordinates and the world position, from the
// mapper's vertexMC and two mapped vertex attributes (its own, so they do not depend on the
// mapper's lighting).
in vec3 pslVectorMC;
in vec3 pslNormalMC;
in float pslMaskMC;         // the mask array (masking by array; 0 when not mapped)
out float pslMaskValue;
out vec3 pslVectorVC;
out vec3 pslNormalVC;
out vec3 pslPosVC;
out vec3 pslPosWC;          // (read by the volume sampling)
uniform mat4 pslMCVC;       // model (actor) to view
uniform mat4 pslMCWC;       // model to world
uniform mat3 pslNormalMCVC; // inverse transpose of its linear part
//PSL::Impl
  vec4 pslP = pslMCVC * vertexMC;
  pslPosVC = pslP.xyz / pslP.w;
  vec4 pslW = pslMCWC * vertexMC;
  pslPosWC = pslW.xyz / pslW.w;
  pslNormalVC = pslNormalMCVC * pslNormalMC;
  pslMaskValue = pslMaskMC;
  pslVectorVC = (pslMCVC * vec4(pslVectorMC, 0.0)).xyz;
