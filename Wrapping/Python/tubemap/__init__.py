"""TubeMap: context preserving maps of tubular structures.

Importing this package loads TubeMap's VTK filters, readers and writers next to VTK's own:

    import vtk
    import tubemap
    phantom = tubemap.vtkTubeMapColonPhantomSource()

The array names the filters read and write are in ``tubemap.arraynames``.
"""
import importlib as _importlib
import importlib.util as _importlib_util

__version__ = "0.1.0"

# The wrapped modules present in this build (Rendering is absent in builds without OpenGL).
_modules = []
for _name in ("tubemapFilters", "tubemapIO", "tubemapImaging", "tubemapRendering"):
    if _importlib_util.find_spec("." + _name, __name__) is None:
        continue  # not built in this configuration
    _mod = _importlib.import_module("." + _name, __name__)
    _modules.append(_name)
    for _attr in dir(_mod):
        if _attr.startswith("vtkTubeMap"):
            globals()[_attr] = getattr(_mod, _attr)

from . import arraynames  # noqa: E402,F401

del _importlib, _importlib_util
