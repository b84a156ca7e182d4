"""How much of the continuum model's P error each closure term explains (docs/closure.md).

Usage: closure-explain.py VGAS OUT CASE ...
For each case (OUT/CASE/closure.json from `vgas closure`, OUT/CASE/args the scene's --set
arguments), runs the cycle-resolved continuum model with one closure at a time scaled by what the
closure test measured ([hydro] closure_scale: the integrated ratio measured / closure, or for a term
that crosses zero the best constant scale), then with all of them, and prints the markdown table of
P against the particles'. A constant scale only approximates "the term replaced by its measured
value": the measured ratio varies over height and phase.
"""
import json
import os
import subprocess
import sys
import tempfile

SCALES = [  # (closure_scale key, where its measured factor is in closure.json)
    ("pressure", ("terms", "normal_stress", "integrated")),
    ("viscosity", ("terms", "stress_difference", "best_scale")),
    ("heat_flux", ("terms", "heat_flux", "best_scale")),
    ("cooling", ("terms", "cooling", "integrated")),
    ("piston_loss", ("walls", "piston_loss")),
    ("lid_loss", ("walls", "lid_loss")),
]


def factor(level, where):
    if where[0] == "walls":
        v = level["walls_summed"][where[1]]["ratio"]["value"]  # each window at its own fields
    else:
        v = level[where[0]][where[1]][where[2]]
        v = v["value"] if isinstance(v, dict) else v
    return v if v is not None and 0.01 < v < 100 else None


def hydro_P(vgas, args, scales, model="cycle"):
    """P of the continuum level, or None when it failed or fell back to another model."""
    with tempfile.TemporaryDirectory() as tmp:
        out = os.path.join(tmp, "hydro.json")
        cmd = [vgas, "run", "--level", "hydro", "--quiet", "--json", out, "--set", f"hydro.model={model}"] + args
        for key, value in scales:
            cmd += ["--set", f"hydro.closure_scale.{key}={value:.6g}"]
        r = subprocess.run(cmd, capture_output=True, text=True)
        if r.returncode not in (0, 1) or not os.path.exists(out):
            return None
        try:
            j = json.load(open(out))
        except ValueError:
            return None
    if not j.get("complete", False) or "in place of" in j.get("messages", {}).get("model", ""):
        return None  # no periodic state, or the steady model in place of the failed cycle-resolved one
    return j["observables"]["P"]["value"]


def main():
    vgas, out, cases = sys.argv[1], sys.argv[2], sys.argv[3:]
    head = ("| case | P particles | hydro | " + " | ".join(f"× {k}" for k, _ in SCALES) +
            " | all | anisotropic model |")
    print(head)
    print("|" + "---|" * (head.count("|") - 1))
    for c in cases:
        path = os.path.join(out, c, "closure.json")
        if not os.path.exists(path):
            continue
        j = json.load(open(path))
        args = open(os.path.join(out, c, "args")).read().split()
        level = j["levels"]["particles"]
        P = j["observables"]["particles"]["P"]["value"]
        base = hydro_P(vgas, args, [])
        cells = [f"{P:.3g}", f"{base:.3g} ({100 * (base / P - 1):+.0f}%)" if base else "—"]
        chosen = []
        for key, where in SCALES:
            k = factor(level, where)
            if k is None:
                cells.append("—")
                continue
            chosen.append((key, k))
            p = hydro_P(vgas, args, [(key, k)])
            cells.append(f"{k:.2f}: {100 * (p / P - 1):+.0f}%" if p else f"{k:.2f}: failed")
        p = hydro_P(vgas, args, chosen)
        cells.append(f"{100 * (p / P - 1):+.0f}%" if p else "failed")
        a = hydro_P(vgas, args, [], model="anisotropic")
        cells.append(f"{a:.3g} ({100 * (a / P - 1):+.0f}%)" if a else "failed")
        print(f"| {c} | " + " | ".join(cells) + " |")


main()
