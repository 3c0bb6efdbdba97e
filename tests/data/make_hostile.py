"""Makes the corpus of hostile data files from one good data file: truncated at several offsets,
not HDF5 at all, datasets missing, wrong shapes and types, NaN where no NaN may be, a file from a
newer vibrobox. Given also a good partial file (an interrupted run's, holding checkpoints), makes
broken partial files too (partial_*.h5: truncated, checkpoint missing or misnamed, arrays missing,
short, NaN or out of range, another format). Usage: make_hostile.py GOOD.h5 OUTDIR
[GOOD.partial.h5]; prints the names it wrote."""
import os
import shutil
import sys

import h5py
import numpy as np


def copy(good, out, name):
    path = os.path.join(out, name)
    shutil.copy(good, path)
    return path


def newer(f):
    """As written by a newer vibrobox."""
    g = f["h5md/creator"]
    del g.attrs["version"]
    g.attrs["version"] = np.bytes_("9.0.0")


def bytes_to_end_of_hdf5(path, out):
    """The file's bytes up to HDF5's end of allocation. A killed run's partial file goes on past
    it (records written after its last flush, which a resume ignores): cut there, it is still
    whole, so truncated copies are cut from the bytes HDF5 uses (a copy opened and closed for
    writing, which HDF5 trims to its end of allocation)."""
    tidy = os.path.join(out, ".tidy.h5")
    shutil.copy(path, tidy)
    h5py.File(tidy, "r+").close()
    with open(tidy, "rb") as f:
        data = f.read()
    os.remove(tidy)
    return data


def truncated(data, out, percents, prefix):
    """Copies of the file's bytes cut at each percentage; their names."""
    names = []
    for pct in percents:
        names.append("%struncated_%02d.h5" % (prefix, pct))
        with open(os.path.join(out, names[-1]), "wb") as f:
            f.write(data[: len(data) * pct // 100])
    return names


def main(good, out):
    os.makedirs(out, exist_ok=True)
    data = open(good, "rb").read()
    made = truncated(data, out, [0, 1, 10, 25, 50, 75, 90, 99], "")
    with open(os.path.join(out, "not_hdf5.h5"), "w") as f:
        f.write("this is not a data file\n")
    made.append("not_hdf5.h5")
    with h5py.File(os.path.join(out, "not_h5md.h5"), "w") as f:
        f["x"] = np.arange(3.0)
    made.append("not_h5md.h5")

    def edit(name, change):
        with h5py.File(copy(good, out, name), "r+") as f:
            change(f)
        made.append(name)

    edit("missing_stats.h5", lambda f: f.__delitem__("stats"))
    edit("missing_positions.h5", lambda f: f["particles/all/position"].__delitem__("value"))
    edit("missing_parameters.h5", lambda f: f.__delitem__("parameters"))
    edit("missing_pdf_values.h5", lambda f: f["stats/pdf_vz"].__delitem__("value"))

    def replace(path, value):
        def change(f):
            del f[path]
            f[path] = value
        return change

    edit("wrong_shape_z.h5", replace("stats/z", np.zeros((2, 2))))
    edit("wrong_shape_profile.h5", replace("stats/n", np.zeros((3, 7))))
    edit("wrong_type_profile.h5", replace("stats/T_plus", np.array([b"a", b"b"])))
    edit("wrong_shape_positions.h5", replace("particles/all/position/value", np.zeros((2, 5))))
    edit("nan_axis.h5", replace("stats/z", np.full(59, np.nan)))
    edges = f_shape(good, "stats/window_edges")[0]
    edit("short_window_edges.h5", replace("stats/window_edges", np.arange(edges - 1, dtype=float)))
    edit("unordered_window_edges.h5", replace("stats/window_edges", np.arange(edges, dtype=float)[::-1].copy()))
    edit("infinite_speed_axis.h5", replace("stats/pdf_vz/v", np.full(f_shape(good, "stats/pdf_vz/v"), np.inf)))
    edit("negative_counts.h5", replace("stats/pdf_vz/count", -np.ones(f_shape(good, "stats/pdf_vz/count"))))
    edit("negative_overflow.h5", replace("stats/pdf_vz/overflow", -np.ones(f_shape(good, "stats/pdf_vz/overflow"))))
    rows, positions, _ = f_shape(good, "stats/pdf_vz/overflow")
    edit("wrong_shape_overflow.h5", replace("stats/pdf_vx/overflow", np.zeros((rows, positions, 3))))

    def nan_positions(f):
        v = f["particles/all/position/value"]
        v[-1, 0, 0] = np.nan
    edit("nan_positions.h5", nan_positions)

    edit("newer_version.h5", newer)
    for name in made:
        print(name)


def partial_variants(good, out):
    """Broken copies of a good partial file, each with one thing wrong."""
    os.makedirs(out, exist_ok=True)
    made = truncated(bytes_to_end_of_hdf5(good, out), out, [1, 10, 50, 90, 99], "partial_")

    def last(f):
        return "checkpoint/" + max(f["checkpoint"], key=lambda n: int(n[1:]))

    def edit(name, change):
        with h5py.File(copy(good, out, name), "r+") as f:
            change(f)
        made.append(name)

    def replace(key, fn):
        def change(f):
            for s in list(f["checkpoint"]):
                g = f["checkpoint/" + s]
                value = fn(g[key][()])
                del g[key]
                g[key] = value
        return change

    edit("partial_no_checkpoint.h5", lambda f: f.__delitem__("checkpoint"))
    edit("partial_misnamed_checkpoint.h5", lambda f: f.move(last(f), "checkpoint/latest"))
    edit("partial_missing_velocities.h5", lambda f: [f["checkpoint/" + s].__delitem__("kernel.v") for s in list(f["checkpoint"])])
    edit("partial_missing_positions.h5", lambda f: f["particles/all/position"].__delitem__("value"))
    edit("partial_nan_velocities.h5", replace("kernel.v", lambda v: v * np.nan))
    edit("partial_infinite_clock.h5", replace("kernel.clock", lambda c: np.full_like(c, np.inf)))
    edit("partial_short_positions.h5", replace("kernel.r", lambda r: r[:-3]))
    edit("partial_strings_for_velocities.h5", replace("kernel.v", lambda v: np.array([b"x"] * len(v))))
    edit("partial_grid_out_of_range.h5", replace("kernel.grid.next", lambda x: x + 10 ** 9))
    edit("partial_queue_out_of_range.h5", replace("kernel.queue.index", lambda x: x - 10 ** 9))
    edit("partial_subscribers_missing.h5", replace("kernel.subscriptions", lambda x: x[:-4]))
    edit("partial_nan_statistics.h5", replace("stats.sums", lambda x: x * np.nan))
    edit("partial_pdf_out_of_order.h5", replace("stats.pdf_starts", lambda x: x[::-1].copy()))
    edit("partial_more_frames_than_written.h5", replace("cell.frames", lambda x: x + 10 ** 6))
    edit("partial_negative_frames.h5", replace("cell.frames", lambda x: x * 0 - 5))
    edit("partial_another_format.h5", replace("run.format", lambda x: x + 1))
    edit("partial_unknown_stage.h5", replace("run.stage", lambda x: x * 0 + 7))

    edit("partial_newer_version.h5", newer)
    for name in made:
        print(name)


def f_shape(path, name):
    with h5py.File(path, "r") as f:
        return f[name].shape


if __name__ == "__main__":
    main(sys.argv[1], sys.argv[2])
    if len(sys.argv) > 3:
        partial_variants(sys.argv[3], sys.argv[2])
