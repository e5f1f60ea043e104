<ServerManagerConfiguration>
  <ProxyGroup name="filters">
    <SourceProxy name="TubeMapSkeletonResampling" class="vtkTubeMapSkeletonResampling" label="TubeMap Skeleton Resampling">
      <Documentation short_help="Resamples the centerline to equal arc-length steps.">Resamples a 3D centerline to equal arc-length steps (paper 3: all operations use an equally spaced skeleton). Radius and OriginalIndex are interpolated.</Documentation>
      <InputProperty name="Input" port_index="0" command="SetInputConnection">
        <ProxyGroupDomain name="groups"><Group name="sources" /><Group name="filters" /></ProxyGroupDomain>
        <DataTypeDomain name="input_type"><DataType value="vtkPolyData" /></DataTypeDomain>
        <Documentation>The centerline: one polyline (optional Radius point array, mm).</Documentation>
      </InputProperty>
      <DoubleVectorProperty name="Spacing" label="Spacing" command="SetSpacing" number_of_elements="1" default_values="1.0">
        <DoubleRangeDomain name="range" min="0.001" max="1000" />
        <Documentation>Step along the centerline, mm (the paper uses 1 mm).</Documentation>
      </DoubleVectorProperty>
      <Hints><ShowInMenu category="TubeMap" /></Hints>
    </SourceProxy>
  </ProxyGroup>
</ServerManagerConfiguration>
