// SPDX-License-Identifier: BSD-3-Clause
// The command line's PNG encoder: 8-bit images (1 to 4 components) through libpng with the "up"
// row filter and zlib level 1. vtkPNGWriter lets libpng try all five filters on every row (its
// adaptive choice), which took most of the encoding time: the colon's 1636 x 2048 map.png took
// 0.11 s of CPU through vtkPNGWriter at level 1 and about 0.04 s here, and the file is no larger
// (1.19 MB against 1.21 MB). The pixels are the same; only the compressed bytes differ.
#ifndef tubemapPNGEncoder_h
#define tubemapPNGEncoder_h

#include <string>

class vtkImageData;

namespace tubemap
{
namespace cli
{
class PNGEncoder
{
public:
  // True when `image` is one this encoder takes: unsigned char scalars with 1 to 4 components,
  // one slice (others go to vtkPNGWriter).
  static bool Accepts(vtkImageData* image);

  // The PNG file of `image` (rows top first, as vtkPNGWriter writes them: the image's highest y
  // row is the file's first). Throws std::runtime_error when libpng fails (out of memory).
  static std::string Encode(vtkImageData* image);
};
}
}

#endif
