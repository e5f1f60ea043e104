<ServerManagerConfiguration>
  <ProxyGroup name="filters">
    <SourceProxy name="TubeMapMeshValidation" class="vtkTubeMapMeshValidation" label="TubeMap Mesh Validation">
      <Documentation short_help="Cleans and checks a surface mesh.">Merges duplicate points, drops degenerate triangles, orients consistently and outward, and reports boundary loops, non-manifold edges and vertices, components, Euler characteristic and genus in field data. An unusable mesh is an error naming the problem.</Documentation>
      <InputProperty name="Input" port_index="0" command="SetInputConnection">
        <ProxyGroupDomain name="groups"><Group name="sources" /><Group name="filters" /></ProxyGroupDomain>
        <DataTypeDomain name="input_type"><DataType value="vtkPolyData" /></DataTypeDomain>
        <Documentation>The surface mesh.</Documentation>
      </InputProperty>
      <DoubleVectorProperty name="MergeTolerance" label="Merge Tolerance" command="SetMergeTolerance" number_of_elements="1" default_values="1e-07">
        <DoubleRangeDomain name="range" min="0" max="0.1" />
        <Documentation>Points closer than this fraction of the bounding-box diagonal are merged.</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="FailOnProblems" label="Fail On Problems" command="SetFailOnProblems" number_of_elements="1" default_values="1">
        <BooleanDomain name="bool" />
        <Documentation>Report an unusable mesh as an error (off: only report it in field data).</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="RequireGenusZero" label="Require Genus Zero" command="SetRequireGenusZero" number_of_elements="1" default_values="0">
        <BooleanDomain name="bool" />
        <Documentation>Also refuse closed meshes of genus above 0 (leave off to repair them next).</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="RepairNonManifold" label="Repair Non-Manifold" command="SetRepairNonManifold" number_of_elements="1" default_values="0">
        <BooleanDomain name="bool" />
        <Documentation>Repair isolated non-manifold edges and vertices (a decimator's dangling fin, two walls touching) and validate again, as the one-step map does; too many defects are an error.</Documentation>
      </IntVectorProperty>
      <Hints><ShowInMenu category="TubeMap" /></Hints>
    </SourceProxy>
  </ProxyGroup>
</ServerManagerConfiguration>
