// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class vtkTubeMapColonCourse
 * @brief The colon's air segments in colon order from the CT alone (issue 24): the air
 * components inside the body chained from the rectum by minimal-cost crossings through the
 * tissue of the collapsed stretches; what vtkTubeMapColonSegments gives with a colon label.
 *
 * A thin wrapper over tubemap::FindColonCourse (Filters/Core/Imaging/tubemapColonCourse.h: the
 * method and its limits: the chain is greedy, a stomach or small bowel pocket nearer than the
 * colon's next segment is taken).
 *
 * Input (vtkImageData): the CT in HU (one-component scalars; a Modality other than CT in its
 * field data is refused).
 *
 * Output (vtkPolyData): as vtkTubeMapColonSegments' (the same arrays and field data, written by
 * the same code): the chained centerline from the rectum, Radius, ArcLength and ColonSegmentId
 * point data; field data ColonSegments.StartArc, .EndArc, .Volume, .SeedPoint per segment,
 * .GapStartArc, .GapEndArc per gap, .BridgeStartArc, .BridgeEndArc per crossing (its tissue
 * part), figures .ColonLength, .AirLengthFraction, .LongestSegment, .SmallComponents,
 * .LeftOutComponents and .LeftOutVolume (candidates the chain did not reach, mm^3);
 * .LabelVoxels and .LabelPieces are 0.
 *
 * Parameters (defaults, tubemap::ColonCourseOptions): AirThreshold (-800 HU); MinSegmentVolume
 * (5000 mm^3); MaxBridgeLength (100 mm); AirCost (0.1); SoftTissueHU (0); BoneThreshold
 * (300 HU); DirectionWeight (1); TipReach (5 mm); MaxArcJump (10 mm); MinGap (5 mm).
 *
 * Failure modes (vtkErrorMacro naming the problem, empty output): a missing or empty CT, a
 * non-CT modality, no air, no air inside the body, fewer than two air components of at least
 * MinSegmentVolume ("colon course: no air component of at least ..."; one is a single segment), invalid
 * parameters. Abort stops it with an empty output.
 */
#ifndef vtkTubeMapColonCourse_h
#define vtkTubeMapColonCourse_h

#include "tubemapImagingModule.h"
#include "vtkTubeMapSetGet.h"

#include <vtkPolyDataAlgorithm.h>

class TUBEMAPIMAGING_EXPORT vtkTubeMapColonCourse : public vtkPolyDataAlgorithm
{
public:
  vtkTubeMapDeclareAlgorithmMacro(vtkTubeMapColonCourse, vtkPolyDataAlgorithm);

  vtkTubeMapSetGetClampMacro(AirThreshold, double, -2000.0, 2000.0);
  vtkTubeMapSetGetClampMacro(MinSegmentVolume, double, 0.0, 1e9);
  vtkTubeMapSetGetClampMacro(MaxBridgeLength, double, 0.01, 1000.0);
  vtkTubeMapSetGetClampMacro(AirCost, double, 0.001, 1.0);
  vtkTubeMapSetGetClampMacro(SoftTissueHU, double, -2000.0, 2000.0);
  vtkTubeMapSetGetClampMacro(BoneThreshold, double, -2000.0, 4000.0);
  vtkTubeMapSetGetClampMacro(DirectionWeight, double, 0.0, 100.0);
  vtkTubeMapSetGetClampMacro(TipReach, double, 0.0, 100.0);
  vtkTubeMapSetGetClampMacro(MaxArcJump, double, 0.01, 1e4);
  vtkTubeMapSetGetClampMacro(MinGap, double, 0.0, 1e4);

protected:
  vtkTubeMapColonCourse();
  ~vtkTubeMapColonCourse() override = default;

  int FillInputPortInformation(int port, vtkInformation* info) override;
  int RequestUpdateExtent(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

private:
  vtkTubeMapColonCourse(const vtkTubeMapColonCourse&) = delete;
  void operator=(const vtkTubeMapColonCourse&) = delete;

  // Defaults: tubemap::ColonCourseOptions (set in the constructor).
  double AirThreshold;
  double MinSegmentVolume;
  double MaxBridgeLength;
  double AirCost;
  double SoftTissueHU;
  double BoneThreshold;
  double DirectionWeight;
  double TipReach;
  double MaxArcJump;
  double MinGap;
};

#endif
