<ServerManagerConfiguration>
  <ProxyGroup name="sources">
    <SourceProxy name="TubeMapDICOMSeriesReader" class="vtkTubeMapDICOMSeriesReader"
                 label="TubeMap DICOM Series Reader">
      <Documentation short_help="Reads a DICOM series through ITK/GDCM in patient coordinates.">
        Reads one DICOM image series (the largest in the folder unless a SeriesInstanceUID is
        given; JPEG 2000 and other compressed syntaxes included), rescaled to HU, in DICOM
        patient coordinates with its direction matrix. Field data: PatientPosition,
        ImageOrientationPatient, Modality and the supine view plane (ViewRight, ViewUp,
        ViewNormal).
      </Documentation>
      <StringVectorProperty name="DirectoryName" label="DICOM Folder" command="SetDirectoryName"
                            number_of_elements="1" panel_visibility="default">
        <FileListDomain name="files" />
        <Documentation>The folder holding the series.</Documentation>
        <Hints><UseDirectoryName /></Hints>
      </StringVectorProperty>
      <StringVectorProperty name="SeriesInstanceUID" label="Series Instance UID"
                            command="SetSeriesInstanceUID" number_of_elements="1" default_values="">
        <Documentation>The series to read; empty picks the series with the most files.</Documentation>
      </StringVectorProperty>
      <IntVectorProperty name="RequireCT" label="Require CT" command="SetRequireCT"
                         number_of_elements="1" default_values="0">
        <BooleanDomain name="bool" />
        <Documentation>Refuse a series whose modality is not CT.</Documentation>
      </IntVectorProperty>
      <Hints><ShowInMenu category="TubeMap" /></Hints>
    </SourceProxy>
  </ProxyGroup>
  <ProxyGroup name="sources">
    <SourceProxy name="TubeMapVolumeReader" class="vtkTubeMapVolumeReader"
                 label="TubeMap Volume Reader">
      <Documentation short_help="Reads NIfTI / NRRD / MetaImage volumes through ITK in patient coordinates.">
        Reads a 3D volume through ITK with its orientation, in DICOM patient (LPS) coordinates.
      </Documentation>
      <StringVectorProperty name="FileName" command="SetFileName" number_of_elements="1"
                            panel_visibility="never">
        <FileListDomain name="files" />
        <Documentation>The volume file.</Documentation>
      </StringVectorProperty>
      <Hints>
        <ReaderFactory extensions="nii nii.gz nrrd nhdr mha mhd"
                       file_description="TubeMap volume (ITK, patient coordinates)" />
      </Hints>
    </SourceProxy>
  </ProxyGroup>
  <ProxyGroup name="sources">
    <SourceProxy name="TubeMapMidlineJSONReader" class="vtkTubeMapMidlineJSONReader"
                 label="TubeMap Midline JSON Reader">
      <Documentation short_help="Reads a GCA-Models midline (JSON) as a polyline.">
        Reads {"n": N, "points": [[x,y,z],...], "tangents": [...], "normals": [...]} into one
        polyline with Tangents, Normals and ArcLength point data.
      </Documentation>
      <StringVectorProperty name="FileName" command="SetFileName" number_of_elements="1"
                            panel_visibility="never">
        <FileListDomain name="files" />
        <Documentation>The midline JSON file.</Documentation>
      </StringVectorProperty>
      <Hints>
        <ReaderFactory extensions="json" file_description="TubeMap midline (GCA JSON)" />
      </Hints>
    </SourceProxy>
  </ProxyGroup>
</ServerManagerConfiguration>
