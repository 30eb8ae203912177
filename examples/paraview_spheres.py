"""Renders a snapshot of a run with ParaView:

    xvfb-run -a pvbatch examples/paraview_spheres.py out/quick/results.xdmf spheres.png [SNAPSHOT]

Debian's ParaView 5.11 renders through X (no OSMesa/EGL build): pvbatch needs a display,
hence xvfb-run on a server. KNOWN ISSUE (issue 15, not finished): in the last check this
script still crashed in ParaView's pipeline (Tube on the contact lines) or saved an empty
view; opening results.xdmf itself is tested (tests/plots/check_xdmf.py).

Spheres: Glyph (sphere, scaled by radius: the true size) coloured by the displacement since
the start of shear; contacts: Tube around the lines between centres, radius by |Fn|.
"""
import sys

from paraview.simple import (ColorBy, CreateView, ExtractBlock, GetColorTransferFunction, Glyph,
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
view.Background = [0.10, 0.11, 0.13]
try:
    view.UseColorPaletteForBackground = 0
except AttributeError:
    pass

spheres = ExtractBlock(Input=reader, Selectors=["/Root/spheres"])
glyph = Glyph(Input=spheres, GlyphType="Sphere")
glyph.ScaleArray = ["POINTS", "radius"]
glyph.ScaleFactor = 2.0  # a unit sphere glyph has diameter 1
glyph.GlyphMode = "All Points"
gd = Show(glyph, view)
ColorBy(gd, ("POINTS", "displacement", "Magnitude"))
gd.RescaleTransferFunctionToDataRange(True)
gd.SetScalarBarVisibility(view, True)

contacts = ExtractBlock(Input=reader, Selectors=["/Root/contacts"])
tube = Tube(Input=contacts)
tube.Scalars = ["CELLS", "fn"]
tube.VaryRadius = "By Scalar"
tube.Radius = 0.004
tube.RadiusFactor = 6
td = Show(tube, view)
ColorBy(td, ("CELLS", "fn"))
td.Opacity = 0.9

view.CameraPosition = [4, 2.5, 5]
ResetCamera(view)
Render(view)
SaveScreenshot(out, view, ImageResolution=[1280, 720])
print("paraview_spheres: time %g of %d steps -> %s" % (t, len(times), out))
