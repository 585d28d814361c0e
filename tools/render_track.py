"""Renders the melt track of a HOTM run headless with ParaView (pvpython) to a PNG: the material points at one
output time, the half y > 0 cut away along the scan axis so that the cross-section through the track shows how
far the particles have flowed into the substrate, coloured by temperature (K), and a second view of the cut face
coloured by the liquid fraction (<out>_section.png). The material points are drawn as points (HOTM writes point sets; no
cells are reconstructed), so the picture shows the discretization as it is.
usage: xvfb-run -a pvpython tools/render_track.py <run>/fields.xmf <out.png> [--time T] [--tmax K]
  (Debian's ParaView renders through X: without a display, run it under xvfb-run, package xvfb)
  --time T: the output time to draw (s; default the last one); --tmax: the top of the colour scale (K, default
  3315, Ti-6Al-4V's boiling temperature in the main job)."""
import argparse
import os

from paraview import servermanager as sm
from paraview.simple import (Clip, ColorBy, CreateView, GetColorTransferFunction, GetScalarBar, Render,
                             SaveScreenshot, Show, Text, TrivialProducer, Xdmf3ReaderT)

ap = argparse.ArgumentParser()
ap.add_argument("xmf")
ap.add_argument("png")
ap.add_argument("--time", type=float, default=None)
ap.add_argument("--tmax", type=float, default=3315.0)
args = ap.parse_args()

reader = Xdmf3ReaderT(FileName=[os.path.abspath(args.xmf)])
reader.UpdatePipelineInformation()
times = list(reader.TimestepValues) if reader.TimestepValues else [0.0]
t = times[-1] if args.time is None else min(times, key=lambda x: abs(x - args.time))

# The material points' block at time t (the nodes are the other one; the reader suffixes repeated grid names
# with "[k]"), handed to the pipeline as a data set of its own.
reader.UpdatePipeline(t)


def find(obj):
    for i in range(obj.GetNumberOfBlocks()):
        child = obj.GetBlock(i)
        if child is None:
            continue
        if child.IsA("vtkMultiBlockDataSet"):
            hit = find(child)
            if hit is not None:
                return hit
        elif obj.GetMetaData(i).Get(obj.NAME()).split("[")[0] == "material_points":
            return child
    return None


grid = find(sm.Fetch(reader))
if grid is None:
    raise SystemExit(f"{args.xmf}: no material_points at t = {t}")
points = TrivialProducer()
points.GetClientSideObject().SetOutput(grid)
# Keep y <= 0: the cut face is the plane through the scan axis.
clip = Clip(Input=points)
clip.ClipType = "Plane"
clip.ClipType.Origin = [0.0, 0.0, 0.0]
clip.ClipType.Normal = [0.0, 1.0, 0.0]
clip.Invert = 1
clip.Crinkleclip = 1


def view(field, lo, hi, title, camera_pos, label, scale):
    v = CreateView("RenderView")
    v.ViewSize = [1400, 620]
    v.Background = [1, 1, 1]
    try:
        v.UseColorPaletteForBackground = 0
    except AttributeError:
        pass
    v.OrientationAxesVisibility = 1
    d = Show(clip, v)
    d.SetRepresentationType("Points")
    d.PointSize = 4
    d.RenderPointsAsSpheres = 1
    ColorBy(d, ("POINTS", field))
    lut = GetColorTransferFunction(field)
    lut.ApplyPreset("Inferno (matplotlib)" if field == "temperature" else "Cool to Warm", True)
    lut.RescaleTransferFunction(lo, hi)
    lut.AutomaticRescaleRangeMode = "Never"
    bar = GetScalarBar(lut, v)
    bar.Title = title
    bar.ComponentTitle = ""
    bar.TitleColor = bar.LabelColor = [0, 0, 0]
    bar.Visibility = 1
    d.SetScalarBarVisibility(v, True)
    txt = Text(Text=label)
    td = Show(txt, v)
    td.Color = [0, 0, 0]
    td.FontSize = 14
    td.WindowLocation = "Upper Left Corner"
    Render(v)  # the first render resets the camera: set it afterwards
    b = grid.GetBounds()
    centre = [0.5 * (b[0] + b[1]), 0.5 * (b[2] + b[3]), 0.5 * (b[4] + b[5])]
    v.CameraFocalPoint = centre
    v.CameraPosition = [centre[i] + camera_pos[i] for i in range(3)]
    v.CameraViewUp = [0.0, 0.0, 1.0]
    v.CameraParallelProjection = 1
    # Half the view's height (m): the run's x extent fills the width (aspect 1400 / 620), with a margin.
    v.CameraParallelScale = scale * (b[1] - b[0])
    Render(v)
    return v


label = f"t = {1e6 * t:.1f} us"
v1 = view("temperature", 293.15, args.tmax, "temperature (K)", [-300e-6, -500e-6, 260e-6],
          label + ": material points, half y > 0 cut away", 0.36)
out1 = args.png
SaveScreenshot(out1, v1, ImageResolution=[1400, 620])
v2 = view("liquid_fraction" if grid.GetPointData().HasArray("liquid_fraction") else "phase", 0.0, 1.0, "liquid fraction", [0.0, -600e-6, 0.0], label + ": the cut face y = 0 (scan axis)", 0.28)
root, ext = os.path.splitext(args.png)
out2 = root + "_section" + ext
SaveScreenshot(out2, v2, ImageResolution=[1400, 620])
print(f"wrote {out1} and {out2} (t = {t:.4e} s of {len(times)} outputs)")
