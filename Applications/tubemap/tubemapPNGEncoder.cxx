// SPDX-License-Identifier: BSD-3-Clause
#include "tubemapPNGEncoder.h"

#include <vtkImageData.h>
#include <vtkType.h>

#include <png.h>

#include <csetjmp>
#include <cstdint>
#include <new>
#include <stdexcept>
#include <vector>

namespace tubemap
{
namespace cli
{
namespace
{
// What the libpng callbacks see: the bytes so far, and the first error.
struct Sink
{
  std::string Bytes;
  std::string Error;
};

void Append(png_structp png, png_bytep data, png_size_t size)
{
  auto* sink = static_cast<Sink*>(png_get_io_ptr(png));
  try
  {
    sink->Bytes.append(reinterpret_cast<const char*>(data), size);
  }
  catch (const std::bad_alloc&)
  {
    png_error(png, "out of memory");
  }
}

void Flush(png_structp) {}

// libpng's errors end in a longjmp back to Encode (an exception must not cross its C frames).
void OnError(png_structp png, png_const_charp message)
{
  auto* sink = static_cast<Sink*>(png_get_error_ptr(png));
  if (sink->Error.empty())
  {
    sink->Error = message ? message : "libpng error";
  }
  png_longjmp(png, 1);
}

void OnWarning(png_structp, png_const_charp) {}

// The encoding itself, apart from every C++ object with a destructor: nothing is left to unwind
// when libpng jumps back to the setjmp here.
bool Write(Sink& sink, const std::uint8_t* pixels, int width, int height, int components)
{
  png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, &sink, OnError, OnWarning);
  if (!png)
  {
    sink.Error = "cannot create the PNG encoder";
    return false;
  }
  png_infop info = png_create_info_struct(png);
  if (!info)
  {
    png_destroy_write_struct(&png, nullptr);
    sink.Error = "cannot create the PNG encoder";
    return false;
  }
  if (setjmp(png_jmpbuf(png)))
  {
    png_destroy_write_struct(&png, &info);
    return false;
  }
  static const int types[] = { PNG_COLOR_TYPE_GRAY, PNG_COLOR_TYPE_GRAY_ALPHA, PNG_COLOR_TYPE_RGB,
    PNG_COLOR_TYPE_RGB_ALPHA };
  png_set_write_fn(png, &sink, Append, Flush);
  png_set_IHDR(png, info, static_cast<png_uint_32>(width), static_cast<png_uint_32>(height), 8,
    types[components - 1], PNG_INTERLACE_NONE, PNG_COMPRESSION_TYPE_DEFAULT,
    PNG_FILTER_TYPE_DEFAULT);
  png_set_filter(png, PNG_FILTER_TYPE_BASE, PNG_FILTER_UP);
  png_set_compression_level(png, 1);
  png_write_info(png, info);
  const std::size_t rowBytes = static_cast<std::size_t>(width) * components;
  for (int y = height - 1; y >= 0; --y)
  {
    png_write_row(png, const_cast<png_bytep>(pixels + rowBytes * static_cast<std::size_t>(y)));
  }
  png_write_end(png, info);
  png_destroy_write_struct(&png, &info);
  return true;
}
}

bool PNGEncoder::Accepts(vtkImageData* image)
{
  if (!image || image->GetScalarType() != VTK_UNSIGNED_CHAR || !image->GetScalarPointer())
  {
    return false;
  }
  const int* dims = image->GetDimensions();
  const int c = image->GetNumberOfScalarComponents();
  return c >= 1 && c <= 4 && dims[0] > 0 && dims[1] > 0 && dims[2] == 1;
}

std::string PNGEncoder::Encode(vtkImageData* image)
{
  const int* dims = image->GetDimensions();
  Sink sink;
  sink.Bytes.reserve(static_cast<std::size_t>(dims[0]) * dims[1]); // about what level 1 gives
  if (!Write(sink, static_cast<const std::uint8_t*>(image->GetScalarPointer()), dims[0], dims[1],
        image->GetNumberOfScalarComponents()))
  {
    throw std::runtime_error(sink.Error);
  }
  return std::move(sink.Bytes);
}
}
}
