// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class vtkTubeMapColonSegments
 * @brief The colon's air segments in colon order, from a CT and a colon label (issue 24): where
 * a collapsed or fluid-filled stretch splits the lumen, which pieces there are, where each lies
 * along the colon, and the gaps between them.
 *
 * A thin wrapper over tubemap::FindColonSegments (Filters/Core/Imaging/tubemapColonSegments.h:
 * the method).
 *
 * Inputs (vtkImageData): port 0 the CT in HU (one-component scalars; a Modality other than CT
 * in its field data is refused); port 1 the colon label (one-component scalars: voxels equal to
 * LabelValue are colon, or every nonzero voxel when LabelValue < 0), on the CT's grid or any
 * other (sampled onto the CT's grid by the nearest voxel in world coordinates).
 *
 * Output (vtkPolyData): the label's centerline, one polyline from the rectum (the tip nearer the
 * feet) in world mm, with point data Radius (mm, in the label), ArcLength (mm) and
 * ColonSegmentId (the segment whose interval holds the point, -1 in a gap); field data, one
 * value per segment in colon order: ColonSegments.StartArc, .EndArc (mm along the centerline),
 * .Volume (mm^3), .SeedPoint (3 components: a voxel of the segment, for the lumen
 * segmentation's seed); per gap .GapStartArc, .GapEndArc; per straight bridge between label
 * pieces (tubemapColonSegments.h, step 1) .BridgeStartArc, .BridgeEndArc; figures .ColonLength
 * (mm), .AirLengthFraction, .LongestSegment (index), .SmallComponents, .LabelVoxels,
 * .LabelPieces.
 *
 * Parameters (defaults): LabelValue (-1: any nonzero); AirThreshold (-800 HU); LabelMargin
 * (3 mm); MinSegmentVolume (1000 mm^3); MaxArcJump (10 mm); MinGap (5 mm);
 * MinLabelPieceVolume (5000 mm^3).
 *
 * Failure modes (vtkErrorMacro naming the problem, empty output): a missing CT or label, an
 * empty volume, a non-CT modality, a label with no voxel of LabelValue on the CT's grid ("colon
 * label has no voxel"), a label too small for a centerline, no air segment in the label ("no
 * air in the colon label: ..."), invalid parameters. Abort stops it with an empty output.
 */
#ifndef vtkTubeMapColonSegments_h
#define vtkTubeMapColonSegments_h

#include "tubemapImagingModule.h"
#include "vtkTubeMapSetGet.h"

#include <vtkPolyDataAlgorithm.h>

class TUBEMAPIMAGING_EXPORT vtkTubeMapColonSegments : public vtkPolyDataAlgorithm
{
public:
  vtkTubeMapDeclareAlgorithmMacro(vtkTubeMapColonSegments, vtkPolyDataAlgorithm);

  /// The CT (port 0) and the colon label (port 1).
  void SetLabelConnection(vtkAlgorithmOutput* o) { this->SetInputConnection(1, o); }
  void SetLabelData(vtkDataObject* d) { this->SetInputData(1, d); }

  vtkTubeMapSetGetClampMacro(LabelValue, int, -1, 1 << 30);
  vtkTubeMapSetGetClampMacro(AirThreshold, double, -2000.0, 2000.0);
  vtkTubeMapSetGetClampMacro(LabelMargin, double, 0.0, 50.0);
  vtkTubeMapSetGetClampMacro(MinSegmentVolume, double, 0.0, 1e9);
  vtkTubeMapSetGetClampMacro(MaxArcJump, double, 0.01, 1e4);
  vtkTubeMapSetGetClampMacro(MinGap, double, 0.0, 1e4);
  vtkTubeMapSetGetClampMacro(MinLabelPieceVolume, double, 0.0, 1e9);

protected:
  vtkTubeMapColonSegments();
  ~vtkTubeMapColonSegments() override = default;

  int FillInputPortInformation(int port, vtkInformation* info) override;
  int RequestUpdateExtent(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

private:
  vtkTubeMapColonSegments(const vtkTubeMapColonSegments&) = delete;
  void operator=(const vtkTubeMapColonSegments&) = delete;

  // Defaults: tubemap::ColonSegmentsOptions (set in the constructor).
  int LabelValue = -1;
  double AirThreshold;
  double LabelMargin;
  double MinSegmentVolume;
  double MaxArcJump;
  double MinGap;
  double MinLabelPieceVolume;
};

#endif
