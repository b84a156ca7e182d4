"""A phase-resolved profile plot from a comparison: the density n(z) of the particle level and of
DSMC in each of 8 bins of the piston phase, and the bed's centre of mass z_cm through the cycle.

    PYTHONPATH=build/python /usr/bin/python3 examples/phase_profiles.py [--quick] [--out DIR]

Writes DIR/phase_profiles.png. The scene is the default one (n = 2, f = 20 Hz); --quick runs 20
cycles instead of its 200.
"""
import argparse
import os

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

import vgas  # noqa: E402

STYLE = {"particles": "-", "dsmc": "--", "hydro": ":"}


def main(argv=None):
    args = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    args.add_argument("--quick", action="store_true")
    args.add_argument("--out", default="results/examples")
    a = args.parse_args(argv)
    os.makedirs(a.out, exist_ok=True)
    scene = vgas.Scene(overrides={"run.cycles": 20, "run.transient": 5} if a.quick else {})
    c = vgas.compare(scene, levels=["particles", "dsmc"])
    phases = c.phases
    fig, axes = plt.subplots(2, 5, figsize=(14, 6), sharey=True)
    panels = axes.flat
    for k, phase in enumerate(phases["phase"]):
        ax = next(panels)
        for level, r in c.results.items():
            p = r.phase_profiles
            ax.plot(p["n"][k] * 1e-4, p.z * 100, STYLE[level], label=level)
        ax.set_title(f"phase {p.phase_lo[k]:.3g}-{p.phase_hi[k]:.3g}", fontsize=9)
        ax.set_xlabel("n (1/cm²)")
    axes[0, 0].set_ylabel("z (cm)")
    axes[1, 0].set_ylabel("z (cm)")
    axes[0, 0].legend(fontsize=8)
    ax = next(panels)
    for level, z in phases["z_cm"].items():
        ax.plot(phases["phase"], z * 100, STYLE[level] + "o", label=level)
    ax.set_title("centre of mass", fontsize=9)
    ax.set_xlabel("piston phase")
    for rest in panels:
        rest.axis("off")
    fig.suptitle(f"n(z) through the piston cycle, {c.scene.source} (reference {c.reference})", fontsize=10)
    fig.tight_layout()
    png = os.path.join(a.out, "phase_profiles.png")
    fig.savefig(png, dpi=100)
    for level, d in phases["n_distance"].items():
        print(f"{level}: L1 distance of n(z) to {c.reference} per phase bin:", " ".join(f"{x:.3f}" for x in d))
    print("wrote", png)
    return png


if __name__ == "__main__":
    main()
