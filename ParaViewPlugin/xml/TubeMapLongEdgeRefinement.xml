<ServerManagerConfiguration>
  <ProxyGroup name="filters">
    <SourceProxy name="TubeMapLongEdgeRefinement" class="vtkTubeMapLongEdgeRefinement" label="TubeMap Long Edge Refinement">
      <Documentation short_help="Bisects edges much longer than the median (decimators' needles) before the map.">Splits every edge longer than Max Edge Factor x the median edge length at its midpoint, longest first, keeping the surface's shape, as the one-step map does after its topology repair. A mesh without such edges passes through unchanged.</Documentation>
      <InputProperty name="Input" command="SetInputConnection">
        <ProxyGroupDomain name="groups"><Group name="sources" /><Group name="filters" /></ProxyGroupDomain>
        <DataTypeDomain name="input_type"><DataType value="vtkPolyData" /></DataTypeDomain>
        <Documentation>The closed mesh (Topology Repair's output).</Documentation>
      </InputProperty>
      <DoubleVectorProperty name="MaxEdgeFactor" label="Max Edge Factor" command="SetMaxEdgeFactor" number_of_elements="1" default_values="4">
        <DoubleRangeDomain name="range" min="0" max="1000000" />
        <Documentation>Split edges longer than this x the median edge length (0: off).</Documentation>
      </DoubleVectorProperty>
      <Hints><ShowInMenu category="TubeMap" /></Hints>
    </SourceProxy>
  </ProxyGroup>
</ServerManagerConfiguration>
