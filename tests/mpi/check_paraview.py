"""Opens the sample run's XDMF indexes with ParaView's XDMF readers (run with pvpython) and
compares what ParaView sees with the HDF5 datasets, so the index is known to work in ParaView
itself and not just to be well-formed. Usage: pvpython check_paraview.py SAMPLE_DIR"""

import os
import sys

import h5py
import numpy as np
from paraview import servermanager, simple
from vtk.util.numpy_support import vtk_to_numpy

failures = []


def check(condition, message):
    if not condition:
        failures.append(message)
        print("FAIL:", message)


def open_with(reader, path):
    if reader == "XDMFReader":
        return simple.XDMFReader(FileNames=[path])
    return getattr(simple, reader)(FileName=[path])


def point_data(source, time):
    source.UpdatePipeline(time)
    data = servermanager.Fetch(source)
    while data.IsA("vtkMultiBlockDataSet") or data.IsA("vtkPartitionedDataSetCollection") \
            or data.IsA("vtkPartitionedDataSet"):
        data = data.GetBlock(0) if data.IsA("vtkMultiBlockDataSet") else data.GetPartition(0, 0) \
            if data.IsA("vtkPartitionedDataSetCollection") else data.GetPartition(0)
    points = vtk_to_numpy(data.GetPoints().GetData())
    arrays = {}
    pd = data.GetPointData()
    for index in range(pd.GetNumberOfArrays()):
        arrays[pd.GetArrayName(index)] = vtk_to_numpy(pd.GetArray(index))
    return points, arrays


def main():
    sample = sys.argv[1]
    for dimension in (1, 2, 3):
        path = os.path.join(sample, f"sample_{dimension}d.xdmf")
        for reader in ("Xdmf3ReaderS", "Xdmf3ReaderT", "XDMFReader"):
            where = f"{reader} {os.path.basename(path)}"
            source = open_with(reader, path)
            times = list(source.TimestepValues)
            check(times == [0.0, 0.01], f"{where}: time steps {times}")
            for step, time in ((0, 0.0), (10, 0.01)):
                points, arrays = point_data(source, time)
                dump = os.path.join(sample, f"sample_{dimension}d_{step:05d}.h5")
                with h5py.File(dump, "r") as handle:
                    check(np.array_equal(points, handle["coordinates"][()]),
                          f"{where} t={time}: points differ from coordinates")
                    check(np.array_equal(arrays.get("id"), handle["id"][()]),
                          f"{where} t={time}: id")
                    check(np.array_equal(arrays.get("rho"), handle["rho"][()]),
                          f"{where} t={time}: rho")
                    check(np.array_equal(arrays.get("material"), handle["material"][()]),
                          f"{where} t={time}: material")
                    v = handle["v"][()]
                    if dimension == 3:
                        check(np.array_equal(arrays.get("v"), v), f"{where} t={time}: v")
                        check(np.array_equal(arrays.get("stress"), handle["stress"][()]),
                              f"{where} t={time}: stress")
                    elif dimension == 2:
                        for component, axis in enumerate("xy"):
                            seen = arrays.get(f"v_{axis}")
                            check(seen is not None
                                  and np.array_equal(seen.reshape(-1), v[:, component]),
                                  f"{where} t={time}: v_{axis}")
                        seen = arrays.get("stress_yx")
                        check(seen is not None
                              and np.array_equal(seen.reshape(-1), handle["stress"][:, 2]),
                              f"{where} t={time}: stress_yx")
                    else:
                        check(np.array_equal(arrays.get("v"), v), f"{where} t={time}: v")
            simple.Delete(source)
    if failures:
        print(f"{len(failures)} check(s) failed")
        return 1
    print("ParaView reads every index")
    return 0


if __name__ == "__main__":
    sys.exit(main())
