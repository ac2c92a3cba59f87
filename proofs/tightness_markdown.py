#!/usr/bin/env python3
# SPDX-License-Identifier: MIT
# Renders `sliverkit claims --search --json` as the tables of proofs/TIGHTNESS.md (called by
# proofs/regenerate-tightness.sh): one row per bound and (rho0, omega0) grid point, each
# maximum with its argument and the closed form beside it (src/claims/closed_forms.hpp); no
# maximum pooled over the grid.
import json, sys

def num(x):
    if x is None: return "-"
    if isinstance(x, str): return x
    return f"{x:.7g}"

def table(w, head, rows):
    w("| " + " | ".join(head) + " |")
    w("|" + "---|" * len(head))
    for r in rows: w("| " + " | ".join(str(x) for x in r) + " |")

def search_row(r):
    cf = r.get("closed_form")
    if isinstance(cf, dict):
        val, formula = num(cf["value"]), cf["formula"] + ("" if cf["maximality"] == "proved" else " (maximality numerical)")
        gap = "-" if r.get("relative_gap") is None else f"{r['relative_gap']:.1e}"
    else:
        val, formula, gap = "none known", "-", "-"
    return [f"`{r['bound']}`", r["role"], r["rho0"], r["omega0"], num(r["sup_ratio"]), r["status"], val, gap,
            formula.replace("|", "&#124;"), f"{r['evaluations']} ({r['climbs']})"]

def main():
    j = json.load(open(sys.argv[1]))
    out = []
    w = out.append
    w(f"Seed {j['seed']}, {j['samples_per_point']} samples and {j['iterations']} search evaluations per bound and "
      f"grid point; rho0 in {{{j['rho0']}}}, omega0 in {{{j['omega0']}}}; held_tight means sup LHS/RHS >= {j['tight_ratio']}.")
    for c in j["claims"]:
        w("")
        w(f"## Claim {c['claim']}: {c['title']} — {c['status']}")
        w("")
        w(c["statement"].replace("|", "&#124;"))
        w("")
        if c.get("status_detail"): w(f"Status detail: {c['status_detail']}.")
        w("")
        w("Sampler (every step, exact): sup LHS/RHS over the grid, with the grid point attaining it.")
        w("")
        table(w, ["step", "role", "held", "violated", "undecided", "sup LHS/RHS", "at", "status"],
              [[f"`{s['id']}`", s["role"], s["held"], s["violations"], s["undecided"], num(s["sup_ratio"]),
                f"rho0 = {s['sup_at']['rho0']}, omega0 = {s['sup_at']['omega0']}" if s.get("sup_at") else "-",
                s["status"]] for s in c["steps"]])
        if c.get("search"):
            w("")
            w("Search (random and hard-case starts, every candidate exact), per grid point, beside the closed form:")
            w("")
            table(w, ["bound", "role", "rho0", "omega0", "search sup LHS/RHS", "status", "closed form",
                      "search/closed - 1", "formula", "evaluations (climbs)"], [search_row(r) for r in c["search"]])
    print("\n".join(out))

main()
