// SPDX-License-Identifier: BSD-3-Clause
// The phantom's VTK outputs from its core description (a centerline and a wall): the lumen
// surface, the centerline, the polyps and the CT-like volume on the scanner's grid. Shared by
// vtkTubeMapColonPhantomSource (the supine phantom) and `tubemap phantom --prone-pair` (the
// prone scan, tubemapPhantomDeformation.h), so both folders are written the same way.
#ifndef vtkTubeMapPhantomOutputs_h
#define vtkTubeMapPhantomOutputs_h

#include "tubemapError.h"
#include "tubemapPhantomCenterline.h"
#include "tubemapPhantomParameters.h"
#include "tubemapPhantomVolume.h"
#include "tubemapPhantomWall.h"
#include "tubemapFiltersModule.h"

#include <string>

class vtkImageData;
class vtkPolyData;

namespace tubemap
{
namespace vtkbridge
{
// The defaults of vtkTubeMapColonPhantomSource and `tubemap phantom` are defined here only.
struct PhantomOutputOptions
{
  double RingSpacing = PhantomParameters::DefaultRingSpacing;
  int VerticesPerRing = PhantomParameters::DefaultVerticesPerRing;
  bool GenerateVolume = true;
  double VolumeSpacing = 0.8;
  double VolumeMargin = 20.0;
  double NoiseSigma = 20.0;
  std::string PatientPosition = "HFS";
  double ObliqueAngle = 0.0;
};

// The scanner's grid for the phantom: axial slices oriented for the patient position, covering
// every centerline point's lumen disc plus wall and margin along each grid axis.
TUBEMAPFILTERS_EXPORT VolumeGrid PhantomScannerGrid(const PhantomCenterline& centerline,
  const PhantomParameters& p, const std::string& position, double oblique, double spacing,
  double margin);

// Fills the four outputs (volume only with GenerateVolume). Throws tubemap::Error (invalid
// options, as the core does) and tubemap::Aborted (from the callbacks).
TUBEMAPFILTERS_EXPORT void FillPhantomOutputs(const PhantomCenterline& centerline,
  const PhantomWall& wall, const PhantomParameters& p, const PhantomOutputOptions& options,
  vtkPolyData* surfaceOut, vtkPolyData* centerlineOut, vtkPolyData* polypsOut,
  vtkImageData* volumeOut, const ProgressCallback& surfaceProgress = {},
  const ProgressCallback& volumeProgress = {});
}
}

#endif
