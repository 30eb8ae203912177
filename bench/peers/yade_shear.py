# YADE peer benchmark: shear (axial compression) stage on the shared packing.
#   yade -n -x [-jT] bench/peers/yade_shear.py PACKING [STEPS] [WARMUP]
# CohFrictMat + Law2_ScGeom6D_CohFrictPhys_CohesionMoment(always_use_moment_law=True,
# useIncrementalForm=True: incremental shear, as in the paper; the total form warns per contact)
# (non-cohesive: Coulomb friction + elastic-plastic rolling moment = the paper's MTL),
# six smooth box walls (utils.box, faces on the packing's box), no gravity, dt = 1e-4 s,
# top and bottom (y) walls approaching each other at VWALL each, Cundall local damping.
# Prints one machine-readable line:
#   peer=yade threads=T steps=N ms_per_step=... particle_steps_per_s=... contacts=...
# Parameter mapping (Ip2_CohFrictMat_CohFrictMat_CohFrictPhys):
#   Kn = 2 E R1 R2/(R1+R2)  -> young = kn/2 (Kn = kn r/2 exactly for equal radii)
#   Ks = poisson * Kn        -> poisson = ks/kn = 0.04
#   kr = alphaKr * Ks R1 R2  -> alphaKr = beta = 0.12
#   M_pl = etaRoll * min(R1,R2) * |Fn| -> etaRoll = eta = 1
import os, sys, time, math
from yade import utils

args = [a for a in sys.argv[1:]]
packing = args[0] if len(args) > 0 else os.environ.get(
    'PACKING', '/work/shared/data/packing_10648.txt')
steps = int(args[1]) if len(args) > 1 else int(os.environ.get('STEPS', '2000'))
warmup = int(args[2]) if len(args) > 2 else int(os.environ.get('WARMUP', '50'))
vwall = float(os.environ.get('VWALL', '0.07'))
damping = float(os.environ.get('DAMPING', '0.2'))
verlet = float(os.environ.get('VERLETDIST', '-0.5'))   # YADE default: 0.5 * min radius

KN, ALPHA, MU, BETA, ETA, RHO = 9.6e8, 0.04, 30.0, 0.12, 1.0, 2650.0

box = None
spheres = []
with open(packing) as fh:
    for line in fh:
        s = line.strip()
        if not s or s.startswith('#'):
            continue
        p = s.split()
        if p[0] == 'box':
            box = [float(v) for v in p[1:7]]
        else:
            spheres.append(tuple(float(v) for v in p[:4]))
xlo, xhi, ylo, yhi, zlo, zhi = box

sph_mat = O.materials.append(CohFrictMat(
    young=KN / 2.0, poisson=ALPHA, frictionAngle=math.radians(MU), density=RHO,
    isCohesive=False, normalCohesion=0, shearCohesion=0,
    momentRotationLaw=True, alphaKr=BETA, etaRoll=ETA, alphaKtw=0, etaTwist=-1,
    label='spheres'))
# walls: frictionless, no rolling stiffness. Ig2_Box_Sphere_ScGeom6D gives the box
# radius1 = radius2 = sphere radius, so young = kn/2 makes sphere-wall Kn = kn r / 2.
wall_mat = O.materials.append(CohFrictMat(
    young=KN / 2.0, poisson=ALPHA, frictionAngle=0.0, density=RHO,
    isCohesive=False, normalCohesion=0, shearCohesion=0,
    momentRotationLaw=False, alphaKr=0, etaRoll=-1, alphaKtw=0, etaTwist=-1,
    label='walls'))

O.bodies.append([utils.sphere((x, y, z), r, material=sph_mat) for (x, y, z, r) in spheres])
nsph = len(spheres)

t = 0.5 * max(xhi - xlo, yhi - ylo, zhi - zlo)   # wall half-thickness
cx, cy, cz = 0.5 * (xlo + xhi), 0.5 * (ylo + yhi), 0.5 * (zlo + zhi)
hx, hy, hz = 0.5 * (xhi - xlo) + 2 * t, 0.5 * (yhi - ylo) + 2 * t, 0.5 * (zhi - zlo) + 2 * t
walls = [
    utils.box((xlo - t, cy, cz), (t, hy, hz), fixed=True, material=wall_mat),
    utils.box((xhi + t, cy, cz), (t, hy, hz), fixed=True, material=wall_mat),
    utils.box((cx, ylo - t, cz), (hx, t, hz), fixed=True, material=wall_mat),
    utils.box((cx, yhi + t, cz), (hx, t, hz), fixed=True, material=wall_mat),
    utils.box((cx, cy, zlo - t), (hx, hy, t), fixed=True, material=wall_mat),
    utils.box((cx, cy, zhi + t), (hx, hy, t), fixed=True, material=wall_mat),
]
wid = O.bodies.append(walls)
O.bodies[wid[2]].state.vel = Vector3(0, vwall, 0)
O.bodies[wid[3]].state.vel = Vector3(0, -vwall, 0)

O.engines = [
    ForceResetter(),
    InsertionSortCollider([Bo1_Sphere_Aabb(), Bo1_Box_Aabb()], verletDist=verlet),
    InteractionLoop(
        [Ig2_Sphere_Sphere_ScGeom6D(), Ig2_Box_Sphere_ScGeom6D()],
        [Ip2_CohFrictMat_CohFrictMat_CohFrictPhys()],
        [Law2_ScGeom6D_CohFrictPhys_CohesionMoment(always_use_moment_law=True,
                                                   useIncrementalForm=True)]),
    NewtonIntegrator(damping=damping, gravity=(0, 0, 0)),
]
O.dt = 1e-4


def count_contacts():
    ss = sw = 0
    for i in O.interactions:
        if not i.isReal:
            continue
        if i.id1 < nsph and i.id2 < nsph:
            ss += 1
        else:
            sw += 1
    return ss, sw


O.run(warmup, True)
t0 = time.time()
O.run(steps, True)
elapsed = time.time() - t0
ss, sw = count_contacts()
ms = 1e3 * elapsed / steps
wall_kn = [i.phys.kn / O.bodies[i.id2 if i.id1 >= nsph else i.id1].shape.radius
           for i in O.interactions if i.isReal and (i.id1 >= nsph or i.id2 >= nsph)][:1]
print('peer_info yade=%s spheres=%d walls=6 warmup=%d dt=%g vwall=%g damping=%g '
      'verletDist=%g wall_Kn_over_r=%s (target kn/2=%g) ybot=%.6g ytop=%.6g'
      % (getattr(yade.config, 'version', '?'), nsph, warmup, O.dt, vwall, damping, verlet,
         ('%.4g' % wall_kn[0]) if wall_kn else 'n/a', KN / 2,
         O.bodies[wid[2]].state.pos[1] + t, O.bodies[wid[3]].state.pos[1] - t))
print('peer=yade threads=%d steps=%d ms_per_step=%.4f particle_steps_per_s=%.4g '
      'contacts=%d wall_contacts=%d' % (O.numThreads, steps, ms, nsph * steps / elapsed, ss, sw))
sys.stdout.flush()
