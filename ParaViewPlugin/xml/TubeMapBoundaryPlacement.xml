<ServerManagerConfiguration>
  <ProxyGroup name="filters">
    <SourceProxy name="TubeMapBoundaryPlacement" class="vtkTubeMapBoundaryPlacement" label="TubeMap Boundary Placement">
      <Documentation short_help="Correspondence, radius and the simple 2D boundary of the map.">Matches boundary vertices to skeleton positions, estimates the radius along the skeleton and places the 2D boundary around the 2D skeleton (paper 4.2-4.4), shrinking the radius locally where ribbons would overlap.</Documentation>
      <OutputPort name="SlicedSurface" index="0" />
      <OutputPort name="Boundary" index="1" />
      <OutputPort name="Skeleton" index="2" />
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
      <InputProperty name="Skeleton2D" port_index="2" command="SetInputConnection">
        <ProxyGroupDomain name="groups"><Group name="sources" /><Group name="filters" /></ProxyGroupDomain>
        <DataTypeDomain name="input_type"><DataType value="vtkPolyData" /></DataTypeDomain>
        <Documentation>The 2D skeleton (Skeleton Layout's first output).</Documentation>
      </InputProperty>
      <IntVectorProperty name="RadiusMethod" label="Radius Method" command="SetRadiusMethod" number_of_elements="1" default_values="0">
        <EnumerationDomain name="enum"><Entry value="0" text="Slab median" /><Entry value="1" text="Paper (cut path)" /></EnumerationDomain>
        <Documentation>How the radius along the skeleton is estimated.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="SmoothingIterations" label="Smoothing Iterations" command="SetSmoothingIterations" number_of_elements="1" default_values="10">
        <IntRangeDomain name="range" min="0" max="10000" />
        <Documentation>Smoothing passes of the correspondence and the radius.</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="CorrespondenceSmoothingSegments" label="Correspondence Smoothing (skeleton segments)" command="SetCorrespondenceSmoothingSegments" number_of_elements="1" default_values="4">
        <DoubleRangeDomain name="range" min="0" max="1000" />
        <Documentation>The correspondence is smoothed over at least this many skeleton segments of the cut path, whatever the mesh resolution (0: Smoothing Iterations only).</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="Clearance" label="Clearance" command="SetClearance" number_of_elements="1" default_values="0.9">
        <DoubleRangeDomain name="range" min="0.01" max="1" />
        <Documentation>Fraction of the available room a ribbon may use.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="RibbonWidthFactor" label="Ribbon Width Factor" command="SetRibbonWidthFactor" number_of_elements="1" default_values="1">
        <DoubleRangeDomain name="range" min="1" max="3.141592653589793" />
        <Documentation>Half-width of the boundary ribbon around the 2D skeleton, in radii, 1 to pi (1: the paper's ribbon, 2r wide for a wall 2 pi r round, which stretches the map about 3:1 across the skeleton; pi: nearly conformal). Give the Skeleton Layout the same value so that its spacing leaves room for the ribbon.</Documentation>
      </DoubleVectorProperty>
      <Hints><ShowInMenu category="TubeMap" /></Hints>
    </SourceProxy>
  </ProxyGroup>
</ServerManagerConfiguration>
