<ServerManagerConfiguration>
  <ProxyGroup name="filters">
    <SourceProxy name="TubeMapOutputFrame" class="vtkTubeMapOutputFrame" label="TubeMap Output Frame">
      <Documentation short_help="The map back in the input's units and frame.">Undoes Input Frame's scaling and translation on the map (points, Position3D, CameraPosition, SkeletonParameter, RectangleCoordinates), as the one-step map does on its result.</Documentation>
      <InputProperty name="Input" port_index="0" command="SetInputConnection">
        <ProxyGroupDomain name="groups"><Group name="sources" /><Group name="filters" /></ProxyGroupDomain>
        <DataTypeDomain name="input_type"><DataType value="vtkPolyData" /></DataTypeDomain>
        <Documentation>The map (Map Cameras' first output).</Documentation>
      </InputProperty>
      <InputProperty name="Frame" port_index="1" command="SetInputConnection">
        <ProxyGroupDomain name="groups"><Group name="sources" /><Group name="filters" /></ProxyGroupDomain>
        <DataTypeDomain name="input_type"><DataType value="vtkPolyData" /></DataTypeDomain>
        <Documentation>An output of Input Frame (its field data holds the frame).</Documentation>
      </InputProperty>
      <InputProperty name="Skeleton2D" port_index="2" command="SetInputConnection">
        <ProxyGroupDomain name="groups"><Group name="sources" /><Group name="filters" /></ProxyGroupDomain>
        <DataTypeDomain name="input_type"><DataType value="vtkPolyData" /></DataTypeDomain>
        <Documentation>The 2D skeleton of Skeleton Layout (its view plane; needed when the frame is translated).</Documentation>
        <Hints><Optional /></Hints>
      </InputProperty>
      <Hints><ShowInMenu category="TubeMap" /></Hints>
    </SourceProxy>
  </ProxyGroup>
</ServerManagerConfiguration>
