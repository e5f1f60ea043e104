// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class vtkTubeMapCenterlineExtraction
 * @brief The centerline of a segmented colon lumen: one polyline through the middle of the
 * lumen from one end to the other, 1 mm spacing, with the local radius.
 *
 * Input: the lumen mask (vtkImageData, one-component scalars, nonzero = lumen, e.g. from
 * vtkTubeMapLumenSegmentation) with origin, spacing and direction matrix.
 *
 * Output: vtkPolyData with one polyline, points in world (patient LPS) coordinates, mm. Point
 * data: Radius (mm, distance to the wall: the exact Euclidean distance map interpolated at the
 * point minus half a voxel), ArcLength (mm from the first point); Radius is the active scalar.
 * Field data: the mask's field data (view plane, PatientPosition, ...) plus
 * CenterlineExtraction.Length (mm), .StartVoxel and .EndVoxel (world mm of the path's end
 * voxels), .MaxDistance (mm), .LumenVoxels, .ComponentVoxels, .Summary.
 *
 * Method (tubemapLumenCenterline.h has the details): exact distance-from-boundary field D (mm);
 * end points by a double geodesic sweep (shortest paths from the deepest voxel to the farthest
 * voxel A, then from A to the farthest voxel B; the path runs from the lower of the two, the
 * rectum for a colon), or the voxels nearest to StartPoint
 * and EndPoint; Dijkstra over the 26-connected lumen voxels with a binary heap, each step costing
 * its length times (Dmax / D)^PenaltyExponent (Bitter et al.'s penalized distance, scale-free
 * form), which keeps the path on the medial ridge; the voxel path is smoothed with a Gaussian
 * along its arc length and resampled at PointSpacing.
 *
 * Parameters (defaults): UseGivenEndpoints (off); StartPoint, EndPoint (world mm);
 * EndpointSearchRadius (10 mm); PenaltyExponent (3, in (0, 16]); SmoothingSigma (2 mm, 0 = none);
 * PointSpacing (1 mm). Threads: VTK_SMP_MAX_THREADS when set, else all cores.
 *
 * Failure modes (vtkErrorMacro, empty output): no input or an empty volume; a mask with no
 * foreground voxel ("mask has no foreground voxel (no lumen)"); a lumen of one voxel; given end
 * points farther than EndpointSearchRadius from the lumen or not connected through it; invalid
 * parameters. Abort (SetAbortExecute) stops it with an empty output.
 */
#ifndef vtkTubeMapCenterlineExtraction_h
#define vtkTubeMapCenterlineExtraction_h

#include "tubemapImagingModule.h"
#include "vtkTubeMapSetGet.h"

#include <vtkPolyDataAlgorithm.h>

class TUBEMAPIMAGING_EXPORT vtkTubeMapCenterlineExtraction : public vtkPolyDataAlgorithm
{
public:
  vtkTubeMapDeclareAlgorithmMacro(vtkTubeMapCenterlineExtraction, vtkPolyDataAlgorithm);

  vtkTubeMapSetGetBooleanMacro(UseGivenEndpoints);
  vtkTubeMapSetGetVector3Macro(StartPoint, double);
  vtkTubeMapSetGetVector3Macro(EndPoint, double);
  vtkTubeMapSetGetClampMacro(EndpointSearchRadius, double, 0.0, 1000.0);
  vtkTubeMapSetGetClampMacro(PenaltyExponent, double, 0.01, 16.0);
  vtkTubeMapSetGetClampMacro(SmoothingSigma, double, 0.0, 100.0);
  vtkTubeMapSetGetClampMacro(PointSpacing, double, 0.01, 100.0);

protected:
  vtkTubeMapCenterlineExtraction();
  ~vtkTubeMapCenterlineExtraction() override = default;

  int FillInputPortInformation(int port, vtkInformation* info) override;
  int RequestUpdateExtent(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

private:
  vtkTubeMapCenterlineExtraction(const vtkTubeMapCenterlineExtraction&) = delete;
  void operator=(const vtkTubeMapCenterlineExtraction&) = delete;

  bool UseGivenEndpoints = false;
  double StartPoint[3] = { 0.0, 0.0, 0.0 };
  double EndPoint[3] = { 0.0, 0.0, 0.0 };
  double EndpointSearchRadius = 10.0;
  double PenaltyExponent = 3.0;
  double SmoothingSigma = 2.0;
  double PointSpacing = 1.0;
};

#endif
