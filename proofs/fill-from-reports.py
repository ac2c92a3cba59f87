#!/usr/bin/env python3
# SPDX-License-Identifier: MIT
# The numbers of proofs/claimNN.md, proofs/sliver-theorem.md and README.md's report excerpts come from the committed reports,
# not from hand copies (issue 15: every number in proofs/*.md is produced by a command the file
# names).  A block
#   <!-- from proofs/EMPIRICAL.md rows "^\| 6 " -->
#   ... (generated) ...
#   <!-- /from -->
# is replaced by the rows of the report's Markdown tables that match the regular expression
# (after "| "), each under its table's header and grouped by the report's "## " / "### "
# heading, and a line naming the report and its code revision stamp.  A block
#   <!-- from proofs/TIGHTNESS.md section "Claim 3:" -->
# copies the tables of the report's "## " section whose heading contains the text.
# Text outside the blocks is hand-written and states no measured number.
#   proofs/fill-from-reports.py           rewrite the files in place (atomically)
#   proofs/fill-from-reports.py --check   exit 1 if a block is not what the reports give (CI)
import os, re, sys, tempfile

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
FILES = [os.path.join("proofs", f) for f in sorted(os.listdir(os.path.join(ROOT, "proofs")))
         if re.match(r"(claim\d\d|sliver-theorem)\.md$", f)] + ["README.md"]
BLOCK = re.compile(r'<!-- from (\S+) (rows|section) "((?:[^"\\]|\\.)*)" -->\n.*?<!-- /from -->', re.S)


def stamp(text):
    m = re.search(r"[Cc]ode revision `([^`]+)`", text)
    return m.group(1) if m else None


def tables(text):
    """(heading path, header lines, rows) of every Markdown table of a report."""
    out, heading, sub = [], "", ""
    lines = text.split("\n")
    i = 0
    while i < len(lines):
        line = lines[i]
        if line.startswith("## "):
            heading, sub = line[3:].strip(), ""
        elif line.startswith("### "):
            sub = line[4:].strip()
        if line.startswith("|") and i + 1 < len(lines) and re.match(r"^\|[-| :]+\|\s*$", lines[i + 1]):
            header = [line, lines[i + 1]]
            rows = []
            i += 2
            while i < len(lines) and lines[i].startswith("|"):
                rows.append(lines[i])
                i += 1
            out.append((heading, sub, header, rows))
            continue
        i += 1
    return out


def render(report, kind, pattern):
    path = os.path.join(ROOT, report)
    if not os.path.exists(path):
        sys.exit(f"fill-from-reports.py: {report} does not exist")
    text = open(path).read()
    rev = stamp(text)
    if rev is None:
        sys.exit(f"fill-from-reports.py: {report} has no code revision stamp")
    parts = []
    if kind == "rows":
        rx = re.compile(pattern)
        for heading, sub, header, rows in tables(text):
            hit = [r for r in rows if rx.search(r)]
            if not hit:
                continue
            title = heading + (f" — {sub}" if sub else "")
            parts.append((f"*{title}*\n\n" if title else "") + "\n".join(header + hit))  # a table under no heading: none
        what = f'the rows matching `{pattern}`'
    else:
        for heading, sub, header, rows in tables(text):
            if pattern in heading:
                parts.append("\n".join(header + rows))
        what = f'the tables of its section "{pattern}"'
    if not parts:
        sys.exit(f'fill-from-reports.py: {report} has no {kind} matching "{pattern}"')
    intro = (f"From `{report}` (code revision `{rev}`; regenerate it with the command it names), {what}; "
             f"copied by `proofs/fill-from-reports.py`:")
    return intro + "\n\n" + "\n\n".join(parts)


def fill(text):
    def one(m):
        report, kind, pattern = m.group(1), m.group(2), m.group(3).replace('\\"', '"')
        return f'<!-- from {report} {kind} "{m.group(3)}" -->\n{render(report, kind, pattern)}\n<!-- /from -->'
    return BLOCK.sub(one, text)


def main():
    check = "--check" in sys.argv[1:]
    stale = []
    for f in FILES:
        path = os.path.join(ROOT, f)
        old = open(path).read()
        new = fill(old)
        if new == old:
            continue
        stale.append(f)
        if not check:
            fd, tmp = tempfile.mkstemp(dir=os.path.dirname(path))
            with os.fdopen(fd, "w") as out:
                out.write(new)
            os.replace(tmp, path)
    blocks = sum(len(BLOCK.findall(open(os.path.join(ROOT, f)).read())) for f in FILES)
    if check:
        for f in stale:
            print(f"FAIL - {f}: a block differs from its report; run proofs/fill-from-reports.py")
        print(f"# {len(FILES)} files, {blocks} blocks, {len(stale)} out of date")
        sys.exit(1 if stale else 0)
    print(f"# {len(FILES)} files, {blocks} blocks, {len(stale)} rewritten")


if __name__ == "__main__":
    main()
