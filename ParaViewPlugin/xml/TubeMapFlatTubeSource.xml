<ServerManagerConfiguration>
  <ProxyGroup name="sources">
    <SourceProxy name="TubeMapFlatTubeSource" class="vtkTubeMapFlatTubeSource"
                 label="TubeMap Flat Tube (test map)">
      <Documentation
        long_help="A synthetic flattened map: a tube cut along a generator and unrolled, and its CT-like volume."
        short_help="Synthetic unrolled tube and volume for the map renderers.">
        A straight or bent tube unrolled to a rectangle (u = arc length, v = radius x angle), with
        Position3D (wall point) and CameraPosition (axis point) per map point, and a CT-like
        volume (air lumen, soft-tissue wall, fat) with optional spherical polyps: the known answer
        for the map renderers. Outputs: Map and Volume (HU).
      </Documentation>
      <OutputPort name="Map" index="0" />
      <OutputPort name="Volume" index="1" />
      <DoubleVectorProperty name="Radius" label="Radius" command="SetRadius" number_of_elements="1" default_values="12">
        <DoubleRangeDomain name="range" min="0.5" max="200" />
        <Documentation>Lumen radius, mm.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="Length" label="Length" command="SetLength" number_of_elements="1" default_values="120">
        <DoubleRangeDomain name="range" min="1" max="2000" />
        <Documentation>Length of the axis, mm.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="BendRadius" label="Bend Radius" command="SetBendRadius" number_of_elements="1" default_values="0">
        <DoubleRangeDomain name="range" min="0" max="100000" />
        <Documentation>0: a straight tube; otherwise the axis is a circular arc of this radius (at most 180 degrees), mm.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="WallThickness" label="Wall Thickness" command="SetWallThickness" number_of_elements="1" default_values="3">
        <DoubleRangeDomain name="range" min="0.1" max="50" />
        <Documentation>Thickness of the soft-tissue wall, mm.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="Polyps" label="Polyps" command="AddPolyp" clean_command="RemoveAllPolyps"
                            repeat_command="1" number_of_elements_per_command="3" use_index="0"
                            default_values="30 1 4 60 3 6 90 5 10">
        <Documentation>Spherical polyps on the wall: arc length (mm), angle (radians), diameter (mm) per polyp.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="NoiseAmplitude" label="Noise Amplitude" command="SetNoiseAmplitude" number_of_elements="1" default_values="0">
        <DoubleRangeDomain name="range" min="0" max="1000" />
        <Documentation>Uniform noise added to the volume, +- HU.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="Spacing" label="Spacing" command="SetSpacing" number_of_elements="3" default_values="0.8 0.8 1.0">
        <DoubleRangeDomain name="range" min="0.05 0.05 0.05" />
        <Documentation>Voxel spacing of the volume, mm.</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="Seed" label="Seed" command="SetSeed" number_of_elements="1" default_values="1">
        <Documentation>Seed of the noise and of the mesh jitter.</Documentation>
      </IntVectorProperty>
      <Hints>
        <ShowInMenu category="TubeMap" />
      </Hints>
    </SourceProxy>
  </ProxyGroup>
</ServerManagerConfiguration>
