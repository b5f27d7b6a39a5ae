//PSL::Dec
// Projection stage by the actor's mapper, vertex shader replacements (vtkPSLProjectionStage):
// the position, normal and point vector in view coordinates, from the mapper's vertexMC and two
// mapped vertex attributes (its own, so they do not depend on the mapper's lighting).
in vec3 pslVectorMC;
in vec3 pslNormalMC;
out vec3 pslVectorVC;
out vec3 pslNormalVC;
out vec3 pslPosVC;
uniform mat4 pslMCVC;       // model (actor) to view
uniform mat3 pslNormalMCVC; // inverse transpose of its linear part
//PSL::Impl
  vec4 pslP = pslMCVC * vertexMC;
  pslPosVC = pslP.xyz / pslP.w;
  pslNormalVC = pslNormalMCVC * pslNormalMC;
  pslVectorVC = (pslMCVC * vec4(pslVectorMC, 0.0)).xyz;
