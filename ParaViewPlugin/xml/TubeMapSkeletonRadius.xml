<ServerManagerConfiguration>
  <ProxyGroup name="filters">
    <SourceProxy name="TubeMapSkeletonRadius" class="vtkTubeMapSkeletonRadius" label="TubeMap Skeleton Radius">
      <Documentation short_help="The lumen radius along the resampled 3D skeleton, measured on the sliced surface.">Estimates the radius along the layout's resampled centerline from the disk and its skeletal correspondence (paper 4.3): point data EstimatedRadius (mm), which Boundary Placement uses for the boundary's half-width.</Documentation>
      <InputProperty name="Input" port_index="0" command="SetInputConnection">
        <ProxyGroupDomain name="groups"><Group name="sources" /><Group name="filters" /></ProxyGroupDomain>
        <DataTypeDomain name="input_type"><DataType value="vtkPolyData" /></DataTypeDomain>
        <Documentation>The disk with its correspondence (Skeletal Correspondence's output).</Documentation>
      </InputProperty>
      <InputProperty name="Centerline3D" port_index="1" command="SetInputConnection">
        <ProxyGroupDomain name="groups"><Group name="sources" /><Group name="filters" /></ProxyGroupDomain>
        <DataTypeDomain name="input_type"><DataType value="vtkPolyData" /></DataTypeDomain>
        <Documentation>The same resampled 3D centerline (Skeleton Layout's second output).</Documentation>
      </InputProperty>
      <IntVectorProperty name="RadiusMethod" label="Radius Method" command="SetRadiusMethod" number_of_elements="1" default_values="0">
        <EnumerationDomain name="enum"><Entry value="0" text="Slab median" /><Entry value="1" text="Paper (cut path)" /></EnumerationDomain>
        <Documentation>How the radius along the skeleton is estimated.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="SmoothingIterations" label="Smoothing Iterations" command="SetSmoothingIterations" number_of_elements="1" default_values="10">
        <IntRangeDomain name="range" min="0" max="10000" />
        <Documentation>Smoothing passes of the radius along the skeleton.</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="SlabHalfWidth" label="Slab Half Width (mm)" command="SetSlabHalfWidth" number_of_elements="1" default_values="0">
        <DoubleRangeDomain name="range" min="0" max="1000000" />
        <Documentation>Half-width of each skeleton point's slab for the slab median (0: the mean skeleton spacing).</Documentation>
      </DoubleVectorProperty>
      <Hints><ShowInMenu category="TubeMap" /></Hints>
    </SourceProxy>
  </ProxyGroup>
</ServerManagerConfiguration>
