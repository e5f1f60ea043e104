<ServerManagerConfiguration>
  <!-- Paper section 5, one step (Filters/Conformal/vtkTubeMapMapCameras.h documents arrays and field data). -->
  <ProxyGroup name="filters">
    <SourceProxy name="TubeMapMapCameras" class="vtkTubeMapMapCameras" label="TubeMap Map Cameras">
      <Documentation short_help="Paper 5.3: The cameras of the map and the straight strip.">Assigns each map vertex its camera on the centerline (CameraPosition, SkeletonParameter) for rendering, and outputs the straight strip of the paper's Figure 12. Its first output is the context preserving map.</Documentation>
      <OutputPort name="Map" index="0" />
      <OutputPort name="Straight" index="1" />
      <InputProperty name="Input" port_index="0" command="SetInputConnection">
        <ProxyGroupDomain name="groups"><Group name="sources" /><Group name="filters" /></ProxyGroupDomain>
        <DataTypeDomain name="input_type"><DataType value="vtkPolyData" /></DataTypeDomain>
        <Documentation>The flattened mesh (Map Composition's output).</Documentation>
      </InputProperty>
      <InputProperty name="Skeleton" port_index="1" command="SetInputConnection">
        <ProxyGroupDomain name="groups"><Group name="sources" /><Group name="filters" /></ProxyGroupDomain>
        <DataTypeDomain name="input_type"><DataType value="vtkPolyData" /></DataTypeDomain>
        <Documentation>The skeleton with the 3D centerline and the measured radius (Boundary Placement's third output).</Documentation>
      </InputProperty>
      <InputProperty name="Boundary" port_index="2" command="SetInputConnection">
        <ProxyGroupDomain name="groups"><Group name="sources" /><Group name="filters" /></ProxyGroupDomain>
        <DataTypeDomain name="input_type"><DataType value="vtkPolyData" /></DataTypeDomain>
        <Documentation>The boundary polygon with the correspondence (Boundary Placement's second output).</Documentation>
      </InputProperty>
      <Hints><ShowInMenu category="TubeMap" /></Hints>
    </SourceProxy>
  </ProxyGroup>
</ServerManagerConfiguration>
