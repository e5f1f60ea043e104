// SPDX-License-Identifier: BSD-3-Clause
// The OpenGL context of the GPU map renderer (vtkTubeMapVolumeMapperMapRenderer). Private to the
// module.
#ifndef vtkTubeMapOpenGLContext_h
#define vtkTubeMapOpenGLContext_h

#include <string>

class vtkOpenGLRenderWindow;
class vtkRenderWindow;

namespace tubemap
{
// Initializes `window`'s OpenGL context and makes it current. Returns it, with `description` set
// to "<GL_RENDERER>, OpenGL <GL_VERSION>"; null, with `error` set, when the window is not an
// OpenGL window or its context cannot be made current.
vtkOpenGLRenderWindow* MakeMapContextCurrent(
  vtkRenderWindow* window, std::string& description, std::string& error);
}

#endif
