"""COCO and labelme from Python: what a COCO reader rebuilds (numpy here, as pycocotools decodes) is the mask."""

import json
import os

import numpy as np
import pytest

import curvesmooth
from conftest import blob_mask


def decode_rle(rle):
    """pycocotools' uncompressed RLE: column-major runs, background first."""
    height, width = rle["size"]
    flat = np.zeros(height * width, bool)
    position = 0
    for i, count in enumerate(rle["counts"]):
        assert count >= 0
        flat[position:position + count] = i % 2 == 1
        position += count
    assert position == height * width
    return flat.reshape(width, height).T  # column-major


def rasterize_polygons(polygons, shape):
    """Pixel centres (c + 0.5, r + 0.5) inside the polygons by the even-odd rule."""
    rows, cols = np.mgrid[0:shape[0], 0:shape[1]]
    x, y = cols + 0.5, rows + 0.5
    inside = np.zeros(shape, bool)
    for flat in polygons:
        p = np.asarray(flat, float).reshape(-1, 2)
        assert len(p) >= 3
        for (x1, y1), (x2, y2) in zip(p, np.roll(p, -1, axis=0)):
            crosses = (y1 > y) != (y2 > y)
            with np.errstate(divide="ignore", invalid="ignore"):
                at = x1 + (y - y1) * (x2 - x1) / (y2 - y1)
            inside ^= crosses & (x < at)
    return inside


def cleared_diagonal_contact(mask, r, c):
    """Whether pixel (r, c), background in the mask, touches a foreground pixel only at a corner."""
    h, w = mask.shape
    for dr in (-1, 1):
        for dc in (-1, 1):
            rr, cc = r + dr, c + dc
            if 0 <= rr < h and 0 <= cc < w and mask[rr, cc] and not mask[rr, c] and not mask[r, cc]:
                return True
    return False


def distance_to_polygons(polygons, x, y):
    """Distance from the point (x, y) to the nearest edge of the polygons."""
    best = np.inf
    for flat in polygons:
        p = np.asarray(flat, float).reshape(-1, 2)
        d = np.roll(p, -1, axis=0) - p
        t = np.clip(((np.array([x, y]) - p) * d).sum(axis=1) / np.maximum((d * d).sum(axis=1), 1e-300), 0.0, 1.0)
        best = min(best, np.min(np.hypot(p[:, 0] + t * d[:, 0] - x, p[:, 1] + t * d[:, 1] - y)))
    return best


def objects(coco, shape, mask=None, precision=-1):
    """Each annotation's pixels. A polygon's pixel centres are the object's pixels, except where smooth() cleared
    a diagonal contact, and, with coordinates rounded to `precision` decimals, a centre within the rounding of the
    ring (formats.hpp): given the mask, those are checked to be such pixels and decided by the mask."""
    # Rounding moves each point, so each edge, by at most sqrt(2) / 2 units of the last decimal: a centre that
    # changes side was within that of the exact ring, so within twice that of the rounded one.
    rounding = 0.0 if precision < 0 else np.sqrt(2.0) * 10.0 ** -precision
    out = []
    for annotation in coco["annotations"]:
        segmentation = annotation["segmentation"]
        pixels = decode_rle(segmentation) if isinstance(segmentation, dict) else rasterize_polygons(segmentation, shape)
        if mask is not None and not isinstance(segmentation, dict):
            for r, c in np.argwhere(pixels & ~(mask > 0)):
                assert cleared_diagonal_contact(mask > 0, r, c) or \
                    distance_to_polygons(segmentation, c + 0.5, r + 0.5) <= rounding, (r, c)
            pixels = pixels & (mask > 0)
            if rounding > 0.0:  # the mask's pixels the rounded ring just left out: at most one pixel from it
                near = np.zeros_like(pixels)
                for r, c in np.argwhere(binary_dilation(pixels) & ~pixels & (mask > 0)):
                    near[r, c] = distance_to_polygons(segmentation, c + 0.5, r + 0.5) <= rounding
                pixels = pixels | near
        assert annotation["area"] == pixels.sum()
        rows, cols = np.nonzero(pixels)
        assert annotation["bbox"] == [cols.min(), rows.min(), cols.max() - cols.min() + 1, rows.max() - rows.min() + 1]
        out.append(pixels)
    return out


def binary_dilation(pixels):
    """The pixels and their 8-neighbours."""
    padded = np.pad(pixels, 1)
    out = np.zeros_like(pixels)
    for dr in (0, 1, 2):
        for dc in (0, 1, 2):
            out |= padded[dr:dr + pixels.shape[0], dc:dc + pixels.shape[1]]
    return out


def test_coco_objects_partition_the_smoothed_mask():
    result = curvesmooth.smooth(blob_mask(), radius=2)
    coco = json.loads(result.to_coco(file_name="blob.png", category_name="cell"))
    assert coco["images"] == [{"id": 1, "file_name": "blob.png", "width": 72, "height": 72}]
    assert coco["categories"][0]["name"] == "cell"
    found = objects(coco, result.mask.shape)
    kinds = {isinstance(a["segmentation"], dict) for a in coco["annotations"]}
    assert kinds == {True, False}  # the disk with its hole is RLE, the speck and the island polygons
    stacked = np.sum(found, axis=0)
    assert stacked.max() == 1 and np.array_equal(stacked > 0, result.mask > 0)


def test_coco_in_label_mode_gives_each_label_its_pixels():
    labels = np.zeros((48, 64), np.int64)
    labels[4:24, 4:24] = 3
    labels[4:24, 24:44] = 5
    labels[28:46, 30:50] = 9
    labels[33:41, 36:44] = 2  # inside 9: a hole of label 9
    result = curvesmooth.smooth_labels(labels, radius=2)
    coco = json.loads(result.to_coco())
    found = objects(coco, labels.shape)
    assert [a["label"] for a in coco["annotations"]] == [2, 3, 5, 9]
    for annotation, pixels in zip(coco["annotations"], found):
        assert np.array_equal(pixels, result.labels == annotation["label"])
        assert isinstance(annotation["segmentation"], dict) == (annotation["label"] == 9)


def test_labelme_has_one_shape_per_ring(tmp_path):
    result = curvesmooth.smooth(blob_mask())
    labelme = json.loads(result.to_labelme(image_path="blob.png", precision=2))
    assert labelme["imagePath"] == "blob.png" and labelme["imageData"] is None
    assert len(labelme["shapes"]) == len(result.contours)
    for shape, contour in zip(labelme["shapes"], result.contours):
        assert shape["flags"]["hole"] == contour.hole
        # Rounded to 2 decimals, less the points that rounding made equal to the one before (cyclically).
        rounded = np.round(np.asarray(contour.points, dtype=float), 2)
        kept = [rounded[0]]
        for p in rounded[1:]:
            if np.any(p != kept[-1]):
                kept.append(p)
        while len(kept) > 1 and np.all(kept[-1] == kept[0]):
            kept.pop()
        assert np.allclose(shape["points"], kept, atol=1e-9)


def test_smooth_file_writes_coco_and_labelme_next_to_the_mask(samples, tmp_path):
    source = os.path.join(samples, "noisy_shape.png")
    curvesmooth.smooth_file(source, tmp_path / "a.png", coco=tmp_path / "a.coco.json", labelme=tmp_path / "a.labelme.json")
    coco = json.loads((tmp_path / "a.coco.json").read_text())
    assert coco["images"][0]["file_name"] == "noisy_shape.png"
    labelme = json.loads((tmp_path / "a.labelme.json").read_text())
    assert os.path.normpath(tmp_path / labelme["imagePath"]) == os.path.normpath(source)
    mask = curvesmooth.read_image(str(tmp_path / "a.png"))
    found = objects(coco, mask.shape, mask, precision=3)  # smooth_file's default precision
    assert np.array_equal(np.sum(found, axis=0) > 0, mask > 0)


def test_a_bad_precision_is_a_value_error():
    with pytest.raises(ValueError, match="precision"):
        curvesmooth.smooth(blob_mask()).to_coco(precision=30)
