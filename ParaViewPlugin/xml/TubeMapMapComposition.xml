<ServerManagerConfiguration>
  <!-- Paper section 5, one step (Filters/Conformal/vtkTubeMapMapComposition.h documents arrays and field data). -->
  <ProxyGroup name="filters">
    <SourceProxy name="TubeMapMapComposition" class="vtkTubeMapMapComposition" label="TubeMap Map Composition">
      <Documentation short_help="Paper 5.2, f = phi2^-1 o h o phi1: the flattened mesh.">Composes the maps: each surface vertex located in D2' and mapped into the target plane, folds repaired and counted, distortion measured. Output: the flattened mesh with Position3D, ConformalDistortion and LogAreaRatio.</Documentation>
      <OutputPort name="Map" index="0" />
      <InputProperty name="Input" port_index="0" command="SetInputConnection">
        <ProxyGroupDomain name="groups"><Group name="sources" /><Group name="filters" /></ProxyGroupDomain>
        <DataTypeDomain name="input_type"><DataType value="vtkPolyData" /></DataTypeDomain>
        <Documentation>The surface with phi1 (Surface Ricci Flow's first output).</Documentation>
      </InputProperty>
      <InputProperty name="Target" port_index="1" command="SetInputConnection">
        <ProxyGroupDomain name="groups"><Group name="sources" /><Group name="filters" /></ProxyGroupDomain>
        <DataTypeDomain name="input_type"><DataType value="vtkPolyData" /></DataTypeDomain>
        <Documentation>The deformed target (Harmonic Rectangle Map's first output).</Documentation>
      </InputProperty>
      <IntVectorProperty name="RepairFolds" label="Repair Folds" command="SetRepairFolds" number_of_elements="1" default_values="1">
        <BooleanDomain name="bool" />
        <Documentation>Repair folded triangles (local kernel repair, then untangling of patches).</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="FailOnFolds" label="Fail On Folds" command="SetFailOnFolds" number_of_elements="1" default_values="0">
        <BooleanDomain name="bool" />
        <Documentation>Make folds left after repair an error (off: they are counted in Composition.FoldedTriangles and warned about).</Documentation>
      </IntVectorProperty>
      <Hints><ShowInMenu category="TubeMap" /></Hints>
    </SourceProxy>
  </ProxyGroup>
</ServerManagerConfiguration>
