<ServerManagerConfiguration>
  <ProxyGroup name="filters">
    <SourceProxy name="TubeMapSkeletalCorrespondence" class="vtkTubeMapSkeletalCorrespondence" label="TubeMap Skeletal Correspondence">
      <Documentation short_help="A position along the skeleton for every boundary vertex of the sliced surface.">Matches the cut path's vertices to positions along the resampled 3D centerline (paper 4.2): point data SkeletonIndex (fractional index) and SkeletonParameter (mm), NaN inside. Boundary Placement and Skeleton Radius read it.</Documentation>
      <InputProperty name="Input" port_index="0" command="SetInputConnection">
        <ProxyGroupDomain name="groups"><Group name="sources" /><Group name="filters" /></ProxyGroupDomain>
        <DataTypeDomain name="input_type"><DataType value="vtkPolyData" /></DataTypeDomain>
        <Documentation>The sliced disk (Surface Slicing's output).</Documentation>
      </InputProperty>
      <InputProperty name="Centerline3D" port_index="1" command="SetInputConnection">
        <ProxyGroupDomain name="groups"><Group name="sources" /><Group name="filters" /></ProxyGroupDomain>
        <DataTypeDomain name="input_type"><DataType value="vtkPolyData" /></DataTypeDomain>
        <Documentation>The resampled 3D centerline (Skeleton Layout's second output).</Documentation>
      </InputProperty>
      <IntVectorProperty name="SmoothingIterations" label="Smoothing Iterations" command="SetSmoothingIterations" number_of_elements="1" default_values="10">
        <IntRangeDomain name="range" min="0" max="10000" />
        <Documentation>Jacobi smoothing passes of the correspondence along the cut path (at least).</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="SmoothingSegments" label="Smoothing (skeleton segments)" command="SetSmoothingSegments" number_of_elements="1" default_values="4">
        <DoubleRangeDomain name="range" min="0" max="1000" />
        <Documentation>The correspondence is smoothed over at least this many skeleton segments of the cut path, whatever the mesh resolution (0: Smoothing Iterations only).</Documentation>
      </DoubleVectorProperty>
      <Hints><ShowInMenu category="TubeMap" /></Hints>
    </SourceProxy>
  </ProxyGroup>
</ServerManagerConfiguration>
