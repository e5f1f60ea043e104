// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class vtkTubeMapLumenSurface
 * @brief The lumen surface of a segmented colon: a closed, manifold, genus-0 triangle mesh in
 * world coordinates with outward normals, decimated like the paper's meshes (section 6: about 5 %
 * of the marching-cubes faces).
 *
 * Input port 0: the lumen mask (vtkImageData, one-component scalars, nonzero = lumen, e.g. the
 * output of vtkTubeMapLumenSegmentation) with its origin, spacing and direction matrix.
 * Input port 1 (optional): the CT in HU on the same grid, used only with IsosurfaceSource = CT.
 *
 * Output: vtkPolyData, triangles, points in world (patient LPS) coordinates, mm: the contour is
 * computed in the image's index frame and every point mapped through the direction matrix
 * (VTK 9.1/9.2 contouring ignores it). Point data: Normals (outward, i.e. from the lumen into the
 * wall, the phantom's convention). Field data: the mask's field data (view plane, PatientPosition,
 * the segmentation report) plus LumenSurface.ContourFaces, .Components (pieces of the contour),
 * .SmoothedFaces (faces entering decimation), .DecimatedFaces, .Faces, .GenusBefore,
 * .GenusAfter, .HandlesRepaired, .HandleLoopLengths (mm, one per handle), .RepairFacesAdded,
 * .Validation (the core's mesh report of the output, one line), .Repair and .Decimation (one line
 * each), .Timing (seconds per step).
 *
 * Steps:
 * 1. IsosurfaceSource = Mask (default): the mask as 0/1 on its bounding box padded with zeros (so
 *    a lumen cut by the volume's edge is closed there), Gaussian smoothed with MaskSmoothing
 *    voxels (default 1.0; 0 = none; tubemapMaskSmoothing.h) and contoured at 0.5 with
 *    vtkFlyingEdges3D. IsosurfaceSource = CT: the CT contoured at WallValue (default -500 HU),
 *    restricted to the mask dilated by 2 voxels (every other voxel reads WallValue + 1500, so no
 *    other air is contoured).
 * 2. The largest piece (faces connected through vertices).
 * 3. Decimation to TargetFaces when > 0, else to TargetFraction of the contour's faces (default
 *    0.05: the paper's meshes "are simplified to approximately 5 % of their original size",
 *    section 6). DecimationMethod TubeMapQuadric (default): quadric edge collapses that keep the
 *    surface closed, manifold, oriented and of the same genus and never flip a face
 *    (tubemapMeshDecimation.h); VTKQuadric: vtkQuadricDecimation (about 8x slower here and
 *    without those guarantees; the validation below then catches what it breaks).
 * 4. vtkWindowedSincPolyDataFilter (SmoothingIterations, default 20, 0 = none; PassBand, default
 *    0.05; normalized coordinates, non-manifold smoothing on). It runs after decimation by
 *    default, on 5 % of the faces: the Gaussian already removed the voxel staircase, and on the
 *    1.5-million-face contour of a 512 x 512 x 400 CT the filter alone would take most of the
 *    time budget. SmoothBeforeDecimation puts it before step 3 (the literal order of the issue).
 * 5. The core's ValidateMesh (merges duplicates, drops degenerate faces, orients outward), then
 *    RepairTopology when the genus is above 0 (RepairTopology on, the default: each handle is cut
 *    along its shortest non-separating loop and capped), then ValidateMesh again: the output must
 *    be one closed manifold surface, of genus 0 when RepairTopology is on
 *    (tubemap::RequireUsableMesh). Point normals by vtkPolyDataNormals without splitting or
 *    reordering.
 *
 * Failure modes (vtkErrorMacro, empty output): no input or an empty mask; a mask with no
 * foreground voxel; IsosurfaceSource = CT without a CT on port 1 or with a CT on another grid;
 * a contour with no triangle; a mesh the repair cannot make closed, manifold and genus 0 (the
 * message names the problem, e.g. "open boundary with 2 loops"); more than 64 handles.
 * Abort is checked between the steps.
 */
#ifndef vtkTubeMapLumenSurface_h
#define vtkTubeMapLumenSurface_h

#include "tubemapImagingModule.h"
#include "vtkTubeMapSetGet.h"

#include <vtkPolyDataAlgorithm.h>

class TUBEMAPIMAGING_EXPORT vtkTubeMapLumenSurface : public vtkPolyDataAlgorithm
{
public:
  vtkTubeMapDeclareAlgorithmMacro(vtkTubeMapLumenSurface, vtkPolyDataAlgorithm);

  enum IsosurfaceSources { Mask = 0, CT = 1 };
  enum DecimationMethods
  {
    TubeMapQuadric = 0, ///< topology-preserving quadric collapses (tubemapMeshDecimation.h)
    VTKQuadric = 1      ///< vtkQuadricDecimation (slower, may change the topology)
  };

  /// The CT for IsosurfaceSource = CT (optional port 1).
  void SetVolumeConnection(vtkAlgorithmOutput* output) { this->SetInputConnection(1, output); }

  vtkTubeMapSetGetClampMacro(IsosurfaceSource, int, Mask, CT);
  vtkTubeMapSetGetClampMacro(MaskSmoothing, double, 0.0, 10.0);
  vtkTubeMapSetGetMacro(WallValue, double);
  vtkTubeMapSetGetClampMacro(SmoothingIterations, int, 0, 1000);
  vtkTubeMapSetGetClampMacro(PassBand, double, 0.001, 2.0);
  vtkTubeMapSetGetClampMacro(TargetFaces, vtkIdType, 0, VTK_ID_MAX);
  vtkTubeMapSetGetClampMacro(TargetFraction, double, 0.0001, 1.0);
  vtkTubeMapSetGetBooleanMacro(RepairTopology);
  vtkTubeMapSetGetClampMacro(DecimationMethod, int, TubeMapQuadric, VTKQuadric);
  vtkTubeMapSetGetBooleanMacro(SmoothBeforeDecimation);

protected:
  vtkTubeMapLumenSurface();
  ~vtkTubeMapLumenSurface() override = default;

  int FillInputPortInformation(int port, vtkInformation* info) override;
  int RequestUpdateExtent(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

private:
  vtkTubeMapLumenSurface(const vtkTubeMapLumenSurface&) = delete;
  void operator=(const vtkTubeMapLumenSurface&) = delete;

  int IsosurfaceSource = Mask;
  double MaskSmoothing = 1.0;
  double WallValue = -500.0;
  int SmoothingIterations = 20;
  double PassBand = 0.05;
  vtkIdType TargetFaces = 0;
  double TargetFraction = 0.05;
  bool RepairTopology = true;
  int DecimationMethod = TubeMapQuadric;
  bool SmoothBeforeDecimation = false;
};

#endif
