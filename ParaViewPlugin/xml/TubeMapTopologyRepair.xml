<ServerManagerConfiguration>
  <ProxyGroup name="filters">
    <SourceProxy name="TubeMapTopologyRepair" class="vtkTubeMapTopologyRepair" label="TubeMap Topology Repair">
      <Documentation short_help="Removes handles: the closed surface becomes genus 0.">Cuts each handle along its shortest non-separating cycle and caps both rims; a genus-0 mesh passes unchanged. What changed is reported in field data (Repair.*).</Documentation>
      <InputProperty name="Input" port_index="0" command="SetInputConnection">
        <ProxyGroupDomain name="groups"><Group name="sources" /><Group name="filters" /></ProxyGroupDomain>
        <DataTypeDomain name="input_type"><DataType value="vtkPolyData" /></DataTypeDomain>
        <Documentation>A closed, manifold, oriented mesh (Mesh Validation's output).</Documentation>
      </InputProperty>
      <IntVectorProperty name="MaxHandles" label="Max Handles" command="SetMaxHandles" number_of_elements="1" default_values="64">
        <IntRangeDomain name="range" min="0" max="100000" />
        <Documentation>Refuse meshes with more handles than this.</Documentation>
      </IntVectorProperty>
      <Hints><ShowInMenu category="TubeMap" /></Hints>
    </SourceProxy>
  </ProxyGroup>
</ServerManagerConfiguration>
