// SPDX-License-Identifier: BSD-3-Clause
// Private helpers of the Imaging filters: vtkImageData <-> the imaging core's grid and buffers,
// and report figures as field data. Not wrapped, not installed (it includes Eigen through the
// core's headers, so it must never be included by a translation unit that includes ITK).
#ifndef vtkTubeMapImagingBridge_h
#define vtkTubeMapImagingBridge_h

#include "tubemapImagingGrid.h"

#include <cstdint>
#include <string>
#include <vector>

class vtkDataArray;
class vtkFieldData;
class vtkImageData;
class vtkInformationVector;

namespace tubemap
{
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

// RequestUpdateExtent of the imaging filters: the whole extent of the input on `port` (their
// algorithms are global: components, distance transforms, surfaces).
void RequestWholeExtent(vtkInformationVector* port);
}
}

#endif
