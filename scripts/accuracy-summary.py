#!/usr/bin/env python3
"""The summary table of docs/accuracy-tables.md: each regime's "Errors taken apart at each level's
default" in one table, written between the file's header and its first regime. Called by
scripts/accuracy-tables after it regenerates the file; run alone it rewrites the summary of the
file as it is. Usage: scripts/accuracy-summary.py [FILE]  (default docs/accuracy-tables.md)."""
import re
import sys

HEADING = "# Errors at each level's default, every regime"


def regimes(text):
    """(name, command, {(level, observable): (statistical, transient, discretisation, model, dominant)})."""
    out = []
    for m in re.finditer(r"^# Regime (\S+) \(`([^`]*)`\)\n(.*?)(?=^# |\Z)", text, re.M | re.S):
        name, command, body = m.group(1), m.group(2).strip(), m.group(3)
        part = body.split("### Errors taken apart", 1)
        rows = {}
        if len(part) == 2:
            for line in part[1].splitlines():
                cells = [c.strip() for c in line.strip().strip("|").split("|")]
                if len(cells) == 7 and cells[0] in ("particles", "dsmc", "hydro"):
                    rows[(cells[0], cells[1])] = tuple(cells[2:])
        out.append((name, command, rows))
    return out


def cell(row):
    if row is None:
        return "–"
    statistical, transient, discretisation, model, dominant = row
    zero = {"0%", "–", "0"}
    parts = [f"stat. {statistical}"]
    if transient not in zero:
        parts.append(f"trans. {transient}")
    if discretisation not in zero:
        parts.append(f"disc. {discretisation}")
    if model not in zero and not model.startswith("0 ("):
        parts.append(f"model {model}")
    return ", ".join(parts) + f" → {dominant}"


def summary(text):
    lines = [HEADING, "",
             "Generated from the tables below. Relative errors of P and T_bed at each level's default; a transient,",
             "discretisation or model error is listed only where it is resolved (beyond 2 standard errors of the",
             "difference); → the dominant one.", "",
             "| regime | level | P | T_bed |", "|---|---|---|---|"]
    for name, command, rows in regimes(text):
        for level in ("particles", "dsmc", "hydro"):
            if (level, "P") in rows or (level, "T_bed") in rows:
                lines.append(f"| {name} (`{command}`) | {level} | {cell(rows.get((level, 'P')))} | "
                             f"{cell(rows.get((level, 'T_bed')))} |")
    return "\n".join(lines) + "\n"


def main():
    path = sys.argv[1] if len(sys.argv) > 1 else "docs/accuracy-tables.md"
    text = open(path, encoding="utf-8").read()
    first = text.find("\n# Regime ")
    if first < 0:
        sys.exit(f"{path}: no '# Regime' section; allowed: a file written by scripts/accuracy-tables")
    head = text[:first]
    if HEADING in head:
        head = head[:head.index(HEADING)].rstrip("\n") + "\n"
    new = head.rstrip("\n") + "\n\n" + summary(text) + text[first:]
    with open(path + ".tmp", "w", encoding="utf-8") as f:
        f.write(new)
    import os
    os.replace(path + ".tmp", path)


if __name__ == "__main__":
    main()
