// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class vtkTubeMapSkeletonProjection
 * @brief Orthogonal projection of the 3D skeleton onto a view plane (paper section 3.1, eq. 1).
 *
 * Input port 0: the (resampled) 3D centerline. Optional input port 1: any data set whose field
 * data carries the view plane (ViewRight, ViewUp), e.g. the volume from
 * vtkTubeMapDICOMSeriesReader; used with ViewMode FromInput.
 * Output: the projected 2D polyline (x = Right . p, y = Up . p, z = 0) with ArcLength (the 2D
 * one), OriginalIndex, Radius, and Position3D (the 3D point each 2D point came from, which
 * vtkTubeMapSkeletonLengthening needs). Field data: ViewRight, ViewUp, ViewNormal (towards the
 * viewer) and, for Automatic, Projection.Intersections and Projection.Overlap (mm) of the chosen
 * view.
 *
 * Parameters:
 * - ViewMode: Supine (default: patient LPS coronal view from the front, head up, patient's right
 *   on the viewer's left), RightUp (Right and Up vectors, orthonormalized), Direction
 *   (ViewDirection from the viewer into the scene, with UpHint), Automatic (search the half
 *   sphere for the plane with fewest self-intersections, then least overlap), FromInput (the
 *   plane in the field data of input port 1).
 * - Right (1,0,0), Up (0,0,1), ViewDirection (0,1,0), UpHint (0,0,1).
 * Failure modes: zero or parallel vectors, a zero view direction, FromInput without a plane on
 * port 1, and the centerline errors of vtkTubeMapSkeletonFilter.
 */
#ifndef vtkTubeMapSkeletonProjection_h
#define vtkTubeMapSkeletonProjection_h

#include "vtkTubeMapSetGet.h"
#include "vtkTubeMapSkeletonFilter.h"
#include "vtkTubeMapViewPlane.h"

class TUBEMAPFILTERS_EXPORT vtkTubeMapSkeletonProjection : public vtkTubeMapSkeletonFilter
{
public:
  vtkTubeMapDeclareAlgorithmMacro(vtkTubeMapSkeletonProjection, vtkTubeMapSkeletonFilter);

  vtkTubeMapViewPlaneProperties();

  /// Connects the data set whose field data holds the view plane (ViewMode FromInput).
  void SetViewSourceConnection(vtkAlgorithmOutput* output) { this->SetInputConnection(1, output); }

protected:
  vtkTubeMapSkeletonProjection();
  int FillInputPortInformation(int port, vtkInformation* info) override;
  void Execute(vtkPolyData* input, vtkPolyData* output, vtkInformationVector** inputVector) override;

private:
  vtkTubeMapViewPlaneMembers();
};

#endif
