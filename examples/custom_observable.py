"""A custom observable from the profiles: the bed's centre of mass and its oscillation through
the piston cycle, with two checks of the arrays against what vgas measures itself.

    PYTHONPATH=build/python /usr/bin/python3 examples/custom_observable.py [--quick] [--out DIR]

From the time-averaged profile n(z) (1/m^2, bins of width dz) and the phase-resolved ones:
  N_profile = L sum_b n_b dz          the disks in the box: the scene's N (every disk is always
                                      between the piston's lowest position and the lid);
  T_mean    = sum_b n_b T_b / sum_b n_b   (over bins a disk reached) the temperature about the
                                      time-averaged flow, which keeps the bed's coherent oscillation;
  T_phases  = the same over the phase bins, about each phase bin's own flow: at most T_mean (a finer
              split of the same samples), and above vgas's T_bed (thermal about the flow at 16 fixed
              phases; docs/physics.md §3.4) by the flow each of the few phase bins averages over;
  z_cm(k)   = sum_b z_b n_kb / sum_b n_kb in each phase bin k, and its peak-to-peak swing.
Writes DIR/custom_observable.png.
"""
import argparse
import os

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

import vgas  # noqa: E402


def bed_observables(result):
    """The custom observables of one particle or DSMC result with profiles and phase bins."""
    p = result.profile
    dz = p.z[1] - p.z[0]
    width = result.scene.values()["box"]["width"]
    ph = result.phase_profiles
    n = ph["n"]
    z_cm = (n * ph.z).sum(axis=1) / n.sum(axis=1)
    return {
        "N_profile": width * p["n"].sum() * dz,
        # T is undefined (NaN) where no disk ever was: those bins carry no weight.
        "T_mean": (p["n"] * p["T"])[p["n"] > 0].sum() / p["n"].sum(),
        "T_phases": (n * ph["T"])[n > 0].sum() / n.sum(),
        "phase": ph.phase,
        "z_cm": z_cm,
        "z_cm_swing": z_cm.max() - z_cm.min(),
    }


def main(argv=None):
    args = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    args.add_argument("--quick", action="store_true")
    args.add_argument("--out", default="results/examples")
    a = args.parse_args(argv)
    os.makedirs(a.out, exist_ok=True)
    scene = vgas.Scene(overrides={"measure.profiles.phase_bins": 10, "measure.clustering": False})
    if a.quick:
        scene.set("run.cycles", 20).set("run.transient", 5)
    r = vgas.run(scene)
    obs = bed_observables(r)
    N = scene.check()["N"]
    print(f"N from the profile: {obs['N_profile']:.6f} (the scene's N: {N})")
    print(f"T about the time-averaged flow: {obs['T_mean']:.6e} J, about each of the {len(obs['phase'])} phase bins' "
          f"flow: {obs['T_phases']:.6e} J (vgas's T_bed, at 16 fixed phases: {r['T_bed']})")
    print(f"z_cm swings by {obs['z_cm_swing'] * 1000:.2f} mm through the cycle "
          f"(piston stroke {scene.values()['piston']['stroke'] * 1000:g} mm)")
    fig, (left, right) = plt.subplots(1, 2, figsize=(9, 3.8))
    left.plot(r.profile["n"] * 1e-4, r.profile.z * 100)
    left.axhline(np.average(r.profile.z, weights=r.profile["n"]) * 100, ls="--", color="grey", label="z_cm")
    left.set_xlabel("n (1/cm²), time average")
    left.set_ylabel("z (cm)")
    left.legend()
    right.plot(obs["phase"], obs["z_cm"] * 100, "o-")
    right.set_xlabel("piston phase")
    right.set_ylabel("z_cm (cm)")
    fig.tight_layout()
    png = os.path.join(a.out, "custom_observable.png")
    fig.savefig(png, dpi=100)
    print("wrote", png)
    return obs


if __name__ == "__main__":
    main()
