<ServerManagerConfiguration>
  <!-- Paper section 5, one step (Filters/Conformal/vtkTubeMapTargetRicciFlow.h documents arrays and field data). -->
  <ProxyGroup name="filters">
    <SourceProxy name="TubeMapTargetRicciFlow" class="vtkTubeMapTargetRicciFlow" label="TubeMap Target Ricci Flow">
      <Documentation short_help="Paper 5.2, phi2: the target triangulation onto its rectangle D2.">Discrete Ricci flow of the target triangulation onto a rectangle whose corners correspond to the surface's. Adds RectangleCoordinates and RicciFlow.* field data; the second output shows D2.</Documentation>
      <OutputPort name="Target" index="0" />
      <OutputPort name="Rectangle" index="1" />
      <InputProperty name="Input" port_index="0" command="SetInputConnection">
        <ProxyGroupDomain name="groups"><Group name="sources" /><Group name="filters" /></ProxyGroupDomain>
        <DataTypeDomain name="input_type"><DataType value="vtkPolyData" /></DataTypeDomain>
        <Documentation>The target triangulation (Target Triangulation's output).</Documentation>
      </InputProperty>
      <StringVectorProperty name="Solver" label="Sparse Solver" command="SetSolver" number_of_elements="1" default_values="default">
        <StringListDomain name="list"><String value="default" /><String value="ldlt" /><String value="llt" /><String value="cholmod" /><String value="cholmod-amd" /><String value="cholmod-metis" /></StringListDomain>
        <Documentation>Sparse solver of the flow: default (CHOLMOD when built with it, else Eigen's LDLT), or a named one (the cholmod ones only when the build has CHOLMOD).</Documentation>
      </StringVectorProperty>
      <DoubleVectorProperty name="Tolerance" label="Tolerance (radians)" command="SetTolerance" number_of_elements="1" default_values="1e-9">
        <DoubleRangeDomain name="range" min="1e-14" max="1" />
        <Documentation>Convergence: the largest curvature error |K - target| left, radians.</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="MaxIterations" label="Max Newton Iterations" command="SetMaxIterations" number_of_elements="1" default_values="200">
        <IntRangeDomain name="range" min="1" max="100000" />
        <Documentation>Newton iterations before the flow is reported as not converged.</Documentation>
      </IntVectorProperty>
      <Hints><ShowInMenu category="TubeMap" /></Hints>
    </SourceProxy>
  </ProxyGroup>
</ServerManagerConfiguration>
