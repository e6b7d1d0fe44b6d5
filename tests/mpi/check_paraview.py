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
    # The Xdmf3 readers resolve the dumps' names against the index's directory only when they
    # get an absolute path.
    path = os.path.abspath(path)
    if reader == "XDMFReader":
        return simple.XDMFReader(FileNames=[path])
    return getattr(simple, reader)(FileName=[path])


def point_data(source, time):
    source.UpdatePipeline(time)
    data = servermanager.Fetch(source)
    while data.IsA("vtkMultiBlockDataSet"):
        data = data.GetBlock(0)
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
                    # Vectors and tensors keep their components, whatever the dimension.
                    for name in ("v", "stress"):
                        seen = arrays.get(name)
                        check(seen is not None and np.array_equal(
                            seen.reshape(handle[name].shape), handle[name][()]),
                            f"{where} t={time}: {name}")
                        width = 1 if handle[name].ndim == 1 else handle[name].shape[1]
                        check(seen is not None and (seen.ndim == 1) == (width == 1)
                              and (width == 1 or seen.shape[1] == width),
                              f"{where} t={time}: {name} has shape {getattr(seen, 'shape', None)}")
            simple.Delete(source)
    if failures:
        print(f"{len(failures)} check(s) failed")
        return 1
    print("ParaView reads every index")
    return 0


if __name__ == "__main__":
    sys.exit(main())
