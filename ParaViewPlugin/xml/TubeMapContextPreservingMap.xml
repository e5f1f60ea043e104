<ServerManagerConfiguration>
  <ProxyGroup name="filters">
    <SourceProxy name="TubeMapContextPreservingMap" class="vtkTubeMapContextPreservingMap"
                 label="TubeMap Context Preserving Map">
      <Documentation short_help="The whole context preserving map: mesh + centerline in, flattened mesh out.">
        Validation and topology repair, skeleton layout, slicing and boundary placement, Ricci
        flow of the surface and of the target domain to rectangles, harmonic map and
        composition (Marino et al. 2011, sections 3-5). The Map output carries Position3D and
        CameraPosition for the map renderers; field data holds the quality figures (moduli,
        flipped triangles, distortion, lengths) and per-stage seconds.
      </Documentation>
      <OutputPort name="Map" index="0" />
      <OutputPort name="Rectangle" index="1" />
      <OutputPort name="StraightStrip" index="2" />
      <OutputPort name="Skeleton2D" index="3" />
      <OutputPort name="Boundary" index="4" />
      <OutputPort name="TargetDomain" index="5" />
      <OutputPort name="SkeletonStages" index="6" />
      <InputProperty name="Input" port_index="0" command="SetInputConnection">
        <ProxyGroupDomain name="groups"><Group name="sources" /><Group name="filters" /></ProxyGroupDomain>
        <DataTypeDomain name="input_type"><DataType value="vtkPolyData" /></DataTypeDomain>
        <Documentation>The closed surface mesh (mm).</Documentation>
      </InputProperty>
      <InputProperty name="Centerline" port_index="1" command="SetInputConnection">
        <ProxyGroupDomain name="groups"><Group name="sources" /><Group name="filters" /></ProxyGroupDomain>
        <DataTypeDomain name="input_type"><DataType value="vtkPolyData" /></DataTypeDomain>
        <Documentation>The 3D centerline: one polyline in the mesh's frame (Radius optional).</Documentation>
      </InputProperty>
      <InputProperty name="ViewSource" port_index="2" command="SetInputConnection">
        <ProxyGroupDomain name="groups"><Group name="sources" /><Group name="filters" /></ProxyGroupDomain>
        <DataTypeDomain name="input_type"><DataType value="vtkDataObject" /></DataTypeDomain>
        <Documentation>Optional: the CT volume whose field data holds the supine view plane (From Input mode).</Documentation>
        <Hints><Optional /></Hints>
      </InputProperty>
      <IntVectorProperty name="ViewMode" label="View Mode" command="SetViewMode" number_of_elements="1" default_values="0">
        <EnumerationDomain name="enum"><Entry value="0" text="Supine" /><Entry value="1" text="Right/Up" /><Entry value="2" text="View Direction" /><Entry value="3" text="Automatic" /><Entry value="4" text="From Input" /></EnumerationDomain>
        <Documentation>How the view plane of the skeleton layout is chosen (see TubeMap Skeleton Layout).</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="Right" label="Right" command="SetRight" number_of_elements="3" default_values="1 0 0">
        <Documentation>Right vector (Right/Up mode).</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="Up" label="Up" command="SetUp" number_of_elements="3" default_values="0 0 1">
        <Documentation>Up vector (Right/Up mode).</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="ViewDirection" label="View Direction" command="SetViewDirection" number_of_elements="3" default_values="0 1 0">
        <Documentation>From the viewer into the scene (View Direction mode).</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="UpHint" label="Up Hint" command="SetUpHint" number_of_elements="3" default_values="0 0 1">
        <Documentation>Preferred up direction (View Direction and Automatic modes).</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="Repair" label="Repair Topology" command="SetRepair" number_of_elements="1" default_values="1">
        <BooleanDomain name="bool" />
        <Documentation>Remove handles (genus above 0); a genus-0 mesh is never changed.</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="RefineEdgesLongerThan" label="Refine Edges Longer Than" command="SetRefineEdgesLongerThan" number_of_elements="1" default_values="4" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0" max="100" />
        <Documentation>Edges longer than this many times the median edge length are bisected before mapping (the needles decimators leave distort the conformal map); a mesh without such edges is unchanged. 0 turns it off.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="TargetMinAngle" label="Target Min Angle" command="SetTargetMinAngle" number_of_elements="1" default_values="20">
        <DoubleRangeDomain name="range" min="0" max="30" />
        <Documentation>Quality bound of the target domain's triangulation, degrees.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="RibbonWidthFactor" label="Ribbon Width Factor" command="SetRibbonWidthFactor" number_of_elements="1" default_values="1">
        <DoubleRangeDomain name="range" min="1" max="3.141592653589793" />
        <Documentation>Half-width of the map's boundary ribbon around the 2D skeleton, in radii, 1 to pi. 1 (the paper's): the ribbon is 2r wide for a wall 2 pi r round, so the map stretches the wall about 3:1 across the skeleton and a round polyp looks oval; pi: the target's modulus about the surface's, a nearly conformal map, wider and with its sections spaced farther apart.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="BoundarySlide" label="Boundary Slide" command="SetBoundarySlide" number_of_elements="1" default_values="0">
        <DoubleRangeDomain name="range" min="0" max="4" />
        <Documentation>Match the map's boundary to the surface's own conformal coordinate: the ribbon's width follows the surface's conformal length (factors 1/2 to 2) and each boundary vertex's skeleton position slides along the skeleton by at most this many local radii towards the one its coordinate asks for. 0 (default): the paper's correspondence and width. With Ribbon Width Factor pi, 1 lowers the distortion (real colon: mean |mu| 0.18 to 0.11).</Documentation>
      </DoubleVectorProperty>
      <StringVectorProperty name="Solver" label="Sparse Solver" command="SetSolver" number_of_elements="1" default_values="default">
        <StringListDomain name="list"><String value="default" /><String value="ldlt" /><String value="llt" /><String value="cholmod" /><String value="cholmod-amd" /><String value="cholmod-metis" /></StringListDomain>
        <Documentation>Sparse solver of both Ricci flows: default (CHOLMOD when built with it, else Eigen's LDLT), or a named one (the cholmod ones only when the build has CHOLMOD).</Documentation>
      </StringVectorProperty>
      <Hints><ShowInMenu category="TubeMap" /></Hints>
    </SourceProxy>
  </ProxyGroup>
</ServerManagerConfiguration>
