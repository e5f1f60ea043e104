// SPDX-License-Identifier: BSD-3-Clause
// Lumen segmentation of an abdominal CT (HU): the air-filled colon as a binary mask on the CT's
// own grid. VTK-free and ITK-free; vtkTubeMapLumenSegmentation wraps it.
//
// The rule (each step's counts go to the report):
//   1. Air: voxels with HU < AirThreshold (default -800 HU; colon gas is about -1000, fat -100,
//      soft tissue +40, so the threshold sits well inside the gas's partial-volume edge).
//   2. Air components (Connectivity: 26 by default, so that gas pockets joined only through a
//      voxel corner at 3 mm stay one lumen; 6 is the conservative choice for thin walls).
//   3. Outside air: every component touching one of the four lateral faces of the volume, i.e.
//      the faces parallel to the patient's head-feet axis (the axis of the direction matrix
//      closest to world z). The body extends through the top and bottom slices, so touching
//      those alone does not make a component "outside": a colon or rectum cut by the first or
//      last slice is kept.
//   4. Lungs: a remaining component that touches the head face (the face at the head end of the
//      head-feet axis) and whose mean HU is above LungMeanHU (default -900 HU). Lung parenchyma
//      below -800 HU averages -830 to -880 HU because of vessels and partial volume, colon gas
//      -950 to -1000 HU: a transverse colon or splenic flexure that reaches the top slice of an
//      abdominal scan is therefore kept (checked on the TotalSegmentator CT, where the lung
//      bases average -832 to -866 HU and the colon pocket at the top slice -963 HU).
//   5. Tagged fluid (off by default; electronic cleansing): fluid = HU > FluidThreshold
//      (default 200 HU). A fluid component (same connectivity) that comes within FluidBand
//      voxels (chessboard distance, default 2) of the remaining air is lumen; so is the
//      partial-volume band at the air / fluid interface: voxels within FluidBand of both that air
//      and that fluid. Bone (> 200 HU too) is not near colon gas, the wall lies between.
//   6. Keep one component (same connectivity) of what remains: the one containing SeedPoint when
//      UseSeedPoint is on (or, when the seed voxel is not lumen, the component of the nearest
//      lumen voxel within SeedSearchRadius mm), otherwise the largest, which must hold at least
//      MinLumenVolume (default 1 mL; a few noisy voxels or a gas bubble is not a colon: refused
//      as "no lumen air"). A seed is taken at its word whatever the size.
//   7. Partial-volume growth (hysteresis): GrowthIterations (default 1) passes that add voxels
//      with HU < GrowthThreshold (default -500 HU, the lumen / wall iso-value of the phantom and
//      of the map renderer) face-adjacent to the lumen, so the mask's edge matches the -500 HU
//      wall instead of the -800 HU core of the gas. 0 passes turn it off.
//   8. FillHoles (default on): background pockets enclosed by the lumen (6-connected background
//      components not connected to the border of the lumen's bounding box) become lumen; they
//      would otherwise become extra inner surfaces.
// Output: one byte per voxel, 1 = lumen, 0 = not, same grid and order as the input.
//
// Failure modes (tubemap::Error): an invalid grid (empty, singular direction; see
// ImagingGrid::Validate), a null buffer, non-finite voxels ("CT volume has 12 non-finite voxels
// (NaN or Inf)"), no voxel below AirThreshold ("no lumen air: no voxel below -800 HU (values from
// 0 to 4095: is the volume in Hounsfield units?)"), no air left after removing the outside air
// and the lungs, a largest component below MinLumenVolume, a seed point that is not in or near the lumen, invalid options (threshold not
// finite, GrowthThreshold < AirThreshold, FluidThreshold <= AirThreshold, connectivity not 6, 18
// or 26, negative band or iterations). tubemap::Aborted when the progress callback asks to stop.
//
// Cost: O(voxels) in a few streaming passes plus O(runs) labelling; about 1 s for a
// 512 x 512 x 400 CT on 2 threads. Memory: the output mask plus the runs (tens of MB).
#ifndef tubemapLumenMask_h
#define tubemapLumenMask_h

#include "tubemapImagingGrid.h"
#include "tubemapVoxelRuns.h"

#include <cstdint>
#include <string>
#include <vector>

namespace tubemap
{
// Air within about this distance of a colon label counts as colon air, mm: a label drawn on the
// wall's inner edge still holds its lumen's partial-volume rim (LumenSegmentationOptions::
// RegionMargin, ColonSegmentsOptions::LabelMargin).
constexpr double DefaultColonLabelMargin = 3.0;

struct LumenSegmentationOptions
{
  double AirThreshold = -800.0; // HU
  int Connectivity = 26;        // 6, 18 or 26
  bool RemoveOutsideAir = true;
  bool RemoveLungs = true;
  double LungMeanHU = -900.0; // HU, see step 4
  bool TaggedFluid = false;
  double FluidThreshold = 200.0; // HU
  int FluidBand = 2;             // voxels
  double MinLumenVolume = 1000.0; // mm^3, for the automatic (largest) choice
  bool UseSeedPoint = false;
  Vec3 SeedPoint = Vec3::Zero();  // world mm
  double SeedSearchRadius = 10.0; // mm
  double GrowthThreshold = -500.0; // HU
  int GrowthIterations = 1;
  bool FillHoles = true;
  // Region of interest (optional, grid.VoxelCount() bytes; nonzero = allowed): air and fluid
  // only within about RegionMargin mm of it (a colon label: gas joined to the outside air or a
  // neighbouring loop through a leak the label excludes is cut there). Null: the whole CT.
  const std::uint8_t* Region = nullptr;
  double RegionMargin = DefaultColonLabelMargin; // mm, see DilateByMargin
  int Threads = 0; // 0: ImagingThreadCount()
};

struct LumenSegmentationReport
{
  Index AirVoxels = 0;          // below AirThreshold
  Index AirComponents = 0;
  Index OutsideAirVoxels = 0;   // removed in step 3
  Index OutsideAirComponents = 0;
  Index LungVoxels = 0;         // removed in step 4
  Index LungComponents = 0;
  Index FluidVoxels = 0;        // fluid and interface band added in step 5
  Index CandidateComponents = 0; // components left for step 6
  Index KeptComponentVoxels = 0; // size of the chosen component
  Index RunnerUpComponentVoxels = 0; // the largest candidate not kept (0: none): other lumen?
  Index GrownVoxels = 0;        // step 7
  Index FilledVoxels = 0;       // step 8
  Index LumenVoxels = 0;        // final
  double LumenVolume = 0.0;     // mm^3
  bool SeedUsed = false;
  Index HeadFeetAxis = 2;       // voxel axis along the patient's head-feet direction
  bool HeadAtIndexZero = false;
  std::string Summary() const;  // one line with every count
};

// hu has grid.VoxelCount() values (i fastest). See above for the rule and the errors.
std::vector<std::uint8_t> SegmentLumen(const float* hu, const ImagingGrid& grid,
  const LumenSegmentationOptions& options = {}, LumenSegmentationReport* report = nullptr,
  const ProgressCallback& progress = {});
std::vector<std::uint8_t> SegmentLumen(const std::int16_t* hu, const ImagingGrid& grid,
  const LumenSegmentationOptions& options = {}, LumenSegmentationReport* report = nullptr,
  const ProgressCallback& progress = {});
std::vector<std::uint8_t> SegmentLumen(const double* hu, const ImagingGrid& grid,
  const LumenSegmentationOptions& options = {}, LumenSegmentationReport* report = nullptr,
  const ProgressCallback& progress = {});

// Steps 1-4 of the rule, with the value checks and errors above up to "no air inside the body":
// the air, its components, and which of them lie inside the body. SegmentLumen goes on from it;
// the colon course (tubemapColonCourse.h) takes the inside components as its candidates and
// the outside air as the outside of the body. Fills report's counts of steps 1-4.
struct BodyAir
{
  VoxelRuns Air;                     // voxels below AirThreshold (within the region when given)
  RunComponents Components;          // of Air (options.Connectivity)
  std::vector<std::uint8_t> Inside;  // per component: 1 = inside the body (steps 3-4 keep it)
  std::vector<std::uint8_t> Outside; // per component: 1 = touches a lateral face (step 3)
  std::vector<std::uint8_t> Region;  // options.Region dilated by RegionMargin (empty: none)
};
// T: float, std::int16_t or double (the three are instantiated in tubemapLumenMask.cxx).
template <class T>
BodyAir FindBodyAir(const T* hu, const ImagingGrid& grid, const LumenSegmentationOptions& options,
  LumenSegmentationReport& report, const ProgressCallback& progress = {});

// Box (chessboard) dilation of every bit plane of `mask` by `radius` voxels: each voxel becomes
// the bitwise OR of the (2 radius + 1)^3 voxels around it (clipped at the border). Separable:
// three passes of 2 radius + 1 reads per voxel.
void DilateBits(std::uint8_t* mask, const std::array<Index, 3>& dims, int radius, int threads = 0);

// DilateBits by ceil(margin / the grid's largest spacing) voxels (none for margin 0): at most
// `margin` mm along the coarsest axis, a little less along finer ones.
void DilateByMargin(std::uint8_t* mask, const ImagingGrid& grid, double margin, int threads = 0);
}

#endif
