"""The Python binding: what it accepts, that it gives the library's (and the command line's) answer, its errors."""

import json
import os
import pickle
import subprocess
import threading

import numpy as np
import pytest

import curvesmooth
from conftest import blob_mask


@pytest.fixture(scope="module")
def reference():
    mask = blob_mask()
    return mask, curvesmooth.smooth(mask.astype(np.uint8))


def same_result(a, b):
    assert np.array_equal(a.mask, b.mask)
    assert len(a.contours) == len(b.contours)
    for ca, cb in zip(a.contours, b.contours):
        assert np.array_equal(ca.points, cb.points)
        assert (ca.hole, ca.parent) == (cb.hole, cb.parent)


@pytest.mark.parametrize("name,encode", [
    ("bool", lambda m: m),
    ("uint8 0/1", lambda m: m.astype(np.uint8)),
    ("uint8 0/255", lambda m: m.astype(np.uint8) * 255),
    ("uint16", lambda m: m.astype(np.uint16) * 1000),
    ("int32 negative ids", lambda m: m.astype(np.int32) * -7),
    ("int64", lambda m: m.astype(np.int64) * 3),
    ("float32 probabilities", lambda m: np.where(m, 0.9, 0.2).astype(np.float32)),
    ("float64 0/1", lambda m: m.astype(np.float64)),
])
def test_every_dtype_gives_the_same_result(reference, name, encode):
    mask, expected = reference
    same_result(curvesmooth.smooth(encode(mask)), expected)


def test_a_float_mask_is_foreground_above_one_half(reference):
    mask, expected = reference
    # 0.5 itself is background, and NaN too: only values > 0.5 count.
    values = np.where(mask, 0.500001, 0.5).astype(np.float64)
    values[~mask & (np.arange(mask.size).reshape(mask.shape) % 7 == 0)] = np.nan
    same_result(curvesmooth.smooth(values), expected)


@pytest.mark.parametrize("name,layout", [
    ("F order", lambda m: np.asfortranarray(m)),
    ("a crop (rows of contiguous pixels)", lambda m: np.pad(m, 5)[5:-5, 5:-5]),
    ("every other column", lambda m: np.repeat(m, 2, axis=1)[:, ::2]),
    ("transposed twice", lambda m: np.ascontiguousarray(m.T).T),
    ("negative strides", lambda m: m[::-1].copy()[::-1]),
])
def test_any_memory_layout_gives_the_same_result(reference, name, layout):
    mask, expected = reference
    for dtype in (np.uint8, np.float32):
        view = layout(mask.astype(dtype))
        assert np.array_equal(view, mask.astype(dtype))  # the same pixels, in another layout
        same_result(curvesmooth.smooth(view), expected)


def test_the_mask_is_uint8_0_255_and_a_view_of_the_result(reference):
    mask, result = reference
    assert result.mask.dtype == np.uint8 and result.mask.shape == mask.shape
    assert set(np.unique(result.mask)) == {0, 255}
    assert np.shares_memory(result.mask, result.mask)  # two reads are views of the same buffer, not copies


def test_contours_are_x_y_rings_with_holes_and_parents(reference):
    _, result = reference
    kinds = [(c.hole, c.parent) for c in result.contours]
    assert (False, -1) in kinds and any(hole for hole, _ in kinds)
    for contour in result.contours:
        p = contour.points
        assert p.dtype == np.float64 and p.ndim == 2 and p.shape[1] == 2 and len(p) >= 3
        area = 0.5 * np.sum(p[:, 0] * np.roll(p[:, 1], -1) - np.roll(p[:, 0], -1) * p[:, 1])
        assert (area < 0) == contour.hole  # outer rings positive, holes negative (geometry.hpp)
        if contour.parent >= 0:
            assert result.contours[contour.parent].hole != contour.hole
    # Pixel coordinates, x = column: every output foreground pixel centre (c + 0.5, r + 0.5) lies inside
    # the outer ring around it, so the rings' extent is the mask's extent to within a pixel.
    rows, cols = np.nonzero(result.mask)
    outer = np.concatenate([c.points for c in result.contours if not c.hole])
    assert abs(outer[:, 0].min() - cols.min()) < 1 and abs(outer[:, 1].min() - rows.min()) < 1


def test_the_report_is_the_stats_json(reference):
    _, result = reference
    report = result.report
    assert report["width"] == 72 and report["height"] == 72
    assert report["contours"] == len(result.contours)
    # the default reads the radius from the mask: a clean blob reads the floor, 2 px
    assert report["radius_auto"] and report["radius_px"] == pytest.approx(2.0)
    assert report["cycles"] and report["stop"] in ("converged", "min_size", "max_cycles")


def test_keywords_reach_the_options(reference):
    mask, default = reference
    coarse = curvesmooth.smooth(mask, radius=12)
    assert coarse.report["radius_px"] == pytest.approx(12.0)
    assert coarse.report["polish_px"] > 0
    paper = curvesmooth.smooth(mask, model="paper")
    assert paper.report["model"] == "paper" and paper.report["polish_px"] == 0
    uniform = curvesmooth.smooth(mask, mesh="uniform")
    assert uniform.report["stop"] == "uniform_mesh"
    simplified = curvesmooth.smooth(mask, simplify=0.5)
    assert sum(map(len, simplified.contours)) < sum(map(len, default.contours))
    read = curvesmooth.smooth(mask, radius="auto")
    assert read.report["radius_auto"] and 2.0 <= read.report["radius_px"] <= 16.0
    thin_off = curvesmooth.smooth(mask, keep_thin=False)
    assert thin_off.report["thin_parts"] == 0


def run_cli(cli, *args):
    completed = subprocess.run([cli, *args, "--quiet"], capture_output=True, text=True)
    assert completed.returncode == 0, completed.stderr


def test_the_result_is_the_command_lines_byte_for_byte(cli, samples, tmp_path):
    source = os.path.join(samples, "noisy_shape.png")
    run_cli(cli, source, "-o", str(tmp_path / "cli.png"), "--contours", str(tmp_path / "cli.json"), "--precision=-1")
    result = curvesmooth.smooth(curvesmooth.threshold_image(curvesmooth.read_image(source)))
    curvesmooth.write_image(tmp_path / "py.png", result.mask)
    assert (tmp_path / "py.png").read_bytes() == (tmp_path / "cli.png").read_bytes()
    assert result.to_json() == (tmp_path / "cli.json").read_text()
    cli_contours = json.loads((tmp_path / "cli.json").read_text())["contours"]
    assert len(cli_contours) == len(result.contours)
    for ours, theirs in zip(result.contours, cli_contours):
        assert np.array_equal(ours.points, np.array(theirs["points"], dtype=np.float64))
        assert (ours.hole, ours.parent) == (theirs["hole"], theirs["parent"])


def test_smooth_file_writes_the_command_lines_files(cli, samples, tmp_path):
    # Both at their default precision, 3 decimals.
    source = os.path.join(samples, "bbbc039_crop_image.png")  # a grey image: Otsu and a blur on the way
    run_cli(cli, source, "-o", str(tmp_path / "cli.png"), "--contours", str(tmp_path / "cli.geojson"),
            "--radius", "3", "--blur", "1")
    curvesmooth.smooth_file(source, tmp_path / "py.png", contours=tmp_path / "py.geojson", radius=3, blur=1.0)
    assert (tmp_path / "py.png").read_bytes() == (tmp_path / "cli.png").read_bytes()
    assert (tmp_path / "py.geojson").read_bytes() == (tmp_path / "cli.geojson").read_bytes()


def test_label_mode_is_the_command_lines_byte_for_byte(cli, samples, tmp_path):
    source = os.path.join(samples, "..", "tests", "data", "cellmigration_voronoi_otsu_t00_labels.png")
    run_cli(cli, source, "--labels", "-o", str(tmp_path / "cli.png"), "--contours", str(tmp_path / "cli.json"))
    labels = curvesmooth.read_image(source)
    assert labels.dtype == np.uint16
    result = curvesmooth.smooth_labels(labels)
    assert result.labels.dtype == np.uint16
    curvesmooth.write_image(tmp_path / "py.png", result.labels)
    assert (tmp_path / "py.png").read_bytes() == (tmp_path / "cli.png").read_bytes()
    assert result.to_json(precision=3) == (tmp_path / "cli.json").read_text()  # the command line's default
    # int64, as skimage.measure.label gives it: the same partition, back in int64
    wide = curvesmooth.smooth_labels(labels.astype(np.int64))
    assert wide.labels.dtype == np.int64 and np.array_equal(wide.labels, result.labels)
    assert {c.label for c in wide.contours} == set(np.unique(result.labels)) - {0}
    # The background rules by name: the default is "touching_groups"
    named = curvesmooth.smooth_labels(labels, background_rule="touching_groups")
    assert np.array_equal(named.labels, result.labels)
    for rule in ("own_level_set", "complement"):
        other = curvesmooth.smooth_labels(labels, background_rule=rule)
        assert other.labels.dtype == np.uint16 and set(np.unique(other.labels)) <= set(np.unique(labels))


def test_threshold_image_takes_colour_and_float_images():
    rng = np.random.default_rng(1)
    grey = np.clip(blob_mask() * 180 + rng.normal(40, 10, (72, 72)), 0, 255)
    from_float = curvesmooth.threshold_image(grey)
    from_uint8 = curvesmooth.threshold_image(grey.astype(np.uint8))
    colour = np.repeat(grey.astype(np.uint8)[:, :, None], 3, axis=2)
    assert from_float.dtype == np.uint8 and set(np.unique(from_float)) == {0, 255}
    assert np.array_equal(curvesmooth.threshold_image(colour), from_uint8)
    assert np.array_equal(curvesmooth.threshold_image(grey, method="fixed", value=127.5), (grey > 127.5) * 255)
    inverted = curvesmooth.threshold_image(grey, method="fixed", value=127.5, invert=True)
    assert np.array_equal(inverted, (grey <= 127.5) * 255)


@pytest.mark.parametrize("call,error,message", [
    (lambda: curvesmooth.smooth(np.zeros((0, 4), bool)), ValueError, "mask is empty"),
    (lambda: curvesmooth.smooth(np.zeros((4, 4, 2), bool)), ValueError, "2-D array"),
    (lambda: curvesmooth.smooth(np.zeros((4, 4), complex)), ValueError, "complex128"),
    (lambda: curvesmooth.smooth(blob_mask(), radius=-2), ValueError, "radius"),
    (lambda: curvesmooth.smooth(blob_mask(), polish=float("nan")), ValueError, "polish"),
    (lambda: curvesmooth.smooth(blob_mask(), model="fancy"), ValueError, "'polished', 'paper'"),
    (lambda: curvesmooth.smooth(blob_mask(), radus=3), TypeError, "unexpected keyword argument 'radus'"),
    (lambda: curvesmooth.smooth(blob_mask(), radius="3"), TypeError, "radius must be a number"),
    (lambda: curvesmooth.smooth(blob_mask(), corners=1), TypeError, "corners must be True or False"),
    (lambda: curvesmooth.smooth(blob_mask(), simplify=-1), ValueError, "simplify"),
    (lambda: curvesmooth.smooth_labels(np.ones((8, 8), np.float32)), ValueError, "bool or integer"),
    (lambda: curvesmooth.smooth_labels(np.full((8, 8), 2**40)), ValueError, "32-bit"),
    (lambda: curvesmooth.smooth_labels(np.ones((8, 8), np.int32), background_rule="x"), ValueError, "complement"),
    (lambda: curvesmooth.threshold_image(np.ones((8, 8, 5), np.uint8)), ValueError, "1 to 4 channels"),
    (lambda: curvesmooth.threshold_image(np.ones((8, 8)), method="fixed", value=np.inf), ValueError,
     "threshold value must be finite"),
    (lambda: curvesmooth.threshold_image(np.ones((8, 8)), adaptive_block=4), ValueError, "adaptive block size"),
    (lambda: curvesmooth.read_image("/nonexistent/mask.png"), OSError, "/nonexistent/mask.png"),
    (lambda: curvesmooth.write_image("/nonexistent/out.png", np.zeros((4, 4), np.uint8)), OSError, "/nonexistent"),
    (lambda: curvesmooth.smooth_file("/nonexistent/mask.png", "out.png"), OSError, "cannot read"),
])
def test_errors_are_python_exceptions_with_the_librarys_message(call, error, message):
    with pytest.raises(error, match=message.replace("(", r"\(").replace(")", r"\)")):
        call()


def test_a_cv_exception_is_a_runtime_error():
    with pytest.raises(RuntimeError):
        curvesmooth._curvesmooth._encode_image(np.zeros((4, 4), np.uint8), ".no-such-format")


def test_results_pickle_and_come_back_the_same(reference):
    mask, result = reference
    back = pickle.loads(pickle.dumps(result))
    same_result(back, result)
    assert back.report == result.report and back.to_coco() == result.to_coco()
    labels = mask.astype(np.int64) * 4 + (np.arange(72)[None, :] > 50)  # ids 0, 1, 4, 5; int64 comes back int64
    labelled = curvesmooth.smooth_labels(labels, radius=2)
    back = pickle.loads(pickle.dumps(labelled))
    assert back.labels.dtype == np.int64 and np.array_equal(back.labels, labelled.labels)
    assert back.report == labelled.report and back.to_json() == labelled.to_json()
    assert [c.label for c in back.contours] == [c.label for c in labelled.contours]
    other = curvesmooth.smooth_labels(labels, radius=2, background_rule="complement")  # the rule comes back too
    assert pickle.loads(pickle.dumps(other)).report == other.report


def test_two_threads_smooth_at_once_and_get_the_serial_answers():
    masks = [blob_mask(160, seed) for seed in (1, 2)]
    serial = [curvesmooth.smooth(m) for m in masks]
    results = [None, None]
    barrier = threading.Barrier(2)

    def work(i):
        barrier.wait()  # both calls start together, so they overlap inside the library
        results[i] = curvesmooth.smooth(masks[i])

    threads = [threading.Thread(target=work, args=(i,)) for i in range(2)]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    for got, expected in zip(results, serial):
        same_result(got, expected)
