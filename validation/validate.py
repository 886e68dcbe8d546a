#!/usr/bin/env python3
"""Validation driver: runs each validation case through the keel CLI at a ladder of resolutions,
compares the results with validation/reference/ and with analytic solutions, and writes
validation/report/ (report.md, PNG plots, and the runs themselves under runs/).

    python3 validation/validate.py [--cases dam_break,hydrostatic] [--level default|fine]
                                   [--jobs 2] [--threads 1] [--keel build/keel] [--rerun]
                                   [--sweep [CASE:]KEY=V1,V2,...] [--report DIR]

A run is skipped when its folder already holds a completed run of the same scene file, overrides
and keel binary (their hash is in validate.json next to run.json), unless --rerun is given.
--sweep runs every rung of the ladder again with KEY set to each value (keel run --set KEY=V,
TOML syntax: strings quoted); with CASE: only for that case; several --sweep options combine.
The cases, their ladders, metrics and tolerances are the CASES table below. See
validation/README.md.
"""
import argparse
import concurrent.futures
import functools
import glob
import hashlib
import itertools
import json
import math
import os
import platform
import re
import shutil
import subprocess
import sys
import time
import tomllib
from dataclasses import dataclass, field
from typing import Callable

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(HERE)
sys.path[:0] = [HERE, os.path.join(ROOT, "scripts")]
import deps  # noqa: E402  (validation/deps.py)

# numpy, h5py, matplotlib and the modules that need them: bound by load_modules() once the
# arguments are parsed
np = h5py = matplotlib = plt = ct = fe = None


def load_modules():
    global np, h5py, matplotlib, plt, ct, fe
    np, matplotlib, h5py = deps.require("validate.py", "numpy", "matplotlib", "h5py")
    plt = matplotlib.pyplot
    import cylinder_tank as ct  # validation/, the dry theory and the wet ledger
    import front_errors as fe  # scripts/, the dam-break front errors and reference reader
    ct.load_modules()

G = 9.81
NAN = float("nan")


# ---------------------------------------------------------------- runs

@dataclass
class Level:
    """One rung of a resolution ladder."""
    label: str
    dx: float
    extra: list = field(default_factory=list)  # other overrides of the rung (e.g. time.dt)

    def overrides(self):
        return [f"particles.dx={self.dx:.10g}"] + self.extra


class Run:
    """One keel run: a case, a series (variant and sweep settings), a rung of the ladder."""

    def __init__(self, case, series, level, rung, overrides, directory):
        self.case, self.series, self.level, self.rung = case, series, level, rung
        self.overrides, self.dir = overrides, directory
        self.notes = []
        self._memo = {}

    @property
    def setting(self):
        return ", ".join(s for s in (self.series, self.level.label) if s)

    @functools.cached_property
    def info(self):
        path = os.path.join(self.dir, "run.json")
        if not os.path.exists(path):
            return {}
        with open(path) as f:
            return json.load(f)

    @property
    def ok(self):
        return self.info.get("status") == "completed"

    @property
    def cpu(self):
        """CPU seconds of the keel process (the cost measure: on a shared machine the wall time
        depends on the load; with one thread the CPU time is the wall time of an idle machine)."""
        return read_json(os.path.join(self.dir, "validate.json")).get("cpu_seconds", NAN)

    @property
    def status(self):
        if self.ok:
            return "completed"
        stamp = read_json(os.path.join(self.dir, "validate.json"))
        message = self.info.get("message") or stamp.get("message", "")
        return f"{self.info.get('status', 'not run')} (exit {stamp.get('exit_code', '?')}): {message}"

    @functools.cached_property
    def scene(self):
        """The resolved scene (overrides applied) that keel wrote to log.txt."""
        with open(os.path.join(self.dir, "log.txt")) as f:
            return tomllib.loads(f.read().split("# resolved scene\n", 1)[1])

    @property
    def rho0(self):
        return self.scene["fluid"].get("rho0", 1000.0)

    @functools.cached_property
    def table(self):
        return ct.read_csv(os.path.join(self.dir, "series.csv"))

    def body(self, name):
        return self.memo("body " + name, lambda: ct.read_csv(os.path.join(self.dir, "bodies", name + ".csv")))

    def final_snapshot(self):
        return self.snapshots()[-1]

    def snapshots(self, t_from=-math.inf):
        """The snapshots at t >= t_from, in time order: x, z, vx, vz, p, kind and t (a run whose end
        falls on a snapshot time writes that state twice: it is taken once)."""
        out = []
        for path in sorted(glob.glob(os.path.join(self.dir, "snapshots", "snap_*.h5"))):
            with h5py.File(path) as f:
                t = float(f.attrs["time"])
                if t >= t_from and not (out and out[-1]["t"] == t):
                    out.append({"t": t, **{k: f[k][:] for k in ("x", "z", "vx", "vz", "p", "kind")}})
        return out

    def memo(self, key, compute):
        if key not in self._memo:
            self._memo[key] = compute()
        return self._memo[key]


def read_json(path):
    if not os.path.exists(path):
        return {}
    with open(path) as f:
        return json.load(f)


def keel_identity(keel):
    """keel --version and the binary's sha256: a rebuilt solver makes every result stale."""
    version = subprocess.run([keel, "--version"], capture_output=True, text=True, check=True).stdout.strip()
    with open(keel, "rb") as f:
        return {"version": version, "sha256": hashlib.sha256(f.read()).hexdigest()}


def run_hash(run, identity):
    with open(case_path(run.case)) as f:
        text = f.read()
    return hashlib.sha256(json.dumps([text, run.overrides, identity]).encode()).hexdigest()


def is_current(run, digest):
    return read_json(os.path.join(run.dir, "validate.json")).get("hash") == digest and run.ok


def execute(run, keel, threads, digest, identity):
    """Runs keel for `run` in a fresh folder; writes validate.json (hash, overrides, exit code)."""
    shutil.rmtree(run.dir, ignore_errors=True)
    os.makedirs(run.dir)
    cmd = [keel, "run", case_path(run.case), "--out", run.dir, "--overwrite", "--threads", str(threads), "--no-progress"]
    for s in run.overrides:
        cmd += ["--set", s]
    with open(os.path.join(run.dir, "keel.log"), "w") as log:
        proc = subprocess.Popen(cmd, stdout=log, stderr=subprocess.STDOUT, cwd=ROOT)
        _, status, usage = os.wait4(proc.pid, 0)  # this child's own CPU time, whatever else runs
        proc.returncode = code = os.waitstatus_to_exitcode(status)
    with open(os.path.join(run.dir, "keel.log")) as log:
        last = (log.read().strip().splitlines() or [""])[-1]
    stamp = {"hash": digest, "case": run.case, "overrides": run.overrides, "keel": identity,
             "exit_code": code, "message": last, "cpu_seconds": usage.ru_utime + usage.ru_stime, "command": cmd}
    with open(os.path.join(run.dir, "validate.json"), "w") as f:
        json.dump(stamp, f, indent=1)
    run.__dict__.pop("info", None)
    return code


def previous_cpu(run):
    """CPU seconds of the run last made in this folder (0 if none): a hint of what it costs."""
    return read_json(os.path.join(run.dir, "validate.json")).get("cpu_seconds", 0.0)


def case_path(name):
    """The scene file of case `name`: cases/<its scene, or its name>.toml."""
    return os.path.join(ROOT, "cases", (CASES[name].scene or name) + ".toml")


# ---------------------------------------------------------------- metrics

@dataclass
class Metric:
    """One number a run is judged by. kind "abs": passes if |value| <= tol; "max": value <= tol;
    "min": value >= tol."""
    name: str
    value: Callable
    tol: float
    kind: str = "abs"
    fmt: str = "{:+.1%}"
    source: str = "chosen here"  # where the tolerance comes from
    converges: bool = True  # False: a count, no convergence order

    def passes(self, v):
        if not math.isfinite(v):
            return False
        return {"abs": abs(v) <= self.tol, "max": v <= self.tol, "min": v >= self.tol}[self.kind]

    def score(self, v):
        """Error over tolerance: <= 1 passes."""
        if not math.isfinite(v):
            return math.inf
        if self.kind == "abs":
            return abs(v) / self.tol if self.tol > 0 else (0.0 if v == 0 else math.inf)
        if self.kind == "max":
            return max(v, 0.0) / self.tol
        return self.tol / v if v > 0 else math.inf

    def show(self, v):
        return self.fmt.format(v) if math.isfinite(v) else "n/a"

    def tolerance(self):
        t = self.fmt.replace("+", "").format(self.tol)
        return {"abs": f"|x| ≤ {t}", "max": f"x ≤ {t}", "min": f"x ≥ {t}"}[self.kind]


def rms(e):
    return float(np.sqrt(np.mean(np.square(e))))


def signed_max(e):
    return float(e[np.argmax(np.abs(e))])


def smoothed(t, y, width):
    """Centred moving average of y(t) over a window of `width` (t increasing)."""
    c = np.concatenate([[0.0], np.cumsum(y)])
    lo, hi = np.searchsorted(t, t - width / 2), np.searchsorted(t, t + width / 2, side="right")
    return (c[hi] - c[lo]) / (hi - lo)


# ---- dam break (Martin & Moyce; Koshizuka & Oka): front Z = x/a against T = t sqrt(2g/a)

MM = "martin_moyce_1952_front_n2_2_a2p25in_table2.csv"
KO_EXP = "koshizuka_oka_1996_front_exp_pysph.csv"
KO_MPS = "koshizuka_oka_1996_front_mps_numerical_pysph.csv"


def front_error(ref_file, t_max, combine):
    """The relative front errors at the reference points with T <= t_max (front_errors.errors, as
    the physics test), combined by `combine` (rms or signed_max)."""
    return lambda run: combine(fe.errors(*fe.front_curve(run.dir), fe.reference(ref_file), t_max=t_max))


def draw_front_references(ax, runs):
    for name, style, label in [(MM, "ko", "Martin & Moyce Table 2"), (KO_EXP, "ks", "Koshizuka & Oka exp."),
                               (KO_MPS, "k--", "Koshizuka & Oka MPS")]:
        r = fe.reference(name)
        ax.plot(r[:, 0], r[:, 1], style, mfc="none", ms=4, lw=1, label=label)
    ax.set_xlim(0, 3.2)


# ---- Zhou / Buchner dam break on a wall: p/(rho g H) at P1, P2 against t sqrt(g/H)

H_ZHOU = 0.6
BUCHNER = {"P1": "buchner_2002_dambreak_p1_trixi.csv", "P2": "buchner_2002_dambreak_p2_trixi.csv"}
PEAK_WINDOW = {"P1": (2.0, 4.0), "P2": (4.0, 6.5)}  # the first impact at P1; the one rise at P2
SMOOTH = 0.1  # t sqrt(g/H), ~25 ms: the moving average the peaks are read from


def pressure_nd(run, probe):
    s = run.table
    return s["t"] * math.sqrt(G / H_ZHOU), s[probe] / (run.rho0 * G * H_ZHOU)


def rise_time(T, p):
    """First time p/(rho g H) reaches 0.1 (the physics test's definition)."""
    hit = np.nonzero(p >= 0.1)[0]
    return T[hit[0]] if len(hit) else NAN


def peak(T, p, window):
    m = (T >= window[0]) & (T <= window[1])
    return p[m].max() if m.any() else NAN


def impulse(T, p, window):
    m = (T >= window[0]) & (T <= window[1])
    return np.trapz(p[m], T[m])


def zhou_error(probe, what):
    """Relative error of the rise time, the peak (of the moving average) or the impulse (integral
    of p over the reference's time span) at a sensor, against the Buchner file."""
    def value(run):
        ref = fe.reference(BUCHNER[probe])
        ref = ref[np.argsort(ref[:, 0], kind="stable")]  # a few digitised rows are out of order
        span = (ref[0, 0], ref[-1, 0])
        measure = {"rise": rise_time,
                   "peak": lambda T, p: peak(T, p, PEAK_WINDOW[probe]),
                   "impulse": lambda T, p: impulse(T, p, span)}[what]
        expected = measure(ref[:, 0], ref[:, 1])
        T, p = pressure_nd(run, probe)
        return measure(T, smoothed(T, p, SMOOTH) if what == "peak" else p) / expected - 1
    return value


def zhou_curve(probe):
    def curve(run):
        T, p = pressure_nd(run, probe)
        return T, smoothed(T, p, SMOOTH)
    return curve


def draw_buchner(probe):
    def draw(ax, runs):
        r = fe.reference(BUCHNER[probe])
        ax.plot(r[:, 0], r[:, 1], "k.", ms=4, label="Buchner (2002), exp.")
        for w in PEAK_WINDOW[probe]:
            ax.axvline(w, color="0.7", lw=0.8, ls=":")
    return draw


# ---- hydrostatic tank

H_TANK = 0.5


def bottom_pressure_error(run):
    """p_bottom (MLS at the floor) / (rho0 g H) - 1 at the end, as the physics test."""
    return run.table["p_bottom"][-1] / (run.rho0 * G * H_TANK) - 1


def max_fluid_speed(run):
    """Largest fluid speed in the last snapshot over sqrt(g H)."""
    s = run.final_snapshot()
    return np.hypot(s["vx"], s["vz"])[s["kind"] == 0].max() / math.sqrt(G * H_TANK)


def draw_hydrostatic(ax, runs):
    ax.axhspan(0.98, 1.02, color="0.9", label="±2%")
    ax.axhline(1.0, color="k", lw=0.8)


# ---- floating bodies: draft = level probe - body bottom (centre - 0.1 m), Archimedes 0.1 m

DRAFT, BOTTOM, DRAFT_WINDOW = 0.1, 0.1, (0.5, 1.5)


def draft_curve(body):
    def curve(run):
        s, b = run.table, run.body(body)
        return s["t"], s["level"] - (np.interp(s["t"], b["t"], b["z"]) - BOTTOM)
    return curve


def draft_error(body):
    def value(run):
        t, d = draft_curve(body)(run)
        m = (t >= DRAFT_WINDOW[0]) & (t <= DRAFT_WINDOW[1])
        return d[m].mean() / DRAFT - 1
    return value


def drift(body):
    """Largest horizontal drift of the body, in dx."""
    def value(run):
        b = run.body(body)
        return np.abs(b["x"] - b["x"][0]).max() / run.scene["particles"]["dx"]
    return value


def draw_archimedes(ax, runs):
    ax.axhspan(0.97 * DRAFT, 1.03 * DRAFT, color="0.9", label="Archimedes ±3%")
    ax.axhline(DRAFT, color="k", lw=0.8)
    ax.axvspan(*DRAFT_WINDOW, color="y", alpha=0.1, label="averaging window")


# ---- wedge at an imposed 6.15 m/s: force against von Karman and Wagner

V_WEDGE, BETA, B_WEDGE = 6.15, math.radians(30), 0.5
T_CHINE = B_WEDGE * math.tan(BETA) / (math.pi * V_WEDGE)  # Wagner's chine-wetting time


def von_karman_rate(rho0):
    """dF/dt of von Karman's force, N/m/s; Wagner's is pi^2/4 times this."""
    return rho0 * math.pi * V_WEDGE ** 3 / math.tan(BETA) ** 2


def wedge_windows(run):
    """The force averaged over successive 1 ms windows from 0.3 to 0.7 of the chine-wetting time
    (the physics test's loop, on the per-step rows): window middles (s) and mean forces (N/m)."""
    b, dt = run.body("wedge"), run.table["dt"]
    mids, forces, impulse_, start = [], [], 0.0, 0.3 * T_CHINE
    for t, f, h in zip(b["t"], b["fz"], dt):
        if t - h >= 0.7 * T_CHINE:
            break
        if t < 0.3 * T_CHINE:
            continue
        impulse_ += f * h
        if t - start < 1e-3:
            continue
        mids.append(0.5 * (t + start))
        forces.append(impulse_ / (t - start))
        impulse_, start = 0.0, t
    return np.array(mids), np.array(forces)


def wedge_ratio(theory_factor, combine):
    """combine ("min" or "max", numpy's) over the windows of F / (theory_factor * von Karman)."""
    def value(run):
        t, f = run.memo("windows", lambda: wedge_windows(run))
        return getattr(np, combine)(f / (theory_factor * von_karman_rate(run.rho0) * t)) if len(t) >= 3 else NAN
    return value


def wedge_force_curve(run):
    b = run.body("wedge")
    return b["t"] * 1e3, smoothed(b["t"], b["fz"], 2e-4) / 1e3


def draw_wedge_theory(ax, runs):
    t = np.linspace(0, T_CHINE, 50)
    vk = von_karman_rate(runs[0].rho0 if runs and runs[0].ok else 1000.0) * t / 1e3
    ax.plot(t * 1e3, vk, "k--", label="von Kármán")
    ax.plot(t * 1e3, vk * math.pi ** 2 / 4, "k-", label="Wagner")
    ax.axvspan(0.3 * T_CHINE * 1e3, 0.7 * T_CHINE * 1e3, color="y", alpha=0.1, label="0.3–0.7 t_chine")


# ---- free-falling wedge (Yettou 2006): downward velocity

YETTOU = "yettou_2006_wedge_drop_velocity_exp.csv"


def wedge_velocity_curve(run):
    b = run.body("wedge")
    return b["t"] * 1e3, -b["vz"]


def velocity_error_at(ms):
    def value(run):
        ref = fe.reference(YETTOU)
        t, v = wedge_velocity_curve(run)
        expected = np.interp(ms, ref[:, 0], ref[:, 1])
        return np.interp(ms, t, v) / expected - 1
    return value


def draw_yettou(ax, runs):
    r = fe.reference(YETTOU)
    ax.plot(r[:, 0], r[:, 1], "ko", mfc="none", ms=4, label="Yettou et al. (2006), exp.")
    ax.axvline(20, color="0.7", lw=0.8, ls=":")


# ---- cylinder in a circular tank (validation/cylinder_tank.py has the theory and the ledger)

def contact_gap(run):
    """The theory's path radius is R - a - gap: the paper's law stops a body at the border of its
    contact zone (default dx), Bullet's at the wall."""
    contact = run.scene.get("contact", {})
    return contact.get("zone", run.scene["particles"]["dx"]) if contact.get("model") == "paper" else 0.0


def dry(run):
    return run.memo("dry", lambda: ct.dry_comparison(run.dir, contact_gap(run)))


def dry_impact_time_error(run):
    """Largest relative error of the impact times, one for one with the theory's."""
    d = dry(run)
    pairs = list(zip(d["impacts"], d["theory_impacts"]))
    return max(abs(t - th) / th for t, th in pairs) if pairs else NAN


def dry_impact_count(run):
    d = dry(run)
    return len(d["impacts"]) - len(d["theory_impacts"])


def dry_velocity(component):
    return lambda run: (dry(run)["body"]["t"], dry(run)["body"][component])


def draw_dry_theory(column):
    def draw(ax, runs):
        ok = [r for r in runs if r.ok]
        if ok:
            th = dry(ok[-1])["theory"]
            ax.plot(th[:, 0], th[:, column], "k--", lw=0.8, label="theory (finest run's gap)")
    return draw


def wet(run):
    return run.memo("wet", lambda: ct.wet_ledger(run.dir))


def wet_unaccounted(run):
    """Energy the ledger does not account for at the end (viscous dissipation), over what the
    body gave up."""
    w = wet(run)
    return w["unaccounted"] / w["body_loss"]


def wet_created(run):
    """Largest rise of the total above its start, over what the body gave up (must be ~0)."""
    w = wet(run)
    return (w["total"] - w["total"][0]).max() / w["body_loss"]


def wet_curve(key):
    def curve(run):
        w = wet(run)
        return w["t"], w[key] - w[key][0]
    return curve


def draw_zero(ax, runs):
    ax.axhline(0, color="k", lw=0.8)


# ---- Poiseuille and Couette start-up (Morris et al. 1997): the series of tests/analytic_flows.hpp

NU_PLATES, L_PLATES, F_POISEUILLE, U_COUETTE = 1e-6, 1e-3, 1e-4, 1.25e-5
U_MAX_POISEUILLE = F_POISEUILLE * L_PLATES ** 2 / (8 * NU_PLATES)


def poiseuille_u(z, t, F=F_POISEUILLE, nu=NU_PLATES, L=L_PLATES, terms=200):
    """Plane Poiseuille start-up from rest (Morris, Fox & Zhu 1997, Eq. 21): the steady parabola
    minus the decaying odd sine modes (tests/analytic_flows.hpp, poiseuille_u)."""
    n = 2.0 * np.arange(terms) + 1.0
    z = np.asarray(z, float)[..., None]
    modes = 4 * F * L ** 2 / (nu * math.pi ** 3 * n ** 3) * np.sin(n * math.pi * z / L) * np.exp(-(n * math.pi / L) ** 2 * nu * t)
    return F / (2 * nu) * z[..., 0] * (L - z[..., 0]) - modes.sum(-1)


def couette_u(z, t, U=U_COUETTE, nu=NU_PLATES, L=L_PLATES, terms=200):
    """Plane Couette start-up, upper plate set moving at t = 0 (Morris et al. 1997, Eq. 22): the
    linear profile plus the decaying sine modes (tests/analytic_flows.hpp, couette_u)."""
    n = np.arange(1, terms + 1, dtype=float)
    z = np.asarray(z, float)[..., None]
    modes = 2 * U * (-1.0) ** n / (n * math.pi) * np.sin(n * math.pi * z / L) * np.exp(-(n * math.pi / L) ** 2 * nu * t)
    return U * z[..., 0] / L + modes.sum(-1)


def row_profile(run):
    """Mean u and mean z of each row of fluid particles (bins of dx in z) in the last snapshot,
    as the physics test: (z, u, t)."""
    s, dx = run.final_snapshot(), run.scene["particles"]["dx"]
    fluid = s["kind"] == 0
    rows = np.floor(s["z"][fluid] / dx).astype(int)
    count = np.bincount(rows)
    keep = count > 0
    z = np.bincount(rows, s["z"][fluid])[keep] / count[keep]
    return z, np.bincount(rows, s["vx"][fluid])[keep] / count[keep], s["t"]


def profile_error(exact, scale):
    """Largest |row mean u - the series at the row's mean z| in the last snapshot, over `scale`
    (ctest ViscousFlow.PoiseuilleStartUp..., CouetteStartUp...)."""
    def value(run):
        z, u, t = row_profile(run)
        return np.abs(u - exact(z, t)).max() / scale
    return value


def profile_curve(scale):
    def curve(run):
        z, u, _ = row_profile(run)
        return u / scale, z / L_PLATES
    return curve


def draw_series(exact, scale):
    def draw(ax, runs):
        ok = [r for r in runs if r.ok]
        t = ok[-1].final_snapshot()["t"] if ok else 1.0
        z = np.linspace(0, L_PLATES, 101)
        ax.plot(exact(z, t) / scale, z / L_PLATES, "k--", lw=0.8, label=f"series, t = {t:.2f} s")
    return draw


# ---- Taylor-Green vortex: kinetic energy against exp(-16 pi^2 nu t / L^2)

def taylor_green_rate(run):
    """-d ln E/dt of the fluid's kinetic energy, a least-squares line through every series row
    (0 <= t <= t_end), as the physics test."""
    s = run.table
    return -np.polyfit(s["t"], np.log(s["kinetic_energy"]), 1)[0]


def taylor_green_exact_rate(run):
    nu = run.scene["physics"]["viscosity"]["nu"]
    side = run.scene["domain"]["max"][0] - run.scene["domain"]["min"][0]
    return 16 * math.pi ** 2 * nu / side ** 2


def taylor_green_rate_error(run):
    return taylor_green_rate(run) / taylor_green_exact_rate(run) - 1


def taylor_green_energy_curve(run):
    s = run.table
    return s["t"], s["kinetic_energy"] / s["kinetic_energy"][0]


def draw_taylor_green(ax, runs):
    ok = [r for r in runs if r.ok]
    if ok:
        t = np.linspace(0, ok[-1].table["t"][-1], 50)
        ax.plot(t, np.exp(-taylor_green_exact_rate(ok[-1]) * t), "k--", lw=0.8, label="exp(−16π²νt/L²)")


# ---- lid-driven cavity: centre lines against Ghia, Ghia & Shin (1982)

GHIA_U, GHIA_V = "ghia_1982_cavity_u_vertical_centreline.csv", "ghia_1982_cavity_v_horizontal_centreline.csv"


def ghia(name, re):
    """Ghia's interior points of one centre line (the end points are the walls' own values):
    (coordinate along the line, velocity over U) for Re = re."""
    with open(os.path.join(HERE, "reference", name)) as f:
        rows = [line.strip() for line in f if line.strip() and not line.startswith("#")]
    header = rows[0].split(",")
    data = np.array([[float(v) for v in r.split(",")] for r in rows[1:]])
    column = header.index(("u" if name == GHIA_U else "v") + f"_re{re}")
    return data[1:-1, 0], data[1:-1, column]


def fitted(s, component, px, pz, radius):
    """The velocity component at the points (px, pz) from the fluid particles of snapshot s: a
    linear fit weighted by a Wendland C2 weight of `radius` (as the physics test: exact for a
    linear field, so the points next to a wall are not pulled towards the fluid's side)."""
    fluid = s["kind"] == 0
    x, z, v = s["x"][fluid], s["z"][fluid], s[component][fluid]
    out = []
    for a, b in zip(px, pz):
        q = np.hypot(x - a, z - b) / radius
        m = q < 1
        w = (1 - q[m]) ** 4 * (1 + 4 * q[m])
        basis = np.stack([np.ones(m.sum()), x[m] - a, z[m] - b], 1)
        out.append(np.linalg.solve((basis * w[:, None]).T @ basis, (basis * w[:, None]).T @ v[m])[0])
    return np.array(out)


def cavity_profiles(re, window):
    """u on the vertical centre line and w on the horizontal one at Ghia's interior points,
    averaged over the snapshots of the last `window` seconds, over U: (y, u, x, w, Ghia's u, v)."""
    def compute(run):
        y, u_ref = ghia(GHIA_U, re)
        x, v_ref = ghia(GHIA_V, re)
        lid = run.scene["walls"][0]["velocity"][0]
        radius = 2 * run.scene["particles"]["dx"]
        snaps = run.snapshots(run.scene["case"]["t_end"] - window - 1e-6)
        u = np.mean([fitted(s, "vx", np.full_like(y, 0.5), y, radius) for s in snaps], 0) / lid
        w = np.mean([fitted(s, "vz", x, np.full_like(x, 0.5), radius) for s in snaps], 0) / lid
        return y, u, x, w, u_ref, v_ref
    return lambda run: run.memo(f"cavity {re} {window}", lambda: compute(run))


def cavity_rms(profiles):
    """RMS over both centre lines of the averaged profile minus Ghia's, over U."""
    def value(run):
        _, u, _, w, u_ref, v_ref = profiles(run)
        return rms(np.concatenate([u - u_ref, w - v_ref]))
    return value


def draw_ghia(name, re):
    def draw(ax, runs):
        c, v = ghia(name, re)
        xy = (v, c) if name == GHIA_U else (c, v)
        ax.plot(*xy, "ko", mfc="none", ms=4, label=f"Ghia et al. (1982), Re = {re}")
    return draw


def cavity_case(re, levels, fine, window, base, note):
    profiles = cavity_profiles(re, window)
    return Case(
        compared=f"u on the vertical and v on the horizontal centre line at Re = {re} against Ghia, Ghia & Shin "
                 f"(1982) Tables I and II: the profiles fitted at Ghia's 15 + 15 interior points, averaged over the "
                 f"snapshots of the last {window:g} s, RMS of the difference over the lid speed",
        levels=levels, fine=fine,
        metrics=[Metric(f"RMS vs Ghia, Re {re}", cavity_rms(profiles), 0.03, "abs", "{:.2%}",
                        "3% of the lid speed (the issue's bound at Re = 100; ctest "
                        "ViscousFlow.LidDrivenCavityRe100CentreLinesWithin3PercentOfGhia)" if re == 100 else
                        "the Re = 100 bound; at Re = 1000 the issue asks for the value only")],
        panels=[Panel("u on x = L/2", "u / U", "y / L", lambda r: profiles(r)[1::-1], draw_ghia(GHIA_U, re)),
                Panel("v on y = L/2", "x / L", "v / U", lambda r: profiles(r)[2:4], draw_ghia(GHIA_V, re))],
        base=base, scene="lid_driven_cavity", note=note)


# ---------------------------------------------------------------- cases

@dataclass
class Panel:
    """One plot of results against references: curve(run) -> (x, y); reference(ax, runs)."""
    title: str
    xlabel: str
    ylabel: str
    curve: Callable
    reference: Callable = None
    yscale: str = "linear"


@dataclass
class Case:
    compared: str  # what the case is compared with
    levels: list  # the default ladder, coarse to fine
    fine: list  # rungs added by --level fine
    metrics: list
    panels: list
    base: list = field(default_factory=list)  # overrides of every run
    variants: dict = field(default_factory=lambda: {"": []})  # name -> overrides, each a series
    note: str = ""  # what the reader should know when judging the numbers
    scene: str = ""  # the cases/*.toml stem it runs (default: the case's name)


def ladder(name, length, ratios, extra=lambda r: []):
    return [Level(f"{name}={r:g}", length / r, extra(r)) for r in ratios]


def floating(body, shape):
    return Case(
        compared=f"Archimedes: a {shape} of density 500 floats at a draft of 0.1 m (level probe minus the "
                 "body bottom, mean over 0.5–1.5 s); runs end at 1.5 s, as the physics test",
        levels=ladder("D/dx", 0.2, [10, 20]), fine=ladder("D/dx", 0.2, [40]),
        metrics=[Metric("draft", draft_error(body), 0.03, "abs", "{:+.2%}","ctest FloatingBox/FloatingCylinder"),
                 Metric("drift (dx)", drift(body), 0.5, "abs", "{:.3f}", "ctest FloatingBox/FloatingCylinder")],
        panels=[Panel("draft", "t (s)", "draft (m)", draft_curve(body), draw_archimedes)],
        base=["case.t_end=1.5"], variants={"dynamic": [], "adami": ['physics.boundary="adami"']})


BULLET = 'contact={model="bullet", restitution=0.0}'
CASES = {
    "poiseuille": Case(
        compared="start-up of plane Poiseuille flow (Morris, Fox & Zhu 1997): the mean u of each row of fluid "
                 "particles at t = 1 s (steady within 1e-4 of u_max) against the series solution, largest "
                 "difference over u_max",
        levels=ladder("L/dx", L_PLATES, [20, 40]), fine=ladder("L/dx", L_PLATES, [80]),
        metrics=[Metric("profile error / u_max", profile_error(poiseuille_u, U_MAX_POISEUILLE), 0.01, "abs",
                        "{:.2%}", "ctest ViscousFlow.PoiseuilleStartUpWithin1PercentOfMorrisSeries")],
        panels=[Panel("u(z) at t_end", "u / u_max", "z / L", profile_curve(U_MAX_POISEUILLE),
                      draw_series(poiseuille_u, U_MAX_POISEUILLE))]),
    "couette": Case(
        compared="start-up of plane Couette flow (Morris et al. 1997), upper plate at U: the mean u of each row of "
                 "fluid particles at t = 1 s against the series solution, largest difference over U",
        levels=ladder("L/dx", L_PLATES, [20, 40]), fine=ladder("L/dx", L_PLATES, [80]),
        metrics=[Metric("profile error / U", profile_error(couette_u, U_COUETTE), 0.01, "abs", "{:.2%}",
                        "ctest ViscousFlow.CouetteStartUpWithin1PercentOfSeries")],
        panels=[Panel("u(z) at t_end", "u / U", "z / L", profile_curve(U_COUETTE), draw_series(couette_u, U_COUETTE))]),
    "taylor_green": Case(
        compared="decay rate of the kinetic energy of the Taylor-Green vortex at Re = 100 (a least-squares line "
                 "through ln E over 0-1 s) against 16π²ν/L²",
        levels=ladder("L/dx", 1.0, [20, 40]), fine=ladder("L/dx", 1.0, [80]),
        metrics=[Metric("decay rate", taylor_green_rate_error, 0.013, "abs", "{:+.2%}",
                        "ctest ViscousFlow.TaylorGreenEnergyDecayRateWithin1Point3PercentAtL40AndConverging")],
        panels=[Panel("kinetic energy", "t (s)", "E / E(0)", taylor_green_energy_curve, draw_taylor_green, "log")]),
    "lid_driven_cavity": cavity_case(
        100, ladder("L/dx", 1.0, [25, 40]), ladder("L/dx", 1.0, [60]), 2.0, [],
        "The case file's run, to t = 10 s: run on to 20 s, the profiles averaged over 8-10 s and 15-20 s differ "
        "by 0.25% of U (RMS) at L/40, whose errors are 0.36% and 0.17%: the L/40 value still holds some of the "
        "start-up."),
    "lid_driven_cavity_re1000": cavity_case(
        1000, ladder("L/dx", 1.0, [30, 50]), ladder("L/dx", 1.0, [70]), 10.0,
        ["physics.viscosity.nu=0.001", "case.t_end=40", "output.snapshot_interval=1"],
        "Steady by t = 30 s at L/50: run on to 60 s, the profiles averaged over 30-40, 40-50 and 50-60 s are "
        "5.02%, 5.09% and 4.99% from Ghia's, and those of 30-40 and 50-60 s differ by 0.56%. The boundary layers "
        "are about L/√Re = L/32 thick, one to two particle spacings at these resolutions."),
    "dam_break": Case(
        compared="front Z = x/a against T = t√(2g/a): Martin & Moyce (1952) Table 2, Koshizuka & Oka (1996) "
                 "experiment and MPS solution; RMS of the relative errors at the reference points with T ≤ 3, "
                 "and the physics test's largest error for T ≤ 2.5",
        levels=ladder("a/dx", 0.05715, [12, 25, 50]), fine=ladder("a/dx", 0.05715, [100]),
        metrics=[Metric("RMS vs M&M (T≤3)", front_error(MM, 3.0, rms), 0.10, "abs", "{:.1%}","10% (issue target, "
                        "ctest DamBreak.DISABLED_FrontWithin10PercentOfMartinMoyceTable2), applied to the RMS"),
                 Metric("RMS vs K&O exp (T≤3)", front_error(KO_EXP, 3.0, rms), 0.10, "abs", "{:.1%}",
                        "chosen here: the experiment's 10%"),
                 Metric("RMS vs K&O MPS (T≤3)", front_error(KO_MPS, 3.0, rms), 0.06, "abs", "{:.1%}",
                        "6% (ctest DamBreak.FrontMatchesMpsSolutionWithin6Percent), applied to the RMS"),
                 Metric("max vs M&M (T≤2.5)", front_error(MM, 2.5, signed_max), 0.10,
                        source="ctest DamBreak.DISABLED_FrontWithin10PercentOfMartinMoyceTable2 (disabled)"),
                 Metric("max vs K&O MPS (T≤2.5)", front_error(KO_MPS, 2.5, signed_max), 0.06,
                        source="ctest DamBreak.FrontMatchesMpsSolutionWithin6Percent")],
        panels=[Panel("surge front", "T = t √(2g/a)", "Z = x / a", lambda r: fe.front_curve(r.dir),
                      draw_front_references)],
        note="The MPS solution is ~20% ahead of Martin & Moyce at T ≈ 1.2, so the 10% on M&M and the 6% on "
             "MPS cannot both hold there: no setting can pass every metric of this case. The lead over M&M "
             "grows as dx shrinks (docs/dam_break_front.md: the experiment's diaphragm release)."),
    "dam_break_wall": Case(
        compared="p/(ρgH) at P1 (z = 0.16 m) and P2 (z = 0.584 m) on the right wall against Buchner (2002) "
                 "(TrixiParticles digitisation): rise time (first p/ρgH ≥ 0.1), peak of the 0.1 t√(g/H) "
                 "moving average (P1: first impact, t√(g/H) 2–4; P2: 4–6.5) and impulse ∫p dt over the "
                 "reference's time span",
        levels=ladder("H/dx", 0.6, [15, 30]), fine=ladder("H/dx", 0.6, [60, 120]),
        metrics=[Metric("P1 rise", zhou_error("P1", "rise"), 0.10, source="ctest DamBreakWall.P1RiseTime..."),
                 Metric("P1 peak", zhou_error("P1", "peak"), 0.20),
                 Metric("P1 impulse", zhou_error("P1", "impulse"), 0.10),
                 Metric("P2 rise", zhou_error("P2", "rise"), 0.10, source="P1's test tolerance"),
                 Metric("P2 peak", zhou_error("P2", "peak"), 0.20),
                 Metric("P2 impulse", zhou_error("P2", "impulse"), 0.10)],
        panels=[Panel(f"{p} (moving average)", "t √(g/H)", "p / (ρ g H)", zhou_curve(p), draw_buchner(p))
                for p in ("P1", "P2")]),
    "hydrostatic": Case(
        compared="water at rest: bottom pressure (MLS probe at the floor) against ρ0 g H at t = 1 s, and the "
                 "largest fluid speed in the last snapshot against √(gH)",
        levels=ladder("H/dx", 0.5, [10, 20, 40]), fine=ladder("H/dx", 0.5, [80]),
        metrics=[Metric("p_bottom / ρgH − 1", bottom_pressure_error, 0.02, source="ctest Hydrostatic"),
                 Metric("max speed / √(gH)", max_fluid_speed, 0.02, "abs", "{:.4f}", source="ctest Hydrostatic")],
        panels=[Panel("bottom pressure", "t (s)", "p_bottom / (ρ g H)",
                      lambda r: (r.table["t"], r.table["p_bottom"] / (r.rho0 * G * H_TANK)), draw_hydrostatic),
                Panel("fluid kinetic energy", "t (s)", "J/m", lambda r: (r.table["t"], r.table["kinetic_energy"]),
                      yscale="log")],
        variants={"dynamic": [], "adami": ['physics.boundary="adami"']}),
    "floating_box": floating("box", "0.2 m box"),
    "floating_cylinder": floating("cylinder", "cylinder of radius 0.1 m"),
    "wedge_imposed": Case(
        compared="vertical force, averaged over 1 ms windows from 0.3 to 0.7 of Wagner's chine-wetting time "
                 "(14.9 ms), between 0.8 × von Kármán and 1.2 × Wagner (the physics test's band)",
        levels=ladder("B/dx", 0.5, [25, 50, 100]), fine=ladder("B/dx", 0.5, [200]),
        metrics=[Metric("min F / F_vK", wedge_ratio(1.0, "min"), 0.8, "min", "{:.3f}",
                        "ctest WedgeImposed.ForceBetweenVonKarmanAndWagner"),
                 Metric("max F / F_Wagner", wedge_ratio(math.pi ** 2 / 4, "max"), 1.2, "max", "{:.3f}",
                        "ctest WedgeImposed.ForceBetweenVonKarmanAndWagner")],
        panels=[Panel("vertical force (0.2 ms moving average)", "t (ms)", "F_z (kN/m)", wedge_force_curve,
                      draw_wedge_theory)],
        base=["output.series_interval=0"]),
    "wedge_free_fall": Case(
        compared="downward velocity 20 ms after entry against Yettou et al. (2006)",
        levels=ladder("B/dx", 1.2, [30, 60, 120]), fine=ladder("B/dx", 1.2, [240]),
        metrics=[Metric("v(20 ms)", velocity_error_at(20.0), 0.15,
                        source="ctest WedgeFreeFall.VelocityAt20msWithin15PercentOfExperiment")],
        panels=[Panel("wedge velocity", "t (ms)", "−v_z (m/s)", wedge_velocity_curve, draw_yettou)]),
    "cylinder_tank_dry": Case(
        compared="the dry theory (validation/cylinder_tank.py): largest velocity error over the largest "
                 "speed away from impacts, impact times one for one, number of impacts; the paper's law as "
                 "published, with the curvature-aware test, and Bullet's contact",
        levels=[Level("dx=4 mm, dt=2e-4", 0.004, ["time.dt=2e-4"]), Level("dx=2 mm, dt=1e-4", 0.002, ["time.dt=1e-4"]),
                Level("dx=1 mm, dt=5e-5", 0.001, ["time.dt=5e-5"])],
        fine=[Level("dx=0.5 mm, dt=2.5e-5", 0.0005, ["time.dt=2.5e-5"])],
        metrics=[Metric("velocity", lambda r: dry(r)["velocity_error"], 0.02, "abs", "{:.2%}",
                        "ctest DryTank.CurvatureAwarePaperLawMatchesTheory"),
                 Metric("impact times", dry_impact_time_error, 0.01, "abs", "{:.2%}", "ctest DryTank (run_dry)"),
                 Metric("impacts − theory's", dry_impact_count, 0, "abs", "{:+.0f}", "ctest DryTank (run_dry)",
                        converges=False)],
        panels=[Panel("vx", "t (s)", "m/s", dry_velocity("vx"), draw_dry_theory(1)),
                Panel("vz", "t (s)", "m/s", dry_velocity("vz"), draw_dry_theory(2))],
        base=["output.series_interval=0"],
        variants={"paper": [], "paper, curvature": ["contact.curvature=true"], "bullet": [BULLET]}),
    "cylinder_tank_wet": Case(
        compared="the energy ledger of series.csv: what it does not account for at the end (viscous "
                 "dissipation) and any rise above its start, both over the energy the body gave up",
        levels=[Level("dx=3 mm", 0.003)],  # coarser ones do not fit the fluid inside the tank's wall
        fine=[Level("dx=2.5 mm", 0.0025), Level("dx=2 mm", 0.002), Level("dx=1.25 mm", 0.00125)],
        metrics=[Metric("unaccounted", wet_unaccounted, 0.5, "max", "{:.1%}",
                        "chosen here: most of what the body gives up should still be in the water after 1 s"),
                 Metric("energy created", wet_created, 0.01, "abs", "{:.2%}",
                        "chosen here: the ledger must not gain energy")],
        panels=[Panel("total − E(0) (−unaccounted)", "t (s)", "J/m", wet_curve("total"), draw_zero),
                Panel("body kinetic + potential − E(0)", "t (s)", "J/m", wet_curve("body"), draw_zero)],
        variants={"paper": [], "bullet": [BULLET]},
        note="At dx = 3 mm the cylinder hits the wall just above the water at t = 0.2349 s with the "
             "paper's law and at 0.2364 s with Bullet's (bodies/contacts.csv), so the two models' runs "
             "differ from then on; about a third of the unaccounted energy goes in the ~20 ms of the "
             "water entry (jets and spray)."),
}


# ---------------------------------------------------------------- which runs

def split_values(text):
    """V1,V2,... split on the commas outside brackets, braces and quotes."""
    values, depth, quote, cur = [], 0, None, ""
    for c in text:
        if quote:
            quote = None if c == quote else quote
        elif c in "\"'":
            quote = c
        elif c in "[{":
            depth += 1
        elif c in "]}":
            depth -= 1
        elif c == "," and depth == 0:
            values.append(cur.strip())
            cur = ""
            continue
        cur += c
    return values + [cur.strip()] if cur.strip() else values


def parse_sweep(text):
    """[CASE:]KEY=V1,V2 -> (case or None, key, [values])."""
    m = re.fullmatch(r"(?:(\w+):)?([\w.]+)=(.+)", text)
    if not m or (m.group(1) and m.group(1) not in CASES):
        raise SystemExit(f"--sweep {text}: expected [CASE:]KEY=V1,V2,... with CASE one of {', '.join(CASES)}")
    return m.group(1), m.group(2), split_values(m.group(3))


def plan(name, case, level, sweeps, report):
    """The runs of a case: variants x sweep combinations (the case's own setting first) x ladder."""
    levels = case.levels + (case.fine if level == "fine" else [])
    dims = [[None] + [(key, v) for v in values] for c, key, values in sweeps if c in (None, name)]
    runs = []
    for (variant, vsets), combo in itertools.product(case.variants.items(), itertools.product(*dims)):
        chosen = [kv for kv in combo if kv]
        series = ", ".join([variant] * bool(variant) + [f"{k}={v}" for k, v in chosen])
        for rung, lv in enumerate(levels):
            overrides = case.base + vsets + lv.overrides() + [f"{k}={v}" for k, v in chosen]
            folder = os.path.join(report, "runs", name, slug(series or "case"), slug(lv.label))
            runs.append(Run(name, series, lv, rung, overrides, folder))
    return runs


def slug(text):
    return re.sub(r"[^A-Za-z0-9.=-]+", "_", text).strip("_")


def run_all(runs, keel, jobs, threads, rerun):
    """Runs what is not current, finest rungs first, `jobs` at a time."""
    identity = keel_identity(keel)
    todo = []
    for run in runs:
        digest = run_hash(run, identity)
        if rerun or not is_current(run, digest):
            todo.append((run, digest))
    print(f"{len(runs)} runs, {len(runs) - len(todo)} current, {len(todo)} to run ({jobs} at a time)", flush=True)
    todo.sort(key=lambda rd: (-previous_cpu(rd[0]), -rd[0].rung))  # the costly runs start first
    with concurrent.futures.ThreadPoolExecutor(max_workers=jobs) as pool:
        futures = {pool.submit(execute, run, keel, threads, digest, identity): run for run, digest in todo}
        for k, fut in enumerate(concurrent.futures.as_completed(futures), 1):
            run = futures[fut]
            print(f"[{k}/{len(todo)}] {run.case} {run.setting}: {run.status[:100]}"
                  f" ({run.info.get('wall_seconds', 0):.1f} s wall, {run.cpu:.1f} s CPU)", flush=True)
    return identity


# ---------------------------------------------------------------- evaluation

def evaluate(case, run):
    """Metric values of a run (nan where the run failed or a metric could not be computed)."""
    values = {}
    for m in case.metrics:
        v = NAN
        if run.ok:
            try:
                v = float(m.value(run))
            except Exception as e:  # a missing column or file is reported, not fatal
                run.notes.append(f"{m.name}: {type(e).__name__}: {e}")
        values[m.name] = v
    return values


def worst_score(case, values):
    return max(m.score(values[m.name]) for m in case.metrics)


def order_vs_reference(dx, e):
    """Observed order from the last two levels' errors: log(|e1|/|e2|) / log(dx1/dx2)."""
    if len(dx) < 2 or not (np.isfinite(e[-2:]).all() and (np.abs(e[-2:]) > 0).all()):
        return NAN
    return math.log(abs(e[-2]) / abs(e[-1])) / math.log(dx[-2] / dx[-1])


def richardson_order(dx, q):
    """Observed order p from the last three levels, q = q* + C dx^p (any ratios; bisection)."""
    if len(dx) < 3 or not np.isfinite(q[-3:]).all():
        return NAN
    (h1, h2, h3), (q1, q2, q3) = dx[-3:], q[-3:]
    if (q1 - q2) * (q2 - q3) <= 0:
        return NAN  # not monotone: no order
    ratio = (q1 - q2) / (q2 - q3)
    gap = lambda p: (h1 ** p - h2 ** p) / (h2 ** p - h3 ** p) - ratio  # noqa: E731  increasing in p
    lo, hi = 0.01, 12.0
    if gap(lo) * gap(hi) > 0:
        return NAN
    for _ in range(60):
        mid = 0.5 * (lo + hi)
        lo, hi = (mid, hi) if gap(mid) < 0 else (lo, mid)
    return 0.5 * (lo + hi)


def by_series(runs):
    out = {}
    for r in runs:
        out.setdefault(r.series, []).append(r)
    return out


# ---------------------------------------------------------------- plots

def colours(n):
    return plt.cm.viridis(np.linspace(0.1, 0.85, max(n, 1)))


def plot_results(name, case, runs, out):
    groups = by_series(runs)
    rows, cols = len(case.panels), len(groups)
    fig, axes = plt.subplots(rows, cols, figsize=(5.2 * cols, 3.6 * rows), squeeze=False)
    for col, (series, group) in enumerate(groups.items()):
        for row, panel in enumerate(case.panels):
            ax = axes[row][col]
            if panel.reference:
                panel.reference(ax, group)
            for colour, run in zip(colours(len(group)), group):
                if run.ok:
                    try:
                        ax.plot(*panel.curve(run), color=colour, lw=1, label=run.level.label)
                    except Exception as e:
                        run.notes.append(f"plot {panel.title}: {e}")
            ax.set_title(f"{panel.title}" + (f" — {series}" if series else ""), fontsize=10)
            ax.set_xlabel(panel.xlabel)
            ax.set_ylabel(panel.ylabel)
            ax.set_yscale(panel.yscale)
            ax.legend(fontsize=7)
    fig.suptitle(f"{name}: results against references")
    fig.tight_layout()
    fig.savefig(os.path.join(out, f"{name}_results.png"), dpi=100)
    plt.close(fig)


def metric_grid(n, row_height=3.8):
    cols = min(n, 3)
    rows = (n + cols - 1) // cols
    return plt.subplots(rows, cols, figsize=(5 * cols, row_height * rows), squeeze=False)


def log_axes(ax, x=True, y=False):
    """Log scales with plain tick labels at 1, 2, 5 x 10^k (readable over small ranges too)."""
    for on, axis, scale in ((x, ax.xaxis, ax.set_xscale), (y, ax.yaxis, ax.set_yscale)):
        if on:
            scale("log")
            axis.set_major_locator(matplotlib.ticker.LogLocator(subs=(1, 2, 5)))
            axis.set_major_formatter(matplotlib.ticker.FormatStrFormatter("%g"))
            axis.set_minor_formatter(matplotlib.ticker.NullFormatter())


def plot_cost(name, case, runs, values, out):
    """Each metric (|error| on a log axis for "abs" metrics) against CPU time, every setting tried
    (filled: passes, open: fails)."""
    fig, axes = metric_grid(len(case.metrics))
    for ax, m in zip(axes.flat, case.metrics):
        shown = (lambda v: abs(v)) if m.kind == "abs" else (lambda v: v)
        plotted = False
        for colour, (series, group) in zip(plt.cm.tab10.colors, by_series(runs).items()):
            pts = [(r.cpu, shown(values[id(r)][m.name]), m.passes(values[id(r)][m.name])) for r in group]
            pts = [p for p in pts if math.isfinite(p[0]) and math.isfinite(p[1]) and (m.kind != "abs" or p[1] > 0)]
            plotted |= bool(pts)
            if pts:
                ax.plot([p[0] for p in pts], [p[1] for p in pts], "-", color=colour, lw=0.8, label=series or "case file")
            for w, v, ok in pts:
                ax.plot(w, v, "o", color=colour, mfc=colour if ok else "none")
        ax.axhline(m.tol, color="r", lw=0.8, ls="--", label="tolerance")
        log_axes(ax, y=m.kind == "abs" and plotted)
        if not plotted:
            ax.text(0.5, 0.5, "all values 0 or n/a", ha="center", transform=ax.transAxes)
        ax.set_title(f"{'|' + m.name + '|' if m.kind == 'abs' else m.name} (tolerance {m.tolerance()})", fontsize=9)
        ax.set_xlabel("CPU time (s, 1 thread)")
        ax.legend(fontsize=7)
    for ax in list(axes.flat)[len(case.metrics):]:
        ax.axis("off")
    fig.suptitle(f"{name}: error against cost (filled: within tolerance)")
    fig.tight_layout()
    fig.savefig(os.path.join(out, f"{name}_cost.png"), dpi=100)
    plt.close(fig)


def plot_convergence(name, case, runs, values, out):
    """|error| (abs metrics) and the change between successive levels |q_k - q_k+1| against dx."""
    metrics = [m for m in case.metrics if m.converges]
    fig, axes = metric_grid(len(metrics), row_height=3.8 + 0.22 * 2 * len(by_series(runs)))
    for ax, m in zip(axes.flat, metrics):
        ys = []
        for colour, (series, group) in zip(plt.cm.tab10.colors, by_series(runs).items()):
            dx = np.array([r.level.dx for r in group])
            q = np.array([values[id(r)][m.name] for r in group], float)
            label = series or "case file"
            if m.kind == "abs":
                ys += loglog_positive(ax, dx, np.abs(q), "o-", colour,
                                      f"{label}: |error|, p={fmt_order(order_vs_reference(dx, q))}")
            ys += loglog_positive(ax, dx[1:], np.abs(np.diff(q)), "s--", colour,
                                  f"{label}: |change from the coarser level|, p={fmt_order(richardson_order(dx, q))}")
        if ys:
            x0, y0 = min(r.level.dx for r in runs), min(ys)
            xs = np.array([x0, 4 * x0])
            ax.loglog(xs, y0 * (xs / x0), "k:", lw=0.8, label="slope 1")
            ax.loglog(xs, y0 * (xs / x0) ** 2, "k-.", lw=0.8, label="slope 2")
            log_axes(ax, y=True)
            ax.legend(fontsize=6, loc="upper center", bbox_to_anchor=(0.5, -0.2))
        else:
            ax.text(0.5, 0.5, "no change between levels", ha="center", transform=ax.transAxes)
        ax.set_title(m.name, fontsize=9)
        ax.set_xlabel("dx (m)")
    for ax in list(axes.flat)[len(metrics):]:
        ax.axis("off")
    fig.suptitle(f"{name}: observed convergence (p: order vs reference from the last two levels; "
                 "Richardson from the last three)", fontsize=10)
    fig.tight_layout()
    fig.savefig(os.path.join(out, f"{name}_convergence.png"), dpi=100)
    plt.close(fig)


def loglog_positive(ax, x, y, style, colour, label):
    """Plots the positive finite points of y(x); returns their y."""
    keep = np.isfinite(y) & (y > 0)
    if keep.any():
        ax.loglog(x[keep], y[keep], style, color=colour, mfc="none" if "--" in style else colour, label=label)
    return list(y[keep])


def pareto_front(points):
    """The points no other point beats in both wall time and score, by wall time."""
    front, best = [], math.inf
    for w, s in sorted(points):
        if s < best:
            front.append((w, s))
            best = s
    return front


def plot_pareto(results, out):
    """Worst error/tolerance of each run against its wall time, every case; the Pareto fronts."""
    names = list(results)
    cols = min(len(names), 3)
    rows = (len(names) + cols - 1) // cols
    fig, axes = plt.subplots(rows, cols, figsize=(5 * cols, 3.8 * rows), squeeze=False)
    for ax, name in zip(axes.flat, names):
        case, runs, values = results[name]
        for colour, (series, group) in zip(plt.cm.tab10.colors, by_series(runs).items()):
            pts = [(r.cpu, worst_score(case, values[id(r)])) for r in group]
            pts = [(w, min(s, 1e3)) for w, s in pts if math.isfinite(w)]
            if pts:
                ax.plot(*zip(*pts), "o", color=colour, label=series or "case file")
        allpts = [(r.cpu, min(worst_score(case, values[id(r)]), 1e3)) for r in runs if r.ok and math.isfinite(r.cpu)]
        front = pareto_front(allpts)
        if front:
            xs, ys = [w for w, _ in front], [s for _, s in front]
            ax.step(xs + [max(w for w, _ in allpts)], ys + ys[-1:], where="post", color="k", lw=0.8,
                    label="Pareto front")
            ax.plot(xs, ys, "o", ms=10, mfc="none", color="k")
        ax.axhline(1, color="r", ls="--", lw=0.8)
        log_axes(ax, y=True)
        ax.set_title(name, fontsize=10)
        ax.set_xlabel("CPU time (s, 1 thread)")
        ax.set_ylabel("worst error / tolerance")
        ax.legend(fontsize=7)
    for ax in list(axes.flat)[len(names):]:
        ax.axis("off")
    fig.suptitle("What accuracy costs: worst metric (error over tolerance, ≤ 1 passes) against CPU time")
    fig.tight_layout()
    fig.savefig(os.path.join(out, "pareto.png"), dpi=100)
    plt.close(fig)


# ---------------------------------------------------------------- report

def cell(m, v):
    return f"{m.show(v)} {'pass' if m.passes(v) else '**FAIL**'}"


def esc(text):
    """Text for a markdown table cell."""
    return str(text).replace("|", "\\|")


def cheapest_per_metric(results):
    """For each metric of each case, the cheapest run that meets its tolerance."""
    lines = ["| case | metric | tolerance | cheapest setting within it | value | CPU s |", "|---|---|---|---|---|---|"]
    for name, (case, runs, values) in results.items():
        for m in case.metrics:
            ok = [r for r in runs if r.ok and m.passes(values[id(r)][m.name])]
            pick = min(ok, key=lambda r: r.cpu) if ok else None
            where = f"{pick.setting or 'case file'} | {m.show(values[id(pick)][m.name])} | {pick.cpu:.1f}" if pick \
                else f"**none of {len(runs)}** | – | –"
            lines.append(f"| {name} | {esc(m.name)} | {esc(m.tolerance())} | {where} |")
    return lines


def cost_table(results):
    lines = ["| case | runs | CPU s | wall s |", "|---|---|---|---|"]
    total = [0, 0.0, 0.0]
    for name, (case, runs, values) in results.items():
        row = [len(runs), sum(r.cpu for r in runs if math.isfinite(r.cpu)),
               sum(r.info.get("wall_seconds", 0.0) for r in runs)]
        total = [a + b for a, b in zip(total, row)]
        lines.append(f"| {name} | {row[0]} | {row[1]:.0f} | {row[2]:.0f} |")
    return lines + [f"| all | {total[0]} | {total[1]:.0f} | {total[2]:.0f} |"]


def headline_row(name, case, runs, values):
    passing = [r for r in runs if r.ok and worst_score(case, values[id(r)]) <= 1]
    pick = min(passing, key=lambda r: r.cpu) if passing else None
    label = "cheapest passing"
    if pick is None:
        done = [r for r in runs if r.ok]
        if not done:
            return f"| {name} | none ran | – | – | – |"
        pick = min(done, key=lambda r: (worst_score(case, values[id(r)]), r.cpu))
        label = f"**none of {len(runs)} passes**; closest"
    errs = "; ".join(f"{esc(m.name)} {cell(m, values[id(pick)][m.name])}" for m in case.metrics)
    return (f"| {name} | {label}: {pick.setting or 'case file'} | {errs} | {pick.info['wall_seconds']:.1f} | "
            f"{pick.cpu:.1f} |")


def case_section(name, case, runs, values):
    scene = f"`cases/{case.scene or name}.toml`"
    if case.scene:  # another case's file, with this case's overrides
        scene += " with " + ", ".join(f"`--set {s}`" for s in case.base)
    lines = [f"## {name}", "", f"{scene}. Compared with: {case.compared}.", ""]
    if case.note:
        lines += [case.note, ""]
    lines += ["| metric | tolerance | source of the tolerance |", "|---|---|---|"]
    lines += [f"| {esc(m.name)} | {esc(m.tolerance())} | {esc(m.source)} |" for m in case.metrics]
    lines += ["", "| series | resolution | particles | steps | wall s | CPU s | particle-steps/s | "
              + " | ".join(esc(m.name) for m in case.metrics) + " | all pass |",
              "|---|---|---|---|---|---|---|" + "---|" * len(case.metrics) + "---|"]
    for r in runs:
        i, v = r.info, values[id(r)]
        if r.ok:
            cost = (f"{i['particles']['total']} | {i['steps']} | {i['wall_seconds']:.1f} | {r.cpu:.1f} | "
                    f"{i['particle_steps_per_second']:.3g}")
        else:
            cost = f"– | – | – | – | {esc(r.status)}"
        verdict = "yes" if r.ok and worst_score(case, v) <= 1 else "**no**"
        lines.append(f"| {r.series or 'case file'} | {r.level.label} | {cost} | "
                     + " | ".join(cell(m, v[m.name]) for m in case.metrics) + f" | {verdict} |")
    lines += ["", "Observed order (p): from the errors of the last two levels (|error| metrics) and by Richardson "
              "from the last three (self-convergence); n/a where the change is not monotone.", "",
              "| metric | series | p vs reference | p Richardson |", "|---|---|---|---|"]
    for m in (m for m in case.metrics if m.converges):
        for series, group in by_series(runs).items():
            dx = np.array([r.level.dx for r in group])
            q = np.array([values[id(r)][m.name] for r in group], float)
            p_ref = order_vs_reference(dx, q) if m.kind == "abs" else NAN
            lines.append(f"| {esc(m.name)} | {series or 'case file'} | {fmt_order(p_ref)} | "
                         f"{fmt_order(richardson_order(dx, q))} |")
    notes = [f"- {r.setting}: {n}" for r in runs for n in r.notes]
    if notes:
        lines += ["", "Notes:"] + notes
    lines += ["", f"![results]({name}_results.png)", "", f"![cost]({name}_cost.png)", "",
              f"![convergence]({name}_convergence.png)", ""]
    return lines


def fmt_order(p):
    return f"{p:.2f}" if math.isfinite(p) else "n/a"


def machine():
    cpu = next((l.split(":", 1)[1].strip() for l in open("/proc/cpuinfo") if l.startswith("model name")), "?")
    return f"{cpu}, {os.cpu_count()} cores, {platform.system()} {platform.release()}"


def write_report(results, args, identity, seconds, load, out):
    lines = ["# keel validation report", "",
             f"{time.strftime('%Y-%m-%d %H:%M')}, `{' '.join(sys.argv)}`, level **{args.level}**; "
             f"{identity['version']} (binary sha256 {identity['sha256'][:12]}); {machine()}; "
             f"load average {load[0]:.2f} before, {os.getloadavg()[0]:.2f} after; driver wall time {seconds:.0f} s "
             f"({args.jobs} run(s) at a time, {args.threads} thread(s) each). Wall s: run.json's stepping time, which "
             "on a shared machine depends on its load; CPU s: the keel process's CPU time (user + system), the "
             "cost measure used to rank settings (with one thread it is the wall time of an idle machine).", "",
             "## Headline: the cheapest setting that meets every tolerance of its case", "",
             "| case | setting | its errors | wall s | CPU s |", "|---|---|---|---|---|"]
    lines += [headline_row(n, *results[n]) for n in results]
    lines += ["", "The cheapest setting within each tolerance on its own:", ""] + cheapest_per_metric(results)
    lines += ["", "What the runs of this report cost (one thread each):", ""] + cost_table(results)
    failing = [(n, r, m, values[id(r)][m.name]) for n, (case, runs, values) in results.items()
               for r in runs for m in case.metrics if not m.passes(values[id(r)][m.name])]
    lines += ["", f"{len(failing)} failing metric values in all (each marked **FAIL** in the tables below).",
              "", "![pareto](pareto.png)", ""]
    for n, (case, runs, values) in results.items():
        lines += case_section(n, case, runs, values)
    with open(os.path.join(out, "report.md"), "w") as f:
        f.write("\n".join(lines) + "\n")


# ---------------------------------------------------------------- main

def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--cases", default=",".join(CASES), help="comma-separated (default: all): " + ", ".join(CASES))
    ap.add_argument("--level", choices=["default", "fine"], default="default")
    ap.add_argument("--jobs", type=int, default=1, help="keel runs at a time (default 1)")
    ap.add_argument("--threads", type=int, default=1, help="OpenMP threads of each run (default 1)")
    ap.add_argument("--keel", default=os.path.join(ROOT, "build", "keel"))
    ap.add_argument("--rerun", action="store_true", help="run again even when the results are current")
    ap.add_argument("--sweep", action="append", default=[], metavar="[CASE:]KEY=V1,V2,...")
    ap.add_argument("--report", default=os.path.join(HERE, "report"))
    args = ap.parse_args()
    load_modules()
    names = [c.strip() for c in args.cases.split(",") if c.strip()]
    unknown = [c for c in names if c not in CASES]
    if unknown:
        raise SystemExit(f"unknown case(s) {', '.join(unknown)}; known: {', '.join(CASES)}")
    sweeps = [parse_sweep(s) for s in args.sweep]
    keel = os.path.abspath(args.keel)
    os.makedirs(args.report, exist_ok=True)
    load, start = os.getloadavg(), time.time()

    runs = {n: plan(n, CASES[n], args.level, sweeps, args.report) for n in names}
    identity = run_all([r for n in names for r in runs[n]], keel, args.jobs, args.threads, args.rerun)
    results = {}
    for n in names:
        case = CASES[n]
        values = {id(r): evaluate(case, r) for r in runs[n]}
        results[n] = (case, runs[n], values)
        plot_results(n, case, runs[n], args.report)
        plot_cost(n, case, runs[n], values, args.report)
        plot_convergence(n, case, runs[n], values, args.report)
    plot_pareto(results, args.report)
    write_report(results, args, identity, time.time() - start, load, args.report)
    print(f"report: {os.path.join(args.report, 'report.md')} ({time.time() - start:.0f} s)")


if __name__ == "__main__":
    main()
