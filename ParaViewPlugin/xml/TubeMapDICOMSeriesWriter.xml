<ServerManagerConfiguration>
  <ProxyGroup name="writers">
    <WriterProxy name="TubeMapDICOMSeriesWriter" class="vtkTubeMapDICOMSeriesWriter"
                 label="TubeMap DICOM Series Writer">
      <Documentation short_help="Writes a volume as a DICOM CT series (one file per slice).">
        Writes image data in DICOM patient coordinates (LPS, mm, Hounsfield units) as a CT
        series, one file per slice, into the folder named by FileName (created if missing).
      </Documentation>
      <InputProperty name="Input" command="SetInputConnection" panel_visibility="never">
        <DataTypeDomain name="input_type"><DataType value="vtkImageData" /></DataTypeDomain>
        <Documentation>The volume (origin, spacing and direction in patient coordinates).</Documentation>
      </InputProperty>
      <StringVectorProperty name="FileName" command="SetDirectoryName" number_of_elements="1"
                            panel_visibility="never">
        <Documentation>The output folder (slice_0000.dcm ... are written into it).</Documentation>
      </StringVectorProperty>
      <StringVectorProperty name="PatientPosition" command="SetPatientPosition"
                            number_of_elements="1" default_values="HFS">
        <Documentation>DICOM PatientPosition (0018,5100).</Documentation>
      </StringVectorProperty>
      <StringVectorProperty name="SeriesDescription" command="SetSeriesDescription"
                            number_of_elements="1" default_values="TubeMap phantom">
        <Documentation>DICOM SeriesDescription.</Documentation>
      </StringVectorProperty>
      <IntVectorProperty name="UIDSeed" command="SetUIDSeed" number_of_elements="1"
                         default_values="1">
        <Documentation>Seed of the UIDs: the same input and seed give the same files.</Documentation>
      </IntVectorProperty>
      <Hints>
        <WriterFactory extensions="dcm" file_description="TubeMap DICOM series (folder)" />
      </Hints>
    </WriterProxy>
  </ProxyGroup>
</ServerManagerConfiguration>
