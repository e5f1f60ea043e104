<ServerManagerConfiguration>
  <ProxyGroup name="filters">
    <SourceProxy name="TubeMapWallCoverage" class="vtkTubeMapWallCoverage"
                 label="TubeMap Wall Coverage">
      <OutputPort name="Wall" index="0" />
      <OutputPort name="UnseenPatches" index="1" />
      <Documentation short_help="Which parts of the wall a fly-through shows; the unseen patches.">
        A face is seen from a camera within View Distance, inside its view cone, facing it, with
        no wall triangle between (occlusion by folds, by ray casting). A map (map.vtp) is taken
        at its 3D positions (Position3D) with its seam joined (OriginalVertexId), so the result
        can be shown on the map and on the 3D surface. Output cell data: Visibility (0 unseen,
        1 antegrade, 2 retrograde, 3 both), UnseenPatchId (-1 none); field data Coverage.Antegrade,
        Coverage.Retrograde, Coverage.Both, Coverage.BothDirections, Coverage.UnseenPatches.
        Output UnseenPatches: one point per unseen patch (largest first) on the wall, with its
        area (UnseenPatchArea), map position (MapPosition) and a camera that sees it
        (CameraPosition, CameraDirection, CameraUp, CameraFieldOfView).
      </Documentation>
      <InputProperty name="Input" port_index="0" command="SetInputConnection">
        <ProxyGroupDomain name="groups"><Group name="sources" /><Group name="filters" /></ProxyGroupDomain>
        <DataTypeDomain name="input_type"><DataType value="vtkPolyData" /></DataTypeDomain>
        <Documentation>The wall: a map or the lumen surface (triangles, mm).</Documentation>
      </InputProperty>
      <InputProperty name="Antegrade" port_index="1" command="SetInputConnection">
        <ProxyGroupDomain name="groups"><Group name="sources" /><Group name="filters" /></ProxyGroupDomain>
        <DataTypeDomain name="input_type"><DataType value="vtkPolyData" /></DataTypeDomain>
        <Documentation>The antegrade cameras (TubeMap Fly Through Path, output Antegrade).</Documentation>
      </InputProperty>
      <InputProperty name="Retrograde" port_index="2" command="SetInputConnection">
        <ProxyGroupDomain name="groups"><Group name="sources" /><Group name="filters" /></ProxyGroupDomain>
        <DataTypeDomain name="input_type"><DataType value="vtkPolyData" /></DataTypeDomain>
        <Documentation>Optional: the retrograde cameras (output Retrograde).</Documentation> <Hints><Optional /></Hints>
      </InputProperty>
      <DoubleVectorProperty name="ViewDistance" label="View Distance" command="SetViewDistance" number_of_elements="1" default_values="60">
        <DoubleRangeDomain name="range" min="0.001" max="10000" />
        <Documentation>Wall farther than this from a camera is not counted as seen (mm).</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="MinPatchArea" label="Min Patch Area" command="SetMinPatchArea" number_of_elements="1" default_values="10">
        <DoubleRangeDomain name="range" min="0" max="1e9" />
        <Documentation>Unseen patches smaller than this are not numbered (mm^2).</Documentation>
      </DoubleVectorProperty>
      <Hints><ShowInMenu category="TubeMap" /></Hints>
    </SourceProxy>
  </ProxyGroup>
</ServerManagerConfiguration>
