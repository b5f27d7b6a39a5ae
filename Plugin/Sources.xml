<ServerManagerConfiguration>
  <ProxyGroup name="sources">

    <!-- ==================================================================================== -->
    <SourceProxy name="PSLTeapot"
                 class="vtkPSLTeapotSource"
                 label="Teapot (PSL)">
      <Documentation
        short_help="The Utah (Newell) teapot as a smooth triangle mesh."
        long_help="Tessellates the 32 bicubic Bezier patches of the classic Newell teapot into triangles with welded seams and smooth, outward point normals.">
        The Utah (Newell) teapot, tessellated from the classic public-domain set of 32 bicubic
        Bezier patches (rim, body, lid, handle, spout and, optionally, bottom). Each patch is
        sampled on a (Resolution+1) x (Resolution+1) grid; vertices are welded along the patch
        seams and carry unit, outward, analytic normals in the point array "Normals" (the active
        normals). The teapot is built with +Z up (its rotation axis), the spout towards +X and the
        handle towards -X, the bottom centre at the origin, 3.15 units tall; each point p is then
        placed at Center + Scale * p. In parallel, the patches are split among the ranks in
        contiguous blocks.
      </Documentation>

      <IntVectorProperty name="Resolution"
                         command="SetResolution"
                         number_of_elements="1"
                         default_values="8">
        <IntRangeDomain name="range" min="1" max="128" />
        <Documentation>
          Number of quads along each patch edge (1 to 1024). A resolution R gives
          64 R^2 - 8 R triangles with the bottom, 56 R^2 - 4 R without. Default 8.
        </Documentation>
      </IntVectorProperty>

      <IntVectorProperty name="IncludeBottom"
                         command="SetIncludeBottom"
                         number_of_elements="1"
                         default_values="1">
        <BooleanDomain name="bool" />
        <Documentation>
          Include the four bottom patches; without them the body is open at z = 0.15 (in the
          teapot's own units). Default on.
        </Documentation>
      </IntVectorProperty>

      <DoubleVectorProperty name="Center"
                            command="SetCenter"
                            number_of_elements="3"
                            default_values="0 0 0">
        <DoubleRangeDomain name="range" />
        <Documentation>
          Where the teapot's own origin (the centre of its bottom) is placed. Default (0, 0, 0).
        </Documentation>
      </DoubleVectorProperty>

      <DoubleVectorProperty name="Scale"
                            command="SetScale"
                            number_of_elements="1"
                            default_values="1">
        <DoubleRangeDomain name="range" />
        <Documentation>
          Uniform scale factor, applied about the teapot's own origin before it is moved to
          Center. A negative value mirrors the teapot (normals stay outward). Default 1.
        </Documentation>
      </DoubleVectorProperty>

      <Hints>
        <ShowInMenu category="Parallel Surface LIC" />
      </Hints>
    </SourceProxy>

    <!-- ==================================================================================== -->
    <SourceProxy name="PSLAnalyticFlow"
                 class="vtkPSLFlowSource"
                 label="Analytic Flow (PSL)">
      <Documentation
        short_help="Samples an analytic 3D vector field onto an image."
        long_help="Samples Crawfis' tornado, the ABC flow, a rigid rotation, a saddle or a spiral sink onto vtkImageData; only the requested extent is computed.">
        Samples an analytic vector field onto an image (vtkImageData) as a 3-component point array
        (VectorArrayName, the active vectors), optionally with its magnitude ("Magnitude", the
        active scalars). By default the image has 128^3 points covering the cube [-1, 1]^3, which
        is mapped affinely onto the field's natural domain: [0, 1]^3 for the tornado,
        [0, 2 pi]^3 for the ABC flow, [-1, 1]^3 for the rotation, the saddle and the spiral sink.
        The stored vectors are the field's own values at the mapped points (the map is an isotropic
        scaling, so the streamlines are preserved). Each rank computes only its own sub-extent.
      </Documentation>

      <IntVectorProperty name="FieldType"
                         command="SetFieldType"
                         number_of_elements="1"
                         default_values="0">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Tornado" />
          <Entry value="1" text="ABC" />
          <Entry value="2" text="Rigid Rotation" />
          <Entry value="3" text="Saddle" />
          <Entry value="4" text="Spiral Sink" />
        </EnumerationDomain>
        <Documentation>
          The field. Tornado: Roger Crawfis' procedural tornado on [0,1]^3 (its frame time is
          Time). ABC: v = (A sin z + C cos y, B sin x + A cos z, C sin y + B cos x) with
          A = sqrt(3), B = sqrt(2), C = 1 on [0, 2 pi]^3. Rigid Rotation: v = (-y, x, 0).
          Saddle: v = (x, -y, 0). Spiral Sink: v = (-a x - y, x - a y, -a z) with a = 0.2.
          Default Tornado.
        </Documentation>
      </IntVectorProperty>

      <IntVectorProperty name="WholeExtent"
                         command="SetWholeExtent"
                         number_of_elements="6"
                         default_values="0 127 0 127 0 127">
        <IntRangeDomain name="range" />
        <Documentation>
          The whole extent of the image (imin imax jmin jmax kmin kmax). Default 0 127 0 127 0 127
          (128^3 points). Changing it does not change the Spacing.
        </Documentation>
      </IntVectorProperty>

      <DoubleVectorProperty name="Origin"
                            command="SetOrigin"
                            number_of_elements="3"
                            default_values="-1 -1 -1">
        <DoubleRangeDomain name="range" />
        <Documentation>
          Position of the point with index (0, 0, 0). Default (-1, -1, -1).
        </Documentation>
      </DoubleVectorProperty>

      <DoubleVectorProperty name="Spacing"
                            command="SetSpacing"
                            number_of_elements="3"
                            default_values="0.015748031496062992 0.015748031496062992 0.015748031496062992">
        <DoubleRangeDomain name="range" min="0 0 0" />
        <Documentation>
          Distance between neighbouring points along each axis. Default 2/127, so that the
          default extent covers [-1, 1]^3.
        </Documentation>
      </DoubleVectorProperty>

      <DoubleVectorProperty name="Time"
                            command="SetTime"
                            number_of_elements="1"
                            default_values="0">
        <DoubleRangeDomain name="range" />
        <Documentation>
          The tornado's time (frame) argument: the funnel's centre line turns as it grows. The
          other fields are steady and ignore it. Default 0.
        </Documentation>
      </DoubleVectorProperty>

      <IntVectorProperty name="GenerateMagnitude"
                         command="SetGenerateMagnitude"
                         number_of_elements="1"
                         default_values="0">
        <BooleanDomain name="bool" />
        <Documentation>
          Also output the point array "Magnitude", the vectors' norms. Default off.
        </Documentation>
      </IntVectorProperty>

      <StringVectorProperty name="VectorArrayName"
                            command="SetVectorArrayName"
                            number_of_elements="1"
                            default_values="Velocity"
                            panel_visibility="advanced">
        <Documentation>
          Name of the output vector array. Default "Velocity".
        </Documentation>
      </StringVectorProperty>

      <IntVectorProperty name="OutputScalarType"
                         command="SetOutputScalarType"
                         number_of_elements="1"
                         default_values="10"
                         panel_visibility="advanced">
        <EnumerationDomain name="enum">
          <Entry value="10" text="float" />
          <Entry value="11" text="double" />
        </EnumerationDomain>
        <Documentation>
          Component type of the output arrays. Default float.
        </Documentation>
      </IntVectorProperty>

      <Hints>
        <ShowInMenu category="Parallel Surface LIC" />
      </Hints>
    </SourceProxy>

  </ProxyGroup>
</ServerManagerConfiguration>
