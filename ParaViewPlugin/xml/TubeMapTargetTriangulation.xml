<ServerManagerConfiguration>
  <!-- Paper section 5, one step (Filters/Conformal/vtkTubeMapTargetTriangulation.h documents arrays and field data). -->
  <ProxyGroup name="filters">
    <SourceProxy name="TubeMapTargetTriangulation" class="vtkTubeMapTargetTriangulation" label="TubeMap Target Triangulation">
      <Documentation short_help="Paper 5.2, S2: the constrained Delaunay triangulation of the boundary polygon.">Refined constrained Delaunay triangulation of the map boundary polygon (the target domain S2), with its boundary loop, corners and boundary Steiner points in field data for the next steps.</Documentation>
      <OutputPort name="Target" index="0" />
      <InputProperty name="Input" port_index="0" command="SetInputConnection">
        <ProxyGroupDomain name="groups"><Group name="sources" /><Group name="filters" /></ProxyGroupDomain>
        <DataTypeDomain name="input_type"><DataType value="vtkPolyData" /></DataTypeDomain>
        <Documentation>The boundary polygon (Boundary Placement's second output).</Documentation>
      </InputProperty>
      <DoubleVectorProperty name="MinAngle" label="Minimum Angle (degrees)" command="SetMinAngle" number_of_elements="1" default_values="20">
        <DoubleRangeDomain name="range" min="0" max="34" />
        <Documentation>Quality bound of the triangles, degrees (0: no angle refinement).</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="EdgeFactor" label="Edge Factor" command="SetEdgeFactor" number_of_elements="1" default_values="2">
        <DoubleRangeDomain name="range" min="0" max="1000000" />
        <Documentation>Longest edge, in mean boundary edge lengths of the polygon (0: no size bound).</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="SplitBoundary" label="Split Boundary" command="SetSplitBoundary" number_of_elements="1" default_values="1">
        <BooleanDomain name="bool" />
        <Documentation>Allow Steiner points on the polygon's edges (needed for the 20 degree bound everywhere).</Documentation>
      </IntVectorProperty>
      <Hints><ShowInMenu category="TubeMap" /></Hints>
    </SourceProxy>
  </ProxyGroup>
</ServerManagerConfiguration>
