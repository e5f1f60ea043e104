<ServerManagerConfiguration>
  <ProxyGroup name="filters">
    <SourceProxy name="TubeMapSurfaceSlicing" class="vtkTubeMapSurfaceSlicing" label="TubeMap Surface Slicing">
      <Documentation short_help="Slices the closed surface open into a disk along a Dijkstra path.">Shortest surface path between the vertices nearest the centerline's ends, one face removed at each end, cut along the path (paper 4.1). Point data: OriginalVertexId, SideLabel, CornerId.</Documentation>
      <InputProperty name="Input" port_index="0" command="SetInputConnection">
        <ProxyGroupDomain name="groups"><Group name="sources" /><Group name="filters" /></ProxyGroupDomain>
        <DataTypeDomain name="input_type"><DataType value="vtkPolyData" /></DataTypeDomain>
        <Documentation>The closed genus-0 mesh.</Documentation>
      </InputProperty>
      <InputProperty name="Centerline" port_index="1" command="SetInputConnection">
        <ProxyGroupDomain name="groups"><Group name="sources" /><Group name="filters" /></ProxyGroupDomain>
        <DataTypeDomain name="input_type"><DataType value="vtkPolyData" /></DataTypeDomain>
        <Documentation>The 3D centerline in the mesh's frame.</Documentation>
      </InputProperty>
      <IntVectorProperty name="TargetFarthest" label="Target Farthest" command="SetTargetFarthest" number_of_elements="1" default_values="0">
        <BooleanDomain name="bool" />
        <Documentation>End the path at the vertex farthest from the source instead of the one nearest the centerline's last point.</Documentation>
      </IntVectorProperty>
      <Hints><ShowInMenu category="TubeMap" /></Hints>
    </SourceProxy>
  </ProxyGroup>
</ServerManagerConfiguration>
