#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# Fills the "Check" blocks of paper-constants/ERRATA.md from the kit (issue 15, deliverable 4:
# every repair argued there is a checked step): each block between
#   <!-- check E3 --> ... <!-- /check -->
# is replaced by the verdicts of the registry's repair steps of that erratum (StepRole::repair,
# `sliverkit claims --errata`) and the status of the claim they serve, and the stamp line
# (the one starting "Checked by") names the command and the code revision.  Text outside the
# blocks is hand-written and states no number of its own (the numbers of `sliverkit constants`
# aside, which the file names).  An erratum with a block but no repair step fails the script.
# Usage: paper-constants/regenerate-errata.sh [path/to/sliverkit]   (default: build/sliverkit; ~1 min)
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
root=$(cd "$here/.." && pwd)
bin=${1:-$root/build/sliverkit}
[ -x "$bin" ] || { echo "regenerate-errata.sh: $bin not found; build it first" >&2; exit 1; }
source "$root/scripts/provenance.sh"
provenance_require_clean "$0"
provenance_require_binary "$bin"

samples=2000
seed=1
cmd="sliverkit claims --errata --samples $samples --seed $seed --json"
json=$(mktemp)
out=$(mktemp)
trap 'rm -f "$json" "$out"' EXIT
"$bin" claims --errata --samples "$samples" --seed "$seed" --json >"$json"

python3 - "$json" "$here/ERRATA.md" "$out" "$cmd" "$(provenance_line "$0")" <<'PY'
import json, re, sys
jpath, mdpath, outpath, cmd, stamp = sys.argv[1:]
j = json.load(open(jpath))
rows = {}
for r in j["repairs"]:
    rows.setdefault(r["erratum"], []).append(r)
grid = "rho0 in {%s} x omega0 in {%s}" % (j["rho0"], j["omega0"])

def ratio(r):
    v, l = r["sup_ratio"], r["log10_sup_ratio"]
    if v is not None:
        return "%.7g" % v
    if isinstance(l, (int, float)):
        return "10^%.1f" % l
    return "0 (below the double range: the constant is astronomic)" if l == "-inf" else None

def block(key):
    if key not in rows:
        sys.exit("regenerate-errata.sh: ERRATA.md has a check block for %s but the kit has no repair step for it" % key)
    lines = ["* **Check** (`%s`, %s, %d samples per grid point; registry steps `%s`):" %
             (cmd, grid, j["samples_per_point"], "`, `".join(r["id"] for r in rows[key]))]
    for r in rows[key]:
        evaluated = r["held"] + r["violations"] + r["undecided"]
        s = "  * `%s` (%s): **%s**; %d of %d evaluated samples violate it" % (
            r["id"], r["statement"], r["status"], r["violations"], evaluated)
        if r["not_applicable"]:
            s += " (%d not applicable)" % r["not_applicable"]
        q = ratio(r)
        if q is not None:
            s += "; sup LHS/RHS %s" % q
            if "sup_at" in r:
                s += " at rho0 = %s, omega0 = %s" % (r["sup_at"]["rho0"], r["sup_at"]["omega0"])
        if "counterexample" in r:
            cx = r["counterexample"]
            s += "; shrunk counterexample (rho0 = %s, omega0 = %s): `%s`" % (cx["rho0"], cx["omega0"], cx["configuration"])
        lines.append(s + ".")
    claims_done = set()
    for r in rows[key]:
        if r["claim"] not in claims_done:
            claims_done.add(r["claim"])
            lines.append("  * Claim %d itself (its conclusions on the same %d samples; %d sampled configurations "
                         "missed a hypothesis and were not evaluated): %s (%s)." %
                         (r["claim"], r["samples"], r["rejected"], r["claim_status"], r["claim_status_detail"]))
    return "\n".join(lines)

md = open(mdpath).read()
seen = set()
def fill(m):
    seen.add(m.group(1))
    return "<!-- check %s -->\n%s\n<!-- /check -->" % (m.group(1), block(m.group(1)))
md = re.sub(r"<!-- check (E\d+) -->.*?<!-- /check -->", fill, md, flags=re.S)
missing = sorted(set(rows) - seen, key=lambda k: int(k[1:]))
if missing:
    sys.exit("regenerate-errata.sh: the kit checks %s but ERRATA.md has no block for it" % ", ".join(missing))
md, n = re.subn(r"^Checked by .*$", "Checked by `paper-constants/regenerate-errata.sh` (`%s`). %s" % (cmd, stamp), md, flags=re.M)
if n != 1:
    sys.exit("regenerate-errata.sh: ERRATA.md needs exactly one line starting 'Checked by'")
md = re.sub(r"^\*\*STALE\*\*.*\n\n", "", md, count=1, flags=re.M)  # filled: no longer stale
open(outpath, "w").write(md)
PY
chmod 644 "$out"
mv "$out" "$here/ERRATA.md"
trap 'rm -f "$json"' EXIT
echo "regenerate-errata.sh: ERRATA.md checked blocks: $(grep -c '^<!-- check ' "$here/ERRATA.md")"
