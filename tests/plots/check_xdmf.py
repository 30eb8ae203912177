# Opens DIR/results.xdmf with ParaView's XDMF reader (headless: pvbatch/pvpython) and checks
# the snapshot count, the number of points and the named arrays against results.h5's own
# numbers given on the command line:  check_xdmf.py XDMF SNAPSHOTS SPHERES
import sys

from paraview.simple import UpdatePipeline, XDMFReader, servermanager

path, want_snapshots, want_spheres = sys.argv[1], int(sys.argv[2]), int(sys.argv[3])
reader = XDMFReader(FileNames=[path])  # XDMF 2 (the Xdmf3 readers see one time step)
if reader is None:
    sys.exit("FAIL: ParaView cannot open %s" % path)
reader.UpdatePipelineInformation()
tv = reader.TimestepValues
times = [tv] if isinstance(tv, float) else list(tv or [])
print("reader %s, %d time steps" % (reader.GetXMLName(), len(times)))
if len(times) != want_snapshots:
    sys.exit("FAIL: %d time steps, want %d" % (len(times), want_snapshots))
UpdatePipeline(time=times[-1], proxy=reader)
data = servermanager.Fetch(reader)
blocks = {}
it = data.NewIterator()
it.InitTraversal()
while not it.IsDoneWithTraversal():
    name = it.GetCurrentMetaData().Get(data.NAME()) if it.GetCurrentMetaData() else "?"
    blocks[name] = it.GetCurrentDataObject()
    it.GoToNextItem()
print("blocks:", {k: (v.GetNumberOfPoints(), v.GetNumberOfCells()) for k, v in blocks.items()})
spheres = [v for k, v in blocks.items() if k.startswith("spheres")]
contacts = [v for k, v in blocks.items() if k.startswith("contacts")]
if not spheres or not contacts:
    sys.exit("FAIL: want a spheres and a contacts block, got %s" % list(blocks))
sp = spheres[0]
if sp.GetNumberOfPoints() != want_spheres:
    sys.exit("FAIL: %d points, want %d" % (sp.GetNumberOfPoints(), want_spheres))
names = [sp.GetPointData().GetArrayName(i) for i in range(sp.GetPointData().GetNumberOfArrays())]
print("point arrays:", names)
for a in ("radius", "velocity", "displacement", "rotation_rad", "rolling_mobilisation"):
    if a not in names:
        sys.exit("FAIL: no point array %s" % a)
r = sp.GetPointData().GetArray("radius").GetRange()
if not (0 < r[0] <= r[1] < 1):
    sys.exit("FAIL: radius range %s" % (r,))
d = sp.GetPointData().GetArray("displacement").GetRange(-1)
if not d[1] > 0:
    sys.exit("FAIL: no displacement at the last snapshot (range %s)" % (d,))
ct = contacts[0]
cnames = [ct.GetCellData().GetArrayName(i) for i in range(ct.GetCellData().GetNumberOfArrays())]
print("contact cells %d, cell arrays %s, fn range %s" % (ct.GetNumberOfCells(), cnames,
      ct.GetCellData().GetArray("fn").GetRange() if "fn" in cnames else None))
if "fn" not in cnames or ct.GetNumberOfCells() == 0 or ct.GetCellData().GetArray("fn").GetRange()[1] <= 0:
    sys.exit("FAIL: contacts without fn")
print("xdmf: ok")
