"""curvesmooth.dask: files (and arrays) smoothed on a distributed cluster of 2 workers give the single-process bytes."""

import os

import numpy as np
import pytest

distributed = pytest.importorskip("distributed")

import dask.bag  # noqa: E402

import curvesmooth
import curvesmooth.dask
from conftest import blob_mask

INPUTS = ["noisy_shape.png", "bbbc039_crop_image.png", "cellmigration_voronoi_otsu_t00.png", "opencv_pic1.png"]


def test_a_two_worker_cluster_writes_the_single_process_files_byte_for_byte(samples, tmp_path):
    paths = [os.path.join(samples, name) for name in INPUTS]
    # The single-process run: the same jobs, one after the other in this process.
    jobs = curvesmooth.dask.output_names(paths, str(tmp_path / "single"))
    os.makedirs(tmp_path / "single")
    for job in jobs:
        curvesmooth.smooth_file(job["input"], job["output"], contours=job["contours"], stats=job["stats"], radius=3)

    # Worker processes (not threads): the module is loaded anew in each, as on other machines.
    with distributed.LocalCluster(n_workers=2, threads_per_worker=1, processes=True, dashboard_address=None) as cluster, \
            distributed.Client(cluster) as client:
        with distributed.get_task_stream(client) as stream:
            summaries = curvesmooth.dask.smooth_files(paths, tmp_path / "cluster", radius=3)
        # Arrays too: results are pickled on the workers and sent back.
        masks = [blob_mask(72, seed) for seed in range(4)]
        from_cluster = dask.bag.from_sequence(masks, npartitions=4).map(curvesmooth.smooth, radius=3).compute()
        cluster_workers = set(client.scheduler_info()["workers"])
    assert len(cluster_workers) == 2
    ran_on = {task["worker"] for task in stream.data}
    assert ran_on and ran_on <= cluster_workers  # every task ran on the cluster's workers

    for got, mask in zip(from_cluster, masks):
        expected = curvesmooth.smooth(mask, radius=3)
        assert np.array_equal(got.mask, expected.mask) and got.to_json() == expected.to_json()

    assert [s["input"] for s in summaries] == paths
    written = sorted(os.listdir(tmp_path / "cluster"))
    assert written == sorted(os.listdir(tmp_path / "single"))
    assert len(written) == 3 * len(paths)  # mask, contours, stats per input
    for name in written:
        if name.endswith(".stats.json"):
            continue  # the timings differ; the rest is compared byte for byte
        assert (tmp_path / "cluster" / name).read_bytes() == (tmp_path / "single" / name).read_bytes(), name


def test_one_bad_file_is_reported_and_the_others_go_on(samples, tmp_path):
    bad = tmp_path / "broken.png"
    bad.write_bytes(b"not a png")
    paths = [os.path.join(samples, "noisy_shape.png"), str(bad)]
    summaries = curvesmooth.dask.smooth_files(paths, tmp_path / "out", on_error="report", scheduler="sync")
    assert "error" not in summaries[0] and summaries[0]["contours"] > 0
    assert "OSError" in summaries[1]["error"] and "broken.png" in summaries[1]["error"]
    with pytest.raises(OSError, match="broken.png"):
        curvesmooth.dask.smooth_files(paths, tmp_path / "out2", scheduler="sync")


def test_outputs_are_named_as_the_command_lines_folder_mode(tmp_path):
    jobs = curvesmooth.dask.output_names(["x/a.png", "x/a.tif", "x/b.png"], "out", contours="geojson", stats=False)
    assert [j["output"] for j in jobs] == ["out/a.png.png", "out/a.tif.png", "out/b.png"]
    assert jobs[2]["contours"] == "out/b.contours.geojson" and "stats" not in jobs[2] and "coco" not in jobs[2]
    job = curvesmooth.dask.output_names(["x/b.png"], "out", coco=True, labelme=True)[0]
    assert (job["coco"], job["labelme"]) == ("out/b.coco.json", "out/b.labelme.json")
    with pytest.raises(ValueError, match="collide"):
        curvesmooth.dask.output_names(["x/a.png", "y/a.png"], "out")
