<ServerManagerConfiguration>
  <ProxyGroup name="filters">
    <SourceProxy name="TubeMapSkeletonLayout" class="vtkTubeMapSkeletonLayout" label="TubeMap Skeleton Layout">
      <Documentation short_help="The whole skeleton layout of paper section 3.">Resample, project, lengthen, untangle, smooth, space and smooth with the paper's defaults. Outputs: the 2D skeleton, the resampled 3D centerline (point for point), and the stages for figures.</Documentation>
      <OutputPort name="Skeleton2D" index="0" />
      <OutputPort name="Centerline3D" index="1" />
      <OutputPort name="Stages" index="2" />
      <InputProperty name="Input" port_index="0" command="SetInputConnection">
        <ProxyGroupDomain name="groups"><Group name="sources" /><Group name="filters" /></ProxyGroupDomain>
        <DataTypeDomain name="input_type"><DataType value="vtkPolyData" /></DataTypeDomain>
        <Documentation>The centerline: one polyline (optional Radius point array, mm).</Documentation>
      </InputProperty>
      <InputProperty name="ViewSource" port_index="1" command="SetInputConnection">
        <ProxyGroupDomain name="groups"><Group name="sources" /><Group name="filters" /></ProxyGroupDomain>
        <DataTypeDomain name="input_type"><DataType value="vtkDataObject" /></DataTypeDomain>
        <Documentation>Optional: a data set whose field data holds ViewRight/ViewUp (From Input mode).</Documentation> <Hints><Optional /></Hints>
      </InputProperty>
      <IntVectorProperty name="ViewMode" label="View Mode" command="SetViewMode" number_of_elements="1" default_values="0">
        <EnumerationDomain name="enum"><Entry value="0" text="Supine" /><Entry value="1" text="Right/Up" /><Entry value="2" text="View Direction" /><Entry value="3" text="Automatic" /><Entry value="4" text="From Input" /></EnumerationDomain>
        <Documentation>Supine: patient LPS coronal view from the front (head up, patient's right on the viewer's left). Right/Up: the given vectors. View Direction: from the viewer into the scene, with Up Hint. Automatic: the plane with fewest self-intersections, then least overlap. From Input: the plane in the field data of the View Source (e.g. the DICOM reader's output).</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="Right" label="Right" command="SetRight" number_of_elements="3" default_values="1 0 0">
        
        <Documentation>Right vector of the plane (Right/Up mode).</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="Up" label="Up" command="SetUp" number_of_elements="3" default_values="0 0 1">
        
        <Documentation>Up vector of the plane (Right/Up mode).</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="ViewDirection" label="View Direction" command="SetViewDirection" number_of_elements="3" default_values="0 1 0">
        
        <Documentation>From the viewer into the scene (View Direction mode).</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="UpHint" label="Up Hint" command="SetUpHint" number_of_elements="3" default_values="0 0 1">
        
        <Documentation>Preferred up direction (View Direction and Automatic modes).</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="Spacing" label="Spacing" command="SetSpacing" number_of_elements="1" default_values="1.0">
        <DoubleRangeDomain name="range" min="0.001" max="1000" />
        <Documentation>Resampling step, mm.</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="SpaceSections" label="Space Sections" command="SetSpaceSections" number_of_elements="1" default_values="1">
        <BooleanDomain name="bool" />
        <Documentation>Run the spacing step.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="RestoreLength" label="Restore Length" command="SetRestoreLength" number_of_elements="1" default_values="1">
        <BooleanDomain name="bool" />
        <Documentation>Rescale the final skeleton to the 3D length.</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="RibbonWidthFactor" label="Ribbon Width Factor" command="SetRibbonWidthFactor" number_of_elements="1" default_values="1">
        <DoubleRangeDomain name="range" min="1" max="3.141592653589793" />
        <Documentation>The spacing keeps sections apart for a boundary ribbon of this half-width in radii, 1 to pi (the Boundary Placement's Ribbon Width Factor; 1: the paper's).</Documentation>
      </DoubleVectorProperty>
      <Hints><ShowInMenu category="TubeMap" /></Hints>
    </SourceProxy>
  </ProxyGroup>
</ServerManagerConfiguration>
