#!/usr/bin/env python3
# SPDX-License-Identifier: MIT
# The soak of issue 18 (deliverable 4), driven by experiments/soak.sh (which checks provenance):
# at least 10^7 cross-checked pumping decisions over seeded random and degenerate inputs,
# periodic and bounded, every criterion and every order.  Every input runs twice:
#  - `--check cross`: double proposes, the certified (exact) path decides, every decision
#    compared; the report's decision counters give the decisions and the mismatches by kind,
#    and its exact validation must pass (regular, equal to CGAL's rebuild, Weight Property);
#  - `--check none`: double alone decides (what trusting double would give); its final weights
#    are compared with the cross run's bit for bit (the weights are the result), and its exact
#    validation and exit status are recorded.
# Writes the per-run CSV (RUNS) and the summary Markdown (REPORT), each through a temporary
# file and a rename.  stdlib only.
#   soak.py --sliverkit BIN --datasets DIR --work DIR --report FILE --runs FILE
#           --header TEXT [--seed S] [--jobs J] [--quick]
import argparse
import concurrent.futures as cf
import csv
import io
import itertools
import json
import os
import subprocess
import sys
import time

CRITERIA = ["sigma", "zeta", "sine"]
ORDERS = ["input", "random", "worst-first"]
KINDS = [("pops", "pop_mismatches", "pop order"), ("invariant_checks", "invariant_violations", "non-decreasing keys"),
         ("argmax", "argmax_mismatches", "skyline argmax"), ("inside", "inside_mismatches", "weight inside interval"),
         ("limit", "limit_mismatches", "weight limit"), ("accept", "accept_mismatches", "polish accept")]
# The small bounded data sets (experiments/datasets.sh --small).
SURFACES = ["cube", "sphere", "torus", "permutahedron_small", "wheel_small", "toothA_small", "head_small"]


def plan(seed, quick):
    """The point sets to refine first, [(file, args of `sliverkit points`)], and every run:
    (group, name, kind, args, twin); kind 'periodic' (exude) or 'bounded' (mesh), twin: also
    run with double trusted."""
    runs, refinements = [], []
    sizes = [300] if quick else [1000, 2000, 3000]
    # The random sets: each generator at each size refined once to Ratio Property [1]
    # (`sliverkit points`, the refinement `exude --n` runs), then exuded under every criterion
    # and order; the double-trusted twin (--check none) at the first size only (the cross runs
    # count, pump by pump, what double would change everywhere).
    for j, n in enumerate(sizes):
        for k, gen in enumerate(["uniform", "jittered", "bcc"]):
            s = seed + 100 * j + k
            f = f"{gen}-{n}-{s}.pts"
            refinements.append((f, ["--n", str(n), "--rho0", "1", "--generator", gen, "--seed", str(s)]))
            for i, (crit, order) in enumerate(itertools.product(CRITERIA, ORDERS)):
                runs.append(("periodic random", f"{gen} n={n} seed={s}", "periodic",
                             ["--points", "@pointsets/" + f, "--seed", str(s + i), "--criterion", crit,
                              "--order", order], j == 0))
    # The degenerate sets and the surfaces: every criterion, the orders in turn.
    turn = lambda i: ORDERS[i % len(ORDERS)]
    for k, name in enumerate(["cubic", "fcc", "bcc", "ulp_pairs", "ulp_faces", "binades"]):
        for i, crit in enumerate(CRITERIA):
            runs.append(("periodic degenerate", name, "periodic",
                         ["--points", f"@degenerate/{name}.xyz", "--seed", str(seed + i), "--criterion", crit,
                          "--order", turn(i + k)], True))
    for k, name in enumerate(SURFACES[:3] if quick else SURFACES):
        for i, crit in enumerate(CRITERIA):
            runs.append(("bounded", name, "bounded",
                         [f"@datasets/{name}.off", "--seed", str(seed + i), "--criterion", crit, "--order",
                          turn(i + k)], True))
    return refinements, runs


def resolve(args, a):
    out = []
    for x in args:
        if x.startswith("@pointsets/"):
            x = os.path.join(a.work, "pointsets", x[len("@pointsets/"):])
        elif x.startswith("@degenerate/"):
            x = os.path.join(a.work, "degenerate", x[len("@degenerate/"):])
        elif x.startswith("@datasets/"):
            x = os.path.join(a.datasets, x[len("@datasets/"):])
        out.append(x)
    return out


def read_weights(path):
    try:
        with open(path) as f:
            return f.read().split("\n")[1:]
    except OSError:
        return None


def cells(path, by_ref):
    """The cells of a Medit .mesh file as a sorted list of vertex quadruples, each vertex named
    by its reference column (periodic: the point's index) or by its coordinates (bounded), so
    two runs' triangulations compare whatever the order of their cells."""
    try:
        with open(path) as f:
            lines = f.read().split("\n")
    except OSError:
        return None
    i = lines.index("Vertices")
    nv = int(lines[i + 1])
    names = [(ln.split()[3] if by_ref else " ".join(ln.split()[:3])) for ln in lines[i + 2:i + 2 + nv]]
    j = lines.index("Tetrahedra")
    nc = int(lines[j + 1])
    return sorted(tuple(sorted(names[int(x) - 1] for x in ln.split()[:4])) for ln in lines[j + 2:j + 2 + nc])


def one(a, index, run, check):
    """Runs one input under one check mode; returns the facts of the run."""
    group, name, kind, args, _ = run
    d = os.path.join(a.work, "runs", f"{index:04d}-{check}")
    os.makedirs(d, exist_ok=True)
    if kind == "periodic":
        cmd = [a.sliverkit, "exude"] + resolve(args, a) + ["--check", check, "--quiet", "--json", "--weights",
                                                            os.path.join(d, "w"), "--mesh", os.path.join(d, "X.mesh")]
        weights = os.path.join(d, "w")
    else:
        cmd = [a.sliverkit, "mesh"] + resolve(args, a) + ["--check", check, "--quiet", "--json", "--no-figure",
                                                           "--out", d]
        weights = os.path.join(d, "X.weights")
    t0 = time.monotonic()
    p = subprocess.run(cmd, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    f = {"rc": p.returncode, "seconds": time.monotonic() - t0, "error": "", "valid": False, "counters": {},
         "vertices": 0, "weights": weights, "mesh": os.path.join(d, "X.mesh"), "by_ref": kind == "periodic"}
    if p.returncode != 0:
        f["error"] = (p.stderr.strip().splitlines() or ["signal %d" % -p.returncode])[-1][:200]
        return f
    r = json.loads(p.stdout)
    if kind == "periodic":
        v = r["validation"]
        f["valid"] = bool(v["regular_exact"] and v["weight_property_exact"] and v["equals_cgal_rebuild"] and
                          not v["problem"] and r["decision_counters"]["exact_invariant_violations"] == 0)
        f["counters"] = r["decision_counters"]
        f["vertices"] = r["vertices"]
        f["min_sigma"] = r["min_sigma_after"]
    else:
        f["valid"] = bool(r["ok"]) and r["exact_invariant_violations"] == 0
        f["counters"] = r["decision_counters"]
        f["vertices"] = r["X"]["vertices"]
        f["min_sigma"] = r["X"]["all"]["min_sigma"] if "min_sigma" in r["X"]["all"] else None
    return f


def empty_group():
    """The tallies of a group of runs (and of all runs)."""
    return {"runs": 0, "vertices": 0, "invalid": 0, "failed": 0, "kinds": {}, "none_failed": 0, "none_invalid": 0,
            "changed_runs": 0, "changed_weights": 0, "seconds": 0.0, "mismatch_runs": 0, "pumps": 0,
            "pumps_changed": 0, "weights_runs": 0, "twins": 0}


def pair(a, index, run):
    cross = one(a, index, run, "cross")
    if not run[4]:
        return index, cross, None, None
    none = one(a, index, run, "none")
    wc, wn = read_weights(cross["weights"]), read_weights(none["weights"])
    # What trusting double changes: the final triangulation (cells compared as vertex
    # quadruples) and the weights (bit for bit; they differ in low bits whenever a double
    # interval's ends do, even with the same cells absorbed).
    changed = None
    if none["rc"] == 0 and wc is not None and wn is not None and len(wc) == len(wn):
        cc, cn = cells(cross["mesh"], cross["by_ref"]), cells(none["mesh"], none["by_ref"])
        changed = {"weights": sum(1 for x, y in zip(wc, wn) if x != y), "cells": cc != cn}
    return index, cross, none, changed


def main():
    ap = argparse.ArgumentParser()
    for k in ["sliverkit", "datasets", "work", "report", "runs", "header"]:
        ap.add_argument("--" + k, required=True)
    ap.add_argument("--seed", type=int, default=20261218)
    ap.add_argument("--jobs", type=int, default=1)
    ap.add_argument("--quick", action="store_true")
    a = ap.parse_args()
    os.makedirs(os.path.join(a.work, "degenerate"), exist_ok=True)
    here = os.path.dirname(os.path.abspath(__file__))
    sys.path.insert(0, os.path.join(here, "..", "tests", "support"))
    import degenerate_sets  # the one home of the degenerate sets (tests share it)
    degenerate_sets.write_sets(os.path.join(a.work, "degenerate"), a.seed)
    refinements, runs = plan(a.seed, a.quick)
    start = time.monotonic()
    os.makedirs(os.path.join(a.work, "pointsets"), exist_ok=True)

    def refine(r):
        f, args = r
        p = subprocess.run([a.sliverkit, "points"] + args + ["--out", os.path.join(a.work, "pointsets", f)],
                           stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True)
        if p.returncode != 0:
            sys.exit(f"soak: sliverkit points {' '.join(args)} failed: {p.stderr.strip()[-300:]}")
        return f

    with cf.ThreadPoolExecutor(max_workers=a.jobs) as ex:
        for f in ex.map(refine, refinements):
            print(f"soak: refined {f}", file=sys.stderr, flush=True)
    seconds_refinement = time.monotonic() - start
    results = [None] * len(runs)
    with cf.ThreadPoolExecutor(max_workers=a.jobs) as ex:
        futures = [ex.submit(pair, a, i, r) for i, r in enumerate(runs)]
        for done, fut in enumerate(cf.as_completed(futures), 1):
            i, cross, none, changed = fut.result()
            results[i] = (cross, none, changed)
            print(f"soak: {done}/{len(runs)} {runs[i][0]}: {runs[i][1]} {' '.join(runs[i][3][-4:])}: "
                  f"{'valid' if cross['valid'] else 'INVALID ' + cross['error']}", file=sys.stderr, flush=True)
    wall = time.monotonic() - start

    # Per-run CSV.
    buf = io.StringIO()
    w = csv.writer(buf, lineterminator="\n")
    w.writerow(["index", "group", "input", "arguments", "vertices", "decisions", "mismatches"] +
               [m for _, m, _ in KINDS] + ["pumps", "pumps_changed_had_double_been_trusted", "cross_valid",
                                           "cross_error", "none_exit", "none_valid", "none_error",
                                           "none_other_cells", "none_other_weights", "seconds_cross", "seconds_none"])
    groups = {}
    for i, (run, (cross, none, changed)) in enumerate(zip(runs, results)):
        c = cross["counters"]
        total = sum(c.get(k, 0) for k, _, _ in KINDS)
        mism = sum(c.get(m, 0) for _, m, _ in KINDS)
        w.writerow([i, run[0], run[1], " ".join(run[3]), cross["vertices"], total, mism] +
                   [c.get(m, 0) for _, m, _ in KINDS] +
                   [c.get("pumps_compared", 0), c.get("pumps_changed_had_double_been_trusted", 0),
                    int(cross["valid"]), cross["error"]] +
                   (["", "", "", "", "", "", ""] if none is None else
                    [none["rc"], int(none["valid"]), none["error"],
                     "" if changed is None else int(changed["cells"]), "" if changed is None else changed["weights"],
                     "%.2f" % cross["seconds"], "%.2f" % none["seconds"]]))
        g = groups.setdefault(run[0], empty_group())
        g["runs"] += 1
        g["vertices"] += cross["vertices"]
        g["failed"] += cross["rc"] != 0
        g["invalid"] += not cross["valid"]
        g["mismatch_runs"] += mism > 0
        for k, m, _ in KINDS:
            kk = g["kinds"].setdefault(k, [0, 0])
            kk[0] += c.get(k, 0)
            kk[1] += c.get(m, 0)
        g["pumps"] += c.get("pumps_compared", 0)
        g["pumps_changed"] += c.get("pumps_changed_had_double_been_trusted", 0)
        g["seconds"] += cross["seconds"]
        if none is None:
            continue
        g["twins"] += 1
        g["seconds"] += none["seconds"]
        g["none_failed"] += none["rc"] != 0
        g["none_invalid"] += none["rc"] == 0 and not none["valid"]
        if changed is not None:  # both runs wrote their result
            g["changed_runs"] += changed["cells"]
            g["weights_runs"] += changed["weights"] > 0
            g["changed_weights"] += changed["weights"]
    tmp = a.runs + ".tmp"
    with open(tmp, "w") as f:
        f.write(buf.getvalue())
    os.replace(tmp, a.runs)

    # Summary.
    allg = empty_group()
    for g in groups.values():
        for k, v in g.items():
            if k == "kinds":
                for kk, (n, m) in v.items():
                    t = allg["kinds"].setdefault(kk, [0, 0])
                    t[0] += n
                    t[1] += m
            else:
                allg[k] += v
    dec = lambda g: sum(n for n, _ in g["kinds"].values())
    mis = lambda g: sum(m for _, m in g["kinds"].values())
    out = io.StringIO()
    P = lambda s="": out.write(s + "\n")
    P("# Soak: cross-checked pumping decisions at scale (issue 18, deliverable 4)")
    P()
    P(a.header)
    P(f"Seed {a.seed}; {len(runs)} inputs, each run with `--check cross`, {allg['twins']} of them again with "
      f"`--check none` (double trusted); {a.jobs} job(s); {wall:.0f} s wall, of which {seconds_refinement:.0f} s "
      f"refining the {len(refinements)} random point sets (not in the groups' seconds).")
    P()
    P(f"- **{dec(allg):,} decisions cross-checked** (double against exact), **{mis(allg):,} mismatches** "
      f"(the exact answer used), in {allg['mismatch_runs']} of {allg['runs']} runs.")
    P(f"- **Exact-validation failures: {allg['invalid']}** of {allg['runs']} cross-checked runs "
      f"({allg['failed']} ended with an error).")
    P(f"- Had double been trusted, pump by pump: {allg['pumps_changed']:,} of {allg['pumps']:,} pumps would have "
      f"ended otherwise (other cells absorbed, or a weight outside the exact interval or above the limit).")
    P(f"- Had double been trusted, run by run (`--check none`, double alone, {allg['twins']} runs): "
      f"{allg['changed_runs']} runs end with "
      f"another triangulation; {allg['none_failed']} stop with an error; {allg['none_invalid']} finish but fail "
      f"the exact validation; the other {allg['twins'] - allg['none_failed'] - allg['none_invalid']} finish and validate.  The weights differ "
      f"in low bits in {allg['weights_runs']} runs ({allg['changed_weights']:,} weights in all) even where the "
      f"cells are the same: double's interval ends differ from the exact ones.")
    P()
    P("| group | runs | vertices | decisions | mismatches | runs with a mismatch | exact validation failed | "
      "pumps double would change | double trusted: other cells / error / invalid (runs) | seconds |")
    P("|---|---:|---:|---:|---:|---:|---:|---:|---|---:|")
    for name, g in list(groups.items()) + [("**all**", allg)]:
        P(f"| {name} | {g['runs']} | {g['vertices']:,} | {dec(g):,} | {mis(g):,} | {g['mismatch_runs']} | "
          f"{g['invalid']} | {g['pumps_changed']:,} of {g['pumps']:,} | {g['changed_runs']} / {g['none_failed']} / "
          f"{g['none_invalid']} of {g['twins']} | {g['seconds']:.0f} |")
    P()
    P("Decisions and mismatches by kind (all groups):")
    P()
    P("| kind | decisions | mismatches |")
    P("|---|---:|---:|")
    for k, m, label in KINDS:
        n, x = allg["kinds"].get(k, [0, 0])
        P(f"| {label} (`{k}`) | {n:,} | {x:,} |")
    P()
    errors = {}
    for run, (cross, none, changed) in zip(runs, results):
        for mode, f in (("cross", cross), ("none", none)):
            if f is not None and f["rc"] != 0:
                errors.setdefault((mode, f["error"]), []).append(run[1])
    if errors:
        P("Runs that ended with an error (mode, last line of stderr, inputs):")
        P()
        for (mode, e), names in sorted(errors.items()):
            P(f"- `--check {mode}`: {e} — {len(names)} runs ({', '.join(sorted(set(names)))})")
        P()
    P("Groups: *periodic random* — `sliverkit points --n N --rho0 1 --generator G` for G in uniform, jittered, "
      "bcc and N in " + ", ".join(sorted({r[1][1] for r in refinements}, key=int)) + ", each set then through "
      "`sliverkit exude --points` under every criterion (sigma, zeta, sine) and order (input, random, worst-first); "
      "*periodic degenerate* — the sets of tests/support/degenerate_sets.py (cubic and FCC lattices, BCC, "
      "ulp pairs, ulp from the faces, many binades) through `sliverkit exude --points`; *bounded* — "
      "`sliverkit mesh` on the small data sets of experiments/datasets.sh (B → I → R → X, X cross-checked). "
      "Per-run rows: `experiments/soak/runs.csv`.")
    tmp = a.report + ".tmp"
    with open(tmp, "w") as f:
        f.write(out.getvalue())
    os.replace(tmp, a.report)
    print(out.getvalue())
    return 0 if allg["invalid"] == 0 else 1


if __name__ == "__main__":
    sys.exit(main())
