"""ParaView reads keel's output: pvpython opens OUT/snapshots.xdmf with the reader ParaView itself
picks (OpenDataFile), checks at each time step the point count and the arrays against the run's
own files (run.json, the snapshot), and renders one PNG. Run by tests/viewer/run_viewer_test.sh."""
import json
import os
import sys

from paraview import servermanager
from paraview.simple import ColorBy, GetActiveViewOrCreate, OpenDataFile, Render, ResetCamera, SaveScreenshot, Show

ARRAYS = ["m", "vx", "vz", "rho", "p", "kind", "id"]


def drawn_pixels(png):
    """The pixels of a PNG that differ from its corner (the background): the axes glyph gives a
    few hundred, the particles thousands."""
    from vtkmodules.vtkIOImage import vtkPNGReader
    from vtkmodules.util.numpy_support import vtk_to_numpy
    reader = vtkPNGReader()
    reader.SetFileName(png)
    reader.Update()
    pixels = vtk_to_numpy(reader.GetOutput().GetPointData().GetScalars())[:, :3]
    return int((pixels != pixels[-1]).any(axis=1).sum())


def main(out, png):
    with open(os.path.join(out, "run.json")) as f:
        total = json.load(f)["particles"]["total"]
    reader = OpenDataFile(os.path.join(out, "snapshots.xdmf"))
    reader.UpdatePipelineInformation()
    times = list(reader.TimestepValues)
    failures = []
    if len(times) < 2:
        failures.append("expected at least two time steps, got %s" % times)
    if len(set(times)) != len(times):
        failures.append("a time step is listed twice: %s" % times)
    for t in times:
        reader.UpdatePipeline(t)
        grid = servermanager.Fetch(reader)
        points = grid.GetNumberOfPoints()
        if points != total or grid.GetNumberOfCells() != total:
            failures.append("t = %g: %d points and %d cells, expected %d of each (run.json)"
                            % (t, points, grid.GetNumberOfCells(), total))
        data = grid.GetPointData()
        for name in ARRAYS:
            a = data.GetArray(name)
            if a is None or a.GetNumberOfTuples() != total:
                failures.append("t = %g: array %s missing or of the wrong length" % (t, name))
        z = [grid.GetPoint(i)[2] for i in range(0, points, max(1, points // 100))]
        if points and max(z) <= 0:
            failures.append("t = %g: every point has z <= 0 (the z coordinate is lost)" % t)
    print("%s: reader %s, %d time steps, %d points each" % (out, reader.GetXMLName(), len(times), total))
    view = GetActiveViewOrCreate("RenderView")
    display = Show(reader, view)
    display.SetRepresentationType("Points")
    ColorBy(display, ("POINTS", "p"))
    view.ViewTime = times[-1] if times else 0
    # keel's plane is x-z (y = 0): look along +y with z up
    view.CameraPosition, view.CameraFocalPoint, view.CameraViewUp = [0, -1, 0], [0, 0, 0], [0, 0, 1]
    ResetCamera(view)
    Render(view)
    SaveScreenshot(png, view, ImageResolution=[400, 300])
    drawn = drawn_pixels(png) if os.path.exists(png) else 0
    if drawn < 1000:
        failures.append("no PNG rendered at %s, or one without particles (%d pixels drawn)" % (png, drawn))
    for f in failures:
        print("FAIL:", f)
    return 1 if failures else 0


if __name__ == "__main__":
    status = main(sys.argv[1], sys.argv[2])
    sys.stdout.flush()
    # Debian's ParaView tears its X render window down with a GLXBadContext error under Xvfb,
    # after the checks and the PNG are done: leave without that teardown
    os._exit(status)
