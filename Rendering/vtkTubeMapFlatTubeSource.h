// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class vtkTubeMapFlatTubeSource
 * @brief A synthetic flattened map with known answers: a straight or bent tube cut along a
 * generator and unrolled to a rectangle, and its CT-like volume (for the map renderers' tests,
 * benchmarks and demos; the real flattened map comes from the conformal filters).
 *
 * The geometry is tubemap::MakeMapTestScene in the core (Filters/Core/Rendering/
 * tubemapMapTestScene.h): map point (u, v) = (s, Radius * theta) for arc length s along the axis
 * and angle theta in [0, 2 pi]; Position3D is the wall point, CameraPosition the axis point.
 *
 * Outputs:
 * - port 0, vtkPolyData: the flattened map, points (u, v, 0) mm, triangles; point data
 *   Position3D and CameraPosition (double, 3 components); field data PolypMapPosition (double,
 *   2 components: each polyp centre's (u, v)) and PolypCentre (double, 3 components, mm).
 * - port 1, vtkImageData: the volume in HU (float scalars "ImageScalars"), with the grid's
 *   direction matrix; empty when GenerateVolume is off.
 *
 * Parameters (defaults): Radius (12 mm), Length (120 mm), BendRadius (0 = straight; else the
 * radius of the axis arc, at most 180 degrees of arc), WallThickness (3 mm), EdgeWidth (0.5 mm,
 * the partial-volume edge), AxialSegments / AngularSegments (0 = about 1 mm cells), Jitter (0,
 * up to 0.4 cells), Spacing (0.8, 0.8, 1.0 mm), Dimensions (0, 0, 0 = automatic), Direction
 * (identity; SetDirection with 9 values, row-major, orthonormal), NoiseAmplitude (0 HU), Seed
 * (1), GenerateVolume (on), polyps (AddPolyp(s mm, theta radians, diameter mm); none).
 *
 * Failure modes (vtkErrorMacro, empty outputs): invalid parameters, named in the message.
 */
#ifndef vtkTubeMapFlatTubeSource_h
#define vtkTubeMapFlatTubeSource_h

#include "tubemapRenderingModule.h"
#include "vtkTubeMapSetGet.h"

#include <vtkPolyDataAlgorithm.h>

#include <vector>

class vtkImageData;

class TUBEMAPRENDERING_EXPORT vtkTubeMapFlatTubeSource : public vtkPolyDataAlgorithm
{
public:
  vtkTubeMapDeclareAlgorithmMacro(vtkTubeMapFlatTubeSource, vtkPolyDataAlgorithm);

  vtkTubeMapSetGetMacro(Radius, double);
  vtkTubeMapSetGetMacro(Length, double);
  vtkTubeMapSetGetMacro(BendRadius, double);
  vtkTubeMapSetGetMacro(WallThickness, double);
  vtkTubeMapSetGetMacro(EdgeWidth, double);
  vtkTubeMapSetGetMacro(AxialSegments, int);
  vtkTubeMapSetGetMacro(AngularSegments, int);
  vtkTubeMapSetGetMacro(Jitter, double);
  vtkTubeMapSetGetVector3Macro(Spacing, double);
  vtkTubeMapSetGetVector3Macro(Dimensions, int);
  void SetDirection(const double d[9]);
  void SetDirection(double d0, double d1, double d2, double d3, double d4, double d5, double d6,
    double d7, double d8);
  vtkGetVectorMacro(Direction, double, 9);
  vtkTubeMapSetGetMacro(NoiseAmplitude, double);
  vtkTubeMapSetGetMacro(Seed, int);
  vtkTubeMapSetGetBooleanMacro(GenerateVolume);

  void AddPolyp(double arcLength, double angle, double diameter);
  void RemoveAllPolyps();
  int GetNumberOfPolyps() { return static_cast<int>(this->Polyps.size() / 3); }

  vtkPolyData* GetMap() { return this->GetOutput(0); }
  vtkImageData* GetVolume();

protected:
  vtkTubeMapFlatTubeSource();
  ~vtkTubeMapFlatTubeSource() override = default;

  int FillOutputPortInformation(int port, vtkInformation* info) override;
  int RequestInformation(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

private:
  vtkTubeMapFlatTubeSource(const vtkTubeMapFlatTubeSource&) = delete;
  void operator=(const vtkTubeMapFlatTubeSource&) = delete;

  double Radius = 12.0;
  double Length = 120.0;
  double BendRadius = 0.0;
  double WallThickness = 3.0;
  double EdgeWidth = 0.5;
  int AxialSegments = 0;
  int AngularSegments = 0;
  double Jitter = 0.0;
  double Spacing[3] = { 0.8, 0.8, 1.0 };
  int Dimensions[3] = { 0, 0, 0 };
  double Direction[9] = { 1, 0, 0, 0, 1, 0, 0, 0, 1 };
  double NoiseAmplitude = 0.0;
  int Seed = 1;
  bool GenerateVolume = true;
  std::vector<double> Polyps; // (s, theta, diameter) triples
};

#endif
