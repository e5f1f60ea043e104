// SPDX-License-Identifier: BSD-3-Clause
// ITK <-> VTK image conversion for TubeMap's readers (private; ITK only, never Eigen).
#ifndef vtkTubeMapITKBridge_h
#define vtkTubeMapITKBridge_h

#include <itkImage.h>

class vtkImageData;

namespace tubemap
{
namespace itkbridge
{
using HUImage = itk::Image<float, 3>;

// Copies voxels, origin, spacing and direction matrix (patient LPS world coordinates) into
// `output`; the scalars are a float array named `scalarName`.
void ToVTK(HUImage* image, vtkImageData* output, const char* scalarName);
}
}

#endif
