<ServerManagerConfiguration>
  <ProxyGroup name="filters">
    <SourceProxy name="TubeMapMapDefects" class="vtkTubeMapMapDefects" label="TubeMap Map Defects">
      <Documentation short_help="Map.Valid and the list of what is wrong with the map.">Finds the map's defects (flipped or crushed triangles, self-intersections of the skeleton or the boundary, folds left by the Ricci flows) as the one-step map does, located along the skeleton: field data Map.Valid, Map.Defects, Map.DefectKinds, Map.DefectCounts, Map.DefectArcLength.</Documentation>
      <InputProperty name="Input" port_index="0" command="SetInputConnection">
        <ProxyGroupDomain name="groups"><Group name="sources" /><Group name="filters" /></ProxyGroupDomain>
        <DataTypeDomain name="input_type"><DataType value="vtkPolyData" /></DataTypeDomain>
        <Documentation>The map (Map Cameras' first output).</Documentation>
      </InputProperty>
      <InputProperty name="Skeleton2D" port_index="1" command="SetInputConnection">
        <ProxyGroupDomain name="groups"><Group name="sources" /><Group name="filters" /></ProxyGroupDomain>
        <DataTypeDomain name="input_type"><DataType value="vtkPolyData" /></DataTypeDomain>
        <Documentation>The 2D skeleton (Skeleton Layout's first output).</Documentation>
      </InputProperty>
      <InputProperty name="Boundary" port_index="2" command="SetInputConnection">
        <ProxyGroupDomain name="groups"><Group name="sources" /><Group name="filters" /></ProxyGroupDomain>
        <DataTypeDomain name="input_type"><DataType value="vtkPolyData" /></DataTypeDomain>
        <Documentation>The boundary polygon (Boundary Placement's second output).</Documentation>
      </InputProperty>
      <InputProperty name="DeformedTarget" port_index="3" command="SetInputConnection">
        <ProxyGroupDomain name="groups"><Group name="sources" /><Group name="filters" /></ProxyGroupDomain>
        <DataTypeDomain name="input_type"><DataType value="vtkPolyData" /></DataTypeDomain>
        <Documentation>The deformed target D2' (Harmonic Rectangle Map's first output).</Documentation>
      </InputProperty>
      <Hints><ShowInMenu category="TubeMap" /></Hints>
    </SourceProxy>
  </ProxyGroup>
</ServerManagerConfiguration>
