# Run with: yade -n -x yade_rve_from_sample.py <sample.h5> <out.yade.gz>
# Builds YADE's RVE of the side-by-side from femxdem's prepared sample (same
# cell, positions and radii), with YADE's linear Cundall-Strack law set to
# femxdem's stiffnesses for equal spheres (k_n = pi R E*/2 -> Young = pi E*/2,
# k_s = k_n / 1.5 -> poisson = 1 / 1.5, friction 0.5, local damping 0.7),
# re-equilibrates it at 100 kPa with PeriTriaxController (YADE's law differs
# a little from femxdem's) and saves the scene for simDEM.initLoad().
import math
import sys

import h5py

sample, out = sys.argv[1], sys.argv[2]
E_star, kappa, mu, rho = 800e6, 1.5, 0.5, 2710.
with h5py.File(sample, "r") as h:
    hcell = h["cell/h"][()]
    pos = h["particles/position"][()]
    rad = h["particles/radius"][()]

O.periodic = True
O.cell.hSize = Matrix3(*[float(hcell[i, j]) for i in range(3) for j in range(3)])
mat = O.materials.append(FrictMat(young=math.pi * E_star / 2, poisson=1. / kappa,
                                  frictionAngle=math.atan(mu), density=rho))
for x, r in zip(pos, rad):
    O.bodies.append(sphere(Vector3(*map(float, x)), float(r), material=mat))
O.dt = 0.5 * PWaveTimeStep()


def done():
    O.engines = O.engines[:3] + O.engines[4:]
    O.cell.trsf = Matrix3.Identity
    O.cell.velGrad = Matrix3.Zero
    for b in O.bodies:
        b.state.vel = Vector3.Zero
        b.state.angVel = Vector3.Zero
        b.state.refPos = b.state.pos
        b.state.refOri = b.state.ori
    s = getStress()
    print("YADE RVE: %d spheres, %d steps to equilibrium, p = %.4g Pa, dt = %.4g s"
          % (len(O.bodies), O.iter, -s.trace() / 3, O.dt))
    O.save(out)
    O.pause()


O.engines = [
    ForceResetter(),
    InsertionSortCollider([Bo1_Sphere_Aabb()]),
    InteractionLoop([Ig2_Sphere_Sphere_ScGeom()], [Ip2_FrictMat_FrictMat_FrictPhys()],
                    [Law2_ScGeom_FrictPhys_CundallStrack()]),
    PeriTriaxController(dynCell=True, goal=(-1e5, -1e5, -1e5), stressMask=7,
                        relStressTol=1e-3, maxUnbalanced=1e-3,
                        maxStrainRate=(50., 50., 50.), doneHook="done()",
                        label="iso"),
    NewtonIntegrator(damping=0.7),
]
O.run(2000000, True)
if not O.bodies or O.iter >= 2000000:
    sys.exit("YADE RVE: no equilibrium at 100 kPa in 2e6 steps")
