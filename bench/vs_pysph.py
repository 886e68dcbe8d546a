#!/usr/bin/python3
"""keel against PySPH on PySPH's 2D dam break, same geometry, particle spacing and threads.

Runs keel on bench/pysph_dam_break.toml and PySPH's own example pysph.examples.dam_break_2d
(scheme wcsph, through bench/pysph_dam_break.py) to the same simulated time, on each thread
count, `--repeats` times (keel and PySPH back to back, alternating which goes first), and
prints the medians: particle-steps per second (all particles, fluid + wall, as each code counts
them) and the wall time to simulate --tf seconds (time to solution: the fair figure, since the
two take different steps and keel's default symplectic scheme makes two rate evaluations per
step, PySPH's PEC one), with the ratios keel/PySPH. keel runs with each of --integrators
(default: symplectic, and verlet, which makes one evaluation per step like PySPH's PEC). PySPH's Cython compile (cached in ~/.pysph) and both codes' set-up are
outside the timings; a short PySPH warm-up run comes first.

    /usr/bin/python3 bench/vs_pysph.py                          # dx = 1/70 m, 1 and 2 threads, 3 repeats
    /usr/bin/python3 bench/vs_pysph.py --dx 0.0125 --repeats 5 --threads 2

Needs python3-pysph (bash scripts/install_deps.sh --bench) and a Release build of keel.
Raw runs go to OUT/results.json (default out/vs_pysph/).
"""
import argparse
import json
import os
import resource
import shutil
import statistics
import subprocess
import sys
import time

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
SCENE = os.path.join(ROOT, "bench", "pysph_dam_break.toml")
DRIVER = os.path.join(ROOT, "bench", "pysph_dam_break.py")
PYTHON = "/usr/bin/python3"


def keel_geometry(dx):
    """--set overrides putting keel's particles where PySPH's example puts them at this dx."""
    h = 0.5 * dx
    return [
        "particles.dx=%r" % dx,
        "walls.0.min=[%r, %r]" % (h, h), "walls.0.max=[%r, 4.0]" % (4.0 - h),
        "fluid_regions.0.min=[%r, %r]" % (h, h),
        "fluid_regions.0.max=[%r, %r]" % (1.0 + 3 * h, 2.0 + 3 * h),
    ]


def run_keel(keel, dx, tf, threads, out, integrator):
    shutil.rmtree(out, ignore_errors=True)
    cmd = [keel, "run", SCENE, "--out", out, "--threads", str(threads), "--no-progress",
           "--set", "case.t_end=%r" % tf, "--set", 'time.integrator="%s"' % integrator]
    for s in keel_geometry(dx):
        cmd += ["--set", s]
    subprocess.run(cmd, check=True, stdout=subprocess.DEVNULL)
    with open(os.path.join(out, "run.json")) as f:
        r = json.load(f)
    if r["status"] != "completed":
        raise RuntimeError("keel: %s: %s" % (r["status"], r["message"]))
    snaps = sorted(os.listdir(os.path.join(out, "snapshots")))
    x_max = float("nan")
    try:
        import h5py
        with h5py.File(os.path.join(out, "snapshots", snaps[-1]), "r") as h:
            x, kind = h["x"][:], h["kind"][:]
            x_max = float(x[kind == 0].max())
    except ImportError:
        pass
    p = r["particles"]
    return {"code": keel_code(integrator), "threads": threads, "n_fluid": p["fluid"], "n_wall": p["wall"],
            "steps": r["steps"], "t_simulated": r["t_simulated"], "wall_seconds": r["wall_seconds"],
            "passes": 1 if integrator == "verlet" else 2, "fluid_x_max": x_max}


def keel_code(integrator):
    return "keel" if integrator == "symplectic" else "keel-" + integrator


def run_pysph(dx, tf, threads, out):
    shutil.rmtree(out, ignore_errors=True)
    cmd = [PYTHON, DRIVER, "--dx", repr(dx), "--tf", repr(tf), "--threads", str(threads), "--out", out]
    res = subprocess.run(cmd, check=True, stdout=subprocess.PIPE, text=True)
    r = json.loads(res.stdout.strip().splitlines()[-1])
    if not r["completed"]:
        raise RuntimeError("PySPH did not complete: %s" % r)
    r["passes"] = 1
    return r


def cpu_jiffies():
    """(busy, total) jiffies of all cores from /proc/stat."""
    with open("/proc/stat") as f:
        v = [int(x) for x in f.readline().split()[1:]]
    idle = v[3] + v[4]
    return sum(v) - idle, sum(v)


def children_cpu():
    r = resource.getrusage(resource.RUSAGE_CHILDREN)
    return r.ru_utime + r.ru_stime


def others_share(before, after, cpu0, cpu1):
    """Share of the cores that other processes used between two cpu_jiffies() samples."""
    busy, total = after[0] - before[0], after[1] - before[1]
    hz = os.sysconf("SC_CLK_TCK")
    return max(0.0, (busy - (cpu1 - cpu0) * hz) / total) if total > 0 else 0.0


def wait_idle(max_seconds, say):
    """Wait (at most max_seconds) until other processes use under 10% of the cores for 5 s."""
    deadline = time.time() + max_seconds
    while True:
        a = cpu_jiffies()
        time.sleep(5)
        share = others_share(a, cpu_jiffies(), 0, 0)
        if share < 0.1 or time.time() > deadline:
            if share >= 0.1:
                say("  (machine still busy: others use %.0f%% of the cores; running anyway)" % (100 * share))
            return


def rates(r):
    n = r["n_fluid"] + r["n_wall"]
    r["particle_steps_per_second"] = n * r["steps"] / r["wall_seconds"]
    return r


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--dx", type=float, default=1.0 / 70, help="particle spacing, m (default 1/70: 10 011 fluid)")
    ap.add_argument("--tf", type=float, default=0.35, help="simulated time, s (PySPH's example fails after ~1 s)")
    ap.add_argument("--threads", default="1,2", help="comma-separated thread counts")
    ap.add_argument("--repeats", type=int, default=3, help="runs per code and thread count (median)")
    ap.add_argument("--wait-idle", type=float, default=0, metavar="S",
                    help="before each run, wait up to S seconds for the other processes to leave the cores")
    ap.add_argument("--keel", default=os.path.join(ROOT, "build", "keel"))
    ap.add_argument("--integrators", default="symplectic,verlet",
                    help="keel's integrators to run, comma-separated (symplectic: 2 rate evaluations per step, verlet: 1)")
    ap.add_argument("--out", default=os.path.join(ROOT, "out", "vs_pysph"))
    args = ap.parse_args()
    threads = [int(t) for t in args.threads.split(",")]
    integrators = args.integrators.split(",")
    codes = [keel_code(i) for i in integrators] + ["pysph"]
    os.makedirs(args.out, exist_ok=True)
    say = lambda *a: print(*a, file=sys.stderr, flush=True)

    say("warm-up: PySPH compiles (or loads from ~/.pysph) its generated code")
    run_pysph(args.dx, 1e-3, threads[0], os.path.join(args.out, "pysph_warmup"))

    runs = []
    load0 = os.getloadavg()[0]
    start = time.time()
    for rep in range(args.repeats):
        for t in threads:
            order = integrators + ["pysph"]
            if rep % 2:
                order.reverse()
            for code in order:
                name = "pysph" if code == "pysph" else keel_code(code)
                out = os.path.join(args.out, "%s_t%d" % (name, t))
                if args.wait_idle > 0:
                    wait_idle(args.wait_idle, say)
                j0, c0 = cpu_jiffies(), children_cpu()
                r = (run_pysph(args.dx, args.tf, t, out) if code == "pysph"
                     else run_keel(args.keel, args.dx, args.tf, t, out, code))
                r = rates(r)
                r["repeat"] = rep
                r["others_share"] = others_share(j0, cpu_jiffies(), c0, children_cpu())
                runs.append(r)
                say("  %-12s %d thread(s), repeat %d: %5d steps, %7.2f s, %.3f M particle-steps/s;"
                    " others used %.0f%% of the cores" % (name, t, rep + 1, r["steps"], r["wall_seconds"],
                                                         r["particle_steps_per_second"] / 1e6,
                                                         100 * r["others_share"]))
    with open(os.path.join(args.out, "results.json"), "w") as f:
        json.dump({"dx": args.dx, "tf": args.tf, "runs": runs}, f, indent=1)

    def med(code, t, key):
        return statistics.median(r[key] for r in runs if r["code"] == code and r["threads"] == t)

    first = {c: next(r for r in runs if r["code"] == c) for c in codes}
    if any(first[c]["n_fluid"] != first["pysph"]["n_fluid"] for c in codes):
        say("warning: fluid particle counts differ")
    print("\nPySPH dam_break_2d geometry, dx = %.5g m, %g s simulated, median of %d run(s); %.0f s in all;"
          " 1-min load average %.2f before, %.2f after\n'others': share of the cores other processes used"
          " during the runs (min-max); they slow OpenMP runs most"
          % (args.dx, args.tf, args.repeats, time.time() - start, load0, os.getloadavg()[0]))
    print("%-12s %-7s %-7s %-7s %-6s %-6s %-8s %-8s %-11s %-11s %-8s %s" % ("code", "threads", "fluid", "total",
          "steps", "evals", "wall s", "best s", "Mp-steps/s", "Mp-evals/s", "front x", "others"))
    for t in threads:
        for c in codes:
            r = first[c]
            ps = med(c, t, "particle_steps_per_second")
            mine = [q for q in runs if q["code"] == c and q["threads"] == t]
            print("%-12s %-7d %-7d %-7d %-6d %-6d %-8.2f %-8.2f %-11.3f %-11.3f %-8.3f %.0f-%.0f%%" % (
                c, t, r["n_fluid"], r["n_fluid"] + r["n_wall"], med(c, t, "steps"), r["passes"],
                med(c, t, "wall_seconds"), min(q["wall_seconds"] for q in mine), ps / 1e6,
                ps * r["passes"] / 1e6, med(c, t, "fluid_x_max"),
                100 * min(q["others_share"] for q in mine), 100 * max(q["others_share"] for q in mine)))
    print("\nratios keel/PySPH (medians; in brackets, of the best runs):")
    print("%-12s %-7s %-18s %-18s %s" % ("code", "threads", "particle-steps/s", "time to solution", "keel speed-up"))
    for k in codes[:-1]:
        for t in threads:
            best = lambda c: min(q["wall_seconds"] for q in runs if q["code"] == c and q["threads"] == t)
            ps = med(k, t, "particle_steps_per_second") / med("pysph", t, "particle_steps_per_second")
            tt = med(k, t, "wall_seconds") / med("pysph", t, "wall_seconds")
            tb = best(k) / best("pysph")
            print("%-12s %-7d %-18s %-18s x%.2f (x%.2f)" % (k, t, "%.2f" % ps, "%.2f (%.2f)" % (tt, tb), 1 / tt, 1 / tb))
    if len(threads) > 1:
        t0, t1 = threads[0], threads[-1]
        print("\nthread scaling %d -> %d: %s" % (t0, t1, ", ".join(
              "%s x%.2f" % (c, med(c, t0, "wall_seconds") / med(c, t1, "wall_seconds")) for c in codes)))


if __name__ == "__main__":
    main()
