// SPDX-License-Identifier: BSD-3-Clause
// Private helpers of the Imaging filters: vtkImageData <-> the imaging core's grid and buffers,
// and report figures as field data. Not wrapped, not installed (it includes Eigen through the
// core's headers, so it must never be included by a translation unit that includes ITK).
#ifndef vtkTubeMapImagingBridge_h
#define vtkTubeMapImagingBridge_h

#include "tubemapImagingGrid.h"

#include <vtkDataArray.h>
#include <vtkDoubleArray.h>
#include <vtkFloatArray.h>
#include <vtkSMPTools.h>
#include <vtkShortArray.h>

#include <cstdint>
#include <string>
#include <vector>

class vtkDataArray;
class vtkFieldData;
class vtkImageData;
class vtkInformationVector;
class vtkPolyData;

namespace tubemap
{
struct ColonSegments;

namespace imagingbridge
{
// The grid of an image: dimensions, origin, spacing, direction matrix. Throws tubemap::Error
// when the image is missing or empty ("input volume is empty (no voxels)").
ImagingGrid GridOf(vtkImageData* image);

// The image's one-component point scalars (the active scalars, else the only point array).
// Throws tubemap::Error when there are none, several components, or the wrong tuple count.
vtkDataArray* ScalarsOf(vtkImageData* image, const char* what);

// 1 where the scalars are nonzero, 0 elsewhere. Throws tubemap::Error when the scalars hold more
// than one nonzero value (a CT or a label map is not a mask) or NaN.
std::vector<std::uint8_t> BinaryMaskOf(vtkImageData* image);

// The value of a one-value string array of the field data, or "" when absent.
std::string FieldString(vtkFieldData* fd, const char* name);
void AddFieldString(vtkFieldData* fd, const char* name, const std::string& value);
// (Numbers and vectors: AddFigure and AddFigureVector, vtkTubeMapCoreBridge.h.)

// A label map as a mask on `grid` (the CT's): 1 where the label's scalars equal `value` (any
// nonzero value when value < 0), sampled by the nearest voxel when the label has another grid.
std::vector<std::uint8_t> LabelMaskOn(vtkImageData* label, int value, const ImagingGrid& grid,
  const char* what);

// Calls f(values) with the CT's one-component scalars as a float, int16 or double pointer
// (the types the imaging core reads without a copy), or with a float copy of any other type.
template <class F>
void WithHounsfieldValues(vtkDataArray* scalars, F&& f)
{
  if (auto* fa = vtkFloatArray::SafeDownCast(scalars))
  {
    f(static_cast<const float*>(fa->GetPointer(0)));
  }
  else if (auto* sa = vtkShortArray::SafeDownCast(scalars))
  {
    f(reinterpret_cast<const std::int16_t*>(sa->GetPointer(0)));
  }
  else if (auto* da = vtkDoubleArray::SafeDownCast(scalars))
  {
    f(static_cast<const double*>(da->GetPointer(0)));
  }
  else
  {
    const vtkIdType n = scalars->GetNumberOfTuples();
    std::vector<float> copy(static_cast<std::size_t>(n));
    vtkSMPTools::For(0, n, [&](vtkIdType b, vtkIdType e) {
      for (vtkIdType v = b; v < e; ++v)
      {
        copy[static_cast<std::size_t>(v)] = static_cast<float>(scalars->GetComponent(v, 0));
      }
    });
    f(static_cast<const float*>(copy.data()));
  }
}

// Throws tubemap::Error when the image's field data names a Modality other than CT ("input
// modality is 'MR'; <who> needs a CT in Hounsfield units (Modality CT)"); none given is taken
// as CT.
void RequireCTModality(vtkImageData* image, const char* who);

// The CT on an imaging filter's input port: the image (a Modality other than CT refused, naming
// `who`, see RequireCTModality), its grid and its one-component scalars. Throws tubemap::Error
// ("no input CT", an empty volume, no or several-component scalars).
struct CTInput
{
  vtkImageData* Image = nullptr;
  ImagingGrid Grid;
  vtkDataArray* HU = nullptr;
};
CTInput ReadCTInput(vtkInformationVector* port, const char* who);

// The output of vtkTubeMapColonSegments and vtkTubeMapColonCourse (their headers list it): the
// colon centerline with Radius, ArcLength and ColonSegmentId point data, the CT's field data
// and the ColonSegments.* figures and per-segment, per-gap and per-bridge values.
void WriteColonSegments(const ColonSegments& r, vtkImageData* ct, vtkPolyData* output);

// RequestUpdateExtent of the imaging filters: the whole extent of the input on `port` (their
// algorithms are global: components, distance transforms, surfaces).
void RequestWholeExtent(vtkInformationVector* port);
}
}

#endif
