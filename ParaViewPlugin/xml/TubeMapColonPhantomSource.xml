<ServerManagerConfiguration>
  <ProxyGroup name="sources">
    <SourceProxy name="TubeMapColonPhantomSource" class="vtkTubeMapColonPhantomSource"
                 label="TubeMap Colon Phantom">
      <Documentation
        long_help="The synthetic large intestine: surface, centerline, polyps and a CT-like volume."
        short_help="Synthetic colon phantom.">
        A realistic colon in DICOM patient coordinates (LPS, mm): rectum, a sigmoid loop that
        crosses itself seen from the front, descending colon, splenic flexure, transverse colon,
        hepatic flexure, ascending colon and cecum (1.2-1.6 m), lumen radius 12-35 mm, haustral
        folds and sessile polyps. Outputs: Surface (closed genus-0 lumen wall), Centerline
        (Radius, ArcLength), Polyps (centres with PolypId, PolypDiameter) and Volume (HU).
      </Documentation>
      <OutputPort name="Surface" index="0" />
      <OutputPort name="Centerline" index="1" />
      <OutputPort name="Polyps" index="2" />
      <OutputPort name="Volume" index="3" />
      <IntVectorProperty name="Seed" label="Seed" command="SetSeed" number_of_elements="1"
                         default_values="1">
        <IntRangeDomain name="range" min="0" />
        <Documentation>Seed of every random choice; the same seed gives the same phantom.</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="PolypDiameters" label="Polyp Diameters"
                            command="AddPolypDiameter" clean_command="RemoveAllPolypDiameters"
                            repeat_command="1" number_of_elements_per_command="1"
                            use_index="0" default_values="4 6 10">
        <DoubleRangeDomain name="range" min="0.1" max="12" />
        <Documentation>One sessile polyp per value, its diameter in mm (at most 12).</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="CollapsedSegments" label="Collapsed Segments"
                         command="SetCollapsedSegments" number_of_elements="1" default_values="0">
        <IntRangeDomain name="range" min="0" max="5" />
        <Documentation>Segments where the lumen is closed (soft tissue over 20-50 mm in the
        volume, seeded, away from the ends and the polyps): the volume's air splits into N + 1
        pieces. The surface stays the whole lumen; the centerline gets Collapsed (0/1).</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="FluidPools" label="Fluid Pools" command="SetFluidPools"
                         number_of_elements="1" default_values="0">
        <IntRangeDomain name="range" min="0" max="3" />
        <Documentation>Pools of tagged fluid (30-60 mm, seeded) in the posterior, gravity-dependent
        part of the lumen of the supine scan; the first fills the lumen completely. The centerline
        gets FluidFill.</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="FluidHU" label="Fluid HU" command="SetFluidHU"
                            number_of_elements="1" default_values="500">
        <DoubleRangeDomain name="range" min="200" max="1500" />
        <Documentation>The tagged fluid's density, HU.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="RingSpacing" label="Ring Spacing" command="SetRingSpacing"
                            number_of_elements="1" default_values="2">
        <DoubleRangeDomain name="range" min="0.1" max="20" />
        <Documentation>Distance between the surface's vertex rings along the centerline, mm.</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="VerticesPerRing" label="Vertices Per Ring"
                         command="SetVerticesPerRing" number_of_elements="1" default_values="48">
        <IntRangeDomain name="range" min="8" max="4096" />
        <Documentation>Vertices around each ring of the surface.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="GenerateVolume" label="Generate Volume" command="SetGenerateVolume"
                         number_of_elements="1" default_values="1">
        <BooleanDomain name="bool" />
        <Documentation>Also sample the CT-like volume (the Volume output).</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="VolumeSpacing" label="Volume Spacing"
                            command="SetVolumeSpacing" number_of_elements="1" default_values="0.8">
        <DoubleRangeDomain name="range" min="0.1" max="10" />
        <Documentation>Isotropic voxel spacing of the volume, mm.</Documentation>
        <Hints><PropertyWidgetDecorator type="GenericDecorator" mode="visibility" property="GenerateVolume" value="1" /></Hints>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="VolumeMargin" label="Volume Margin"
                            command="SetVolumeMargin" number_of_elements="1" default_values="20">
        <DoubleRangeDomain name="range" min="0" max="200" />
        <Documentation>Space around the colon's wall inside the volume, mm.</Documentation>
        <Hints><PropertyWidgetDecorator type="GenericDecorator" mode="visibility" property="GenerateVolume" value="1" /></Hints>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="NoiseSigma" label="Noise Sigma" command="SetNoiseSigma"
                            number_of_elements="1" default_values="20">
        <DoubleRangeDomain name="range" min="0" max="1000" />
        <Documentation>Standard deviation of the Gaussian noise added to the volume, HU.</Documentation>
        <Hints><PropertyWidgetDecorator type="GenericDecorator" mode="visibility" property="GenerateVolume" value="1" /></Hints>
      </DoubleVectorProperty>
      <StringVectorProperty name="PatientPosition" label="Patient Position"
                            command="SetPatientPosition" number_of_elements="1" default_values="HFS">
        <StringListDomain name="list">
          <String value="HFS" /><String value="HFP" /><String value="FFS" />
          <String value="FFP" /><String value="HFDL" /><String value="HFDR" />
        </StringListDomain>
        <Documentation>The position the scanner recorded: it orients the volume's axial slices.</Documentation>
      </StringVectorProperty>
      <DoubleVectorProperty name="ObliqueAngle" label="Oblique Angle"
                            command="SetObliqueAngle" number_of_elements="1" default_values="0">
        <DoubleRangeDomain name="range" min="-89" max="89" />
        <Documentation>Tilt of the slices about the image row direction (a gantry tilt), degrees.</Documentation>
      </DoubleVectorProperty>
      <Hints>
        <ShowInMenu category="TubeMap" />
      </Hints>
    </SourceProxy>
  </ProxyGroup>
</ServerManagerConfiguration>
