//VTK::System::Dec
// Pixel counting for load balancing: the LIC surfaces rasterised unshaded into a down-sampled
// depth target; covered pixels per row give the stripe heights.
in vec3 vertexMC;
uniform mat4 MCDC; // model to clip, full (unrestricted) viewport
void main()
{
  gl_Position = MCDC * vec4(vertexMC, 1.0);
}
