<ServerManagerConfiguration>
  <!-- Paper section 5, one step (Filters/Conformal/vtkTubeMapHarmonicRectangleMap.h documents arrays and field data). -->
  <ProxyGroup name="filters">
    <SourceProxy name="TubeMapHarmonicRectangleMap" class="vtkTubeMapHarmonicRectangleMap" label="TubeMap Harmonic Rectangle Map">
      <Documentation short_help="Paper 5.2, h: the target's mesh moved from D2 onto D1 (D2').">Mean-value harmonic map of the target's mesh from its rectangle D2 onto the surface's rectangle D1, boundary fixed by the correspondence. Adds DeformedRectangleCoordinates; the second output shows D2'.</Documentation>
      <OutputPort name="Target" index="0" />
      <OutputPort name="DeformedTarget" index="1" />
      <InputProperty name="Input" port_index="0" command="SetInputConnection">
        <ProxyGroupDomain name="groups"><Group name="sources" /><Group name="filters" /></ProxyGroupDomain>
        <DataTypeDomain name="input_type"><DataType value="vtkPolyData" /></DataTypeDomain>
        <Documentation>The target with phi2 (Target Ricci Flow's first output).</Documentation>
      </InputProperty>
      <InputProperty name="Surface" port_index="1" command="SetInputConnection">
        <ProxyGroupDomain name="groups"><Group name="sources" /><Group name="filters" /></ProxyGroupDomain>
        <DataTypeDomain name="input_type"><DataType value="vtkPolyData" /></DataTypeDomain>
        <Documentation>The surface with phi1 (Surface Ricci Flow's first output).</Documentation>
      </InputProperty>
      <Hints><ShowInMenu category="TubeMap" /></Hints>
    </SourceProxy>
  </ProxyGroup>
</ServerManagerConfiguration>
