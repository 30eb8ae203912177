"""Renders a snapshot of a run with ParaView (pvbatch):

    xvfb-run -a pvbatch examples/paraview_spheres.py out/quick/results.xdmf spheres.png [SNAPSHOT]

Debian's ParaView 5.11 renders through X (it has no OSMesa/EGL build), so on a server
pvbatch runs under xvfb-run. Spheres: Glyph (Sphere, scaled by radius: their true size),
translucent, coloured by the displacement since the
start of shear; contacts: Tube around the lines between centres, coloured by |Fn|.
"""
import sys

from paraview.simple import (ColorBy, CreateView, ExtractBlock, ExtractSurface, Glyph,
                             Render, ResetCamera, SaveScreenshot, Show, Tube, XDMFReader)

path = sys.argv[1]
out = sys.argv[2] if len(sys.argv) > 2 else "spheres.png"
reader = XDMFReader(FileNames=[path])  # XDMF 2 reader: both time series
reader.UpdatePipelineInformation()
tv = reader.TimestepValues
times = [tv] if isinstance(tv, float) else list(tv or [0])
t = times[int(sys.argv[3])] if len(sys.argv) > 3 else times[-1]

view = CreateView("RenderView")
view.ViewSize = [1280, 720]
view.ViewTime = t
view.OrientationAxesVisibility = 1

spheres = ExtractBlock(Input=reader, Selectors=["/Root/spheres"])
spheres.UpdatePipeline(t)
glyph = Glyph(Input=spheres, GlyphType="Sphere")
glyph.ScaleArray = ["POINTS", "radius"]
glyph.ScaleFactor = 2.0  # the sphere glyph has diameter 1
glyph.GlyphMode = "All Points"
glyph.GlyphType.ThetaResolution = 16
glyph.GlyphType.PhiResolution = 12
gd = Show(glyph, view)
ColorBy(gd, ("POINTS", "displacement", "Magnitude"))
gd.RescaleTransferFunctionToDataRange(True, False)
gd.SetScalarBarVisibility(view, True)
gd.Opacity = 0.35  # the force chains show through

contacts = ExtractBlock(Input=reader, Selectors=["/Root/contacts"])
tube = Tube(Input=ExtractSurface(Input=contacts))
b = spheres.GetDataInformation().GetBounds()
tube.Radius = 0.012 * max(b[1] - b[0], b[3] - b[2], b[5] - b[4])
tube.NumberofSides = 8
td = Show(tube, view)
ColorBy(td, ("CELLS", "fn"))
td.RescaleTransferFunctionToDataRange(True, False)
td.SetScalarBarVisibility(view, True)

view.CameraPosition = [b[1] + 3 * (b[1] - b[0]), b[3] + 0.5 * (b[3] - b[2]), b[5] + 3 * (b[5] - b[4])]
view.CameraFocalPoint = [(b[0] + b[1]) / 2, (b[2] + b[3]) / 2, (b[4] + b[5]) / 2]
view.CameraViewUp = [0, 1, 0]
ResetCamera(view)
Render(view)
SaveScreenshot(out, view, ImageResolution=[1280, 720])
print("paraview_spheres: time %g s (%d of %d snapshots), %d spheres -> %s"
      % (t, times.index(t) + 1, len(times), spheres.GetDataInformation().GetNumberOfPoints(), out))
