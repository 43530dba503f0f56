#!/usr/bin/python3
"""YADE's side of the side-by-side: the rough-platen triaxial of YADE's
examples/FEMxDEM/triaxialRough.py reduced to the problem of issue 12, driven
through the repaired msFEM3D.MultiScale (repair_yade_femxdem.py): box
0.05 x 0.05 x 0.1 m, 2 x 2 x 2 second-order bricks with 8 Gauss points each
(64 RVEs, all loading 0.yade.gz from the work folder), lateral traction
100 kPa, bottom fixed, top pushed down 1e-4 m per step (0.1 % axial strain),
2 steps, Newton tolerance 1e-2 on |du| / |u|, 1e-5 strain per DEM step
(simDEM.shear3D), 2 worker processes.
Run in the work folder with PYTHONPATH=/usr/lib/python3-escript:<work>.
Prints one line 'yade_result <key>=<value> ...' for run_side_by_side.sh."""
import os
import sys
import time

from esys.escript import Vector, Solution, whereZero, FunctionOnBoundary
from esys.escript import integrate, interpolate, matrix_mult
from esys.escript.pdetools import Projector
from esys.finley import Brick
from msFEM3D import MultiScale

STEPS = int(os.environ.get("SBS_STEPS", "2"))
PROCESSES = int(os.environ.get("SBS_PROCESSES", "2"))
lx, ly, lz, n = 0.05, 0.05, 0.1, 2
dz, confining = -1e-4, 1e5

t0 = time.time()
domain = Brick(l0=lx, l1=ly, l2=lz, n0=n, n1=n, n2=n, order=2,
               integrationOrder=2)
gauss_points = 8 * n ** 3
problem = MultiScale(domain=domain, ng=gauss_points, useMPI=False,
                     np=PROCESSES, rtol=1e-2)
t_init = time.time() - t0

x = domain.getX()
bx = FunctionOnBoundary(domain).getX()
top = whereZero(bx[2] - lz)
fixed = whereZero(x[2]) * [1, 1, 1] + whereZero(x[2] - lz) * [1, 1, 1]
moved = whereZero(x[2]) * [0, 0, 0] + whereZero(x[2] - lz) * [0, 0, dz]
lateral = (whereZero(bx[0]) * [confining, 0, 0] -
           whereZero(bx[0] - lx) * [confining, 0, 0] +
           whereZero(bx[1]) * [0, confining, 0] -
           whereZero(bx[1] - ly) * [0, confining, 0])

forces = []
t1 = time.time()
for step in range(STEPS):
    problem.initialize(f=lateral, specified_u_mask=fixed,
                       specified_u_val=moved)
    problem.solve(iter_max=100)
    sig = Projector(problem.getDomain())(problem.getCurrentStress())
    traction = matrix_mult(interpolate(sig, FunctionOnBoundary(domain)),
                           problem.getDomain().getNormal())
    forces.append(integrate(traction * top,
                            where=FunctionOnBoundary(domain))[2])
    print("YADE step %d: F_z(top) = %.6g N, %.1f s" %
          (step + 1, forces[-1], time.time() - t1), flush=True)
t_solve = time.time() - t1
problem.exitSimulation()

iterations = [int(l.split()[0]) for l in open("newton.log")]
dem_steps = particle_steps = evaluations = 0
for f in os.listdir("."):
    if f.startswith("dem_steps_"):
        for l in open(f):
            ns, bodies = map(int, l.split())
            dem_steps += ns
            particle_steps += ns * bodies
            evaluations += 1
print("yade_result wall_init=%.3f wall_steps=%.3f newton=%d solves=%d "
      "evaluations=%d dem_steps=%d particle_steps=%d force=%s" %
      (t_init, t_solve, sum(iterations), len(iterations), evaluations,
       dem_steps, particle_steps, ",".join("%.6g" % f for f in forces)))
