"""theta(n) for two restitution laws: the exponents of P ~ V^theta (and N_c, T_total) from a
frequency scan at each n, with the paper's velocity-dependent r(v) and with a constant r.

    PYTHONPATH=build/python /usr/bin/python3 examples/theta_two_laws.py [--quick] [--out DIR]

Writes DIR/theta_two_laws.png (and DIR/theta_<law>.h5, the scans, which a second call resumes).
--quick: 2 layers x 3 frequencies x 20 cycles, a few seconds; without it 6 x 6 points of 200
cycles (the paper's range of n, about 10 minutes on 2 cores).
"""
import argparse
import os

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

import vgas  # noqa: E402

LAWS = {
    "velocity-dependent": {"restitution": {"law": "velocity-dependent", "r0": 0.95, "v0": 0.3}},
    "constant r = 0.9": {"restitution": {"law": "constant", "r": 0.9}},
}
OBSERVABLES = [("P", "P (lid pressure)"), ("N_c", "N_c (lid collisions)"), ("T_total", "T_total")]


def main(argv=None):
    args = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    args.add_argument("--quick", action="store_true")
    args.add_argument("--out", default="results/examples")
    a = args.parse_args(argv)
    os.makedirs(a.out, exist_ok=True)
    layers, freq, cycles = ([1, 2], [15, 20, 25], 20) if a.quick else ([0.5, 1, 1.5, 2, 2.5, 3], [10, 14, 18, 22, 26, 30], 200)
    fig, axes = plt.subplots(1, len(OBSERVABLES), figsize=(12, 3.8), sharex=True)
    for (law, section), marker in zip(LAWS.items(), "os"):
        scene = vgas.Scene(dict(section, run={"cycles": cycles, "transient": 50 if not a.quick else 5}),
                           overrides={"measure.clustering": False})
        stem = law.split()[0]
        s = vgas.scan(scene, layers=layers, freq=freq, out=os.path.join(a.out, f"theta_{stem}.h5"))
        for ax, (name, label) in zip(axes, OBSERVABLES):
            t = s.fit("particles", name)
            ok = t["is_power_law"]
            ax.errorbar(t["layers"][ok], t["theta"][ok], yerr=t["theta_err"][ok], fmt=marker + "-", label=law, capsize=3)
            ax.plot(t["layers"][~ok], t["theta"][~ok], marker, mfc="none", color=ax.lines[-1].get_color())
            ax.set_title(f"theta of {label}")
            ax.set_xlabel("layers n")
        print(f"{law}: theta(P) =", ", ".join(f"{th:.3f}±{e:.3f} (n={n:g})" for n, th, e in
                                            zip(*(s.fit("particles", "P")[k] for k in ("layers", "theta", "theta_err")))))
    axes[0].set_ylabel("theta  (X ~ V^theta)")
    axes[0].legend(fontsize=8)
    fig.suptitle("particle level; hollow: no power law (max |ln residual| > 0.25)", fontsize=9)
    fig.tight_layout()
    png = os.path.join(a.out, "theta_two_laws.png")
    fig.savefig(png, dpi=110)
    print("wrote", png)
    return png


if __name__ == "__main__":
    main()
