# Reads a run's output.xmf with ParaView's XDMF Reader and checks it against output.h5 (read with
# h5py, independently of the XDMF): every set is one block that keeps its name at every time step,
# ExtractBlock by name finds the set at the last time step, the geometry is the stored positions,
# and the arrays, their components and their values are those documented in FrameWriter.hpp.
#
#   pvpython check_xdmf.py OUT_DIR      (run by check_paraview.sh under xvfb-run)
# Exit 0: all checks pass; 1: a check failed; 77: h5py/numpy missing in pvpython's Python (skip).
import sys

try:
    import h5py
    import numpy as np
except ImportError as error:
    print("skipped: pvpython cannot import h5py/numpy (%s)" % error)
    sys.exit(77)

from paraview import servermanager as sm
from paraview.simple import ExtractBlock, XDMFReader

# The stored stress columns (spsph/core/StressLayout.hpp) of ParaView's xx, yy, zz, xy, yz, xz;
# None: zero in that dimension.
STRESS_COLUMNS = {
    1: [0, 1, 2, None, None, None],  # xx, yy, zz
    2: [0, 1, 3, 2, None, None],  # xx, yy, xy, zz
    3: [0, 1, 2, 3, 4, 5],  # xx, yy, zz, xy, yz, xz
}
failures = []


def check(condition, message):
    if not condition:
        failures.append(message)
        print("FAIL: " + message)


def padded(values, width):
    """(n, c) values as (n, width), zero-filled on the right."""
    out = np.zeros((values.shape[0], width))
    out[:, : values.shape[1]] = values
    return out


def block_names(dataset):
    return [dataset.GetMetaData(i).Get(dataset.NAME()) for i in range(dataset.GetNumberOfBlocks())]


def vtk_values(array):
    n, c = array.GetNumberOfTuples(), array.GetNumberOfComponents()
    return np.array([[array.GetComponent(i, j) for j in range(c)] for i in range(n)]).reshape(n, c)


def check_block(block, h5set, where):
    """One set of one frame: point count, coordinates, arrays and values against the HDF5 data."""
    dim = int(h5set.attrs["dim"])
    position = h5set["position"][()]
    check(block.GetNumberOfPoints() == position.shape[0],
          "%s: %d points, HDF5 has %d" % (where, block.GetNumberOfPoints(), position.shape[0]))
    if block.GetNumberOfPoints() != position.shape[0]:
        return
    points = np.array([block.GetPoint(i) for i in range(block.GetNumberOfPoints())])
    check(np.array_equal(points, padded(position, 3)), "%s: coordinates differ from /position" % where)
    data = block.GetPointData()
    arrays = sorted(data.GetArrayName(i) for i in range(data.GetNumberOfArrays()))
    fields = sorted(name for name in h5set.keys() if name != "position")
    check(arrays == fields, "%s: arrays %s, HDF5 fields %s" % (where, arrays, fields))
    for name in fields:
        stored = h5set[name][()]
        array = data.GetArray(name)
        if array is None:
            continue
        shown = vtk_values(array)
        if name == "stress":
            expected = np.zeros((stored.shape[0], 6))
            for k, column in enumerate(STRESS_COLUMNS[dim]):
                if column is not None:
                    expected[:, k] = stored[:, column]
        elif name in ("velocity", "displacement"):
            expected = padded(stored, 3)
        else:
            expected = stored
        check(shown.shape == expected.shape and np.array_equal(shown, expected),
              "%s: %s shown %s, expected %s from HDF5" % (where, name, shown.shape, expected.shape))


def main(out_dir):
    h5 = h5py.File(out_dir + "/output.h5", "r")
    groups = sorted(h5["frames"].keys())
    times = [float(h5["frames"][g].attrs["time"]) for g in groups]
    # The sets in order of first appearance with particles (FrameWriter's index order).
    sets = []
    for g in groups:
        for name in h5["frames"][g].keys():
            if h5["frames"][g][name]["position"].shape[0] > 0 and name not in sets:
                sets.append(name)
    reader = XDMFReader(FileNames=[out_dir + "/output.xmf"])
    reader.UpdatePipelineInformation()
    check(list(reader.TimestepValues) == times,
          "time steps %s, HDF5 frames %s" % (list(reader.TimestepValues), times))

    # Component names as ParaView shows them (array information, as in the GUI's colour menu).
    reader.UpdatePipeline(times[0])
    info = reader.PointData
    stress = info.GetArray("stress")
    check(stress is not None, "no stress array")
    if stress is not None:
        names = [stress.GetComponentName(i) for i in range(stress.GetNumberOfComponents())]
        check(names == ["XX", "YY", "ZZ", "XY", "YZ", "XZ"], "stress components named %s" % names)
    for vector in ("velocity", "displacement"):
        v = info.GetArray(vector)
        if v is not None:
            names = [v.GetComponentName(i) for i in range(v.GetNumberOfComponents())]
            check(names == ["X", "Y", "Z"], "%s components named %s" % (vector, names))

    first_names = None
    for k, (group, time) in enumerate(zip(groups, times)):
        reader.UpdatePipeline(time)
        output = sm.Fetch(reader)
        names = block_names(output)
        print("t = %-10g blocks %s" % (time, names))
        if first_names is None:
            first_names = names
        check(names == first_names, "t = %g: blocks %s, at t = %g: %s" % (time, names, times[0], first_names))
        if k in (0, len(groups) - 1):
            for b, name in enumerate(names):
                check(name in h5["frames"][group], "t = %g: block %s is no set of frame %s" % (time, name, group))
                if name in h5["frames"][group]:
                    check_block(output.GetBlock(b), h5["frames"][group][name], "t = %g, block %s" % (time, name))
    check(sorted(first_names) == sorted(sets), "blocks %s, HDF5 sets %s" % (first_names, sets))

    # ExtractBlock by name at the last time step: the set's last frame, not an empty block.
    last = groups[-1]
    for name in sets:
        extract = ExtractBlock(Input=reader, Selectors=["/Root/" + name])
        extract.UpdatePipeline(times[-1])
        extracted = sm.Fetch(extract)
        n = extracted.GetNumberOfPoints()
        print("ExtractBlock /Root/%s at t = %g: %d points" % (name, times[-1], n))
        stored = h5["frames"][last][name]["position"][()]
        check(n == stored.shape[0], "ExtractBlock %s at the last time: %d points, HDF5 %d" % (name, n, stored.shape[0]))
        if n == stored.shape[0] and n > 0:
            block = extracted.GetBlock(0) if extracted.IsA("vtkMultiBlockDataSet") else extracted
            while block is not None and block.IsA("vtkMultiBlockDataSet"):
                block = block.GetBlock(0)
            points = np.array([block.GetPoint(i) for i in range(n)])
            check(np.array_equal(points, padded(stored, 3)), "ExtractBlock %s: not the last frame's positions" % name)

    print("%d failures" % len(failures))
    return 1 if failures else 0


if __name__ == "__main__":
    if len(sys.argv) != 2:
        print("usage: pvpython check_xdmf.py OUT_DIR")
        sys.exit(2)
    sys.exit(main(sys.argv[1]))
