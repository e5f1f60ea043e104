<ServerManagerConfiguration>
  <ProxyGroup name="filters">
    <SourceProxy name="TubeMapCenterlineRadius" class="vtkTubeMapCenterlineRadius" label="TubeMap Centerline Radius">
      <Documentation short_help="Paper 4.3: the radius measured on the surface along a centerline that has none.">Slices the surface along the centerline, matches boundary vertices to centerline points and measures the lumen radius at each point (what the one-step map does for a midline without a radius), so that the skeleton layout can space the sections.</Documentation>
      <InputProperty name="Input" port_index="0" command="SetInputConnection">
        <ProxyGroupDomain name="groups"><Group name="sources" /><Group name="filters" /></ProxyGroupDomain>
        <DataTypeDomain name="input_type"><DataType value="vtkPolyData" /></DataTypeDomain>
        <Documentation>The closed genus-0 surface (Topology Repair's output).</Documentation>
      </InputProperty>
      <InputProperty name="Centerline" port_index="1" command="SetInputConnection">
        <ProxyGroupDomain name="groups"><Group name="sources" /><Group name="filters" /></ProxyGroupDomain>
        <DataTypeDomain name="input_type"><DataType value="vtkPolyData" /></DataTypeDomain>
        <Documentation>The centerline (one polyline in the surface's frame).</Documentation>
      </InputProperty>
      <IntVectorProperty name="KeepGivenRadius" label="Keep Given Radius" command="SetKeepGivenRadius" number_of_elements="1" default_values="1">
        <BooleanDomain name="bool" />
        <Documentation>A centerline that has a Radius array keeps it (off: measure anyway).</Documentation>
      </IntVectorProperty>
      <Hints><ShowInMenu category="TubeMap" /></Hints>
    </SourceProxy>
  </ProxyGroup>
</ServerManagerConfiguration>
