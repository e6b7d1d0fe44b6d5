#!/usr/bin/env python3
"""Debris of the steel sphere of steel_sphere_pmma_*.toml: fragments, mass distribution,
debris-cloud diameter and shape at the x-ray station (seed 000).

    steel_sphere_report.py DUMP.h5 FRAGMENTS.csv [--plot cloud.png]

DUMP.h5 is the final dump of the run (fields x, v, m, h, material, damage), FRAGMENTS.csv the
fragment table written at its end (<basename>_fragments.csv).

Fragments of the sphere. The run's table bonds particles of all materials, so a steel fragment
that still touches plate material carries PMMA mass, and the row's `material` is the one with
most of the mass. The sphere's own fragments are therefore found again here from the dump with
the run's bond definition restricted to the sphere material: two steel particles are bonded
when both have damage below the threshold and their distance is below
link_factor (h_i + h_j) / 2 (the defaults, or the attributes of <basename>_fragments.h5 when it
exists). The CSV rows whose material is the sphere's are reported alongside.

Debris cloud. The x-ray station is 80 mm past the plate's back face (assumed; the seed does not
give it). Fragments fly freely once they have left the plate, so each is moved ballistically
from the dump, x(t) = x_f + v_f (t - t_f), to the time at which the centre of mass of the sphere
material is at the station; a dump taken at that time needs no extrapolation. Reported there:

- the cloud diameter: twice the largest distance of a fragment centre from the flight axis
  (x = y = 0), plus one particle spacing for the fragments' own size, and twice the radius
  that holds 95% of the sphere's mass;
- the cloud's diameter and sag against the distance past the plate (10 to 160 mm), since a
  freely flying cloud widens linearly with the distance and the station is assumed;
- the shape: the mass-weighted mean axial position of the rim fragments (radius above half the
  largest) relative to the core (radius below a fifth of it), and the sag of the least-squares
  paraboloid z = a + b r^2 across the cloud, b R^2. A planar cloud has both small against its
  diameter; an umbrella has its rim well behind (negative) or ahead of the core.
"""
import argparse
import os

import h5py
import numpy as np
from scipy.sparse import coo_matrix
from scipy.sparse.csgraph import connected_components
from scipy.spatial import cKDTree


def bond_definition(csv_path, link_factor, damage_threshold):
    h5 = os.path.splitext(csv_path)[0] + ".h5"
    if os.path.exists(h5):
        with h5py.File(h5, "r") as f:
            return float(f.attrs["link_factor"]), float(f.attrs["damage_threshold"])
    return link_factor, damage_threshold


def fragments_of(x, h, damage, link_factor, damage_threshold):
    """Labels of the connected components of the bond graph (one label per particle)."""
    n = len(h)
    intact = np.flatnonzero(damage < damage_threshold)
    tree = cKDTree(x[intact])
    pairs = tree.query_pairs(link_factor * h[intact].max(), output_type="ndarray")
    i, j = intact[pairs[:, 0]], intact[pairs[:, 1]]
    keep = np.linalg.norm(x[i] - x[j], axis=1) < link_factor * 0.5 * (h[i] + h[j])
    graph = coo_matrix((np.ones(keep.sum()), (i[keep], j[keep])), shape=(n, n))
    return connected_components(graph, directed=False)[1]


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("dump", help="final dump, <basename>_NNNN.h5")
    ap.add_argument("fragments", help="fragment table, <basename>_fragments.csv")
    ap.add_argument("--material", type=int, default=0, help="material index of the sphere")
    ap.add_argument("--plate-back", type=float, default=3.38e-3, help="z of the plate's back face, m")
    ap.add_argument("--station", type=float, default=80e-3, help="x-ray distance past the plate, m")
    ap.add_argument("--link-factor", type=float, default=1.0)
    ap.add_argument("--damage-threshold", type=float, default=1.0)
    ap.add_argument("--plot", help="write a side view and the mass distribution to this image")
    a = ap.parse_args()

    with h5py.File(a.dump, "r") as f:
        t = float(f.attrs["time"])
        sel = f["material"][()] == a.material
        x, v = f["x"][()][sel], f["v"][()][sel]
        m, h, damage = f["m"][()][sel], f["h"][()][sel], f["damage"][()][sel]
        rho = f["rho"][()][sel]
    M = m.sum()
    dx = np.median(np.cbrt(m / rho))  # the particle spacing
    link, threshold = bond_definition(a.fragments, a.link_factor, a.damage_threshold)

    print(f"dump {a.dump}: t = {t * 1e6:.3f} us, sphere: {len(m)} particles, {M * 1e3:.4f} g")
    print(f"damage: mass fraction with D >= 1: {m[damage >= 1].sum() / M:.4f}, "
          f"D >= 0.5: {m[damage >= 0.5].sum() / M:.4f}, D > 0: {m[damage > 0].sum() / M:.4f}")

    # The sphere material's own fragments.
    label = fragments_of(x, h, damage, link, threshold)
    nf = label.max() + 1
    fm = np.bincount(label, weights=m, minlength=nf)
    fn = np.bincount(label, minlength=nf)
    fx = np.stack([np.bincount(label, weights=m * x[:, k], minlength=nf) for k in range(3)], 1) / fm[:, None]
    fv = np.stack([np.bincount(label, weights=m * v[:, k], minlength=nf) for k in range(3)], 1) / fm[:, None]
    order = np.argsort(-fm)
    print(f"sphere fragments (bond graph of the sphere material, link {link}, D < {threshold}): "
          f"{nf}, of which {np.count_nonzero(fn > 1)} of two or more particles")
    print("  largest: " + ", ".join(f"{fm[k] / M:.4f} ({fn[k]} p)" for k in order[:5]) + " of the sphere mass")

    # The run's table, rows of the sphere material.
    csv = np.genfromtxt(a.fragments, delimiter=",", names=True)
    rows = csv[csv["material"] == a.material]
    big = np.sort(rows["mass_kg"])[::-1]
    print(f"fragment table {a.fragments}: {len(rows)} rows of material {a.material} "
          f"(of {len(csv)}); largest {big[0] / M:.4f} of the sphere mass, total "
          f"{rows['mass_kg'].sum() / M:.4f} (above 1: bonded plate material counted in)")

    # Cumulative count N(>= mass): the pieces of two or more particles, and the single particles
    # (fully damaged or isolated: debris below the resolution) apart.
    pieces, dust = fn > 1, fn == 1
    print(f"pieces of two or more particles: {np.count_nonzero(pieces)} "
          f"({fm[pieces].sum() / M:.4f} of the sphere mass); single particles: "
          f"{np.count_nonzero(dust)} ({fm[dust].sum() / M:.4f}); Grady's estimate for the "
          f"experiment at 4.57 km/s: about 440 fragments, one per {M / 440 / np.median(m):.1f} "
          f"particles of this resolution")
    print("mass distribution of the pieces of two or more particles, N(>= m):")
    if pieces.any():
        lo, hi = fm[pieces].min(), fm[pieces].max()
        qs = np.logspace(np.log10(lo), np.log10(hi), 7) if hi > lo * (1 + 1e-9) else [hi]
        for q in qs:
            print(f"  m >= {q:.3e} kg ({q / M:.2e} of the sphere): "
                  f"{np.count_nonzero(fm[pieces] >= q * (1 - 1e-12))}")

    def cloud(distance):
        """The fragments carried ballistically to `distance` past the plate's back face."""
        zc, vc = (fm * fx[:, 2]).sum() / M, (fm * fv[:, 2]).sum() / M
        target = a.plate_back + distance
        dt = (target - zc) / vc
        xs = fx + fv * dt
        r = np.hypot(xs[:, 0], xs[:, 1])
        zrel = xs[:, 2] - target
        r_max = r.max()
        o = np.argsort(r)
        r95 = r[o][np.searchsorted(np.cumsum(fm[o]) / M, 0.95)]
        w = np.sqrt(fm)
        A = np.stack([np.ones_like(r), r**2], 1)
        sag = np.linalg.lstsq(A * w[:, None], zrel * w, rcond=None)[0][1] * r_max**2
        return dict(t=t + dt, dt=dt, xs=xs, r=r, zrel=zrel, r_max=r_max, r95=r95, sag=sag,
                    target=target, zc=zc, vc=vc, diameter=2 * r_max + dx)

    # At the station.
    c = cloud(a.station)
    dt, xs, r, zrel, r_max, target = c["dt"], c["xs"], c["r"], c["zrel"], c["r_max"], c["target"]
    kind = "no extrapolation" if abs(dt) < 1e-9 else (
        f"ballistic extrapolation by {dt * 1e6:+.2f} us from the dump")
    print(f"centre of mass of the sphere material: z = {c['zc'] * 1e3:.2f} mm, "
          f"v_z = {c['vc']:.1f} m/s; at {a.station * 1e3:.0f} mm past the plate at "
          f"t = {c['t'] * 1e6:.2f} us ({kind})")
    print(f"debris-cloud diameter: {c['diameter'] * 1e3:.1f} mm (largest radius of a fragment "
          f"centre, plus one spacing {dx * 1e3:.3f} mm); 95% of the mass within a diameter of "
          f"{2 * c['r95'] * 1e3:.1f} mm")

    # Shape: rim against core, and the sag of a paraboloid fit.
    rim, core = r > 0.5 * r_max, r < 0.2 * r_max
    z_rim = (fm[rim] * zrel[rim]).sum() / fm[rim].sum() if rim.any() else np.nan
    z_core = (fm[core] * zrel[core]).sum() / fm[core].sum() if core.any() else np.nan
    lo, hi = np.percentile(zrel, [5, 95])
    print(f"shape: rim (r > {0.5 * r_max * 1e3:.1f} mm, {rim.sum()} fragments, "
          f"{fm[rim].sum() / M:.3f} of the mass) at {(z_rim - z_core) * 1e3:+.2f} mm from the core "
          f"(r < {0.2 * r_max * 1e3:.1f} mm); paraboloid sag over the radius {c['sag'] * 1e3:+.2f} mm; "
          f"axial extent (5-95% of fragments) {(hi - lo) * 1e3:.1f} mm; "
          f"sag / diameter {c['sag'] / c['diameter']:+.3f}")

    # The cloud against the distance flown: free flight makes the diameter grow linearly, from
    # the fragments' lateral velocities, so a diameter is only comparable at a known distance.
    # Distances the cloud passed before the dump are left out: it was not yet flying freely.
    print("the cloud against the distance past the plate (ballistic from the dump; distances "
          "passed before the dump left out):")
    print("  distance (mm)  time (us)  diameter (mm)  95% of the mass (mm)  sag / diameter")
    for d in (10e-3, 20e-3, 40e-3, 80e-3, 120e-3, 160e-3):
        k = cloud(d)
        if k["dt"] < -1e-9:
            continue
        print(f"  {d * 1e3:13.0f}  {k['t'] * 1e6:9.2f}  {k['diameter'] * 1e3:13.1f}  "
              f"{2 * k['r95'] * 1e3:20.1f}  {k['sag'] / k['diameter']:+14.3f}")

    if a.plot:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
        fig, ax = plt.subplots(1, 2, figsize=(10, 4.2))
        ax[0].scatter(xs[:, 0] * 1e3, zrel * 1e3, s=4 + 200 * fm / fm.max(), c="k", lw=0)
        ax[0].set_xlabel("x (mm)")
        ax[0].set_ylabel(f"z - {target * 1e3:.1f} mm (mm)")
        ax[0].set_aspect("equal")
        ax[0].set_title(f"side view at t = {(t + dt) * 1e6:.1f} us")
        ms = np.sort(fm)[::-1]
        ax[1].loglog(ms * 1e3, np.arange(1, len(ms) + 1), drawstyle="steps-post")
        ax[1].set_xlabel("fragment mass m (g)")
        ax[1].set_ylabel("N(>= m)")
        ax[1].set_title(f"{nf} sphere fragments")
        fig.tight_layout()
        fig.savefig(a.plot, dpi=120)
        print(f"plot: {a.plot}")


if __name__ == "__main__":
    main()
