<ServerManagerConfiguration>
  <ProxyGroup name="filters">
    <SourceProxy name="TubeMapSkeletonSmoothing" class="vtkTubeMapSkeletonSmoothing" label="TubeMap Skeleton Smoothing">
      <Documentation short_help="Smooths the 2D skeleton without creating intersections.">Iterative neighbour averaging with fixed end points; a move that would create an intersection is refused.</Documentation>
      <InputProperty name="Input" port_index="0" command="SetInputConnection">
        <ProxyGroupDomain name="groups"><Group name="sources" /><Group name="filters" /></ProxyGroupDomain>
        <DataTypeDomain name="input_type"><DataType value="vtkPolyData" /></DataTypeDomain>
        <Documentation>A 2D skeleton (one polyline in z = 0).</Documentation>
      </InputProperty>
      <IntVectorProperty name="Iterations" label="Iterations" command="SetIterations" number_of_elements="1" default_values="10">
        <IntRangeDomain name="range" min="0" max="100000" />
        <Documentation>Smoothing passes.</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="Factor" label="Factor" command="SetFactor" number_of_elements="1" default_values="0.5">
        <DoubleRangeDomain name="range" min="1e-06" max="1" />
        <Documentation>Relaxation factor lambda.</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="Method" label="Method" command="SetMethod" number_of_elements="1" default_values="1">
        <EnumerationDomain name="enum"><Entry value="0" text="Laplacian" /><Entry value="1" text="Taubin" /></EnumerationDomain>
        <Documentation>Laplacian: the paper's averaging (shrinks); Taubin: lambda/mu smoothing (keeps the length).</Documentation>
      </IntVectorProperty>
      <Hints><ShowInMenu category="TubeMap" /></Hints>
    </SourceProxy>
  </ProxyGroup>
</ServerManagerConfiguration>
