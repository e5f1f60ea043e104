<ServerManagerConfiguration>
  <ProxyGroup name="filters">
    <SourceProxy name="TubeMapVolumeMapperMapRenderer" class="vtkTubeMapVolumeMapperMapRenderer" label="TubeMap Map Renderer (VTK Volume Mapper)">
      <Documentation long_help="Renders the flattened map with VTK's GPU volume mapper (vtkOpenGLGPUVolumeRayCastMapper, VTK 9.2): each pixel's ray starts at its camera and passes through its wall point; the transfer functions, shading and lighting are the mapper's own. Other VTK versions fall back to the CPU ray caster with a warning. Needs an X display." short_help="Renders the flattened map with VTK's GPU volume mapper.">
        Renders the flattened map with VTK's GPU volume mapper (vtkOpenGLGPUVolumeRayCastMapper, VTK 9.2): each pixel's ray starts at its camera (CameraPosition) and passes through its wall point (Position3D), and the mapper's own transfer-function lookup, shading and compositing draw it.
        Isosurface uses the mapper's isosurface blend mode at Wall Value, Direct Volume its composite mode with the Color Transfer Function and Scalar Opacity below. Other VTK versions, or a shader that does not build, fall back to the CPU ray caster with a warning. Needs an X display.
        Output: an RGBA image (unsigned char "RGBA", alpha 255 inside the map) whose origin and spacing are in map mm, so it overlays the flattened mesh (paper section 5.3).
      </Documentation>
      <InputProperty name="Input" port_index="0" command="SetInputConnection">
        <ProxyGroupDomain name="groups"><Group name="sources" /><Group name="filters" /></ProxyGroupDomain>
        <DataTypeDomain name="input_type"><DataType value="vtkPolyData" /></DataTypeDomain>
        <InputArrayDomain name="position3d" attribute_type="point" number_of_components="3" />
        <Documentation>The flattened map: points (u, v, 0) in mm, triangles, and the point arrays Position3D and CameraPosition.</Documentation>
      </InputProperty>
      <InputProperty name="Volume" port_index="1" command="SetInputConnection">
        <ProxyGroupDomain name="groups"><Group name="sources" /><Group name="filters" /></ProxyGroupDomain>
        <DataTypeDomain name="input_type"><DataType value="vtkImageData" /></DataTypeDomain>
        <Hints><Optional /></Hints>
        <Documentation>The CT volume in HU (one-component point scalars, with its direction matrix). Without it the mesh is rendered.</Documentation>
      </InputProperty>
      <IntVectorProperty name="Mode" label="Mode" command="SetMode" number_of_elements="1" default_values="0">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Isosurface" />
          <Entry value="1" text="Direct Volume" />
          <Entry value="2" text="Mesh Shading" />
          <Entry value="3" text="Mesh Curvature" />
        </EnumerationDomain>
        <Documentation>Isosurface: the mapper's isosurface at the wall value, Phong-shaded with the light at the camera. Direct Volume: front-to-back compositing with the transfer functions. Mesh Shading / Mesh Curvature: the 3D surface's Lambert shading or mean curvature, no volume needed.</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="WallValue" label="Wall Value" command="SetWallValue" number_of_elements="1" default_values="-500">
        <Documentation>Lumen / wall threshold of the Isosurface mode, HU.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="MmPerPixel" label="mm Per Pixel" command="SetMmPerPixel" number_of_elements="1" default_values="0">
        <DoubleRangeDomain name="range" min="0" max="1000" />
        <Documentation>Image scale; 0 chooses it so the longer side has Longer Side Pixels pixels.</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="LongerSidePixels" label="Longer Side Pixels" command="SetLongerSidePixels" number_of_elements="1" default_values="2048">
        <IntRangeDomain name="range" min="2" max="32768" />
        <Documentation>Pixels along the map's longer side when the scale is automatic.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="MarginPixels" label="Margin Pixels" command="SetMarginPixels" number_of_elements="1" default_values="2">
        <IntRangeDomain name="range" min="0" max="4096" />
        <Documentation>Empty pixels around the map's bounds.</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="StepFactor" label="Step Factor" command="SetStepFactor" number_of_elements="1" default_values="0.5">
        <DoubleRangeDomain name="range" min="0.01" max="0.5" />
        <Documentation>Ray step in units of the smallest voxel spacing.</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="RefineSteps" label="Refine Steps" command="SetRefineSteps" number_of_elements="1" default_values="3">
        <IntRangeDomain name="range" min="0" max="16" />
        <Documentation>Regula falsi steps that refine the hit points of the wall crossing (the mapper shades at the first sample past it).</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="FarFactor" label="Far Factor" command="SetFarFactor" number_of_elements="1" default_values="1.5">
        <DoubleRangeDomain name="range" min="0" max="100" />
        <Documentation>Rays end at Far Factor times |X - C| plus Far Offset.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="FarOffset" label="Far Offset" command="SetFarOffset" number_of_elements="1" default_values="10">
        <DoubleRangeDomain name="range" min="0" max="10000" />
        <Documentation>Rays end at Far Factor times |X - C| plus Far Offset, mm.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="Ambient" label="Ambient" command="SetAmbient" number_of_elements="1" default_values="0.15">
        <DoubleRangeDomain name="range" min="0" max="10" />
        <Documentation>Ambient lighting coefficient.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="Diffuse" label="Diffuse" command="SetDiffuse" number_of_elements="1" default_values="0.75">
        <DoubleRangeDomain name="range" min="0" max="10" />
        <Documentation>Diffuse lighting coefficient.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="Specular" label="Specular" command="SetSpecular" number_of_elements="1" default_values="0.25">
        <DoubleRangeDomain name="range" min="0" max="10" />
        <Documentation>Specular lighting coefficient.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="SpecularPower" label="Specular Power" command="SetSpecularPower" number_of_elements="1" default_values="24">
        <DoubleRangeDomain name="range" min="0" max="1000" />
        <Documentation>Specular exponent.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="SurfaceColor" label="Surface Color" command="SetSurfaceColor" number_of_elements="3" default_values="0.93 0.66 0.58">
        <DoubleRangeDomain name="range" min="0 0 0" max="1 1 1" />
        <Hints><PropertyWidgetDecorator type="GenericDecorator" mode="visibility" property="Mode" value="1" inverse="1" /></Hints>
        <Documentation>Colour of the wall (Isosurface and mesh modes).</Documentation>
      </DoubleVectorProperty>
      <ProxyProperty name="ColorTransferFunction" label="Color Transfer Function" command="SetColorTransferFunction">
        <ProxyGroupDomain name="groups"><Group name="lookup_tables" /></ProxyGroupDomain>
        <Documentation>Direct Volume: HU to colour (its nodes, linear in between).</Documentation>
      </ProxyProperty>
      <ProxyProperty name="ScalarOpacity" label="Scalar Opacity" command="SetScalarOpacity">
        <ProxyGroupDomain name="groups"><Group name="piecewise_functions" /></ProxyGroupDomain>
        <Documentation>Direct Volume: HU to opacity per Opacity Unit Distance.</Documentation>
      </ProxyProperty>
      <DoubleVectorProperty name="OpacityUnitDistance" label="Opacity Unit Distance" command="SetOpacityUnitDistance" number_of_elements="1" default_values="1">
        <DoubleRangeDomain name="range" min="1e-06" max="1000000.0" />
        <Documentation>Direct Volume: the ray length the opacity values refer to, mm.</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="ShadeVolume" label="Shade Volume" command="SetShadeVolume" number_of_elements="1" default_values="1">
        <BooleanDomain name="bool" />
        <Documentation>Direct Volume: light each sample with its gradient normal.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="SobelGradient" label="Sobel Gradient" command="SetSobelGradient" number_of_elements="1" default_values="1">
        <BooleanDomain name="bool" />
        <Documentation>Shade with a Sobel gradient (27 samples: smooth shading of a smooth wall) instead of central differences (6 samples, cheaper; VTK's volume mapper's own).</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="EarlyTermination" label="Early Termination" command="SetEarlyTermination" number_of_elements="1" default_values="0.99">
        <DoubleRangeDomain name="range" min="0.01" max="1" />
        <Documentation>Used by the CPU fallback only: the mapper stops compositing at its own opacity 1 - 1/255.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="CurvatureRange" label="Curvature Range" command="SetCurvatureRange" number_of_elements="1" default_values="0">
        <DoubleRangeDomain name="range" min="0" max="1000000.0" />
        <Documentation>Mesh Curvature: the colour range, 1/mm; 0 = the 95th percentile of |H|.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="MaxOutsideFraction" label="Max Outside Fraction" command="SetMaxOutsideFraction" number_of_elements="1" default_values="0.01">
        <DoubleRangeDomain name="range" min="0" max="1" />
        <Documentation>Fraction of Position3D points that may lie outside the volume before it is refused.</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="GenerateHitPoints" label="Generate Hit Points" command="SetGenerateHitPoints" number_of_elements="1" default_values="0">
        <BooleanDomain name="bool" />
        <Documentation>Also output HitPoint: the 3D point each pixel shows.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="GenerateTriangleIds" label="Generate Triangle Ids" command="SetGenerateTriangleIds" number_of_elements="1" default_values="0">
        <BooleanDomain name="bool" />
        <Documentation>Also output TriangleId: the map triangle of each pixel.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="TileSize" label="Tile Size" command="SetTileSize" number_of_elements="1" default_values="2048">
        <IntRangeDomain name="range" min="16" max="16384" />
        <Documentation>Widest image tile rendered at once, pixels.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="BandRows" label="Band Rows" command="SetBandRows" number_of_elements="1" default_values="256">
        <IntRangeDomain name="range" min="1" max="16384" />
        <Documentation>Rows rendered at once; progress and abort come between bands.</Documentation>
      </IntVectorProperty>
      <Hints>
        <ShowInMenu category="TubeMap" />
      </Hints>
    </SourceProxy>
  </ProxyGroup>
</ServerManagerConfiguration>
