<ServerManagerConfiguration>
  <ProxyGroup name="filters">
    <SourceProxy name="TubeMapInputFrame" class="vtkTubeMapInputFrame" label="TubeMap Input Frame">
      <Documentation short_help="The mesh and centerline in mm near the origin, as the one-step map computes.">Scales a mesh not in mm (metres, micrometres) by a power of 1000 and moves one far from the origin to a frame centred on it, as the one-step map does before mapping; field data Frame.Origin, Frame.Exponent, Frame.UnitScale. Output Frame brings the map back.</Documentation>
      <OutputPort name="Mesh" index="0" />
      <OutputPort name="Centerline" index="1" />
      <InputProperty name="Input" port_index="0" command="SetInputConnection">
        <ProxyGroupDomain name="groups"><Group name="sources" /><Group name="filters" /></ProxyGroupDomain>
        <DataTypeDomain name="input_type"><DataType value="vtkPolyData" /></DataTypeDomain>
        <Documentation>The surface mesh.</Documentation>
      </InputProperty>
      <InputProperty name="Centerline" port_index="1" command="SetInputConnection">
        <ProxyGroupDomain name="groups"><Group name="sources" /><Group name="filters" /></ProxyGroupDomain>
        <DataTypeDomain name="input_type"><DataType value="vtkPolyData" /></DataTypeDomain>
        <Documentation>Its centerline (Radius optional, scaled too).</Documentation>
      </InputProperty>
      <IntVectorProperty name="CheckCenterlineUnits" label="Check Centerline Units" command="SetCheckCenterlineUnits" number_of_elements="1" default_values="1">
        <BooleanDomain name="bool" />
        <Documentation>Refuse a centerline in other units than its mesh before scaling.</Documentation>
      </IntVectorProperty>
      <Hints><ShowInMenu category="TubeMap" /></Hints>
    </SourceProxy>
  </ProxyGroup>
</ServerManagerConfiguration>
