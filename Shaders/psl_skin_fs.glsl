// Fragment code appended to a LIC surface's own mapper shader after its colouring
// (//VTK::TCoord::Impl), for frames with translucent LIC surfaces (vtkPSLTranslucentSurfaces).
// The frame's LIC image holds the shaded colour and the depth of the nearest LIC layer at each
// pixel; a fragment of that layer takes the shaded colour and keeps its own alpha (the surface's
// Opacity), so the mapper's blending or ParaView's depth peeling composites it as the Surface
// representation's fragment. Fragments of deeper layers keep the mapper's colour.
  if (pslUseImage != 0)
  {
    ivec2 pslTexel = ivec2(floor(gl_FragCoord.xy));
    float pslLayer = texelFetch(pslDepth, pslTexel, 0).r;
    if (pslLayer < 1.0 && abs(gl_FragCoord.z - pslLayer) <= pslDepthTolerance)
    {
      gl_FragData[0].rgb = texelFetch(pslImage, pslTexel, 0).rgb;
    }
  }
