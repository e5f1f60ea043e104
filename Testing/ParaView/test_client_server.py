"""Client-server, for data too big for a desktop: starts pvserver on a free port (clients connect
over loopback), connects to it from pvpython, loads the TubeMap plugin on the server, runs the
whole pipeline there (coarse phantom with its CT -> one-step map -> CPU ray cast of the map ->
polyps placed by the navigation filter) and brings back only the rendered map image (the ray
caster's output; the mesh and the CT stay on the server) and the three polyp points. The server is shut down in every case:
terminated in a finally block, killed if it does not stop, and tied to this process with
PR_SET_PDEATHSIG so that it dies with the test even if the test itself is killed.

ctest runs this file with pvbatch (the orchestrator); it starts itself again with pvpython as
the client (--client PORT OUT)."""
import os
import shutil
import signal
import subprocess
import sys
import tempfile
import time

# The port helpers of the MPI launcher (Testing/Scripts/run_mpi_pvbatch.py), which starts a
# pvserver the same way.
sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "Scripts"))
from run_mpi_pvbatch import free_port, listening  # noqa: E402


def check(cond, msg):
    print(("ok: " if cond else "FAIL: ") + msg)
    sys.stdout.flush()
    if not cond:
        sys.exit(1)


def client(port, out):
    from paraview.simple import Connect, Disconnect, LoadPlugin, OutputPort
    from paraview import servermanager

    connection = Connect("localhost", port)
    check(connection is not None and connection.IsRemote(), "connected to pvserver on port %d" % port)
    ns = {"__name__": "tubemap_plugin"}  # non-empty: LoadPlugin treats an empty dict as "no namespace"
    LoadPlugin(os.environ["TUBEMAP_PLUGIN"], remote=True, ns=ns)
    check("TubeMapContextPreservingMap" in ns, "the plugin is loaded on the server (its filters are available)")
    src = ns["TubeMapColonPhantom"](Seed=1, RingSpacing=4.0, VerticesPerRing=32, GenerateVolume=1,
                                    VolumeSpacing=1.5)
    cpm = ns["TubeMapContextPreservingMap"](Input=OutputPort(src, 0), Centerline=OutputPort(src, 1))
    ray = ns["TubeMapMapRayCasterCPU"](Input=OutputPort(cpm, 0), Volume=OutputPort(src, 3), LongerSidePixels=512)
    nav = ns["TubeMapMapNavigation"](Input=OutputPort(cpm, 0), Points=OutputPort(src, 2))
    t = time.time()
    ray.UpdatePipeline()
    # Only meta-data comes back for the map: its size, not its points.
    info = cpm.GetDataInformation()
    check(info.GetNumberOfCells() > 10000, "the map was computed on the server (%d triangles, %.1f s)"
          % (info.GetNumberOfCells(), time.time() - t))
    # The rendered map is the ray caster's image, computed on the server: fetch only it.
    image = servermanager.Fetch(ray)
    check(image is not None and image.GetNumberOfPoints() > 100000,
          "fetched the server-rendered map image (%s pixels)" % (image.GetDimensions()[:2],))
    from vtkmodules.vtkIOImage import vtkPNGWriter
    w = vtkPNGWriter()
    w.SetInputData(image)
    w.SetFileName(out)
    w.Write()
    check(os.path.exists(out), "the rendered map was written on the client (%s)" % out)
    # After the image: a Fetch re-executes the phantom through its polyp port (known issue, see
    # the report: a ray cast after that found the phantom's CT port empty).
    polyps = servermanager.Fetch(nav)
    check(polyps.GetNumberOfPoints() == 3, "fetched only the 3 polyp points placed on the map")
    Disconnect()
    print("ok: disconnected")


def die_with_parent():
    """Runs in the child before exec: SIGKILL it when this process dies (Linux)."""
    try:
        import ctypes
        ctypes.CDLL("libc.so.6", use_errno=True).prctl(1, signal.SIGKILL)  # PR_SET_PDEATHSIG
    except Exception:
        pass
    os.setsid()


def orchestrate():
    pvserver, pvpython = shutil.which("pvserver"), shutil.which("pvpython")
    if not pvserver or not pvpython:
        print("SKIP: pvserver or pvpython not found")
        sys.exit(77)
    tmp = tempfile.mkdtemp(prefix="tubemap-cs-")
    out = os.path.join(tmp, "map.png")
    port = free_port()
    log = open(os.path.join(tmp, "pvserver.log"), "w")
    server = subprocess.Popen([pvserver, "--server-port=%d" % port, "--force-offscreen-rendering",
                               "--timeout=10"], stdout=log, stderr=subprocess.STDOUT,
                              preexec_fn=die_with_parent)
    try:
        # Wait until the port is in LISTEN state (read from /proc/net/tcp*: probing the port
        # with a connection would be taken as a client).
        ready, deadline = False, time.time() + 60
        while time.time() < deadline and server.poll() is None and not ready:
            ready = listening(port)
            time.sleep(0.2)
        check(ready, "pvserver listens on port %d (%s)" % (port, open(log.name).read().strip()[-300:]))
        res = subprocess.run([pvpython, "--force-offscreen-rendering", os.path.abspath(__file__),
                              "--client", str(port), out], capture_output=True, text=True, timeout=300)
        print(res.stdout.strip())
        check(res.returncode == 0, "the pvpython client succeeded (%s)" % res.stderr.strip()[-600:])
        # The server exits once its only client disconnects.
        try:
            server.wait(timeout=20)
        except subprocess.TimeoutExpired:
            pass
        from vtkmodules.vtkIOImage import vtkPNGReader
        from vtkmodules.util.numpy_support import vtk_to_numpy
        r = vtkPNGReader()
        r.SetFileName(out)
        r.Update()
        px = vtk_to_numpy(r.GetOutput().GetPointData().GetScalars()).astype(float)
        check(px.shape[1] == 4, "the image is RGBA (%s)" % (r.GetOutput().GetDimensions()[:2],))
        inside = px[:, 3] > 0
        check(0.1 < inside.mean() < 0.9, "%.1f %% of the server-rendered image shows the map" % (100 * inside.mean()))
        wall = px[inside]
        check((wall[:, 0] > wall[:, 2] + 20).mean() > 0.5, "the server-rendered map is wall-coloured")
        check(wall[:, :3].mean(axis=1).std() > 5, "the server-rendered map is shaded, not flat")
    finally:
        if server.poll() is None:
            server.terminate()
            try:
                server.wait(timeout=10)
            except subprocess.TimeoutExpired:
                os.killpg(server.pid, signal.SIGKILL)
                server.wait(timeout=10)
        log.close()
        print("pvserver said: " + open(log.name).read().strip()[:3000])
        if os.environ.get("TUBEMAP_SCREENSHOT_DIR") and os.path.exists(out):
            shutil.copy(out, os.path.join(os.environ["TUBEMAP_SCREENSHOT_DIR"], "client_server.png"))
        shutil.rmtree(tmp, ignore_errors=True)
    check(server.poll() is not None, "pvserver has exited (code %s): no leftover process" % server.returncode)
    check(not listening(port), "nothing listens on port %d any more" % port)


if __name__ == "__main__":
    if len(sys.argv) >= 4 and sys.argv[1] == "--client":
        client(int(sys.argv[2]), sys.argv[3])
    else:
        orchestrate()
