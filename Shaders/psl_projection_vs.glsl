//VTK::System::Dec
// Projection stage, vertex shader: transforms the LIC surface into view and clip space and passes
// the per-vertex vector (point-vector mode), the world position (volume mode) and the normal on
// to the fragment shader. (The surface colours are drawn by the props' own mappers.)
in vec3 vertexMC;
in vec3 normalMC;
in vec3 vectorMC;

uniform mat4 MCWC;      // model (actor) to world
uniform mat4 WCVC;      // world to view (camera)
uniform mat4 VCDC;      // view to clip (projection, optionally restricted to a sub-rectangle)
uniform mat3 normalMCVC; // inverse transpose of the linear part of WCVC * MCWC

out vec3 posVC;
out vec3 posWC;
out vec3 normalVC;
out vec3 vectorVC;

void main()
{
  vec4 pWC = MCWC * vec4(vertexMC, 1.0);
  vec4 pVC = WCVC * pWC;
  posWC = pWC.xyz / pWC.w;
  posVC = pVC.xyz / pVC.w;
  normalVC = normalMCVC * normalMC;
  vectorVC = (WCVC * (MCWC * vec4(vectorMC, 0.0))).xyz;
  gl_Position = VCDC * pVC;
}
