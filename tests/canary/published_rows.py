#!/usr/bin/env python3
# SPDX-License-Identifier: MIT
# Canary rows of the committed data sets (issue 15, "staleness cannot land"): a few published
# rows of each committed report are re-run at this revision and compared exactly with what is
# committed (timing columns aside).  A change in src/ that moves a published number fails
# here until the report is regenerated (the message names the command that regenerates it).
#   tests/canary/published_rows.py SLIVERKIT [--only NAME | --skip NAME]   (NAME: sigma0, constants, empirical, tables)
# CTest runs it twice: published_rows.sh (all but tables, ~40 s) and published_tables.sh (tables, ~65 s CPU).
# The rows are chosen from the committed data, not listed here: a sweep's smallest run and
# its median run (by vertex count), the reference point of paper-constants/ and its whole
# catalog, the |S0| ~ 1000 column of EMPIRICAL.md's trend table at rho0 = 1, the tables of the
# smallest data set of TABLES.md (Permutahedron: our rows B, I, R, X, X+ of Table 1, run times masked).
import csv, io, os, re, subprocess, sys, tempfile

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
failures = []


def fail(report, what, regenerate):
    failures.append(f"FAIL - {report}: {what}; a change moved a published number: regenerate it ({regenerate})")
    print(failures[-1])


def ok(report, what):
    print(f"ok   - {report}: {what}")


def run(sk, args, **kw):
    p = subprocess.run([sk] + args, capture_output=True, text=True, **kw)
    if p.returncode != 0:
        raise RuntimeError(f"sliverkit {' '.join(args)} exited {p.returncode}: {p.stderr.strip()}")
    return p.stdout


# ---- sigma0 sweeps: experiments/sigma0/*/sigma0.csv ----

def read_sweep(path):
    comments, lines = {}, []
    with open(path) as f:
        for line in f:
            if line.startswith("# "):
                k, _, v = line[2:].rstrip("\n").partition(" ")
                comments[k] = v
            elif line.strip():
                lines.append(line)
    rows = list(csv.DictReader(io.StringIO("".join(lines))))
    return comments, rows


def option(command, name):
    words = command.split()
    return words[words.index(name) + 1] if name in words else None


def canary_sigma0(sk):
    base = os.path.join(ROOT, "experiments", "sigma0")
    for d in sorted(os.listdir(base)):
        path = os.path.join(base, d, "sigma0.csv")
        if d.endswith(".regenerating") or not os.path.exists(path):
            continue
        rel = os.path.relpath(path, ROOT)
        regen = ("experiments/sigma0/power.sh" if d == "power"
                 else f"experiments/sigma0/regenerate.sh experiments/sigma0/{d}")
        comments, rows = read_sweep(path)
        ok_rows = sorted((r for r in rows if r["status"] == "ok"),
                         key=lambda r: (int(r["vertices"]), [r[k] for k in ("rho0_target", "omega0", "n", "seed", "order")]))
        if not ok_rows:
            fail(rel, "no finished row to re-run", regen)
            continue
        picks = [ok_rows[0]] + ([ok_rows[len(ok_rows) // 2]] if len(ok_rows) > 1 else [])
        check = option(comments.get("command", ""), "--check") or "cross"
        for r in picks:
            label = f"row rho0 {r['rho0_target']}, omega0 {r['omega0']}, n {r['n']}, seed {r['seed']}, {r['order']}, {r['criterion']}"
            with tempfile.TemporaryDirectory() as tmp:
                run(sk, ["sigma0", "--rho0", r["rho0_target"], "--omega0", r["omega0"], "--n", r["n"],
                         "--generator", r["generator"], "--order", r["order"], "--criterion", r["criterion"],
                         "--seeds", "1", "--seed-base", r["seed"], "--check", check, "--out", tmp, "--quiet",
                         "--jobs", "1"])
                _, fresh = read_sweep(os.path.join(tmp, "sigma0.csv"))
            if len(fresh) != 1:
                fail(rel, f"{label}: the re-run gave {len(fresh)} rows", regen)
                continue
            moved = [f"{k} committed {r[k]!r}, now {fresh[0].get(k)!r}" for k in r
                     if not k.startswith("seconds") and fresh[0].get(k) != r[k]]
            if moved:
                fail(rel, f"{label}: " + "; ".join(moved), regen)
            else:
                ok(rel, f"{label}: every column but the timings equal ({r['vertices']} vertices)")


# ---- paper-constants/: the catalog and the reference point of the grid ----

def canary_constants(sk):
    regen = "paper-constants/regenerate.sh"
    pc = os.path.join(ROOT, "paper-constants")
    committed = open(os.path.join(pc, "constants.csv")).read()
    if run(sk, ["constants", "--list", "--format", "csv"]) == committed:
        ok("paper-constants/constants.csv", "the catalog is the same bytes")
    else:
        fail("paper-constants/constants.csv", "the catalog differs", regen)
    grid = open(os.path.join(pc, "grid.csv")).read().splitlines()
    fresh = run(sk, ["constants", "--rho0", "1", "--omega0", "0.45", "--digits", "20", "--format", "csv"]).splitlines()
    row = [l for l in grid if l.startswith("1,0.45,")]
    if fresh[0] != grid[0] or len(row) != 1 or fresh[1] != row[0]:
        fail("paper-constants/grid.csv", "the row rho0 = 1, omega0 = 0.45 differs", regen)
    else:
        ok("paper-constants/grid.csv", "the row rho0 = 1, omega0 = 0.45 (20 digits, every enclosure) is the same")
    md = open(os.path.join(pc, "grid.md")).read().splitlines()
    fresh_md = run(sk, ["constants", "--rho0", "1", "--omega0", "0.45", "--format", "markdown"]).splitlines()
    if len(fresh_md) < 3 or fresh_md[2] not in md:
        fail("paper-constants/grid.md", "the row rho0 = 1, omega0 = 0.45 differs", regen)
    else:
        ok("paper-constants/grid.md", "the row rho0 = 1, omega0 = 0.45 is the same")


# ---- proofs/EMPIRICAL.md: the |S0| ~ 1000 column of the trend table, rho0 = 1 ----

def trend_column(md_text, rho0, column):
    """{row label: cell} of the trend table of `rho0` in the column whose header is `column`."""
    block = md_text.split(f"### rho0 = {rho0}, omega0 = 0.45\n", 1)
    if len(block) < 2:
        return None
    lines = [l for l in block[1].lstrip("\n").split("\n\n", 1)[0].splitlines() if l.startswith("|")]
    if len(lines) < 3:
        return None
    head = [c.strip() for c in lines[0].strip("|").split("|")]
    if column not in head:
        return None
    k = head.index(column)
    out = {}
    for l in lines[2:]:
        cells = [c.strip() for c in re.split(r"(?<!\\)\|", l.strip().strip("|"))]
        out[cells[0]] = cells[k]
    return out


def canary_empirical(sk):
    rel, regen = "proofs/EMPIRICAL.md", "proofs/regenerate-empirical.sh"
    committed = trend_column(open(os.path.join(ROOT, rel)).read(), 1, "n ~ 1000")
    if committed is None:
        fail(rel, "no trend table with an 'n ~ 1000' column for rho0 = 1", regen)
        return
    with tempfile.TemporaryDirectory() as tmp:
        out = os.path.join(tmp, "e.md")
        run(sk, ["claims", "--empirical", "--rho0", "1", "--omega0", "0.45", "--table-n", "1000", "--trend", "1000",
                 "--seed", "1", "--out", out])
        fresh = trend_column(open(out).read(), 1, "n ~ 1000")
    if fresh is None:
        fail(rel, "the re-run printed no 'n ~ 1000' trend column", regen)
        return
    keys = [k for k in committed if not k.startswith("time")]
    moved = [f"{k!r}: committed {committed[k]!r}, now {fresh.get(k)!r}" for k in keys if fresh.get(k) != committed[k]]
    if moved:
        fail(rel, "rho0 = 1, n ~ 1000: " + "; ".join(moved), regen)
    else:
        ok(rel, f"rho0 = 1, n ~ 1000: all {len(keys)} rows of the trend column equal (time aside)")


# ---- experiments/TABLES.md: the smallest data set's tables (Table 1, Permutahedron) ----

def table_block(md_text, title):
    """The lines of section `title` ("## Table 1: Permutahedron") up to the paper's table."""
    part = md_text.split(title + "\n", 1)
    if len(part) < 2:
        return None
    body = part[1].split("\n## ", 1)[0]
    return body.split("The paper's", 1)[0]


def mask_time(line):
    """A table row with the run-time column (the 5th cell) masked."""
    cells = line.split("|")
    if len(cells) > 6 and re.search(r"\d", cells[5] or "") and re.search(r"(s|min|h) $", cells[5]):
        cells[5] = " (time) "
    return "|".join(cells)


def canary_tables(sk):
    rel, regen = "experiments/TABLES.md", "experiments/tables.sh"
    name, title = "permutahedron", "## Table 1: Permutahedron"
    committed = table_block(open(os.path.join(ROOT, rel)).read(), title)
    if committed is None:
        fail(rel, f"no section '{title}'", regen)
        return
    md_bin = os.path.join(os.path.dirname(sk), "make_datasets")
    with tempfile.TemporaryDirectory() as tmp:
        subprocess.run([md_bin, "build", "--out", tmp, "--only", name], check=True, capture_output=True)
        out = os.path.join(tmp, "T.md")
        run(sk, ["tables", name, "--data", tmp, "--paper", os.path.join(ROOT, "src", "studies", "tables_paper.json"),
                 "--runs", os.path.join(tmp, "runs"), "--out", out, "--figures", os.path.join(tmp, "fig"), "--quiet"])
        fresh = table_block(open(out).read(), title)
    rows = lambda b: [mask_time(l) for l in b.splitlines() if l.startswith("| ") and not l.startswith("| |")]
    a, b = rows(committed), rows(fresh or "")
    if a != b:
        moved = [f"committed {x!r}, now {y!r}" for x, y in zip(a, b) if x != y]
        fail(rel, f"{title[3:]}: {len(a)} rows committed, {len(b)} now; " + "; ".join(moved[:4]), regen)
    else:
        ok(rel, f"{title[3:]}: all {len(a)} rows of our tables equal (run times aside)")


def main():
    sk = os.path.abspath(sys.argv[1])
    only = sys.argv[sys.argv.index("--only") + 1] if "--only" in sys.argv else None
    skip = sys.argv[sys.argv.index("--skip") + 1] if "--skip" in sys.argv else None
    for name, f in (("sigma0", canary_sigma0), ("constants", canary_constants), ("empirical", canary_empirical),
                    ("tables", canary_tables)):
        if only in (None, name) and name != skip:
            try:
                f(sk)
            except Exception as e:  # a canary that cannot run is a failure, never a pass
                fail(name, f"the canary could not run: {e}", "see the message")
    sys.exit(1 if failures else 0)


main()
