<ServerManagerConfiguration>
  <ProxyGroup name="filters">
    <SourceProxy name="TubeMapFlyThroughPath" class="vtkTubeMapFlyThroughPath"
                 label="TubeMap Fly Through Path">
      <Documentation short_help="Endoluminal fly-through cameras along the centerline, antegrade and retrograde.">
        Cameras on the centerline every Step mm, in both directions. Each looks towards the
        centerline Look Ahead mm farther on, turning by at most Max Turn degrees per mm; its up
        is carried by parallel transport (no roll). With a wall surface, the clearance of each
        camera is measured and end cameras nearer than Min Clearance are dropped. Output point
        data: CameraDirection, CameraUp, CameraFieldOfView, ArcLength, CameraClearance.
      </Documentation>
      <OutputPort name="Antegrade" index="0" />
      <OutputPort name="Retrograde" index="1" />
      <InputProperty name="Input" port_index="0" command="SetInputConnection">
        <ProxyGroupDomain name="groups"><Group name="sources" /><Group name="filters" /></ProxyGroupDomain>
        <DataTypeDomain name="input_type"><DataType value="vtkPolyData" /></DataTypeDomain>
        <Documentation>The centerline: one polyline (mm).</Documentation>
      </InputProperty>
      <InputProperty name="Wall" port_index="1" command="SetInputConnection">
        <ProxyGroupDomain name="groups"><Group name="sources" /><Group name="filters" /></ProxyGroupDomain>
        <DataTypeDomain name="input_type"><DataType value="vtkPolyData" /></DataTypeDomain>
        <Documentation>Optional: the lumen surface (triangles, mm), for the clearance.</Documentation> <Hints><Optional /></Hints>
      </InputProperty>
      <DoubleVectorProperty name="Step" label="Step" command="SetStep" number_of_elements="1" default_values="1">
        <DoubleRangeDomain name="range" min="0.001" max="1000" />
        <Documentation>Camera spacing along the centerline (mm).</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="FieldOfView" label="Field Of View" command="SetFieldOfView" number_of_elements="1" default_values="90">
        <DoubleRangeDomain name="range" min="1" max="179" />
        <Documentation>Full angle of the cameras' view cone (degrees).</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="MaxTurn" label="Max Turn" command="SetMaxTurn" number_of_elements="1" default_values="3">
        <DoubleRangeDomain name="range" min="0.001" max="180" />
        <Documentation>Largest change of view direction per mm of travel (degrees).</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="LookAhead" label="Look Ahead" command="SetLookAhead" number_of_elements="1" default_values="15">
        <DoubleRangeDomain name="range" min="0" max="1000" />
        <Documentation>The camera aims at the centerline point this far ahead (mm).</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="MinClearance" label="Min Clearance" command="SetMinClearance" number_of_elements="1" default_values="1">
        <DoubleRangeDomain name="range" min="0" max="1000" />
        <Documentation>End cameras nearer the wall than this (mm) are dropped.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="UpHint" label="Up Hint" command="SetUpHint" number_of_elements="3" default_values="0 0 1">
        <Documentation>The first camera's up, made perpendicular to its view direction.</Documentation>
      </DoubleVectorProperty>
      <Hints><ShowInMenu category="TubeMap" /></Hints>
    </SourceProxy>
  </ProxyGroup>
</ServerManagerConfiguration>
