#!/usr/bin/env python3
# SPDX-License-Identifier: MIT
# Field-by-field comparison of the JSON outputs of two golden runs (scripts/golden_outputs.sh):
# for every JSON file (and JSON stdout, *.out) present in both directories, the fields only in
# A (removed), only in B (added) and in both with another value (changed), with array indices
# folded to [] so a field is counted once per file.  Timing and revision fields are left out,
# as in the golden comparison.  With --map OLD=NEW (repeatable; '.'-separated paths, matched as
# suffixes; '*' stands for one field name and is carried over), every removed field OLD must reappear as NEW beside it with the same value.
#   scripts/json_field_diff.py DIR_A DIR_B [--map OLD=NEW ...]
import json, os, re, sys
from collections import defaultdict

timing = re.compile(r"seconds|revision|_over_delaunay|git_rev")

def load(path):
    raw = open(path, "rb").read()
    if path.endswith(".out"):
        body, _, tail = raw.rstrip(b"\n").rpartition(b"\n")
        raw = body if tail.startswith(b"exit ") else raw
    try:
        return json.loads(raw)
    except Exception:
        return None

def flatten(x, prefix, out):
    if isinstance(x, dict):
        for k, v in x.items():
            if not timing.search(k):
                flatten(v, prefix + (k,), out)
    elif isinstance(x, list) and x and all(isinstance(v, (dict, list)) for v in x):
        for i, v in enumerate(x):
            flatten(v, prefix + (i,), out)
    else:
        out[prefix] = x

def fold(p):
    return ".".join("[]" if isinstance(k, int) else k for k in p)

def main():
    args = sys.argv[1:]
    maps = [a.split("=", 1) for a in args[2:] if "=" in a]
    a_dir, b_dir = args[0], args[1]
    removed, added, changed = defaultdict(set), defaultdict(set), defaultdict(set)
    map_checked, map_failed = defaultdict(int), []
    files = 0
    for root, _, names in os.walk(a_dir):
        for n in sorted(names):
            pa = os.path.join(root, n)
            rel = os.path.relpath(pa, a_dir)
            pb = os.path.join(b_dir, rel)
            if not (n.endswith(".json") or n.endswith(".out")) or not os.path.exists(pb):
                continue
            ja, jb = load(pa), load(pb)
            if ja is None or jb is None:
                continue
            files += 1
            fa, fb = {}, {}
            flatten(ja, (), fa)
            flatten(jb, (), fb)
            for p in fa.keys() - fb.keys():
                removed[fold(p)].add(rel)
                for old, new in maps:
                    o = tuple(old.split("."))
                    tail = p[-len(o):]
                    if len(tail) == len(o) and all(a == b or a == "*" for a, b in zip(o, tail)):
                        star = [b for a, b in zip(o, tail) if a == "*"]
                        q = p[:-len(o)] + tuple(star.pop(0) if c == "*" else c for c in new.split("."))
                        if q in fb and fb[q] == fa[p]:
                            map_checked[old] += 1
                        else:
                            map_failed.append(f"{rel}: {fold(p)} = {fa[p]!r} -> {fold(q)} = {fb.get(q, '(absent)')!r}")
            for p in fb.keys() - fa.keys():
                added[fold(p)].add(rel)
            for p in fa.keys() & fb.keys():
                if fa[p] != fb[p]:
                    changed[fold(p)].add(rel)
    print(f"{files} JSON outputs compared field by field")
    for title, d in (("removed", removed), ("added", added), ("changed value", changed)):
        print(f"\n{title}: {len(d)} fields" + (" (none)" if not d else ""))
        for k in sorted(d):
            print(f"  {k}  [{len(d[k])} files]")
    if maps:
        print("\nremoved fields mapped to new ones with the same value:")
        for old, new in maps:
            print(f"  {old} -> {new}: {map_checked[old]} values equal")
        for f in map_failed:
            print("  MISMATCH " + f)
    def mapped(k):
        parts = k.split(".")
        return any(len(parts) >= len(o.split(".")) and all(a == b or a == "*" for a, b in zip(o.split("."), parts[-len(o.split(".")):])) for o, _ in maps)
    unmapped = [k for k in removed if not mapped(k)]
    if maps and unmapped:
        print("  removed and not mapped: " + ", ".join(sorted(unmapped)))
    sys.exit(1 if map_failed or (maps and unmapped) or changed else 0)

main()
