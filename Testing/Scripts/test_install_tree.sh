#!/usr/bin/env bash
# Installs the build tree into a scratch prefix, then checks that the installed tree is usable
# on its own: the Python package imports next to vtk, the ParaView plugin and CMake package are
# there, and the out-of-tree C++ example (Examples/Cxx) configures with find_package(TubeMap),
# builds and runs.
set -euo pipefail
build=$1 source=$2 python=$3 cmake=$4
prefix="$build/Testing/install-tree"
rm -rf "$prefix" "$build/Testing/example-build"
"$cmake" --install "$build" --prefix "$prefix" > "$build/Testing/install.log"

libdir=lib
test -f "$prefix/$libdir/cmake/TubeMap/TubeMapConfig.cmake" || { echo "FAIL: no TubeMapConfig.cmake installed"; exit 1; }
test -f "$prefix/include/tubemap/vtkTubeMapDICOMSeriesReader.h" || { echo "FAIL: headers not installed"; exit 1; }
ls "$prefix/$libdir"/paraview-*/plugins/TubeMap/TubeMap.so > /dev/null || { echo "FAIL: ParaView plugin not installed"; exit 1; }
echo "ok: headers, CMake package and ParaView plugin installed"

# Python from the installed tree only (the build tree's PYTHONPATH is dropped).
PYTHONPATH="$prefix/$libdir/python3/dist-packages" LD_LIBRARY_PATH="$prefix/$libdir" \
  "$python" -c "
import vtk, tubemap, sys
src = tubemap.vtkTubeMapColonPhantomSource()
src.SetGenerateVolume(False)
src.Update()
n = src.GetOutput(0).GetNumberOfCells()
assert tubemap.__file__.startswith('$prefix'), tubemap.__file__
assert n > 1000, n
print('ok: installed tubemap imports next to vtk and builds a phantom of %d faces' % n)
"

# The out-of-tree C++ example.
"$cmake" -S "$source/Examples/Cxx" -B "$build/Testing/example-build" -DCMAKE_BUILD_TYPE=Release \
  -DCMAKE_PREFIX_PATH="$prefix" > "$build/Testing/example-configure.log" 2>&1 \
  || { cat "$build/Testing/example-configure.log"; echo "FAIL: example does not configure"; exit 1; }
"$cmake" --build "$build/Testing/example-build" > "$build/Testing/example-build.log" 2>&1 \
  || { tail -30 "$build/Testing/example-build.log"; echo "FAIL: example does not build"; exit 1; }
LD_LIBRARY_PATH= "$build/Testing/example-build/PhantomInfo"
echo "ok: out-of-tree example built against the installed tree and ran"
