# tests/plots/check_xdmf.py on several files in one pvpython (ParaView starts once):
#   check_xdmf_each.py CHECK_XDMF_PY XDMF SNAPSHOTS SPHERES [XDMF SNAPSHOTS SPHERES ...]
# Prints "xdmf: ok" per file that passes and "FAIL: <file>: <why>" per one that does not;
# exits 1 if any failed.
import runpy
import sys

check, triples = sys.argv[1], sys.argv[2:]
if not triples or len(triples) % 3:
    sys.exit("usage: check_xdmf_each.py CHECK_XDMF_PY (XDMF SNAPSHOTS SPHERES)...")
failed = 0
for k in range(0, len(triples), 3):
    sys.argv = [check] + triples[k:k + 3]
    try:
        runpy.run_path(check, run_name="__main__")
    except SystemExit as e:
        if e.code not in (None, 0):
            print("FAIL: %s: %s" % (triples[k], e.code))
            failed += 1
sys.exit(1 if failed else 0)
