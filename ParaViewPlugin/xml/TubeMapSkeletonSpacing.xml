<ServerManagerConfiguration>
  <ProxyGroup name="filters">
    <SourceProxy name="TubeMapSkeletonSpacing" class="vtkTubeMapSkeletonSpacing" label="TubeMap Skeleton Spacing">
      <Documentation short_help="Spaces close sections apart by their radii.">Moves points perpendicular to the skeleton so that every radius segment crosses no other section (paper 3.4); moves that create an intersection are undone.</Documentation>
      <InputProperty name="Input" port_index="0" command="SetInputConnection">
        <ProxyGroupDomain name="groups"><Group name="sources" /><Group name="filters" /></ProxyGroupDomain>
        <DataTypeDomain name="input_type"><DataType value="vtkPolyData" /></DataTypeDomain>
        <Documentation>A 2D skeleton (one polyline in z = 0).</Documentation>
      </InputProperty>
      <DoubleVectorProperty name="RadiusScale" label="Radius Scale" command="SetRadiusScale" number_of_elements="1" default_values="1.0">
        <DoubleRangeDomain name="range" min="0" max="100" />
        <Documentation>Half-length of the radius segment, in radii.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="DefaultRadius" label="Default Radius" command="SetDefaultRadius" number_of_elements="1" default_values="0.0">
        <DoubleRangeDomain name="range" min="0" max="1000000.0" />
        <Documentation>Radius used when the skeleton has no Radius array, mm (0: nothing is spaced).</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="MaxPasses" label="Max Passes" command="SetMaxPasses" number_of_elements="1" default_values="200">
        <IntRangeDomain name="range" min="0" max="100000" />
        <Documentation>Bound on spacing passes.</Documentation>
      </IntVectorProperty>
      <Hints><ShowInMenu category="TubeMap" /></Hints>
    </SourceProxy>
  </ProxyGroup>
</ServerManagerConfiguration>
