#!/usr/bin/env python3
"""Convert a Triax packing file (see shared/data/README.md) to a LIGGGHTS data file.

Input : '#' comments, one 'box xmin xmax ymin ymax zmin zmax' line (inner faces of the
        six walls, m), then 'x y z r' per sphere (m).
Output: <out>.data      LIGGGHTS data file, atom_style sphere
                        (atom-ID atom-type diameter density x y z)
        <out>.mat.in    include file: material properties (fix property/global) and the
                        wall positions, consumed by liggghts_shear.in
        <out>.ybot.stl, <out>.ytop.stl   two-triangle planes for the moving axial walls
                        (used by liggghts_shear.in with ywalls=mesh, the default)

Contact stiffness mapping (paper eq. 6, Kn = kn * r / 2 with r = (rA + rB)/2):
LIGGGHTS 'hooke/stiffness' takes a constant k_n per atom-type pair, so the spheres are
split into NTYPES radius bins (equal counts) and every type pair (I, J) gets
    k_n(I,J) = kn * (rI + rJ) / 4          rI = mean radius of bin I
    k_t(I,J) = (ks/kn) * k_n(I,J)
One extra type W = NTYPES + 1 is the wall material:
    k_n(I,W) = kn * rI / 2,  friction 0, rolling friction 0   (smooth walls)
Rolling resistance (rolling_friction epsd3):
    LIGGGHTS: kr = S * k_n * rmu^2 * reff^2,  M_max = rmu * reff * |Fn|,
              reff = rI rJ / (rI + rJ)
    paper   : kr = beta * Ks * r^2 = beta * alpha * Kn * r^2,  M_pl = eta * r * |Fn|
    => rmu(I,J) = eta * r / reff   (= 2 eta for equal radii),  S = beta * alpha / eta^2
    LIGGGHTS 3.8 rejects rollingStiffness S < 1 in SI units, and S = 0.0048 here, so one
    of the two cannot be matched (--epsd3-match):
      kr  (default): S = 1, rmu = sqrt(beta*alpha) * r / reff  -> paper kr exactly,
                     plastic limit M_max = sqrt(beta*alpha)/eta * M_pl (0.069 M_pl)
      mpl          : S = 1, rmu = eta * r / reff -> paper M_pl exactly, kr 1/(beta*alpha)
                     = 208x stiffer than the paper (rotational mode near dt stability limit)
Model 'hooke' (whitelisted/optimised in the Debian build together with epsd3) derives
    kn = 16/15 sqrt(R*) Y* (15 m* V^2 / (16 sqrt(R*) Y*))^(1/5),  kt = kn,
    R* = rI rJ/(rI+rJ), m* = reduced mass, Y* = 1/((1-nu^2)/YI + (1-nu^2)/YJ),
    V = characteristicVelocity.  With one density kn is proportional to R*, so one
    youngsModulus Y makes same-size pairs exact (Kn = kn * r / 2 = kn * R*); unequal
    pairs get R* (harmonic) instead of the arithmetic mean radius (up to ~45 % softer for
    the most extreme pairs).  The wall type gets its own Y so sphere-wall Kn = kn * r / 2.
    kt = kn cannot be changed to ks/kn = 0.04 in 'hooke' (only 2/7 via ktToKnUser).
    coefficientRestitution e = exp(-pi zeta / sqrt(1 - zeta^2)) gives the same damping
    ratio zeta as gamman above.
Only python3 stdlib.
"""
import argparse
import math
import sys


def read_packing(path):
    box = None
    spheres = []
    with open(path) as fh:
        for line in fh:
            s = line.strip()
            if not s or s.startswith('#'):
                continue
            parts = s.split()
            if parts[0] == 'box':
                box = [float(v) for v in parts[1:7]]
                continue
            x, y, z, r = (float(v) for v in parts[:4])
            spheres.append((x, y, z, r))
    if box is None:
        sys.exit('no box line in ' + path)
    return box, spheres


def matrix_line(fix_id, name, mat):
    n = len(mat)
    vals = ' '.join('%.10g' % mat[i][j] for i in range(n) for j in range(n))
    return 'fix %s all property/global %s peratomtypepair %d %s\n' % (fix_id, name, n, vals)


def main():
    ap = argparse.ArgumentParser(description=__doc__,
                                 formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument('packing')
    ap.add_argument('out', help='output prefix (writes OUT.data and OUT.mat.in)')
    ap.add_argument('--ntypes', type=int, default=8, help='radius bins (particle types)')
    ap.add_argument('--kn', type=float, default=9.6e8, help='paper kn (Pa)')
    ap.add_argument('--alpha', type=float, default=0.04, help='ks/kn')
    ap.add_argument('--mu', type=float, default=30.0, help='friction angle (deg)')
    ap.add_argument('--beta', type=float, default=0.12, help='rolling stiffness coefficient')
    ap.add_argument('--eta', type=float, default=1.0, help='plastic moment coefficient')
    ap.add_argument('--density', type=float, default=2650.0)
    ap.add_argument('--poisson', type=float, default=0.25, help="hooke: poissonsRatio")
    ap.add_argument('--charvel', type=float, default=1.0, help="hooke: characteristicVelocity")
    ap.add_argument('--epsd3-match', choices=('kr', 'mpl'), default='kr',
                    help='which rolling quantity to match when S=beta*alpha/eta^2 < 1')
    ap.add_argument('--zeta', type=float, default=0.05,
                    help='normal viscous damping ratio (LIGGGHTS gamman, mass-scaled)')
    args = ap.parse_args()

    box, sph = read_packing(args.packing)
    n = len(sph)
    nt = max(1, min(args.ntypes, n))
    order = sorted(range(n), key=lambda i: sph[i][3])
    ptype = [0] * n
    sums = [0.0] * nt
    counts = [0] * nt
    for rank, i in enumerate(order):
        t = min(nt - 1, rank * nt // n)
        ptype[i] = t
        sums[t] += sph[i][3]
        counts[t] += 1
    rbin = [sums[t] / counts[t] for t in range(nt)]
    rmax = max(s[3] for s in sph)
    rmean = sum(s[3] for s in sph) / n

    # simulation box: walls are inner faces; leave room beyond them
    pad = 2.0 * rmax + 0.1
    xlo, xhi, ylo, yhi, zlo, zhi = box
    with open(args.out + '.data', 'w') as fh:
        fh.write('LIGGGHTS data file from %s (%d spheres, %d radius types + 1 wall type)\n\n'
                 % (args.packing, n, nt))
        fh.write('%d atoms\n%d atom types\n\n' % (n, nt + 1))
        fh.write('%.9g %.9g xlo xhi\n' % (xlo - pad, xhi + pad))
        fh.write('%.9g %.9g ylo yhi\n' % (ylo - pad, yhi + pad))
        fh.write('%.9g %.9g zlo zhi\n\n' % (zlo - pad, zhi + pad))
        fh.write('Atoms\n\n')
        for i, (x, y, z, r) in enumerate(sph):
            fh.write('%d %d %.10g %.6g %.10g %.10g %.10g\n'
                     % (i + 1, ptype[i] + 1, 2.0 * r, args.density, x, y, z))

    T = nt + 1
    W = nt  # 0-based index of the wall type
    kn = [[0.0] * T for _ in range(T)]
    kt = [[0.0] * T for _ in range(T)]
    cof = [[0.0] * T for _ in range(T)]
    rmu = [[0.0] * T for _ in range(T)]
    gam = [[0.0] * T for _ in range(T)]
    crv = [[0.0] * T for _ in range(T)]
    tanmu = math.tan(math.radians(args.mu))
    S = args.beta * args.alpha / args.eta ** 2
    rfac = args.eta
    if S < 1.0:
        if args.epsd3_match == 'kr':
            rfac = math.sqrt(args.beta * args.alpha / 1.0)   # S=1: S*rmu^2 = beta*alpha
        S = 1.0
    mass = lambda r: args.density * 4.0 / 3.0 * math.pi * r ** 3
    for I in range(T):
        for J in range(T):
            if I < W and J < W:
                ri, rj = rbin[I], rbin[J]
                kn[I][J] = args.kn * (ri + rj) / 4.0
                cof[I][J] = tanmu
                rmean_ij = 0.5 * (ri + rj)
                reff = ri * rj / (ri + rj)
                rmu[I][J] = rfac * rmean_ij / reff
                meff = mass(ri) * mass(rj) / (mass(ri) + mass(rj))
            elif I == W and J == W:
                kn[I][J] = args.kn * rmean / 2.0
                meff = mass(rmean)
            else:
                rp = rbin[I] if I < W else rbin[J]
                kn[I][J] = args.kn * rp / 2.0
                meff = mass(rp)
            kt[I][J] = args.alpha * kn[I][J]
            # hooke/stiffness with absolute_damping off: F_damp = meff * gamman * vn
            gam[I][J] = 2.0 * args.zeta * math.sqrt(kn[I][J] / meff)

    # 'hooke' mapping: solve Y* for a same-size pair (R* = r/2, m* = m/2), target kn*r/2
    def hooke_kn(Ystar, Rs, ms):
        return 16.0 / 15.0 * math.sqrt(Rs) * Ystar * (
            15.0 * ms * args.charvel ** 2 / (16.0 * math.sqrt(Rs) * Ystar)) ** 0.2
    def solve_ystar(target, Rs, ms):
        # kn = c * Y*^0.8  ->  Y* = (target / c)^1.25
        c = hooke_kn(1.0, Rs, ms)
        return (target / c) ** 1.25
    nu2 = 1.0 - args.poisson ** 2
    ys_pp = solve_ystar(args.kn * rmean / 2.0, rmean / 2.0, mass(rmean) / 2.0)
    Y = 2.0 * nu2 * ys_pp
    ys_pw = solve_ystar(args.kn * rmean / 2.0, rmean, mass(rmean))
    Yw = nu2 / (1.0 / ys_pw - nu2 / Y)
    e_rest = math.exp(-math.pi * args.zeta / math.sqrt(1.0 - args.zeta ** 2))

    kn_avg = args.kn * rmean / 2.0

    def write_plane_stl(path, y):
        x0, x1, z0, z1 = xlo - pad / 2, xhi + pad / 2, zlo - pad / 2, zhi + pad / 2
        with open(path, 'w') as fh:
            fh.write('solid plane\n')
            for tri in (((x0, y, z0), (x1, y, z0), (x1, y, z1)),
                        ((x0, y, z0), (x1, y, z1), (x0, y, z1))):
                fh.write(' facet normal 0 1 0\n  outer loop\n')
                for v in tri:
                    fh.write('   vertex %.10g %.10g %.10g\n' % v)
                fh.write('  endloop\n endfacet\n')
            fh.write('endsolid plane\n')
    write_plane_stl(args.out + '.ybot.stl', ylo)
    write_plane_stl(args.out + '.ytop.stl', yhi)
    with open(args.out + '.mat.in', 'w') as fh:
        fh.write('# generated by packing_to_liggghts.py from %s\n' % args.packing)
        fh.write('# %d spheres, mean r = %.6g m, r_max = %.6g m; type %d = walls\n'
                 % (n, rmean, rmax, T))
        fh.write('# radius bins (type: mean r): %s\n'
                 % ', '.join('%d: %.4f' % (t + 1, rbin[t]) for t in range(nt)))
        fh.write('# kn(avg) = kn_paper * rmean / 2 = %.6g N/m\n' % kn_avg)
        fh.write('# epsd3: rollingStiffness S = %.6g, rmu = %.6g * r / reff (match %s)\n'
                 % (S, rfac, args.epsd3_match))
        fh.write('variable ntypes equal %d\n' % T)
        fh.write('variable walltype equal %d\n' % T)
        fh.write('variable nspheres equal %d\n' % n)
        for name, v in zip(('wxlo', 'wxhi', 'wylo', 'wyhi', 'wzlo', 'wzhi'), box):
            fh.write('variable %s equal %.10g\n' % (name, v))
        fh.write('variable stlbot string %s.ybot.stl\n' % args.out)
        fh.write('variable stltop string %s.ytop.stl\n' % args.out)
        fh.write(matrix_line('m_kn', 'kn', kn))
        fh.write(matrix_line('m_kt', 'kt', kt))
        fh.write(matrix_line('m_gn', 'gamman', gam))
        fh.write(matrix_line('m_gt', 'gammat', [[0.0] * T for _ in range(T)]))
        fh.write(matrix_line('m_cof', 'coefficientFriction', cof))
        fh.write(matrix_line('m_crf', 'coefficientRollingFriction', rmu))
        fh.write(matrix_line('m_crv', 'coefficientRollingViscousDamping', crv))
        fh.write('fix m_krs all property/global rollingStiffness scalar %.10g\n' % S)
        fh.write('# model hooke: Y = %.6g Pa (spheres), %.6g Pa (walls), nu = %g, V = %g m/s, '
                 'e = %.6g\n' % (Y, Yw, args.poisson, args.charvel, e_rest))
        fh.write('fix m_Y all property/global youngsModulus peratomtype %s\n'
                 % ' '.join(['%.10g' % Y] * nt + ['%.10g' % Yw]))
        fh.write('fix m_nu all property/global poissonsRatio peratomtype %s\n'
                 % ' '.join(['%g' % args.poisson] * T))
        fh.write(matrix_line('m_e', 'coefficientRestitution', [[e_rest] * T for _ in range(T)]))
        fh.write('fix m_v all property/global characteristicVelocity scalar %g\n' % args.charvel)
    print('wrote %s.data, %s.mat.in, *.stl: %d spheres, %d types (+wall), kn_avg=%.4g N/m, '
          'rollingStiffness=%.4g' % (args.out, args.out, n, nt, kn_avg, S))


if __name__ == '__main__':
    main()
