#!/usr/bin/env python3
"""Static benchmarks of ShellSPH, with CalculiX (S8R shells) run side by side in the same script.

Usage: benchmarks/statics.py SHELLSPH [--only NAME,...] [--cap-reference PROGRAM]

Prints a Markdown section on standard output (the progress goes to standard error): the
performance report's template (tools/report/performance.md.in) runs it and copies the section
into docs/performance.md.

Every time is the whole process's CPU time (user + system of the child, from wait4), one
thread (OMP_NUM_THREADS=1) for both programs, with the load average printed beside it: on a
shared machine wall time says little. Memory is the child's peak resident set.

Parts (names for --only):
  scaling     linear thin clamped plate, full model, 1,000 to 20,000 particles: time and
              memory per particle, log-log slope of CPU time against particles
  ratio       ShellSPH / CalculiX at the same accuracy: Scordelis-Lo B within 1 %, thin plate
              d/a = 0.01 within 1 %, pinched cylinder within 2 %
  cantilever  strip under tip shear rolling up past 60 degrees (nonlinear, load stepping),
              against the inextensible elastica computed here
  methods     every static method on every static case: error, time, memory
  startup     the process alone: `shellsph help run` (part of every run's CPU time below), and
              `shellsph --version`, which loads the GUI and rendering module
  threads     the explicit step on a shared machine: the shipped cap (0.2 ms of it) with 1 and 2
              threads, OpenMP waiting passively (the default of shellsph) and actively
  direct      the two direct factorisations on the same systems, 600 to 3,500 equations: the
              envelope Cholesky against CHOLMOD (SHELLSPH_ENVELOPE_EQUATIONS), whole-process
              CPU (median of 5) and the log's CPU of ordering and factorisation; CHOLMOD's
              includes loading its module
  cap         snap-through of a shallow clamped spherical cap under follower pressure by arc
              length (Crisfield, Riks): limit pressure against the exact axisymmetric shell of
              tests/solver/cap_reference.hpp (its value printed by the test program
              tests/solver/solver_cap_reference of the same build, found next to SHELLSPH or
              given by --cap-reference PROGRAM)
"""
import json
import math
import os
import re
import shutil
import subprocess
import sys
import tempfile
import time

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(HERE)
CASES = os.path.join(ROOT, "cases")


LAST_SYSTEM_CPU = 0.0


def load():
    return os.getloadavg()[0]


def run_child(cmd, cwd=None, threads=1, wait=None, extra_env=None):
    """Runs cmd; returns (stdout+stderr, cpu seconds, wall seconds, peak RSS bytes)."""
    env = dict(os.environ, OMP_NUM_THREADS=str(threads), **(extra_env or {}))
    if wait:
        env["OMP_WAIT_POLICY"] = wait
    env.pop("DISPLAY", None)
    t0 = time.perf_counter()
    p = subprocess.Popen(cmd, cwd=cwd, env=env, stdout=subprocess.PIPE, stderr=subprocess.STDOUT)
    out = p.stdout.read().decode(errors="replace")
    _, status, ru = os.wait4(p.pid, 0)
    wall = time.perf_counter() - t0
    global LAST_SYSTEM_CPU
    LAST_SYSTEM_CPU = ru.ru_stime  # of it in the kernel (page faults, first touch of memory)
    return out, ru.ru_utime + ru.ru_stime, wall, ru.ru_maxrss * 1024.0


MEDIAN_RUNS = {}  # shellsph_median's results by model: a part that asks for a model run before reuses it


def shellsph_median(exe, case, sets, repeats=3, threads=1, key=2):
    """The run of median time among `repeats` runs of the same model (key 2: CPU, 3: wall): a single
    run varies by a third with what else the machine is doing, enough to move a slope."""
    global LAST_SYSTEM_CPU
    model = (exe, case, tuple(sorted((k, str(v)) for k, v in sets.items())), repeats, threads, key)
    if model not in MEDIAN_RUNS:
        runs = []
        for _ in range(repeats):
            r = shellsph(exe, case, sets, threads)
            runs.append((r, LAST_SYSTEM_CPU))
        runs.sort(key=lambda rs: rs[0][key])
        MEDIAN_RUNS[model] = runs[len(runs) // 2]
    chosen, LAST_SYSTEM_CPU = MEDIAN_RUNS[model]  # the kernel's share of the run chosen
    return chosen


def shellsph(exe, case, sets, threads=1):
    cmd = [exe, "run", case, "--json"]
    for k, v in sets.items():
        cmd += ["--set", f"{k}={v}"]
    with tempfile.TemporaryDirectory() as tmp:
        out, cpu, wall, rss = run_child(cmd + ["-o", os.path.join(tmp, "out")], threads=threads)
    js = [json.loads(l) for l in out.splitlines() if l.startswith("{")]
    if not js:
        raise RuntimeError("no JSON from " + " ".join(cmd) + "\n" + out[-2000:])
    return js[-1], out, cpu, wall, rss


# ---------------------------------------------------------------- CalculiX (S8R) models
def s8r_grid(n, m, coord):
    """n x m eight-node elements on a parametric grid coord(s, t), s, t in [0, 1]."""
    nodes, ids = [], {}

    def node(i, j):
        if (i, j) not in ids:
            ids[(i, j)] = len(nodes) + 1
            nodes.append(coord(i / (2 * n), j / (2 * m)))
        return ids[(i, j)]

    elems = []
    for a in range(n):
        for b in range(m):
            i, j = 2 * a, 2 * b
            elems.append([node(i, j), node(i + 2, j), node(i + 2, j + 2), node(i, j + 2),
                          node(i + 1, j), node(i + 2, j + 1), node(i + 1, j + 2), node(i, j + 1)])
    return nodes, ids, elems


def ccx_run(nodes, elems, sets, body, probe, comp):
    with tempfile.TemporaryDirectory() as tmp:
        with open(os.path.join(tmp, "job.inp"), "w") as f:
            f.write("*NODE\n")
            for k, (x, y, z) in enumerate(nodes, 1):
                f.write(f"{k},{x:.12g},{y:.12g},{z:.12g}\n")
            f.write("*ELEMENT,TYPE=S8R,ELSET=EALL\n")
            for k, c in enumerate(elems, 1):
                f.write(f"{k}," + ",".join(map(str, c)) + "\n")
            for name, ns in sets.items():
                f.write(f"*NSET,NSET={name}\n")
                ns = sorted(set(ns))
                for i in range(0, len(ns), 10):
                    f.write(",".join(map(str, ns[i:i + 10])) + ",\n")
            f.write(body)
        out, cpu, wall, rss = run_child(["ccx", "-i", "job"], cwd=tmp)
        disp = {}
        with open(os.path.join(tmp, "job.dat")) as f:
            for line in f:
                p = line.split()
                if len(p) == 4:
                    try:
                        disp[int(p[0])] = [float(v) for v in p[1:]]
                    except ValueError:
                        pass
    return disp[sets[probe][0]][comp], cpu, wall, rss, len(nodes)


def ccx_roof(n):
    """Whole Scordelis-Lo roof (2n x 2n elements), vertical displacement of B (m)."""
    R, L, d, phi = 7.62, 15.24, 0.0762, math.radians(40)
    nodes, ids, elems = s8r_grid(2 * n, 2 * n, lambda s, t: ((s - 0.5) * L, R * math.sin((2 * t - 1) * phi),
                                                             R * math.cos((2 * t - 1) * phi)))
    I, mid = 4 * n, 2 * n
    sets = {"DIAPH": [v for (i, j), v in ids.items() if i in (0, I)],
            "MIDSPAN": [v for (i, j), v in ids.items() if i == mid], "B": [ids[(mid, I)]]}
    body = ("*MATERIAL,NAME=M\n*ELASTIC\n2.068e10,0.0\n*DENSITY\n5766.55\n"
            f"*SHELL SECTION,ELSET=EALL,MATERIAL=M\n{d}\n*BOUNDARY\nDIAPH,2,3\nMIDSPAN,1,1\n"
            "*STEP\n*STATIC\n*DLOAD\nEALL,GRAV,9.8,0.,0.,-1.\n*NODE PRINT,NSET=B\nU\n*END STEP\n")
    return ccx_run(nodes, elems, sets, body, "B", 2)


def ccx_plate(n, d):
    """Whole clamped square plate a = 1 m, 1 MPa, 2n x 2n elements: centre deflection (m)."""
    nodes, ids, elems = s8r_grid(2 * n, 2 * n, lambda s, t: (s - 0.5, t - 0.5, 0.0))
    I, mid = 4 * n, 2 * n
    sets = {"CLAMP": [v for (i, j), v in ids.items() if i in (0, I) or j in (0, I)], "MID": [ids[(mid, mid)]]}
    body = (f"*MATERIAL,NAME=M\n*ELASTIC\n2.0e11,0.3\n*SHELL SECTION,ELSET=EALL,MATERIAL=M\n{d}\n"
            "*BOUNDARY\nCLAMP,1,6\n*STEP\n*STATIC\n*DLOAD\nEALL,P,1.0e6\n*NODE PRINT,NSET=MID\nU\n*END STEP\n")
    v, cpu, wall, rss, nn = ccx_run(nodes, elems, sets, body, "MID", 2)
    return abs(v), cpu, wall, rss, nn


def ccx_pinched(n):
    """Whole pinched cylinder R = 300, L = 600, t = 3 between rigid diaphragms, two opposite unit
    loads at midspan: radial displacement under a load (2n elements along, 4n around)."""
    R, L, t = 300.0, 600.0, 3.0
    nodes, ids, elems = s8r_grid(2 * n, 4 * n, lambda s, u: ((s - 0.5) * L, R * math.sin(2 * math.pi * u),
                                                             R * math.cos(2 * math.pi * u)))
    # close the seam: nodes at u = 1 equal those at u = 0
    I, J, mid = 4 * n, 8 * n, 2 * n
    remap = {ids[(i, J)]: ids[(i, 0)] for i in range(I + 1) if (i, J) in ids}
    elems = [[remap.get(c, c) for c in e] for e in elems]
    sets = {"DIAPH": [v for (i, j), v in ids.items() if i in (0, I) and j < J],
            "TOP": [ids[(mid, 0)]], "BOTTOM": [ids[(mid, J // 2)]]}
    body = ("*MATERIAL,NAME=M\n*ELASTIC\n3.0e6,0.3\n"
            f"*SHELL SECTION,ELSET=EALL,MATERIAL=M\n{t}\n*BOUNDARY\nDIAPH,2,3\n"
            "*STEP\n*STATIC\n*CLOAD\nTOP,3,-1.0\nBOTTOM,3,1.0\n*NODE PRINT,NSET=TOP\nU\n*END STEP\n")
    # one node never used (the seam copies) is harmless for CalculiX's statics? it is not: drop them
    used = sorted({c for e in elems for c in e})
    renum = {old: k + 1 for k, old in enumerate(used)}
    nodes = [nodes[old - 1] for old in used]
    elems = [[renum[c] for c in e] for e in elems]
    sets = {k: [renum[v] for v in vs if v in renum] for k, vs in sets.items()}
    v, cpu, wall, rss, nn = ccx_run(nodes, elems, sets, body, "TOP", 2)
    return abs(v), cpu, wall, rss, nn


# ---------------------------------------------------------------- parts
def loglog_slope(pts):
    """Least-squares slope of log(time) against log(particles) of (particles, time) pairs."""
    xs = [math.log(p) for p, _ in pts]
    ys = [math.log(c) for _, c in pts]
    mx, my = sum(xs) / len(xs), sum(ys) / len(ys)
    return sum((x - mx) * (y - my) for x, y in zip(xs, ys)) / sum((x - mx) ** 2 for x in xs)


def plate(n):
    """The clamped plate of the scaling sweep: a full model of n x n particles, d/a = 0.01, linear implicit."""
    return {"geometry.portion": "full", "geometry.thickness": 0.01, "analysis.static_method": "implicit",
            "analysis.nonlinear": "false", "discretisation.count_u": n, "discretisation.count_v": n,
            "references": "[]", "outputs.lines": "[]",
            "supports": '[{"edge":"x_min","type":"clamped"},{"edge":"x_max","type":"clamped"},'
                        '{"edge":"y_min","type":"clamped"},{"edge":"y_max","type":"clamped"}]'}


def part_scaling(exe, lines):
    lines.append("### Linear statics at scale\n")
    lines.append("Thin clamped plate (a = 1 m, d/a = 0.01, 1 MPa, all four edges clamped), whole model of "
                 "n x n particles, linear implicit (exact stiffness, supports by augmented Lagrangian, CHOLMOD). "
                 "CPU = whole process (set-up, assembly, factorisation, output), one thread; each row the run of median "
                 "CPU of 3.\n")
    lines.append("| particles | equations | entries of L | factor | GFlop | CPU [s] | of it: assembly, ordering, "
                 "factorisation [s] | wall [s] | peak memory | per particle | of it: kernel tables, K, "
                 "CHOLMOD's peak [MB] | load avg |")
    lines.append("|---|---|---|---|---|---|---|---|---|---|---|---|")
    pts, flop_pts = [], []
    for n in (32, 45, 71, 100, 141):
        la = load()
        js, out, cpu, wall, rss = shellsph_median(exe, os.path.join(CASES, "clamped_plate.json"),
                                                  dict(plate(n), **{"analysis.linear_solver": "direct"}))
        m = re.search(r"(\d+) equations.*?CHOLMOD.*?: ([0-9.e+]+) entries in L, ([0-9.]+ [MG]B), ([0-9.e+]+) GFlop",
                      out)
        eq, nnz, fac, gflop = (m.group(1), float(m.group(2)), m.group(3), float(m.group(4))) if m else ("?", 0, "?", 0)
        ph = re.search(r"CPU: assembly ([0-9.e+-]+) s, ordering and symbolic analysis ([0-9.e+-]+) s, "
                       r"factorisation ([0-9.e+-]+) s", out)
        phases = ", ".join(f"{float(x):.2f}" for x in ph.groups()) if ph else "?"
        mem = [re.search(r, out) for r in (r"kernel tables ([0-9.e+]+) MB", r"stiffness entries \(([0-9.e+]+) MB\)",
                                           r"CHOLMOD's peak ([0-9.e+]+) MB")]
        tables = ", ".join(f"{float(x.group(1)):.0f}" if x else "?" for x in mem)
        np_ = js["particles"]
        pts.append((np_, cpu))
        if gflop > 0:
            flop_pts.append((np_, gflop))
        lines.append(f"| {np_} | {eq} | {nnz:.3g} | {fac} | {gflop:.3g} | {cpu:.2f} | {phases} | {wall:.2f} | {rss / 1e6:.0f} MB | "
                     f"{rss / np_ / 1e3:.0f} kB | {tables} | {la:.1f} |")
        print(lines[-1], file=sys.stderr, flush=True)
    lines.append(f"\nLog-log slope of CPU time against particles ({pts[0][0]} to {pts[-1][0]}): "
                 f"**{loglog_slope(pts):.2f}**; of the factorisation's flops (the symbolic analysis's count): "
                 + (f"{loglog_slope(flop_pts):.2f}" if len(flop_pts) > 1 else "?")
                 + " (docs/method.md, \"Factorisation\": K couples each particle with some 150 others, and "
                 "nested dissection is not yet in its n^1.5 range at these sizes).\n")
    # The same sweep with the iterative solver (CG with the two-level preconditioner), one thread.
    lines.append("The same models with `analysis.linear_solver = iterative` (conjugate gradients, IC(0) and a "
                 "coarse level), one thread, median of 3:\n")
    lines.append("| particles | CPU [s] | wall [s] | peak memory | per particle | CG iterations | load avg |")
    lines.append("|---|---|---|---|---|---|---|")
    its_pts = []
    for n in (32, 45, 71, 100, 141):
        la = load()
        js, out, cpu, wall, rss = shellsph_median(exe, os.path.join(CASES, "clamped_plate.json"),
                                                  dict(plate(n), **{"analysis.linear_solver": "iterative"}))
        its = re.search(r"; CG (\d+) iterations in all", out)
        np_ = js["particles"]
        its_pts.append((np_, cpu))
        lines.append(f"| {np_} | {cpu:.2f} | {wall:.2f} | {rss / 1e6:.0f} MB | {rss / np_ / 1e3:.0f} kB | "
                     f"{its.group(1) if its else '?'} | {la:.1f} |")
        print(lines[-1], file=sys.stderr, flush=True)
    lines.append(f"\nLog-log slope of CPU time against particles with the iterative solver ({its_pts[0][0]} to "
                 f"{its_pts[-1][0]}): **{loglog_slope(its_pts):.2f}**.\n")
    # The wall-time goal with the machine's two cores (the default team; the factorisation's BLAS
    # then runs on both, core/solve/spd_solver.hpp threaded_flops).
    la = load()
    js, out, cpu, wall, rss = shellsph_median(exe, os.path.join(CASES, "clamped_plate.json"), plate(100), threads=2,
                                              key=3)
    lines.append(f"The {js['particles']}-particle model with two threads (the run of median wall time of 3): "
                 f"**{wall:.2f} s wall** including set-up "
                 f"and output, {cpu:.2f} s CPU (of it {LAST_SYSTEM_CPU:.2f} s in the kernel: page faults and the "
                 f"first touch of memory), {rss / 1e6:.0f} MB peak ({rss / js['particles'] / 1e3:.0f} kB per "
                 f"particle), load average {la:.1f} before the run.\n")
    print(lines[-1], file=sys.stderr, flush=True)
    # The same model with the iterative solver (analysis.linear_solver = iterative: CG with the
    # two-level preconditioner, for models whose factor does not fit): the memory side of the goal.
    la = load()
    js, out, cpu, wall, rss = shellsph_median(exe, os.path.join(CASES, "clamped_plate.json"),
                                              dict(plate(100), **{"analysis.linear_solver": "iterative"}), threads=2,
                                              key=3)
    its = re.search(r"constraint rows: (\d+) solves.*?; CG (\d+) iterations in all", out)
    w_cg = js["probes"]["centre"]["u"][2]
    lines.append(f"The same model with `analysis.linear_solver = iterative` (conjugate gradients, IC(0) and a coarse level), two "
                 f"threads: **{wall:.2f} s wall**, {cpu:.2f} s CPU, **{rss / 1e6:.0f} MB peak ({rss / js['particles'] / 1e3:.0f} kB "
                 f"per particle)**; centre deflection {w_cg:.7g} m"
                 + (f", {its.group(2)} CG iterations over {its.group(1)} multiplier solves" if its else "")
                 + f"; load average {la:.1f} before the run.\n")
    print(lines[-1], file=sys.stderr, flush=True)


def coarsest(levels, run, tol, repeats=5):
    """The coarsest of `levels` (coarse to fine) whose error meets `tol`: run(level) returns
    (error, cpu seconds, description). The finest tried is returned, marked, when none meets it.
    Its CPU time is the median of `repeats` runs of that level (the first one included): a
    single run of a few tens of milliseconds moves by several milliseconds with the machine."""
    for level in levels:
        err, cpu, what = run(level)
        print(f"  {what}: error {err:.3%}, {cpu:.3f} s CPU", file=sys.stderr, flush=True)
        if err <= tol:
            break
    cpus = sorted([cpu] + [run(level)[1] for _ in range(repeats - 1)])
    print(f"  {what}: CPU of {repeats} runs {', '.join(f'{c:.3f}' for c in cpus)} s", file=sys.stderr,
          flush=True)
    return err, cpus[len(cpus) // 2], what, err <= tol


def ratio_row(lines, name, tol, ours, theirs, la):
    e1, c1, w1, ok1 = ours
    e2, c2, w2, ok2 = theirs
    ratio = f"**{c1 / c2:.2f}**" if ok1 and ok2 else "not comparable: " + (
        "ShellSPH" if not ok1 else "CalculiX") + " did not meet the tolerance"
    mark = lambda e, ok: f"{e:.2%}" + ("" if ok else " (not met)")
    lines.append(f"| {name} | {tol:.0%} | {w1} | {mark(e1, ok1)} | {c1:.3f} | {w2} | {mark(e2, ok2)} | "
                 f"{c2:.3f} | {ratio} | {la:.1f} |")
    print(lines[-1], file=sys.stderr, flush=True)


def part_startup(exe, lines):
    lines.append("### Start-up of the process\n")
    def median(cmd):
        runs = [run_child(cmd) for _ in range(5)]
        return sorted(r[1] for r in runs)[2], sorted(r[3] for r in runs)[2], runs[0][0]
    cpu, rss, _ = median([exe, "help", "run"])
    vcpu, vrss, version = median([exe, "--version"])
    build = "with" if "GUI and rendering: Qt" in version else "without"
    lines.append(f"`shellsph help run` (a build {build} the GUI and rendering): {cpu:.2f} s CPU, {rss / 1e6:.0f} MB "
                 "peak memory (median of 5): the cost of starting the process, included in every "
                 "whole-process CPU time below. `shellsph --version`, which loads the GUI and rendering "
                 f"module to print its libraries' versions (as `gui`, `render` and `run --snapshot` do): "
                 f"{vcpu:.2f} s, {vrss / 1e6:.0f} MB.\n")
    print(lines[-1], file=sys.stderr, flush=True)


def part_solvers(exe, lines):
    """The two linear solvers on three shells at two sizes: when conjugate gradients pays."""
    lines.append("### Direct or iterative, by shell\n")
    lines.append("The linear solvers on the same models (the default `automatic` takes the direct one while its factor "
                 "fits): the thin clamped plate of the sweep, the pinched cylinder (R/t = 100) and the pinched "
                 "hemisphere (R/t = 250) at two spacings each; whole-process CPU and peak memory of the run of median "
                 "CPU of 3, one thread; CG iterations over the augmented Lagrangian's solves; the probe's deflection by CG against "
                 "the direct one. (The plate's rows are the runs of the sweep above when both parts run.)\n")
    lines.append("| model | particles | GFlop of the factor | direct CPU [s] | direct memory | CG CPU [s] | CG memory | "
                 "CG iterations (solves) | CG / direct CPU | deflection difference | load avg |")
    lines.append("|---|---|---|---|---|---|---|---|---|---|---|")
    models = [("clamped plate", "clamped_plate.json", plate(71), "centre"),
              ("clamped plate", "clamped_plate.json", plate(141), "centre"),
              ("pinched cylinder", "pinched_cylinder.json", {"discretisation.spacing": 5}, "load"),
              ("pinched cylinder", "pinched_cylinder.json", {"discretisation.spacing": 2.5}, "load"),
              ("pinched hemisphere", "pinched_hemisphere.json", {"discretisation.spacing": 0.2}, "load"),
              ("pinched hemisphere", "pinched_hemisphere.json", {"discretisation.spacing": 0.1}, "load")]
    for name, case, sets, probe in models:
        la = load()
        jd, out_d, cpu_d, _, rss_d = shellsph_median(exe, os.path.join(CASES, case),
                                                     dict(sets, **{"analysis.linear_solver": "direct"}))
        ji, out_i, cpu_i, _, rss_i = shellsph_median(exe, os.path.join(CASES, case),
                                                     dict(sets, **{"analysis.linear_solver": "iterative"}))
        fl = re.search(r"([0-9.e+]+) GFlop", out_d)
        its = re.search(r"; CG (\d+) iterations in all", out_i)
        solves = re.search(r"constraint rows: (\d+) solves", out_i)
        ud, ui = jd["probes"][probe]["u"], ji["probes"][probe]["u"]
        diff = math.dist(ud, ui) / max(math.hypot(*ud), 1e-300)
        lines.append(f"| {name} | {jd['particles']} | {float(fl.group(1)) if fl else float('nan'):.3g} | {cpu_d:.2f} | "
                     f"{rss_d / 1e6:.0f} MB | {cpu_i:.2f} | {rss_i / 1e6:.0f} MB | "
                     f"{its.group(1) if its else '?'} ({solves.group(1) if solves else '?'}) | {cpu_i / cpu_d:.2f} | "
                     f"{diff:.1e} | {la:.1f} |")
        print(lines[-1], file=sys.stderr, flush=True)


def part_direct(exe, lines):
    lines.append("### The two direct factorisations\n")
    lines.append("The same linear systems factorised in their envelope (reverse Cuthill-McKee; "
                 "`SHELLSPH_ENVELOPE_EQUATIONS` above the size) and by CHOLMOD (`SHELLSPH_ENVELOPE_EQUATIONS=0`; "
                 "its time includes loading its module and METIS ordering). Whole process: CPU of the run, "
                 "one thread, median of 5; factor: the log's CPU of ordering, symbolic analysis and "
                 "factorisation. The default sends systems of at most 2,000 equations to the envelope.\n")
    lines.append("| case | equations | envelope: run [ms] | factor [ms] | array [MB] | CHOLMOD: run [ms] | factor [ms] | load avg |")
    lines.append("|---|---|---|---|---|---|---|---|")
    pattern = re.compile(r"(\d+) equations.*?: ([0-9.e+]+) entries in L, ([0-9.]+) MB.*?ordering and symbolic analysis "
                         r"([0-9.e-]+) s, factorisation ([0-9.e-]+) s")
    plate = {"analysis.static_method": "implicit", "analysis.nonlinear": "false"}
    runs = [("clamped_plate.json", dict(plate, **{"discretisation.spacing": h}), "plate", h) for h in (0.05, 0.035, 0.025)]
    runs += [("scordelis_lo_roof.json", {"discretisation.spacing": h}, "roof", h) for h in (0.6, 0.4)]
    runs += [("pinched_cylinder.json", {"discretisation.spacing": h}, "pinched cylinder", h) for h in (19.6, 14.7)]
    for case, sets, name, h in runs:
        la = load()
        row = {}
        for which, size in (("envelope", "1000000"), ("cholmod", "0")):
            cmd = [exe, "run", os.path.join(CASES, case)]
            for k, v in sets.items():
                cmd += ["--set", f"{k}={v}"]
            results = [run_child(cmd, extra_env={"SHELLSPH_ENVELOPE_EQUATIONS": size}) for _ in range(5)]
            cpu = sorted(r[1] for r in results)[2]
            m = pattern.search(results[0][0])
            if not m:
                raise RuntimeError("no factorisation in the log of " + " ".join(cmd) + "\n" + results[0][0][-2000:])
            factor = sorted(float(pattern.search(r[0]).group(4)) + float(pattern.search(r[0]).group(5)) for r in results)[2]
            row[which] = (cpu, factor, int(m.group(1)), float(m.group(3)))
        e, c = row["envelope"], row["cholmod"]
        lines.append(f"| {name}, spacing {h:g} | {e[2]} | {1e3 * e[0]:.1f} | {1e3 * e[1]:.1f} | {e[3]:.1f} | "
                     f"{1e3 * c[0]:.1f} | {1e3 * c[1]:.1f} | {la:.1f} |")
        print(lines[-1], file=sys.stderr, flush=True)


def part_ratio(exe, lines):
    lines.append("### ShellSPH / CalculiX at the same accuracy\n")
    lines.append("CalculiX 2.20 (Debian calculix-ccx), S8R whole models (its shells expand to solids, so no "
                 "symmetry planes); ShellSPH quarter or octant models of the shipped cases, linear implicit. "
                 "For each program the coarsest of a refinement sequence whose error against the one "
                 "reference of the row meets the tolerance (a row says when none did). CPU = whole "
                 "process of that model, median of 5 runs, one thread; the two programs run back to back.\n")
    lines.append("| case | tolerance | ShellSPH model | error | CPU [s] | CalculiX mesh | error | CPU [s] | ratio | load avg |")
    lines.append("|---|---|---|---|---|---|---|---|---|---|")

    def ours(case, sets, probe, ref, unit):
        def run(h):
            js, _, cpu, _, _ = shellsph(exe, os.path.join(CASES, case),
                                        dict(sets, **{"discretisation.spacing": h}))
            w = js["probes"][probe]["u"][2]
            return abs(w - ref) / abs(ref), cpu, f"spacing {h:g} {unit}, {js['particles']} particles"
        return run

    def theirs(model, describe, ref):
        def run(n):
            v, cpu, _, _, nn = model(n)
            return abs(abs(v) - abs(ref)) / abs(ref), cpu, f"{describe(n)} S8R, {nn} nodes"
        return run

    # Scordelis-Lo roof: B vertical against -0.3024 ft (MacNeal-Harder)
    ref = -0.3024 * 0.3048
    la = load()
    a = coarsest((1.0, 0.7, 0.6, 0.5, 0.35), ours("scordelis_lo_roof.json", {"analysis.static_method": "implicit"},
                                             "B", ref, "m"), 0.01)
    b = coarsest((1, 2, 3, 4, 6), theirs(ccx_roof, lambda n: f"{2 * n} x {2 * n}", ref), 0.01)
    ratio_row(lines, "Scordelis-Lo B", 0.01, a, b, la)
    # thin clamped plate d/a = 0.01: centre deflection against the Mindlin series value
    ref = -0.0692273
    la = load()
    a = coarsest((0.0625, 0.05, 0.04, 0.03125, 0.025),
                 ours("clamped_plate.json", {"geometry.thickness": 0.01, "references": "[]",
                                             "analysis.static_method": "implicit", "analysis.nonlinear": "false"},
                      "centre", ref, "m"), 0.01)
    b = coarsest((6, 8, 12, 16, 24, 32), theirs(lambda n: ccx_plate(n, 0.01), lambda n: f"{2 * n} x {2 * n}", ref),
                 0.01)
    ratio_row(lines, "thin plate d/a = 0.01", 0.01, a, b, la)
    # pinched cylinder with rigid diaphragms: radial deflection under a load
    ref = -1.8248e-5  # inward: -z at the loaded generator of the octant
    la = load()
    a = coarsest((29.4, 19.6, 14.7, 11.8, 9.8, 7.35),
                 ours("pinched_cylinder.json", {}, "load", ref, "m"), 0.02)
    b = coarsest((8, 12, 16, 24), theirs(ccx_pinched, lambda n: f"{2 * n} x {4 * n}", ref), 0.02)
    ratio_row(lines, "pinched cylinder", 0.02, a, b, la)
    lines.append("\nReferences: roof B -0.3024 ft (MacNeal-Harder), thin plate -0.0692273 m (the Mindlin series "
                 "value of the case with d/a = 0.01; Kirchhoff's 0.00126532 q a^4 / D is 0.12 % below it), "
                 "pinched cylinder 1.8248e-5 (MacNeal-Harder).\n")


def elastica(alpha):
    """Inextensible cantilever under a tip shear P with alpha = P L^2 / EI: tip rotation and the
    tip displacements (along, across) over L, by shooting on theta'' = -alpha cos(theta)."""
    def shoot(k0, n=4000):
        th, dth, x, y = 0.0, k0, 0.0, 0.0
        h = 1.0 / n
        for _ in range(n):  # RK4 on (theta, theta', x, y) in s in [0, 1]
            def f(s):
                t, dt_ = s
                return (dt_, -alpha * math.cos(t))
            k1 = f((th, dth)); k2 = f((th + h / 2 * k1[0], dth + h / 2 * k1[1]))
            k3 = f((th + h / 2 * k2[0], dth + h / 2 * k2[1])); k4 = f((th + h * k3[0], dth + h * k3[1]))
            x += h * math.cos(th) + h * h / 2 * (-math.sin(th) * dth)
            y += h * math.sin(th) + h * h / 2 * (math.cos(th) * dth)
            th += h / 6 * (k1[0] + 2 * k2[0] + 2 * k3[0] + k4[0])
            dth += h / 6 * (k1[1] + 2 * k2[1] + 2 * k3[1] + k4[1])
        return th, dth, x, y
    lo, hi = 0.0, alpha  # theta'(0) = alpha cos-weighted moment: bracket the zero of theta'(1)
    for _ in range(80):
        mid = 0.5 * (lo + hi)
        if shoot(mid)[1] > 0:
            hi = mid
        else:
            lo = mid
    th, _, x, y = shoot(0.5 * (lo + hi))
    return th, 1 - x, y


def part_cantilever(exe, lines):
    lines.append("### Cantilever strip under tip shear (large rotation)\n")
    L, b, t, E, P = 10.0, 1.0, 0.1, 1.2e6, 4.0
    nu_, nv, steps = 41, 5, 20  # the goal: past 60 degrees in at most 20 increments
    tip = [{"type": "point_force", "direction": [0, 0, P / (nv - 1) * (0.5 if k in (0, nv - 1) else 1.0)],
            "location": [L / 2, -b / 2 + k * b / (nv - 1), 0]} for k in range(nv)]
    sets = {"geometry.portion": "full", "geometry.size_x": L, "geometry.size_y": b, "geometry.thickness": t,
            "material.youngs_modulus": E, "material.poisson_ratio": 0.0,
            "discretisation.count_u": nu_, "discretisation.count_v": nv,
            "analysis.static_method": "implicit", "analysis.nonlinear": "true", "analysis.load_steps": steps,
            "analysis.tol_residual": 1e-8, "references": "[]", "outputs.lines": "[]",
            "supports": '[{"edge":"x_min","type":"clamped"}]', "loads": json.dumps(tip),
            "outputs.probes": json.dumps([{"name": "tip", "location": [L / 2, 0, 0]}])}
    la = load()
    js, out, cpu, wall, rss = shellsph(exe, os.path.join(CASES, "clamped_plate.json"), sets)
    incs = re.findall(r"increment (\d+): load factor ([0-9.e-]+) \(\+([0-9.e-]+)\), (\d+) Newton iterations", out)
    res = [float(x) for x in re.findall(r"Newton iteration \d+: residual ([0-9.e+-]+)", out)]
    if "tip" not in js.get("probes", {}):
        lines.append(f"Status {js.get('status')}: {js.get('message')} (no tip result; CPU {cpu:.1f} s, "
                     f"load average {la:.1f}).\n")
        return
    u = js["probes"]["tip"]["u"]
    rot = math.degrees(math.hypot(*js["probes"]["tip"]["rotation"]))
    th, ux, uz = elastica(P * L * L / (E * b * t ** 3 / 12))
    lines.append(f"L = {L}, b = {b}, t = {t}, E = {E:g}, nu = 0, tip shear P = {P} (P L^2 / EI = "
                 f"{P * L * L / (E * b * t ** 3 / 12):.1f}), {nu_} x {nv} particles, first increment 1/{steps} of the load, "
                 f"tolerance 1e-8. Status {js['status']}: {js['message']}. CPU {cpu:.1f} s (load average {la:.1f}).\n")
    lines.append(f"Tip rotation {rot:.1f} deg (elastica {math.degrees(th):.1f} deg), tip displacement along "
                 f"{-u[0]:.3f} m (elastica {ux * L:.3f}), across {u[2]:.3f} m (elastica {uz * L:.3f}).\n")
    lines.append(f"{len(incs)} load increments, Newton iterations per increment: "
                 + ", ".join(i[3] for i in incs) + f" (largest {max(int(i[3]) for i in incs) if incs else 0}).\n")
    # The log's residuals grouped by increment (its start, then one per iteration): the last
    # iterations of each show the convergence rate.
    groups, at = [], 0
    for i in incs:
        groups.append(res[at:at + int(i[3]) + 1])
        at += int(i[3]) + 1
    shown = [(k, g) for k, g in enumerate(groups) if k < 3 or k == len(groups) - 1]
    lines.append("Relative residuals of the log (start of the increment, then after each iteration): "
                 + "; ".join(f"increment {k + 1}: " + ", ".join(f"{r:.1e}" for r in g) for k, g in shown)
                 + ".\n")


def part_methods(exe, lines):
    lines.append("### Every static method on every static case\n")
    lines.append("Shipped static cases at a common spacing, error of the first reference quantity, CPU of the whole "
                 "process, peak memory; one thread.\n")
    lines.append("| case | method | status | error | CPU [s] | peak memory | load avg |")
    lines.append("|---|---|---|---|---|---|---|")
    cases = [("clamped_plate.json", {"discretisation.spacing": 0.0625}),
             ("scordelis_lo_roof.json", {"discretisation.spacing": 0.5}),
             ("spherical_cap_linear.json", {"analysis.type": "static", "discretisation.spacing": 0.02})]
    for case, sets in cases:
        # implicit twice: the direct solver (what automatic chooses here) and CG
        for m in ("implicit", "implicit_iterative", "kinetic_damping", "dynamic_relaxation", "velocity_smoothing"):
            la = load()
            method = {"analysis.static_method": m}
            if m == "implicit_iterative":
                method = {"analysis.static_method": "implicit", "analysis.linear_solver": "iterative"}
            try:
                js, out, cpu, wall, rss = shellsph(exe, os.path.join(CASES, case), dict(sets, **method))
                err = js["reference"][0]["rel_error"] if js.get("reference") else float("nan")
                label = "implicit, linear_solver iterative" if m == "implicit_iterative" else m
                lines.append(f"| {case[:-5]} | {label} | {js['status']} | {err:+.2%} | {cpu:.2f} | {rss / 1e6:.0f} MB | {la:.1f} |")
            except RuntimeError:
                lines.append(f"| {case[:-5]} | {m} | error | | | | {la:.1f} |")
            print(lines[-1], file=sys.stderr, flush=True)


def part_threads(exe, lines):
    lines.append("### The explicit step on a shared machine\n")
    lines.append("Shipped spherical cap (cases/spherical_cap.json, explicit, nonlinear), the first 0.2 ms; whole "
                 "process CPU and wall time; OMP_WAIT_POLICY passive is what shellsph sets when the variable is "
                 "not set, active is the spinning policy. The load average (other processes) is printed with "
                 "each run.\n")
    lines.append("| threads | OpenMP waiting | CPU [s] | wall [s] | load avg |")
    lines.append("|---|---|---|---|---|")
    for threads, wait in ((1, "passive"), (2, "passive"), (2, "active"), (1, "active")):
        la = load()
        cmd = [exe, "run", os.path.join(CASES, "spherical_cap.json"), "--set", "analysis.end_time=0.0002"]
        with tempfile.TemporaryDirectory() as tmp:
            out, cpu, wall, rss = run_child(cmd + ["-o", os.path.join(tmp, "out")], threads=threads, wait=wait)
        lines.append(f"| {threads} | {wait} | {cpu:.2f} | {wall:.2f} | {la:.1f} |")
        print(lines[-1], file=sys.stderr, flush=True)


def part_cap(exe, lines, reference_program):
    lines.append("### Snap-through of a clamped spherical cap (arc length)\n")
    # The cap of tests/solver/test_cap_snap.cpp: R = 1 m, half angle 10 deg, t = 5 mm, E = 70 GPa,
    # nu = 0.3, rim clamped, follower pressure 1.3 MPa (above the limit), quarter model.
    R, alpha, t, pressure = 1.0, 10.0, 0.005, 1.3e6
    rise = R * (1 - math.cos(math.radians(alpha)))
    out, _, _, _ = run_child([reference_program, "testCapAgainstShallowShellTheory"])
    rows = re.findall(r"test cap \(lambda [0-9.]+\): limit ([0-9.]+) Pa", out)
    if not rows:
        lines.append(f"No reference from {reference_program}:\n\n    " + out[-500:].replace("\n", "\n    ") + "\n")
        return
    ref = float(rows[0])  # the exact axisymmetric shell's limit pressure
    lines.append(f"The cap of `tests/solver/test_cap_snap.cpp`: R = {R:g} m, half angle {alpha:g} deg, t = {t * 1e3:g} mm, "
                 f"E = 70 GPa, nu = 0.3, rim clamped, follower pressure {pressure / 1e6:g} MPa (above the limit), quarter "
                 f"model, nonlinear implicit with arc length, first arc length that of 1/40 of the load, residual "
                 f"tolerance 1e-6. Reference: the limit pressure of the geometrically exact axisymmetric shell "
                 f"(`tests/solver/cap_reference.hpp`), {ref:.1f} Pa. The SPH limit is the highest pressure on the "
                 "path refined by a cubic through four increments around it against the apex deflection (as the test). "
                 "CPU = whole process, one thread.\n")
    lines.append("| method | spacing [m] | particles | limit pressure [Pa] | error | increments | iterations | cut backs | CPU [s] | load avg |")
    lines.append("|---|---|---|---|---|---|---|---|---|---|")
    for h, method in ((0.01, "crisfield"), (0.01, "riks"), (0.007, "crisfield")):
        sets = {"analysis.type": "static", "analysis.static_method": "implicit", "analysis.nonlinear": "true",
                "analysis.path_following": method, "analysis.load_steps": 40, "analysis.tol_residual": 1e-6,
                "geometry.radius": R, "geometry.half_angle_deg": alpha, "geometry.thickness": t,
                "material.youngs_modulus": 7e10, "material.poisson_ratio": 0.3,
                "discretisation.spacing": h, "references": "[]", "outputs.lines": "[]",
                "loads": json.dumps([{"type": "pressure", "magnitude": pressure, "follower": True}]),
                "outputs.probes": json.dumps([{"name": "apex", "location": [0, 0, rise]}])}
        la = load()
        cmd = [exe, "run", os.path.join(CASES, "spherical_cap.json"), "--json"]
        for k, v in sets.items():
            cmd += ["--set", f"{k}={v}"]
        with tempfile.TemporaryDirectory() as tmp:
            out, cpu, wall, rss = run_child(cmd + ["-o", os.path.join(tmp, "out")])
            # The apex history: one sample per increment, the load factor in the time column.
            run_child([exe, "export", os.path.join(tmp, "out"), "--csv", os.path.join(tmp, "h.csv")])
            path = []
            if os.path.exists(os.path.join(tmp, "h.csv")):
                for row in open(os.path.join(tmp, "h.csv")):
                    c = row.split(",")
                    if c[0] == "probe" and c[1] == "apex":
                        path.append((-float(c[10]), float(c[3])))
        js = [json.loads(l) for l in out.splitlines() if l.startswith("{")]
        js = js[-1] if js else {}
        incs = re.findall(r"increment (\d+): load factor ([0-9.e+-]+) \(([0-9.e+-]+)\), (\d+) iterations, "
                          r"arc length ([0-9.e+-]+)", out)
        cuts = len(re.findall(r"cut back:", out))
        w = [0.0] + [p[0] for p in path]
        lam = [0.0] + [p[1] for p in path]
        top = 0
        while top + 1 < len(lam) and lam[top + 1] >= lam[top]:
            top += 1
        if top < 2 or top + 2 >= len(lam):
            lines.append(f"| {method} | {h:g} | {js.get('particles', '')} | no limit point ({js.get('status')}: "
                         f"{js.get('message')}) | | {len(incs)} | | {cuts} | {cpu:.1f} | {la:.1f} |")
            continue
        # As tests/solver/test_cap_snap.cpp: the cubic through the top, its neighbours and the
        # next point on the higher neighbour's side, in the apex deflection, maximised around
        # the top.
        first = top - 1 if lam[top + 1] > lam[top - 1] else top - 2
        pts = list(zip(w, lam))[first:first + 4]
        peak = lam[top]
        for i in range(2001):
            x = w[top - 1] + (w[top + 1] - w[top - 1]) * i / 2000
            v = 0.0
            for jj, (xj, yj) in enumerate(pts):
                l = 1.0
                for k, (xk, _) in enumerate(pts):
                    if k != jj:
                        l *= (x - xk) / (xj - xk)
                v += l * yj
            peak = max(peak, v)
        q = peak * pressure
        its = sum(int(i[3]) for i in incs)
        lines.append(f"| {method} | {h:g} | {js['particles']} | {q:.1f} | {q / ref - 1:+.2%} | {len(incs)} | {its} | "
                     f"{cuts} | {cpu:.1f} | {la:.1f} |")
        print(lines[-1], file=sys.stderr, flush=True)


def main():
    exe = os.path.abspath(sys.argv[1])
    args = dict(zip(sys.argv[2::2], sys.argv[3::2]))
    only = args.get("--only", "startup,scaling,solvers,direct,ratio,cantilever,methods,threads,cap").split(",")
    cap_reference = args.get("--cap-reference",
                             os.path.join(os.path.dirname(exe), "tests", "solver", "solver_cap_reference"))
    if any(p in only for p in ("ratio",)) and not shutil.which("ccx"):
        sys.exit("CalculiX is needed for the ratio part: install it (Debian: apt-get install calculix-ccx) "
                 "or leave the part out (--only scaling,cantilever,methods,threads)")
    # Date and machine: the header of the document this goes into (tools/report.py).
    lines = [f"Printed by `benchmarks/statics.py`; load average at start {load():.1f}.", ""]
    for name, fn in (("startup", part_startup), ("scaling", part_scaling),
                     ("solvers", part_solvers), ("direct", part_direct),
                     ("ratio", part_ratio), ("cantilever", part_cantilever),
                     ("methods", part_methods), ("threads", part_threads),
                     ("cap", lambda e, l: part_cap(e, l, cap_reference))):
        if name in only:
            fn(exe, lines)
            lines.append("")
    print("\n".join(lines))


if __name__ == "__main__":
    main()
