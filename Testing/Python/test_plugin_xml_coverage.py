"""The ParaView plugin exposes every public filter, reader and writer: each vtkTubeMap*.h class of
the modules (Filters, IO, Rendering) has a proxy in ParaViewPlugin/xml/*.xml, except the explicit
list below, and every proxy's class exists. Run on the sources (no ParaView needed); that the XML
loads is test paraview.test_step_filters_chain's job."""
import glob
import os
import re
import sys
import xml.etree.ElementTree as ET

from tubemap_testing import check

src = os.environ["TUBEMAP_SOURCE_DIR"]

# Headers that are not algorithms a ParaView user could instantiate. Each entry says why; a
# stale entry (the header is gone) fails the test so that the list stays honest.
EXCLUDED = {
    # Private helpers (conversions between VTK data and the core's types; no class).
    "vtkTubeMapCoreBridge": "private conversion helpers",
    "vtkTubeMapSkeletonBridge": "private conversion helpers",
    "vtkTubeMapSurfaceBridge": "private conversion helpers",
    "vtkTubeMapConformalBridge": "private conversion helpers",
    "vtkTubeMapReadingBridge": "private conversion helpers (camera paths)",
    "vtkTubeMapImagingBridge": "private conversion helpers",
    "vtkTubeMapITKBridge": "private conversion helpers (ITK <-> VTK images)",
    "vtkTubeMapParallelGather": "private helper: gathers pieces to rank 0 under MPI (no class)",
    "vtkTubeMapPrintProperties": "private helper: the property lines of every PrintSelf (no class)",
    "vtkTubeMapOpenGLContext": "private helper: the GPU renderers' OpenGL context (no class)",
    "vtkTubeMapPhantomOutputs": "private helper: the phantom source's outputs, shared with "
                                "`tubemap phantom --prone-pair` (no class)",
    # Shared declarations, not algorithms.
    "vtkTubeMapViewPlane": "the ViewModes enum and view-plane property macros of the skeleton filters",
    "vtkTubeMapSetGet": "the declaration macros of every class (New/type/PrintSelf, accessors)",
    # Abstract bases: their concrete subclasses are exposed.
    "vtkTubeMapSkeletonFilter": "abstract base of the skeleton step filters",
    "vtkTubeMapGlobalFilter": "abstract base of the step filters with a global method",
    "vtkTubeMapRicciFlowFilter": "abstract base of the two Ricci-flow step filters",
    "vtkTubeMapMapRendererBase": "abstract base of the map renderers",
}

headers = {}
for part in ("Filters", "IO", "Rendering"):
    for h in glob.glob(os.path.join(src, part, "**", "vtkTubeMap*.h"), recursive=True):
        if os.sep + "Testing" + os.sep in h:
            continue
        headers[os.path.splitext(os.path.basename(h))[0]] = h
check(len(headers) > 30, "%d vtkTubeMap headers found under Filters, IO, Rendering" % len(headers))

for name, why in sorted(EXCLUDED.items()):
    check(name in headers, "excluded %s (%s) still exists" % (name, why))

# Every class the XML names, and by which proxy.
proxies = {}
xmls = sorted(glob.glob(os.path.join(src, "ParaViewPlugin", "xml", "*.xml")))
check(len(xmls) > 0, "%d plugin XML files" % len(xmls))
for x in xmls:
    try:
        root = ET.parse(x).getroot()
    except ET.ParseError as e:
        check(False, "%s is well-formed XML (%s)" % (os.path.basename(x), e))
    for el in root.iter():
        cls = el.get("class")
        if cls and cls.startswith("vtkTubeMap"):
            proxies.setdefault(cls, []).append("%s:%s" % (os.path.basename(x), el.get("name")))

missing = sorted(set(headers) - set(EXCLUDED) - set(proxies))
check(not missing, "every public class has a plugin proxy (missing: %s)" % ", ".join(missing))
unknown = sorted(set(proxies) - set(headers))
check(not unknown, "every proxy's class has a header (unknown: %s)" % ", ".join(unknown))
exposed_excluded = sorted(set(proxies) & set(EXCLUDED))
check(not exposed_excluded, "no excluded class has a proxy (%s)" % ", ".join(exposed_excluded))

# Exported classes only: a header listed above that declares no exported class is a helper that
# belongs in EXCLUDED (a plugin proxy for it could not be instantiated).
for name, h in sorted(headers.items()):
    if name in EXCLUDED:
        continue
    text = open(h, encoding="utf-8").read()
    check(re.search(r"class\s+TUBEMAP\w*_EXPORT\s+%s\b" % name, text) is not None,
          "%s declares the exported class it is named after" % os.path.relpath(h, src))

# The section-5 step filters are there by name (the point of issue 18).
for cls in ("vtkTubeMapSurfaceRicciFlow", "vtkTubeMapTargetTriangulation", "vtkTubeMapTargetRicciFlow",
            "vtkTubeMapHarmonicRectangleMap", "vtkTubeMapMapComposition", "vtkTubeMapMapCameras",
            "vtkTubeMapSurfaceReader", "vtkTubeMapDICOMSeriesWriter"):
    check(cls in proxies, "%s is exposed (%s)" % (cls, ", ".join(proxies.get(cls, []))))
sys.exit(0)
