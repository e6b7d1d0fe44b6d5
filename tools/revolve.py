#!/usr/bin/env python3
"""Revolve an axisymmetric (r-z) Shard dump into a 3D point set that ParaView shows as a solid.

    revolve.py DUMP.h5 [--sectors N] [--angle DEG] [--out OUT.h5]

Each particle of the r-z dump (a ring of radius r at height z) becomes N points at the angles
theta_k = (k + 1/2) DEG / N, k = 0..N-1, at (r cos theta, r sin theta, z): the symmetry axis is
the 3D z axis. An angle below 360 leaves a cut-away wedge open, so that the inside shows.

Fields, per point:
- scalars (rho, p, u, damage, ...) are copied from the ring;
- `m` is the ring's mass over N, so that sums over the points are the ring totals;
- `v` becomes the 3D vector (v_r cos theta, v_r sin theta, v_z);
- `x` and `coordinates` are the revolved positions;
- tensors (`stress_deviator`, ...) keep their cylindrical components (rr, zz, tt, rz, 0, 0), the
  order of the r-z dump, as does every other multi-component field.

OUT.h5 (default DUMP_revolved.h5 beside the dump) holds `coordinates` (n N, 3) and one dataset
per field, and OUT.xdmf beside it opens in ParaView (File > Open, Xdmf3 reader).
See docs/output-format.md for the dump layout.
"""
import argparse
import os
import sys

import tomllib

import h5py
import numpy as np


def revolve(dump, out, sectors, angle):
    with h5py.File(dump, "r") as f:
        if f.attrs.get("format") != "shard-dump":
            sys.exit(f"revolve.py: {dump}: not a Shard dump (no format = 'shard-dump' attribute)")
        deck = f.attrs["deck"]
        deck = deck.decode() if isinstance(deck, bytes) else str(deck)
        geometry = tomllib.loads(deck).get("run", {}).get("geometry")
        if int(f.attrs["dimension"]) != 2 or geometry != "2d-cylindrical":
            sys.exit(f"revolve.py: {dump}: not an r-z dump (geometry \"2d-cylindrical\")")
        x = f["x"][:]
        fields = {name: f[name][:] for name in f if name not in ("x", "coordinates")}
        attrs = dict(f.attrs)
    n = x.shape[0]
    theta = (np.arange(sectors) + 0.5) * np.radians(angle) / sectors
    c, s = np.cos(theta), np.sin(theta)
    r = np.repeat(x[:, 0], sectors)
    z = np.repeat(x[:, 1], sectors)
    cs, sn = np.tile(c, n), np.tile(s, n)
    with h5py.File(out, "w") as g:
        for key, value in attrs.items():
            g.attrs[key] = value
        g.attrs["dimension"] = 3
        g.attrs["n_particles"] = n * sectors
        g.attrs["revolved_from"] = os.path.basename(dump)
        g.attrs["revolved_sectors"] = sectors
        g.attrs["revolved_angle_deg"] = angle
        g["coordinates"] = np.column_stack([r * cs, r * sn, z])
        g["x"] = g["coordinates"][:]
        for name, value in fields.items():
            if name == "v":
                vr = np.repeat(value[:, 0], sectors)
                vz = np.repeat(value[:, 1], sectors)
                g[name] = np.column_stack([vr * cs, vr * sn, vz])
            elif name == "m":
                g[name] = np.repeat(value, sectors) / sectors
            else:
                g[name] = np.repeat(value, sectors, axis=0)
        shapes = {name: g[name].shape for name in g}
        dtypes = {name: g[name].dtype for name in g}
    write_xdmf(out, shapes, dtypes, float(attrs["time"]))


def write_xdmf(out, shapes, dtypes, time):
    base = os.path.basename(out)
    n = shapes["coordinates"][0]

    def item(name):
        shape = " ".join(str(d) for d in shapes[name])
        kind = "Int" if np.issubdtype(dtypes[name], np.integer) else "Float"
        return (f'<DataItem Dimensions="{shape}" NumberType="{kind}" '
                f'Precision="{dtypes[name].itemsize}" Format="HDF">{base}:/{name}</DataItem>')

    lines = ['<?xml version="1.0" encoding="utf-8"?>',
             '<Xdmf Version="3.0">', "  <Domain>", '    <Grid Name="revolved" GridType="Uniform">',
             f'      <Time Value="{time!r}"/>',
             f'      <Topology TopologyType="Polyvertex" NumberOfElements="{n}" NodesPerElement="1"/>',
             f'      <Geometry GeometryType="XYZ">{item("coordinates")}</Geometry>']
    for name in sorted(shapes):
        if name == "coordinates":
            continue
        kind = "Scalar" if len(shapes[name]) == 1 else (
            "Vector" if shapes[name][1] == 3 else "Matrix")
        lines.append(f'      <Attribute Name="{name}" AttributeType="{kind}" Center="Node">'
                     f'{item(name)}</Attribute>')
    lines += ["    </Grid>", "  </Domain>", "</Xdmf>"]
    with open(os.path.splitext(out)[0] + ".xdmf", "w") as f:
        f.write("\n".join(lines) + "\n")


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("dump", help="an r-z dump, <basename>_NNNN.h5")
    ap.add_argument("--sectors", type=int, default=36, help="points per ring (default 36)")
    ap.add_argument("--angle", type=float, default=360.0,
                    help="angle of revolution in degrees, 0 < angle <= 360 (default 360)")
    ap.add_argument("--out", help="output file (default DUMP_revolved.h5)")
    a = ap.parse_args()
    if a.sectors < 1:
        sys.exit("revolve.py: --sectors must be at least 1")
    if not 0.0 < a.angle <= 360.0:
        sys.exit("revolve.py: --angle must lie in (0, 360]")
    out = a.out or os.path.splitext(a.dump)[0] + "_revolved.h5"
    revolve(a.dump, out, a.sectors, a.angle)
    print(f"wrote  {out} and {os.path.splitext(out)[0]}.xdmf")


if __name__ == "__main__":
    main()
