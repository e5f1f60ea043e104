<ServerManagerConfiguration>
  <ProxyGroup name="sources">
    <SourceProxy name="TubeMapSurfaceReader" class="vtkTubeMapSurfaceReader"
                 label="TubeMap Surface Reader">
      <Documentation short_help="Reads a surface mesh or a centerline (.vtp .vtk .stl .obj .ply).">
        Reads a surface mesh or a centerline by file extension, as stored (no cleaning: that is
        Mesh Validation's job), refusing files that are malformed (non-finite coordinates, cells
        referring to missing points, points without cells).
      </Documentation>
      <StringVectorProperty name="FileName" command="SetFileName" number_of_elements="1"
                            panel_visibility="never">
        <FileListDomain name="files" />
        <Documentation>The surface or centerline file.</Documentation>
      </StringVectorProperty>
      <Hints>
        <ReaderFactory extensions="vtp vtk stl obj ply"
                       file_description="TubeMap surface (checked)" />
      </Hints>
    </SourceProxy>
  </ProxyGroup>
</ServerManagerConfiguration>
