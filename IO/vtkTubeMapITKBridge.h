// SPDX-License-Identifier: BSD-3-Clause
// ITK <-> VTK image conversion for TubeMap's readers (private; ITK only, never Eigen).
#ifndef vtkTubeMapITKBridge_h
#define vtkTubeMapITKBridge_h

#include <itkImage.h>

#include <vtkType.h>

#include <cstdio>
#include <fcntl.h>
#include <functional>
#include <unistd.h>

class vtkAlgorithm;
class vtkImageData;
class vtkInformationVector;

namespace tubemap
{
namespace itkbridge
{
using HUImage = itk::Image<float, 3>;

// The C libraries under ITK print their complaints straight to file descriptor 2, whatever
// gdcm::Trace or ITK's warning settings say: the JPEG 2000 decoder under GDCM ("A marker ID was
// expected ..."), niftilib ("** ERROR: nifti_convert_nhdr2nim: bad dim[0]"). While a file is
// decoded, fd 2 points to /dev/null, so that a damaged file gives the reader's one error and
// nothing else; it is restored right after (also when decoding throws). Keep the scope to the
// decoding call: VTK's own error output must not be inside it.
class SilencedStderr
{
public:
  SilencedStderr()
  {
    std::fflush(stderr);
    this->Saved = ::dup(2);
    const int null = ::open("/dev/null", O_WRONLY);
    if (this->Saved >= 0 && null >= 0)
    {
      ::dup2(null, 2);
    }
    if (null >= 0)
    {
      ::close(null);
    }
  }
  ~SilencedStderr()
  {
    std::fflush(stderr);
    if (this->Saved >= 0)
    {
      ::dup2(this->Saved, 2);
      ::close(this->Saved);
    }
  }
  SilencedStderr(const SilencedStderr&) = delete;
  SilencedStderr& operator=(const SilencedStderr&) = delete;

private:
  int Saved = -1;
};

// Moves the voxels (the buffer itself when the image owns it: the image must not be used
// afterwards) and copies origin, spacing and direction matrix (patient LPS world coordinates)
// into `output`; the scalars are a float array named `scalarName`.
void ToVTK(HUImage* image, vtkImageData* output, const char* scalarName);

// What both readers' RequestInformation publish about the volume they read (`image`): whole
// extent, spacing, origin, direction and one float scalar.
void SetImageInformation(vtkInformationVector* outputVector, vtkImageData* image);

// Both readers' RequestInformation: calls `read` (which fills `cache` or reports its own error
// and returns false) when `reader` changed since `readTime` or nothing is cached, then publishes
// the cached volume (SetImageInformation). Returns RequestInformation's result.
int RequestCachedInformation(vtkAlgorithm* reader, vtkMTimeType& readTime, vtkImageData* cache,
  vtkInformationVector* outputVector, const std::function<bool()>& read);
}
}

#endif
