<ServerManagerConfiguration>
  <ProxyGroup name="filters">
    <SourceProxy name="TubeMapCenterlineFit" class="vtkTubeMapCenterlineFit" label="TubeMap Centerline Fit">
      <Documentation short_help="Checks that the centerline belongs to the surface; trims tails outside it, smooths a zigzag one.">Refuses a centerline in other units than the surface, outside it, out of order or covering only part of the tube (each named); trims end tails that lie outside the surface and smooths a rough (staircase) centerline, as the one-step map does. Field data CenterlineFit.* report what was done.</Documentation>
      <InputProperty name="Input" port_index="0" command="SetInputConnection">
        <ProxyGroupDomain name="groups"><Group name="sources" /><Group name="filters" /></ProxyGroupDomain>
        <DataTypeDomain name="input_type"><DataType value="vtkPolyData" /></DataTypeDomain>
        <Documentation>The closed surface (Topology Repair's output).</Documentation>
      </InputProperty>
      <InputProperty name="Centerline" port_index="1" command="SetInputConnection">
        <ProxyGroupDomain name="groups"><Group name="sources" /><Group name="filters" /></ProxyGroupDomain>
        <DataTypeDomain name="input_type"><DataType value="vtkPolyData" /></DataTypeDomain>
        <Documentation>The centerline (one polyline in the surface's frame).</Documentation>
      </InputProperty>
      <Hints><ShowInMenu category="TubeMap" /></Hints>
    </SourceProxy>
  </ProxyGroup>
</ServerManagerConfiguration>
