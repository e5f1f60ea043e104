<ServerManagerConfiguration>
  <ProxyGroup name="filters">
    <SourceProxy name="TubeMapSkeletonUntangling" class="vtkTubeMapSkeletonUntangling" label="TubeMap Skeleton Untangling">
      <Documentation short_help="Removes every self-intersection of the 2D skeleton.">Finds, classifies (abutment, loop, crossing) and corrects intersections as the paper describes (3.3), with a bounded iteration count and a documented fallback that always ends with none.</Documentation>
      <InputProperty name="Input" port_index="0" command="SetInputConnection">
        <ProxyGroupDomain name="groups"><Group name="sources" /><Group name="filters" /></ProxyGroupDomain>
        <DataTypeDomain name="input_type"><DataType value="vtkPolyData" /></DataTypeDomain>
        <Documentation>A 2D skeleton (one polyline in z = 0).</Documentation>
      </InputProperty>
      <IntVectorProperty name="MaxIterations" label="Max Iterations" command="SetMaxIterations" number_of_elements="1" default_values="0">
        <IntRangeDomain name="range" min="0" max="1000000" />
        <Documentation>Bound on corrections; 0 chooses 200 + 20 x the initial intersections.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="Fallback" label="Fallback" command="SetFallback" number_of_elements="1" default_values="1">
        <BooleanDomain name="bool" />
        <Documentation>Use the documented fallback when the paper's corrections stall (off: the paper's loop only, which may leave intersections).</Documentation>
      </IntVectorProperty>
      <Hints><ShowInMenu category="TubeMap" /></Hints>
    </SourceProxy>
  </ProxyGroup>
</ServerManagerConfiguration>
