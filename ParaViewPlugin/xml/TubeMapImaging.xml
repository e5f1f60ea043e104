<ServerManagerConfiguration>
  <ProxyGroup name="filters">
    <SourceProxy name="TubeMapLumenSegmentation" class="vtkTubeMapLumenSegmentation"
                 label="TubeMap Lumen Segmentation">
      <Documentation short_help="Segments the air-filled colon of a CT (HU) into a 0/1 mask."
                     long_help="Air below the threshold, minus the air connected to the sides of the volume (outside the body) and the lungs, optionally plus tagged fluid; the component at the seed point or else the largest; grown into the partial-volume edge; enclosed pockets filled.">
        Air below Air Threshold; minus the components touching the four sides parallel to the
        head-feet axis (outside air) and those touching the head face with a mean above Lung
        Mean HU (lungs); optionally plus tagged fluid (electronic cleansing) that touches the
        air, with the air / fluid interface band; then the component containing the seed point,
        or else the largest; grown into voxels below Growth Threshold next to it; enclosed
        pockets filled. Output: unsigned char "LumenMask" (1 = lumen) on the CT's grid, its
        direction matrix included; field data LumenSegmentation.* with every count. Refuses a
        non-CT Modality, a volume without air below the threshold and NaN voxels.
      </Documentation>
      <InputProperty name="Input" command="SetInputConnection">
        <ProxyGroupDomain name="groups"><Group name="sources" /><Group name="filters" /></ProxyGroupDomain>
        <DataTypeDomain name="input_type"><DataType value="vtkImageData" /></DataTypeDomain>
        <InputArrayDomain name="input_array" attribute_type="point" number_of_components="1" />
        <Documentation>The CT in Hounsfield units (one-component point scalars), in patient coordinates.</Documentation>
      </InputProperty>
      <DoubleVectorProperty name="AirThreshold" label="Air Threshold" command="SetAirThreshold" number_of_elements="1" default_values="-800">
        <DoubleRangeDomain name="range" min="-1100" max="0" />
        <Documentation>Voxels below this value (HU) are air.</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="Connectivity" label="Connectivity" command="SetConnectivity" number_of_elements="1" default_values="26">
        <EnumerationDomain name="enum"><Entry value="6" text="6 (faces)" /><Entry value="18" text="18 (faces, edges)" /><Entry value="26" text="26 (faces, edges, corners)" /></EnumerationDomain>
        <Documentation>Voxel connectivity of the components.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="RemoveOutsideAir" label="Remove Outside Air" command="SetRemoveOutsideAir" number_of_elements="1" default_values="1">
        <BooleanDomain name="bool" />
        <Documentation>Drop air components that touch the sides of the volume parallel to the head-feet axis.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="RemoveLungs" label="Remove Lungs" command="SetRemoveLungs" number_of_elements="1" default_values="1">
        <BooleanDomain name="bool" />
        <Documentation>Drop air components that touch the head face of the volume and whose mean is above Lung Mean HU.</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="LungMeanHU" label="Lung Mean HU" command="SetLungMeanHU" number_of_elements="1" default_values="-900">
        <DoubleRangeDomain name="range" min="-1100" max="-500" />
        <Documentation>Lung parenchyma averages -830 to -880 HU, colon gas -950 to -1000 HU.</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="TaggedFluid" label="Tagged Fluid" command="SetTaggedFluid" number_of_elements="1" default_values="0">
        <BooleanDomain name="bool" />
        <Documentation>Electronic cleansing: bright fluid touching the air, and the partial-volume band between them, is lumen.</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="FluidThreshold" label="Fluid Threshold" command="SetFluidThreshold" number_of_elements="1" default_values="200">
        <DoubleRangeDomain name="range" min="0" max="3000" />
        <Hints><PropertyWidgetDecorator type="GenericDecorator" mode="visibility" property="TaggedFluid" value="1" /></Hints>
        <Documentation>Tagged fluid is above this value (HU).</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="FluidBand" label="Fluid Band" command="SetFluidBand" number_of_elements="1" default_values="2">
        <IntRangeDomain name="range" min="0" max="16" />
        <Hints><PropertyWidgetDecorator type="GenericDecorator" mode="visibility" property="TaggedFluid" value="1" /></Hints>
        <Documentation>Voxels: how near the air fluid must come, and the width of the interface band.</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="MinLumenVolume" label="Min Lumen Volume" command="SetMinLumenVolume" number_of_elements="1" default_values="1000">
        <DoubleRangeDomain name="range" min="0" max="1e9" />
        <Documentation>The largest component must hold at least this volume (mm^3) or the CT is refused as having no lumen air; a seed point is kept whatever its size.</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="UseSeedPoint" label="Use Seed Point" command="SetUseSeedPoint" number_of_elements="1" default_values="0">
        <BooleanDomain name="bool" />
        <Documentation>Keep the component at the seed point instead of the largest.</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="SeedPoint" label="Seed Point" command="SetSeedPoint" number_of_elements="3" default_values="0 0 0">
        <Hints><PropertyWidgetDecorator type="GenericDecorator" mode="visibility" property="UseSeedPoint" value="1" /></Hints>
        <Documentation>World (patient) coordinates, mm.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="SeedSearchRadius" label="Seed Search Radius" command="SetSeedSearchRadius" number_of_elements="1" default_values="10">
        <DoubleRangeDomain name="range" min="0" max="1000" />
        <Hints><PropertyWidgetDecorator type="GenericDecorator" mode="visibility" property="UseSeedPoint" value="1" /></Hints>
        <Documentation>A seed outside the lumen takes the nearest lumen voxel within this distance, mm.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="GrowthThreshold" label="Growth Threshold" command="SetGrowthThreshold" number_of_elements="1" default_values="-500">
        <DoubleRangeDomain name="range" min="-1100" max="0" />
        <Documentation>Partial-volume growth adds neighbouring voxels below this value (HU).</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="GrowthIterations" label="Growth Iterations" command="SetGrowthIterations" number_of_elements="1" default_values="1">
        <IntRangeDomain name="range" min="0" max="16" />
        <Documentation>Layers of partial-volume growth (0 = none).</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="FillHoles" label="Fill Holes" command="SetFillHoles" number_of_elements="1" default_values="1">
        <BooleanDomain name="bool" />
        <Documentation>Fill background pockets enclosed by the lumen.</Documentation>
      </IntVectorProperty>
      <Hints><ShowInMenu category="TubeMap" /></Hints>
    </SourceProxy>
  </ProxyGroup>
  <ProxyGroup name="filters">
    <SourceProxy name="TubeMapLumenSurface" class="vtkTubeMapLumenSurface" label="TubeMap Lumen Surface">
      <Documentation short_help="Closed, genus-0, decimated lumen surface of a mask, in world coordinates."
                     long_help="Flying edges on the Gaussian-smoothed mask (or on the CT at the wall value), mapped through the direction matrix, largest piece, topology-preserving quadric decimation to 5 percent of the faces, windowed-sinc smoothing, validation and genus repair.">
        Flying edges at 0.5 on the Gaussian-smoothed mask (or on the CT at Wall Value, restricted
        to the mask's neighbourhood), every point mapped through the image's direction matrix into
        patient coordinates; the largest piece; decimation to Target Faces, or else Target
        Fraction of the contour's faces (the paper's 5 %); windowed-sinc smoothing; validation and
        topology repair so the output is one closed, manifold, genus-0 surface with outward
        normals. Field data LumenSurface.* reports face counts, genus before/after, the handles
        cut and the seconds per step.
      </Documentation>
      <InputProperty name="Input" port_index="0" command="SetInputConnection">
        <ProxyGroupDomain name="groups"><Group name="sources" /><Group name="filters" /></ProxyGroupDomain>
        <DataTypeDomain name="input_type"><DataType value="vtkImageData" /></DataTypeDomain>
        <Documentation>The lumen mask (nonzero = lumen), e.g. from TubeMap Lumen Segmentation.</Documentation>
      </InputProperty>
      <InputProperty name="Volume" port_index="1" command="SetInputConnection">
        <ProxyGroupDomain name="groups"><Group name="sources" /><Group name="filters" /></ProxyGroupDomain>
        <DataTypeDomain name="input_type"><DataType value="vtkImageData" /></DataTypeDomain>
        <Hints><Optional /></Hints>
        <Documentation>The CT on the mask's grid, used when Isosurface Source is CT.</Documentation>
      </InputProperty>
      <IntVectorProperty name="IsosurfaceSource" label="Isosurface Source" command="SetIsosurfaceSource" number_of_elements="1" default_values="0">
        <EnumerationDomain name="enum"><Entry value="0" text="Mask" /><Entry value="1" text="CT" /></EnumerationDomain>
        <Documentation>Contour the smoothed mask at 0.5, or the CT at Wall Value.</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="MaskSmoothing" label="Mask Smoothing" command="SetMaskSmoothing" number_of_elements="1" default_values="1">
        <DoubleRangeDomain name="range" min="0" max="10" />
        <Documentation>Standard deviation of the Gaussian applied to the mask, voxels (0 = none).</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="WallValue" label="Wall Value" command="SetWallValue" number_of_elements="1" default_values="-500">
        <Hints><PropertyWidgetDecorator type="GenericDecorator" mode="visibility" property="IsosurfaceSource" value="1" /></Hints>
        <Documentation>Lumen / wall iso-value of the CT, HU.</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="TargetFaces" label="Target Faces" command="SetTargetFaces" number_of_elements="1" default_values="0">
        <IntRangeDomain name="range" min="0" max="100000000" />
        <Documentation>Faces after decimation; 0 uses Target Fraction.</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="TargetFraction" label="Target Fraction" command="SetTargetFraction" number_of_elements="1" default_values="0.05">
        <DoubleRangeDomain name="range" min="0.0001" max="1" />
        <Documentation>Fraction of the contour's faces kept when Target Faces is 0 (1 = no decimation).</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="DecimationMethod" label="Decimation Method" command="SetDecimationMethod" number_of_elements="1" default_values="0">
        <EnumerationDomain name="enum"><Entry value="0" text="TubeMap Quadric (topology preserving)" /><Entry value="1" text="vtkQuadricDecimation" /></EnumerationDomain>
        <Documentation>The decimator; TubeMap's keeps the surface manifold and its genus, and is several times faster.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="SmoothingIterations" label="Smoothing Iterations" command="SetSmoothingIterations" number_of_elements="1" default_values="20">
        <IntRangeDomain name="range" min="0" max="1000" />
        <Documentation>Windowed-sinc iterations (0 = none).</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="PassBand" label="Pass Band" command="SetPassBand" number_of_elements="1" default_values="0.05">
        <DoubleRangeDomain name="range" min="0.001" max="2" />
        <Documentation>Windowed-sinc pass band (smaller smooths more).</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="SmoothBeforeDecimation" label="Smooth Before Decimation" command="SetSmoothBeforeDecimation" number_of_elements="1" default_values="0">
        <BooleanDomain name="bool" />
        <Documentation>Run the windowed sinc on the full contour before decimating (slower) instead of after.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="RepairTopology" label="Repair Topology" command="SetRepairTopology" number_of_elements="1" default_values="1">
        <BooleanDomain name="bool" />
        <Documentation>Cut handles so the output is genus 0 (off: any genus is passed).</Documentation>
      </IntVectorProperty>
      <Hints><ShowInMenu category="TubeMap" /></Hints>
    </SourceProxy>
  </ProxyGroup>
  <ProxyGroup name="filters">
    <SourceProxy name="TubeMapCenterlineExtraction" class="vtkTubeMapCenterlineExtraction"
                 label="TubeMap Centerline Extraction">
      <Documentation short_help="Centerline of a lumen mask, 1 mm spacing, with Radius."
                     long_help="Exact distance-from-boundary field, end points by a double geodesic sweep (or given), Dijkstra minimal path with the penalty (Dmax / D)^p, Gaussian smoothing, 1 mm resampling, Radius from the distance field.">
        Exact Euclidean distance from the wall D; end points found by a double geodesic sweep (the
        two tips of the lumen) or given; minimal path over the 26-connected lumen voxels where a
        step costs its length times (Dmax / D)^p (Bitter et al.'s penalized distance), which keeps
        it in the middle; smoothed along its length and resampled at Point Spacing. Output: one
        polyline in patient coordinates with Radius (mm) and ArcLength point data; field data
        CenterlineExtraction.* and the mask's view plane.
      </Documentation>
      <InputProperty name="Input" command="SetInputConnection">
        <ProxyGroupDomain name="groups"><Group name="sources" /><Group name="filters" /></ProxyGroupDomain>
        <DataTypeDomain name="input_type"><DataType value="vtkImageData" /></DataTypeDomain>
        <Documentation>The lumen mask (nonzero = lumen).</Documentation>
      </InputProperty>
      <IntVectorProperty name="UseGivenEndpoints" label="Use Given End Points" command="SetUseGivenEndpoints" number_of_elements="1" default_values="0">
        <BooleanDomain name="bool" />
        <Documentation>Use Start Point and End Point instead of the automatic tips.</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="StartPoint" label="Start Point" command="SetStartPoint" number_of_elements="3" default_values="0 0 0">
        <Hints><PropertyWidgetDecorator type="GenericDecorator" mode="visibility" property="UseGivenEndpoints" value="1" /></Hints>
        <Documentation>World (patient) coordinates, mm.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="EndPoint" label="End Point" command="SetEndPoint" number_of_elements="3" default_values="0 0 0">
        <Hints><PropertyWidgetDecorator type="GenericDecorator" mode="visibility" property="UseGivenEndpoints" value="1" /></Hints>
        <Documentation>World (patient) coordinates, mm.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="EndpointSearchRadius" label="End Point Search Radius" command="SetEndpointSearchRadius" number_of_elements="1" default_values="10">
        <DoubleRangeDomain name="range" min="0" max="1000" />
        <Documentation>Given end points move to the nearest lumen voxel within this distance, mm.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="PenaltyExponent" label="Penalty Exponent" command="SetPenaltyExponent" number_of_elements="1" default_values="3">
        <DoubleRangeDomain name="range" min="0.01" max="16" />
        <Documentation>p in the step cost length * (Dmax / D)^p; higher keeps the path more central.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="SmoothingSigma" label="Smoothing Sigma" command="SetSmoothingSigma" number_of_elements="1" default_values="2">
        <DoubleRangeDomain name="range" min="0" max="100" />
        <Documentation>Gaussian smoothing of the voxel path along its length, mm (0 = none).</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="PointSpacing" label="Point Spacing" command="SetPointSpacing" number_of_elements="1" default_values="1">
        <DoubleRangeDomain name="range" min="0.01" max="100" />
        <Documentation>Distance between output points, mm.</Documentation>
      </DoubleVectorProperty>
      <Hints><ShowInMenu category="TubeMap" /></Hints>
    </SourceProxy>
    <SourceProxy name="TubeMapColonSegments" class="vtkTubeMapColonSegments"
                 label="TubeMap Colon Segments">
      <Documentation short_help="The colon's air segments in colon order, from a CT and a colon label."
                     long_help="Centerline of the colon label (pieces chained by straight bridges), air components within the label margin, each segment's interval along the colon and the gaps.">
        Where a collapsed or fluid-filled stretch splits the lumen: the colon label's centerline
        (rectum first; a label in pieces is chained by straight bridges), the air components
        within Label Margin of the label of at least Min Segment Volume, each one's interval of
        arc length along the colon, and the gaps. Output: the centerline with Radius, ArcLength
        and ColonSegmentId point data; field data ColonSegments.* (one value per segment, gap or
        bridge, in colon order).
      </Documentation>
      <InputProperty name="Input" port_index="0" command="SetInputConnection">
        <ProxyGroupDomain name="groups"><Group name="sources" /><Group name="filters" /></ProxyGroupDomain>
        <DataTypeDomain name="input_type"><DataType value="vtkImageData" /></DataTypeDomain>
        <Documentation>The CT in Hounsfield units.</Documentation>
      </InputProperty>
      <InputProperty name="Label" port_index="1" command="SetInputConnection">
        <ProxyGroupDomain name="groups"><Group name="sources" /><Group name="filters" /></ProxyGroupDomain>
        <DataTypeDomain name="input_type"><DataType value="vtkImageData" /></DataTypeDomain>
        <Documentation>The colon label (any grid: sampled onto the CT's by the nearest voxel).</Documentation>
      </InputProperty>
      <IntVectorProperty name="LabelValue" label="Label Value" command="SetLabelValue" number_of_elements="1" default_values="-1">
        <IntRangeDomain name="range" min="-1" max="1073741824" />
        <Documentation>The colon's value in the label (e.g. 20 in TotalSegmentator's); -1: every nonzero voxel.</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="AirThreshold" label="Air Threshold" command="SetAirThreshold" number_of_elements="1" default_values="-800">
        <DoubleRangeDomain name="range" min="-2000" max="2000" />
        <Documentation>Air is below this, HU.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="LabelMargin" label="Label Margin" command="SetLabelMargin" number_of_elements="1" default_values="3">
        <DoubleRangeDomain name="range" min="0" max="50" />
        <Documentation>Air within about this distance of the label counts as colon air, mm.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="MinSegmentVolume" label="Min Segment Volume" command="SetMinSegmentVolume" number_of_elements="1" default_values="1000">
        <DoubleRangeDomain name="range" min="0" max="1e9" />
        <Documentation>Smaller air pockets are not segments, mm^3.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="MaxArcJump" label="Max Arc Jump" command="SetMaxArcJump" number_of_elements="1" default_values="10">
        <DoubleRangeDomain name="range" min="0.01" max="10000" />
        <Documentation>A segment's interval is its longest run of arc lengths without a jump above this, mm.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="MinGap" label="Min Gap" command="SetMinGap" number_of_elements="1" default_values="5">
        <DoubleRangeDomain name="range" min="0" max="10000" />
        <Documentation>Shorter uncovered stretches are not reported as gaps, mm.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="MinLabelPieceVolume" label="Min Label Piece Volume" command="SetMinLabelPieceVolume" number_of_elements="1" default_values="5000">
        <DoubleRangeDomain name="range" min="0" max="1e9" />
        <Documentation>Smaller pieces of the label are left out of the centerline, mm^3.</Documentation>
      </DoubleVectorProperty>
      <Hints><ShowInMenu category="TubeMap" /></Hints>
    </SourceProxy>
    <SourceProxy name="TubeMapColonCourse" class="vtkTubeMapColonCourse"
                 label="TubeMap Colon Course">
      <Documentation short_help="The colon's air segments in colon order, from the CT alone."
                     long_help="Air components inside the body chained from the rectum by minimal-cost crossings through tissue; each segment's interval along the chained centerline and the gaps.">
        Where a collapsed or fluid-filled stretch splits the lumen and no colon label is at hand:
        the air components inside the body of at least Min Segment Volume, chained from the one
        with the lowest tip (the rectum) by minimal-cost paths through the tissue between their
        end faces (air cheap, soft tissue moderate, bone and outside air impassable), each
        one's interval of arc length along the chained centerline, and the gaps. Components the
        chain does not reach are left out and counted. Output as TubeMap Colon Segments'.
      </Documentation>
      <InputProperty name="Input" command="SetInputConnection">
        <ProxyGroupDomain name="groups"><Group name="sources" /><Group name="filters" /></ProxyGroupDomain>
        <DataTypeDomain name="input_type"><DataType value="vtkImageData" /></DataTypeDomain>
        <Documentation>The CT in Hounsfield units.</Documentation>
      </InputProperty>
      <DoubleVectorProperty name="AirThreshold" label="Air Threshold" command="SetAirThreshold" number_of_elements="1" default_values="-800">
        <DoubleRangeDomain name="range" min="-2000" max="2000" />
        <Documentation>Air is below this, HU.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="MinSegmentVolume" label="Min Segment Volume" command="SetMinSegmentVolume" number_of_elements="1" default_values="5000">
        <DoubleRangeDomain name="range" min="0" max="1e9" />
        <Documentation>Smaller air pockets are not candidates (a crossing still passes them as air), mm^3.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="MaxBridgeLength" label="Max Bridge Length" command="SetMaxBridgeLength" number_of_elements="1" default_values="100">
        <DoubleRangeDomain name="range" min="0.01" max="1000" />
        <Documentation>The longest crossing of tissue between two air components, mm of soft tissue.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="AirCost" label="Air Cost" command="SetAirCost" number_of_elements="1" default_values="0.1">
        <DoubleRangeDomain name="range" min="0.001" max="1" />
        <Documentation>Cost per mm of a crossing in air (soft tissue: 1).</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="SoftTissueHU" label="Soft Tissue HU" command="SetSoftTissueHU" number_of_elements="1" default_values="0">
        <DoubleRangeDomain name="range" min="-2000" max="2000" />
        <Documentation>The cost per mm rises from Air Cost at the air threshold to 1 here, then to 3 at the bone threshold, HU.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="BoneThreshold" label="Bone Threshold" command="SetBoneThreshold" number_of_elements="1" default_values="300">
        <DoubleRangeDomain name="range" min="-2000" max="4000" />
        <Documentation>Crossings do not pass voxels at or above this, HU.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="DirectionWeight" label="Direction Weight" command="SetDirectionWeight" number_of_elements="1" default_values="1">
        <DoubleRangeDomain name="range" min="0" max="100" />
        <Documentation>How much a turn away from the colon's heading raises a crossing's cost (0: none).</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="TipReach" label="Tip Reach" command="SetTipReach" number_of_elements="1" default_values="5">
        <DoubleRangeDomain name="range" min="0" max="100" />
        <Documentation>A crossing enters an air component within this of its end face, mm.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="MaxArcJump" label="Max Arc Jump" command="SetMaxArcJump" number_of_elements="1" default_values="10">
        <DoubleRangeDomain name="range" min="0.01" max="10000" />
        <Documentation>A segment's interval is its longest run of arc lengths without a jump above this, mm.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="MinGap" label="Min Gap" command="SetMinGap" number_of_elements="1" default_values="5">
        <DoubleRangeDomain name="range" min="0" max="10000" />
        <Documentation>Shorter uncovered stretches are not reported as gaps, mm.</Documentation>
      </DoubleVectorProperty>
      <Hints><ShowInMenu category="TubeMap" /></Hints>
    </SourceProxy>
  </ProxyGroup>
</ServerManagerConfiguration>
