"""What the Python examples share (importable from their folder): running a VTK algorithm and
exiting with the filter's own error message when it fails."""
import sys

import vtk


def run(alg, what, program):
    """Updates alg; exits with "<program>: <what>: <the filter's message>" when it fails."""
    err = vtk.vtkStringOutputWindow()
    previous = vtk.vtkOutputWindow.GetInstance()
    vtk.vtkOutputWindow.SetInstance(err)
    ok = alg.GetExecutive().Update()
    vtk.vtkOutputWindow.SetInstance(previous)
    if not ok:
        text = [l for l in err.GetOutput().splitlines() if l.strip() and not l.startswith(("ERROR: In", "Warning: In"))]
        msg = next((l for l in text if l.startswith("vtk")), text[0] if text else "failed")
        sys.exit("%s: %s: %s" % (program, what, msg.split("): ", 1)[-1]))
