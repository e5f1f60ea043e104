<ServerManagerConfiguration>
  <ProxyGroup name="filters">
    <SourceProxy name="TubeMapSkeletonLengthening" class="vtkTubeMapSkeletonLengthening" label="TubeMap Skeleton Lengthening">
      <Documentation short_help="Restores the projected skeleton's true length.">Rebuilds the projected skeleton from straight segments of the 3D lengths, turning by each projected angle (paper 3.2, eqs. 2-3). Input: the output of Skeleton Projection.</Documentation>
      <InputProperty name="Input" port_index="0" command="SetInputConnection">
        <ProxyGroupDomain name="groups"><Group name="sources" /><Group name="filters" /></ProxyGroupDomain>
        <DataTypeDomain name="input_type"><DataType value="vtkPolyData" /></DataTypeDomain>
        <Documentation>The output of TubeMap Skeleton Projection.</Documentation>
      </InputProperty>
      <Hints><ShowInMenu category="TubeMap" /></Hints>
    </SourceProxy>
  </ProxyGroup>
</ServerManagerConfiguration>
