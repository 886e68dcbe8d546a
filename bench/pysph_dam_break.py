#!/usr/bin/python3
"""Drives PySPH's own example pysph.examples.dam_break_2d (scheme wcsph) at a chosen dx.

The example takes the particle mass m = dx^2 rho0 and the initial smoothing length h = hdx dx
from its module-level dx = 0.03 whatever `--dx` says (and with update_h its Ferrari update
recomputes h from m), so this sets the module's dx, h and m from --dx before the application
builds its particles. Everything else is the example as shipped: WCSPH with Tait EOS (gamma 7,
c0 = 10 sqrt(2 g H) = 62.6 m/s), Monaghan artificial viscosity alpha = 0.1, XSPH, Hughes-Graham
wall correction, WendlandQuintic kernel, h = 1.3 dx, PEC integrator (one acceleration
evaluation per step), adaptive dt (CFL 0.3, 50 damped start-up steps), 4 wall layers.

Prints one JSON line: fluid/wall particle counts, steps, simulated time, wall seconds of the
integration alone (PySPH's solver.solve; setup and the Cython compile, cached in ~/.pysph after
the first run, are excluded and reported separately), threads.

Usage: /usr/bin/python3 bench/pysph_dam_break.py --dx 0.01 --tf 0.35 --threads 2 [--out DIR]
Run with the interpreter that has the Debian package python3-pysph (/usr/bin/python3).
"""
import argparse
import json
import os
import sys
import tempfile
import time


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--dx", type=float, default=0.01, help="particle spacing (m)")
    ap.add_argument("--tf", type=float, default=0.35, help="simulated time (s)")
    ap.add_argument("--threads", type=int, default=1, help="OpenMP threads")
    ap.add_argument("--out", default=None, help="PySPH output folder (default: a temporary one)")
    ap.add_argument("--serial", action="store_true", help="PySPH's serial build instead of OpenMP")
    args = ap.parse_args()

    # OpenMP reads this when the compiled extension first starts its threads.
    os.environ["OMP_NUM_THREADS"] = str(args.threads)

    from pysph.examples import dam_break_2d as ex

    ex.dx = args.dx
    ex.h = ex.hdx * args.dx
    ex.m = args.dx ** 2 * ex.ro

    out = args.out or tempfile.mkdtemp(prefix="pysph_db_")
    argv = ["--scheme", "wcsph", "--dx", repr(args.dx), "--tf", repr(args.tf),
            "--no-openmp" if args.serial else "--openmp", "--disable-output", "-q", "-d", out]
    app = ex.DamBreak2D(fname="dam_break_2d")
    t0 = time.time()
    app.setup(argv)
    setup_s = time.time() - t0
    fluid = next(pa for pa in app.particles if pa.name == "fluid")
    wall = next(pa for pa in app.particles if pa.name == "boundary")
    # Sanity: the example's particles carry this run's dx, not the module default.
    assert abs(fluid.m[0] - args.dx ** 2 * ex.ro) < 1e-9 * fluid.m[0]
    assert abs(fluid.h[0] - ex.hdx * args.dx) < 1e-12

    t0 = time.time()
    app.solve()
    wall_s = time.time() - t0
    solver = app.solver
    rho = fluid.rho
    ok = bool((rho == rho).all() and abs(solver.t - args.tf) < 1e-9 + 1e-6 * args.tf)
    n_fluid, n_wall = fluid.get_number_of_particles(), wall.get_number_of_particles()
    print(json.dumps({
        "code": "pysph", "threads": args.threads, "openmp": not args.serial, "dx": args.dx, "h_over_dx": ex.hdx,
        "c0": ex.co, "n_fluid": n_fluid, "n_wall": n_wall, "steps": int(solver.count),
        "t_simulated": float(solver.t), "wall_seconds": wall_s, "setup_seconds": setup_s,
        "particle_steps_per_second": (n_fluid + n_wall) * solver.count / wall_s,
        "fluid_x_max": float(fluid.x.max()), "completed": ok, "out": out}))
    sys.stdout.flush()


if __name__ == "__main__":
    main()
