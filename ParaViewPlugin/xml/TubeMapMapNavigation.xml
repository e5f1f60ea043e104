<ServerManagerConfiguration>
  <ProxyGroup name="filters">
    <SourceProxy name="TubeMapMapNavigation" class="vtkTubeMapMapNavigation"
                 label="TubeMap Map Navigation">
      <Documentation short_help="Maps 3D points (polyps, an endoscope path) onto the map, and map points back to the 3D surface and their camera.">
        The navigation link between the 3D view and the context preserving map. Surface To Map:
        each point is projected onto the original surface (its nearest point) and placed on the
        map with the same barycentric coordinates in the same triangle. Ray To Map: the same
        with the first surface hit of a ray (point array Ray Direction). Map To Surface: a map
        point (x, y) goes to its 3D surface point; the camera (skeleton point) is interpolated
        too. Map To Map: a point on one map of a supine/prone pair goes to the other map and the
        other scan's wall; the map must be supine_map.vtp or prone_map.vtp of `tubemap register`
        (point arrays RegisteredPosition3D, RegisteredMapPosition, RegistrationValid), the output
        points lie at the other map's position and carry RegisteredMapPosition,
        RegisteredPosition3D, RegistrationValid and RegistrationAcrossCut. Output point data:
        InputPoint, MapPosition, SurfacePoint, CameraPosition, MapTriangleId, Barycentric,
        SurfaceDistance or MapDistance, NavigationValid (0 for points outside the map or without
        a surface hit; their values are NaN).
      </Documentation>
      <InputProperty name="Input" port_index="0" command="SetInputConnection">
        <ProxyGroupDomain name="groups"><Group name="sources" /><Group name="filters" /></ProxyGroupDomain>
        <DataTypeDomain name="input_type"><DataType value="vtkPolyData" /></DataTypeDomain>
        <InputArrayDomain name="input_array" attribute_type="point" number_of_components="3" />
        <Documentation>The flattened map (TubeMap Context Preserving Map, output Map) with the Position3D and CameraPosition point arrays.</Documentation>
      </InputProperty>
      <InputProperty name="Points" port_index="1" command="SetInputConnection">
        <ProxyGroupDomain name="groups"><Group name="sources" /><Group name="filters" /></ProxyGroupDomain>
        <DataTypeDomain name="input_type"><DataType value="vtkPointSet" /></DataTypeDomain>
        <Documentation>The points to map: 3D points in the surface's frame (mm), or map points (x, y) for Map To Surface and Map To Map. A polyline stays a polyline.</Documentation>
      </InputProperty>
      <IntVectorProperty name="Mode" label="Mode" command="SetMode" number_of_elements="1" default_values="0">
        <EnumerationDomain name="enum"><Entry value="0" text="Surface To Map" /><Entry value="1" text="Ray To Map" /><Entry value="2" text="Map To Surface" /><Entry value="3" text="Map To Map" /></EnumerationDomain>
        <Documentation>Surface To Map: nearest surface point. Ray To Map: first hit of the ray along the Ray Direction array. Map To Surface: map point to the 3D surface point and its camera. Map To Map: map point to the other scan's map and wall (a map with the correspondence of tubemap register).</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="MapSnapDistance" label="Map Snap Distance" command="SetMapSnapDistance" number_of_elements="1" default_values="1">
        <DoubleRangeDomain name="range" min="0" max="100" />
        <Documentation>Map points outside the map but at most this far (mm) snap onto it; farther ones are flagged invalid.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="MaxSurfaceDistance" label="Max Surface Distance" command="SetMaxSurfaceDistance" number_of_elements="1" default_values="0">
        <DoubleRangeDomain name="range" min="0" max="1000" />
        <Documentation>3D points or ray hits farther than this from the surface (mm) are flagged invalid; 0 = no limit.</Documentation>
      </DoubleVectorProperty>
      <StringVectorProperty name="RayDirectionArrayName" label="Ray Direction Array" command="SetRayDirectionArrayName" number_of_elements="1" default_values="RayDirection">
        <Documentation>Name of the 3-component point array of ray directions (Ray To Map mode).</Documentation>
      </StringVectorProperty>
      <Hints><ShowInMenu category="TubeMap" /></Hints>
    </SourceProxy>
  </ProxyGroup>
</ServerManagerConfiguration>
