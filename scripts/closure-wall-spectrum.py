#!/usr/bin/env python3
"""Where a wall's energy arrives, in impact speed: the measured impact spectra of `vgas closure`
against a Gaussian of the normal velocity with the moments (n, u_z, T_z) of the bin beside the wall,
window by window (docs/closure.md, "What the test finds"). Prints a markdown table; with --figure CASE_DIR, also
draws that case's spectra (energy brought per decade of impact speed, measured and Gaussian).

Usage: scripts/closure-wall-spectrum.py OUT CASE [CASE ...] [--figure CASE PNG]
"""
import sys

import h5py
import numpy as np

trapezoid = getattr(np, "trapezoid", None) or np.trapz


def half_range_flux(n, u, s, w):
    """Impacts per wall length, time and unit impact speed w for a Gaussian of the normal velocity
    toward the wall with mean u and spread s: n w f(w)."""
    return n * w * np.exp(-0.5 * ((w - u) / s) ** 2) / (np.sqrt(2 * np.pi) * s)


def case_rows(path):
    f = h5py.File(path, "r")
    g = f["particles/closure"]
    a = g.attrs
    m, width, bins = a["mass"], a["width"], int(a["bins"])
    dz_lab = (a["z_hi"] - a["z_lo"]) / bins
    dz_piston, K = a["near_piston_width"], int(a["near_piston_bins"])
    edges = g["impact_speed_edges"][()]
    nbins = len(edges) - 1
    centres = np.sqrt(edges[1:] * edges[:-1])
    fine = np.geomspace(edges[0], edges[-1], 20 * nbins)
    out = {}
    for wall in ("piston", "lid"):
        meas_spec = np.zeros(nbins)
        pred_spec = np.zeros(nbins)
        meas_total = pred_total = 0.0
        fast_meas = fast_pred = 0.0
        for key in sorted((k for k in g.keys() if k.isdigit() and k != "0"), key=int):
            s = g[key]
            time = s["time"][()].sum()
            brought = s[wall + "_spectrum_brought"][()].reshape(-1, nbins).sum(axis=0) / (time * width)
            if wall == "lid":
                pre, k, dz = "", bins - 1, dz_lab
                stride = bins
            else:
                pre, k, dz = "piston_frame_", 0, dz_piston
                stride = K
            w = s[pre + "w"][()].reshape(-1, stride)[:, k].sum()
            wvz = s[pre + "w_vz"][()].reshape(-1, stride)[:, k].sum()
            wvz2 = s[pre + "w_vz2"][()].reshape(-1, stride)[:, k].sum()
            if w <= 0:
                continue
            n = w / (time * width * dz)
            u = wvz / w
            Tz_m = wvz2 / w - u * u
            toward = u if wall == "lid" else -u
            spread = np.sqrt(max(Tz_m, 1e-30))
            flux = half_range_flux(n, toward, spread, fine)
            e = 0.5 * m * fine ** 2 * flux
            # Energy brought per bin of the spectrum: integrate the Gaussian over each bin.
            pred = np.array([trapezoid(e[(fine >= lo) & (fine < hi)], fine[(fine >= lo) & (fine < hi)])
                             for lo, hi in zip(edges[:-1], edges[1:])])
            frac = time / g["0"]["time"][()].sum()  # the window's share of the cycle
            meas_spec += frac * brought
            pred_spec += frac * pred
            meas_total += frac * brought.sum()
            pred_total += frac * pred.sum()
            fast = centres > max(toward, 0) + 3 * spread
            fast_meas += frac * brought[fast].sum()
            fast_pred += frac * pred[fast].sum()
        out[wall] = dict(ratio=meas_total / pred_total, fast_meas=fast_meas / meas_total,
                         fast_pred=fast_pred / pred_total, centres=centres, meas=meas_spec, pred=pred_spec)
    return out


def main(argv):
    figure = None
    if "--figure" in argv:
        i = argv.index("--figure")
        figure = (argv[i + 1], argv[i + 2])
        argv = argv[:i] + argv[i + 3:]
    out, cases = argv[0], argv[1:]
    print("| case | piston: energy brought, measured / Gaussian(n, u, T_z) | share above u + 3 sqrt(T_z/m): measured / Gaussian "
          "| lid: energy brought, measured / Gaussian | share above: measured / Gaussian |")
    print("|---|---|---|---|---|")
    for c in cases:
        r = case_rows(f"{out}/{c}/closure.h5")
        p, l = r["piston"], r["lid"]
        print(f"| {c} | {p['ratio']:.2f} | {p['fast_meas']:.2f} / {p['fast_pred']:.3f} | {l['ratio']:.2f} | "
              f"{l['fast_meas']:.2f} / {l['fast_pred']:.3f} |")
    if figure:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
        r = case_rows(f"{out}/{figure[0]}/closure.h5")
        fig, axes = plt.subplots(1, 2, figsize=(10, 4))
        for ax, wall in zip(axes, ("piston", "lid")):
            d = r[wall]
            per_decade = 10.0  # the spectrum's bins per decade
            ax.step(d["centres"], d["meas"] * per_decade, where="mid", label="particles (measured)")
            ax.step(d["centres"], d["pred"] * per_decade, where="mid", label="Gaussian with the bin's n, u_z, T_z")
            ax.set_xscale("log")
            ax.set_yscale("log")
            top = max(d["meas"].max(), d["pred"].max()) * per_decade
            ax.set_ylim(top * 1e-4, top * 3)
            shown = d["centres"][(d["meas"] + d["pred"]) * per_decade > top * 1e-4]
            ax.set_xlim(shown.min() / 2, shown.max() * 2)
            ax.set_xlabel("impact speed relative to the wall (m/s)")
            ax.set_title(f"{wall}: energy brought per decade of impact speed")
            ax.legend(fontsize=8)
        for ax in axes:
            ax.set_ylabel("W/m per decade")
        fig.suptitle(f"closure study, case {figure[0]} (cycle average of 16 windows)")
        fig.tight_layout()
        fig.savefig(figure[1], dpi=110)


if __name__ == "__main__":
    main(sys.argv[1:])
