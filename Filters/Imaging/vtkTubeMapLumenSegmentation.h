// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class vtkTubeMapLumenSegmentation
 * @brief Segments the air-filled colon lumen of a CT volume (HU) into a binary mask.
 *
 * Input: vtkImageData, one-component point scalars in Hounsfield units (float, short or double
 * are used in place; other types are converted to float), with origin, spacing and direction
 * matrix in patient LPS world coordinates (as vtkTubeMapDICOMSeriesReader, vtkTubeMapVolumeReader
 * and vtkTubeMapColonPhantomSource write them). When the field data holds a Modality string it
 * must be "CT".
 *
 * Output: vtkImageData on the same grid (extent, origin, spacing, direction matrix), unsigned
 * char point scalars "LumenMask": 1 = lumen, 0 = not. The input's field data is passed on (the
 * view plane, PatientPosition, Modality) and the report added: LumenSegmentation.Summary
 * (string), LumenSegmentation.LumenVoxels, .LumenVolume (mm^3), .AirVoxels, .OutsideAirVoxels,
 * .LungVoxels, .LungComponents, .FluidVoxels, .CandidateComponents, .KeptComponentVoxels,
 * .RunnerUpComponentVoxels (the largest candidate left out: more colon?), .GrownVoxels,
 * .FilledVoxels.
 *
 * The rule (tubemapLumenMask.h has the details): air below AirThreshold; minus air components
 * touching the four sides of the volume parallel to the head-feet axis (outside air); minus
 * components touching the head face whose mean HU is above LungMeanHU (lungs); optionally plus
 * tagged fluid touching the air and the partial-volume band between them; then the component
 * containing SeedPoint (UseSeedPoint) or else the largest (at least MinLumenVolume); grown into the -500 HU partial-volume
 * edge; enclosed pockets filled.
 *
 * Parameters (defaults): AirThreshold (-800 HU); Connectivity (26; 6, 18 or 26);
 * RemoveOutsideAir (on); RemoveLungs (on); LungMeanHU (-900 HU); TaggedFluid (off, electronic
 * cleansing); FluidThreshold (200 HU); FluidBand (2 voxels); MinLumenVolume (1000 mm^3, i.e. 1 mL,
 * for the automatic choice); UseSeedPoint (off); SeedPoint (world
 * mm); SeedSearchRadius (10 mm); GrowthThreshold (-500 HU); GrowthIterations (1, 0 = off);
 * FillHoles (on); RegionMargin (3 mm). Threads: VTK_SMP_MAX_THREADS when set, else all cores.
 *
 * Optional input port 1 (vtkImageData, one-component scalars: voxels equal to RegionValue, or
 * every nonzero voxel when RegionValue < 0 (default -1); any grid, sampled onto the CT's by the
 * nearest voxel): a region of interest such as a colon label (TotalSegmentator: value 20): air and fluid count only within about
 * RegionMargin mm of it, so gas joined to the outside air or a neighbouring loop through a leak
 * outside the region is cut there (tubemapLumenMask.h).
 *
 * Failure modes (vtkErrorMacro, empty output, RequestData returns 0): no input or an empty
 * volume; scalars missing or with several components; a Modality other than CT ("input modality
 * is 'MR'; lumen segmentation needs a CT"); NaN/Inf voxels; no voxel below AirThreshold ("no
 * lumen air: ..."); all air outside the body or in the lungs; a largest component below
 * MinLumenVolume; a seed point not in or near the
 * lumen; invalid parameters. Abort (SetAbortExecute) stops it with an empty output.
 */
#ifndef vtkTubeMapLumenSegmentation_h
#define vtkTubeMapLumenSegmentation_h

#include "tubemapImagingModule.h"
#include "vtkTubeMapSetGet.h"

#include <vtkImageAlgorithm.h>

class TUBEMAPIMAGING_EXPORT vtkTubeMapLumenSegmentation : public vtkImageAlgorithm
{
public:
  vtkTubeMapDeclareAlgorithmMacro(vtkTubeMapLumenSegmentation, vtkImageAlgorithm);

  vtkTubeMapSetGetMacro(AirThreshold, double);
  vtkTubeMapSetGetMacro(Connectivity, int);
  vtkTubeMapSetGetBooleanMacro(RemoveOutsideAir);
  vtkTubeMapSetGetBooleanMacro(RemoveLungs);
  vtkTubeMapSetGetMacro(LungMeanHU, double);
  vtkTubeMapSetGetBooleanMacro(TaggedFluid);
  vtkTubeMapSetGetMacro(FluidThreshold, double);
  vtkTubeMapSetGetClampMacro(FluidBand, int, 0, 16);
  vtkTubeMapSetGetClampMacro(MinLumenVolume, double, 0.0, 1e12);
  vtkTubeMapSetGetBooleanMacro(UseSeedPoint);
  vtkTubeMapSetGetVector3Macro(SeedPoint, double);
  vtkTubeMapSetGetClampMacro(SeedSearchRadius, double, 0.0, 1000.0);
  vtkTubeMapSetGetMacro(GrowthThreshold, double);
  vtkTubeMapSetGetClampMacro(RegionValue, int, -1, 1 << 30);
  vtkTubeMapSetGetClampMacro(RegionMargin, double, 0.0, 50.0);

  /// The optional region of interest (port 1).
  void SetRegionConnection(vtkAlgorithmOutput* o) { this->SetInputConnection(1, o); }
  void SetRegionData(vtkDataObject* d) { this->SetInputData(1, d); }
  vtkTubeMapSetGetClampMacro(GrowthIterations, int, 0, 16);
  vtkTubeMapSetGetBooleanMacro(FillHoles);

protected:
  vtkTubeMapLumenSegmentation();
  ~vtkTubeMapLumenSegmentation() override = default;

  int FillInputPortInformation(int port, vtkInformation* info) override;
  int RequestInformation(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  int RequestUpdateExtent(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

private:
  vtkTubeMapLumenSegmentation(const vtkTubeMapLumenSegmentation&) = delete;
  void operator=(const vtkTubeMapLumenSegmentation&) = delete;

  double AirThreshold = -800.0;
  int Connectivity = 26;
  bool RemoveOutsideAir = true;
  bool RemoveLungs = true;
  double LungMeanHU = -900.0;
  bool TaggedFluid = false;
  double FluidThreshold = 200.0;
  int FluidBand = 2;
  double MinLumenVolume = 1000.0;
  bool UseSeedPoint = false;
  double SeedPoint[3] = { 0.0, 0.0, 0.0 };
  double SeedSearchRadius = 10.0;
  double GrowthThreshold = -500.0;
  int GrowthIterations = 1;
  bool FillHoles = true;
  int RegionValue = -1;
  double RegionMargin; // tubemap::DefaultColonLabelMargin, set in the constructor
};

#endif
