// SPDX-License-Identifier: BSD-3-Clause
#include "vtkTubeMapOpenGLContext.h"

#include <vtkOpenGLRenderWindow.h>
#include <vtkRenderWindow.h>
#include <vtk_glew.h>

namespace tubemap
{
vtkOpenGLRenderWindow* MakeMapContextCurrent(
  vtkRenderWindow* window, std::string& description, std::string& error)
{
  auto* ctx = vtkOpenGLRenderWindow::SafeDownCast(window);
  if (!ctx)
  {
    error = "VTK's render window is not an OpenGL window";
    return nullptr;
  }
  ctx->Initialize();
  ctx->MakeCurrent();
  if (!ctx->IsCurrent())
  {
    error = "could not make an OpenGL context current";
    return nullptr;
  }
  const char* renderer = reinterpret_cast<const char*>(glGetString(GL_RENDERER));
  const char* version = reinterpret_cast<const char*>(glGetString(GL_VERSION));
  description = std::string(renderer ? renderer : "?") + ", OpenGL " + (version ? version : "?");
  return ctx;
}
}
