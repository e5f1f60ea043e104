// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class vtkTubeMapColonPhantomSource
 * @brief The synthetic large intestine: TubeMap's embedded default input and the ground truth
 * of its tests.
 *
 * A realistic colon in DICOM patient coordinates (LPS, mm: +x the patient's left, +y the back,
 * +z the head): rectum, a sigmoid loop that crosses itself when seen from the front, descending
 * colon, splenic flexure, a sagging transverse colon, hepatic flexure, ascending colon and
 * cecum; 1.2-1.6 m long, lumen radius 12-35 mm, haustral folds, and sessile polyps of the
 * given diameters. The geometry is tubemap::ColonPhantom in the core; see its header for the
 * construction and its guarantees. Deterministic for a seed.
 *
 * Outputs:
 * - port 0 (SurfacePort), vtkPolyData: the lumen surface, triangles, closed, manifold, genus 0,
 *   outward (away from the lumen axis) orientation. Point data: PolypId (-1 off polyps).
 * - port 1 (CenterlinePort), vtkPolyData: one polyline, about 1 mm spacing, from the anus to the
 *   cecum, the whole colon (collapsed parts included). Point data: Radius (mm), ArcLength (mm);
 *   with collapsed segments also Collapsed (1 in a collapse, else 0) and the field data
 *   CollapsedSegments (per collapse: start and end arc length, start and end point); with fluid
 *   pools FluidFill (filled fraction of the diameter) and FluidPools (start, end, fill, points).
 * - port 2 (PolypsPort), vtkPolyData: one vertex per polyp at its centre. Point data: PolypId,
 *   PolypDiameter (mm).
 * - port 3 (VolumePort), vtkImageData: a CT-like volume in HU (float scalars "ImageScalars"):
 *   lumen air about -1000, wall and polyps about +40, surrounding fat about -100, optional
 *   Gaussian noise, with a partial-volume transition so the -500 HU isosurface lies on the
 *   surface of port 0. The grid is the one a scanner would write for PatientPosition (axial
 *   slices, ImageOrientationPatient from the position, tilted by ObliqueAngle), with isotropic
 *   VolumeSpacing, covering the colon plus VolumeMargin. Empty when GenerateVolume is off. Field
 *   data: PatientPosition and the supine view plane (ViewRight, ViewUp, ViewNormal).
 *
 * Parameters (defaults): Seed (1); polyp diameters in mm (4, 6, 10; AddPolypDiameter /
 * RemoveAllPolypDiameters; each in (0, 12]); CollapsedSegments (0; at most 5: the lumen is
 * soft tissue over 20-50 mm at each, so the volume's air splits into N + 1 pieces; the surface
 * stays the whole, uncollapsed lumen); RingSpacing (2 mm) and VerticesPerRing (48) of the
 * surface; GenerateVolume (on); VolumeSpacing (0.8 mm); VolumeMargin (20 mm); NoiseSigma
 * (20 HU); PatientPosition ("HFS"); ObliqueAngle (0 degrees).
 *
 * Failure modes (vtkErrorMacro, empty outputs): an invalid parameter (named in the message),
 * an unknown patient position, a volume that would exceed 2^31 voxels.
 */
#ifndef vtkTubeMapColonPhantomSource_h
#define vtkTubeMapColonPhantomSource_h

#include "tubemapFiltersModule.h"
#include "vtkTubeMapSetGet.h"

#include <vtkPolyDataAlgorithm.h>

#include <string>
#include <vector>

class vtkImageData;
namespace tubemap
{
namespace vtkbridge
{
struct PhantomOutputOptions;
}
}

class TUBEMAPFILTERS_EXPORT vtkTubeMapColonPhantomSource : public vtkPolyDataAlgorithm
{
public:
  vtkTubeMapDeclareAlgorithmMacro(vtkTubeMapColonPhantomSource, vtkPolyDataAlgorithm);

  enum Ports { SurfacePort = 0, CenterlinePort = 1, PolypsPort = 2, VolumePort = 3 };

  vtkTubeMapSetGetMacro(Seed, unsigned int);
  /// Collapsed segments (0 to 5): the lumen closed in the volume (tubemapPhantomCollapse.h).
  /// Validated by the core (an error names the rule), not clamped.
  vtkTubeMapSetGetMacro(CollapsedSegments, int);
  /// Tagged-fluid pools (0 to 3) at FluidHU (200 to 1500, default 500) in the posterior
  /// (supine) part of the lumen, pool 0 filling it (tubemapPhantomFluid.h). Validated by the core.
  vtkTubeMapSetGetMacro(FluidPools, int);
  vtkTubeMapSetGetMacro(FluidHU, double);

  void AddPolypDiameter(double diameter);
  void RemoveAllPolypDiameters();

#ifndef __VTK_WRAP__
  /// The surface and volume settings above, as vtkTubeMapPhantomOutputs.h takes them (the
  /// prone scan of `tubemap phantom --prone-pair` is written with the same settings).
  void GetOutputOptions(tubemap::vtkbridge::PhantomOutputOptions& options) const;
#endif
  int GetNumberOfPolypDiameters() { return static_cast<int>(this->PolypDiameters.size()); }
  double GetPolypDiameter(int i);

  vtkTubeMapSetGetClampMacro(RingSpacing, double, 0.1, 20.0);
  vtkTubeMapSetGetClampMacro(VerticesPerRing, int, 8, 4096);

  vtkTubeMapSetGetBooleanMacro(GenerateVolume);
  vtkTubeMapSetGetClampMacro(VolumeSpacing, double, 0.1, 10.0);
  vtkTubeMapSetGetClampMacro(VolumeMargin, double, 0.0, 200.0);
  vtkTubeMapSetGetClampMacro(NoiseSigma, double, 0.0, 1000.0);
  vtkTubeMapSetGetStringMacro(PatientPosition);
  vtkTubeMapSetGetClampMacro(ObliqueAngle, double, -89.0, 89.0);

  /// Convenience for the outputs' types.
  vtkPolyData* GetSurface() { return this->GetOutput(SurfacePort); }
  vtkPolyData* GetCenterline() { return this->GetOutput(CenterlinePort); }
  vtkPolyData* GetPolyps() { return this->GetOutput(PolypsPort); }
  vtkImageData* GetVolume();

protected:
  vtkTubeMapColonPhantomSource();
  ~vtkTubeMapColonPhantomSource() override = default;

  int FillOutputPortInformation(int port, vtkInformation* info) override;
  int RequestInformation(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

private:
  vtkTubeMapColonPhantomSource(const vtkTubeMapColonPhantomSource&) = delete;
  void operator=(const vtkTubeMapColonPhantomSource&) = delete;

  // Defaults from tubemap::PhantomParameters and tubemap::vtkbridge::PhantomOutputOptions (set
  // in the constructor, so that they are defined once).
  unsigned int Seed;
  std::vector<double> PolypDiameters;
  int CollapsedSegments;
  int FluidPools;
  double FluidHU;
  double RingSpacing;
  int VerticesPerRing;
  bool GenerateVolume;
  double VolumeSpacing;
  double VolumeMargin;
  double NoiseSigma;
  std::string PatientPosition;
  double ObliqueAngle;
};

#endif
