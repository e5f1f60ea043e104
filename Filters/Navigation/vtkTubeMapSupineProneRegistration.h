// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class vtkTubeMapSupineProneRegistration
 * @brief Registers the supine and the prone scan of one colon (issue 22) and carries supine
 * points (a polyp, a finding) to their predicted prone positions.
 *
 * A thin wrapper over tubemap::SupineProneRegistration
 * (Filters/Core/Registration/tubemapSupineProneRegistration.h: the method and the confidence
 * rule).
 *
 * Inputs (vtkPolyData): port 0 the supine lumen surface, port 1 the supine centerline (one
 * polyline, anus -> cecum), port 2 the prone surface, port 3 the prone centerline; port 4
 * (optional, vtkPointSet) supine points to carry over.
 *
 * Outputs (vtkPolyData):
 * - port 0: the supine surface with the point array ProneRegisteredPosition (3 components, each
 *   vertex's predicted prone position, mm) and the field data Registration.FoldRadiusCost,
 *   Registration.WarpingCost, Registration.FoldCorrelation, Registration.AngularCorrelation,
 *   Registration.LengthRatio, Registration.LowConfidence (1 or 0) and Registration.Seconds;
 * - port 1: one vertex per point of port 4 at its predicted prone position, with the point array
 *   SupinePosition (the input point) and the input's point data; empty without port 4.
 *
 * Failure modes (vtkErrorMacro naming the problem, empty outputs): a missing or empty input, a
 * centerline that is not one polyline of at least 3 points or has a non-finite point, a wall
 * that does not follow its centerline. A low-confidence match (two different colons) is not a
 * failure: Registration.LowConfidence = 1 and a warning gives the reason.
 */
#ifndef vtkTubeMapSupineProneRegistration_h
#define vtkTubeMapSupineProneRegistration_h

#include "tubemapFiltersModule.h"
#include "vtkTubeMapGlobalFilter.h"
#include "vtkTubeMapSetGet.h"

class TUBEMAPFILTERS_EXPORT vtkTubeMapSupineProneRegistration : public vtkTubeMapGlobalFilter
{
public:
  vtkTubeMapDeclareAlgorithmMacro(vtkTubeMapSupineProneRegistration, vtkTubeMapGlobalFilter);

  void SetSupineSurfaceConnection(vtkAlgorithmOutput* o) { this->SetInputConnection(0, o); }
  void SetSupineCenterlineConnection(vtkAlgorithmOutput* o) { this->SetInputConnection(1, o); }
  void SetProneSurfaceConnection(vtkAlgorithmOutput* o) { this->SetInputConnection(2, o); }
  void SetProneCenterlineConnection(vtkAlgorithmOutput* o) { this->SetInputConnection(3, o); }
  void SetPointsConnection(vtkAlgorithmOutput* o) { this->SetInputConnection(4, o); }
  void SetPointsData(vtkDataObject* d) { this->SetInputData(4, d); }

  /// The last run's confidence flag (see the core class for the rule).
  vtkGetMacro(LowConfidence, bool);

protected:
  vtkTubeMapSupineProneRegistration();
  ~vtkTubeMapSupineProneRegistration() override = default;
  int FillInputPortInformation(int port, vtkInformation* info) override;
  void Execute(vtkInformationVector** inputs, vtkPolyData* const* outputs) override;

private:
  bool LowConfidence = false;
};

#endif
