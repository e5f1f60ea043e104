<ServerManagerConfiguration>
  <ProxyGroup name="filters">
    <SourceProxy name="TubeMapSupineProneRegistration" class="vtkTubeMapSupineProneRegistration"
                 label="TubeMap Supine Prone Registration">
      <Documentation short_help="Registers the supine and prone scans of one colon and carries supine points (polyps) to their predicted prone positions.">
        Both walls in tube coordinates around their centerlines; the arc lengths matched by
        dynamic time warping of the fold and radius profiles, the angles by windowed
        circular cross-correlation of the walls' angular profiles; a supine point keeps its depth
        below the wall. Output 0: the supine surface with the ProneRegisteredPosition point array
        and the Registration.* field data (costs, correlations, LowConfidence: 1 when the two
        scans do not look like one colon). Output 1: the optional supine points at their predicted
        prone positions, with SupinePosition.
      </Documentation>
      <InputProperty name="Input" port_index="0" command="SetInputConnection">
        <ProxyGroupDomain name="groups"><Group name="sources" /><Group name="filters" /></ProxyGroupDomain>
        <DataTypeDomain name="input_type"><DataType value="vtkPolyData" /></DataTypeDomain>
        <Documentation>The supine lumen surface.</Documentation>
      </InputProperty>
      <InputProperty name="SupineCenterline" port_index="1" command="SetInputConnection">
        <ProxyGroupDomain name="groups"><Group name="sources" /><Group name="filters" /></ProxyGroupDomain>
        <DataTypeDomain name="input_type"><DataType value="vtkPolyData" /></DataTypeDomain>
        <Documentation>The supine centerline: one polyline from the anus to the cecum.</Documentation>
      </InputProperty>
      <InputProperty name="ProneSurface" port_index="2" command="SetInputConnection">
        <ProxyGroupDomain name="groups"><Group name="sources" /><Group name="filters" /></ProxyGroupDomain>
        <DataTypeDomain name="input_type"><DataType value="vtkPolyData" /></DataTypeDomain>
        <Documentation>The prone lumen surface.</Documentation>
      </InputProperty>
      <InputProperty name="ProneCenterline" port_index="3" command="SetInputConnection">
        <ProxyGroupDomain name="groups"><Group name="sources" /><Group name="filters" /></ProxyGroupDomain>
        <DataTypeDomain name="input_type"><DataType value="vtkPolyData" /></DataTypeDomain>
        <Documentation>The prone centerline: one polyline from the anus to the cecum.</Documentation>
      </InputProperty>
      <InputProperty name="Points" port_index="4" command="SetInputConnection">
        <ProxyGroupDomain name="groups"><Group name="sources" /><Group name="filters" /></ProxyGroupDomain>
        <DataTypeDomain name="input_type"><DataType value="vtkPointSet" /></DataTypeDomain>
        <Hints><Optional /></Hints>
        <Documentation>Optional supine points (polyp centres) to carry to the prone scan.</Documentation>
      </InputProperty>
      <OutputPort name="Registered Supine Surface" index="0" />
      <OutputPort name="Prone Points" index="1" />
      <Hints><ShowInMenu category="TubeMap" /></Hints>
    </SourceProxy>
  </ProxyGroup>
</ServerManagerConfiguration>
