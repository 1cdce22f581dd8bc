"""One image file through the pipeline of the command line: read, threshold (or labels), smooth, write.

The mask is encoded by the command line's encoder and the contours by the same writers, so for the same
file and options the outputs are the command line's byte for byte.
"""

import json
import os

from . import _curvesmooth

_CONTOUR_WRITERS = {".geojson": "to_geojson", ".json": "to_json", ".svg": "to_svg"}


def write_image(path, image):
    """Writes an array as an image file, the format by the extension (as OpenCV's imwrite), atomically:
    to a temporary name first, then renamed, so a failure never leaves half a file."""
    path = os.fspath(path)
    _curvesmooth._write_files({path: _curvesmooth._encode_image(image, os.path.splitext(path)[1] or ".png")})


def _threshold_keywords(threshold):
    # The command line's --threshold: "otsu", "adaptive" or a fixed value.
    if isinstance(threshold, str) and threshold in ("otsu", "adaptive"):
        return {"method": threshold}
    try:
        return {"method": "fixed", "value": float(threshold)}
    except (TypeError, ValueError):
        raise ValueError(f"threshold must be 'otsu', 'adaptive' or a number, got {threshold!r}") from None


def _contour_text(result, path, precision):
    lower = os.fspath(path).lower()
    for extension, writer in _CONTOUR_WRITERS.items():
        if lower.endswith(extension):
            if writer == "to_svg" and isinstance(result, _curvesmooth.LabelResult):
                raise ValueError(f"{path}: label mode writes .json or .geojson contours")
            return getattr(result, writer)(precision=precision)
    raise ValueError(f"{path}: contours file must end in .json, .geojson or .svg")


def smooth_file(input, output, *, contours=None, stats=None, coco=None, labelme=None, precision=3, labels=False,
                threshold="otsu", invert=False, blur=0.0, **keywords):
    """Smooths one image file and writes the outputs the command line writes for it.

    input: an image file (anything OpenCV reads). output: the smoothed mask (8-bit 0/255) or, with
    labels=True, the label image in the input's type. contours: a .json, .geojson or .svg file, or None.
    stats: a .json file of the report, or None. coco, labelme: COCO and labelme JSON files, or None (the
    input's file name is the COCO file_name, its path relative to the labelme file the imagePath).
    precision: decimals of the coordinates in all of them (the command line's --precision, default 3;
    -1 = exact). threshold ('otsu', 'adaptive' or a value), invert and
    blur turn a grey-level image into a mask, as the command line's flags (not in label mode).
    Other keywords go to smooth() or smooth_labels().
    All outputs are written together and atomically. Returns a summary dict.
    """
    input, output = os.fspath(input), os.fspath(output)
    image = _curvesmooth.read_image(input)
    if labels:
        result = _curvesmooth.smooth_labels(image, **keywords)
        outputs = {output: _curvesmooth._encode_image(result.labels, os.path.splitext(output)[1])}
    else:
        mask = _curvesmooth.threshold_image(image, invert=invert, blur=blur, **_threshold_keywords(threshold))
        result = _curvesmooth.smooth(mask, **keywords)
        outputs = {output: _curvesmooth._encode_image(result.mask, os.path.splitext(output)[1])}
    if contours is not None:
        outputs[os.fspath(contours)] = _contour_text(result, contours, precision).encode()
    if coco is not None:
        outputs[os.fspath(coco)] = result.to_coco(file_name=os.path.basename(input), precision=precision).encode()
    if labelme is not None:
        image_path = os.path.relpath(input, os.path.dirname(os.path.abspath(os.fspath(labelme))))
        outputs[os.fspath(labelme)] = result.to_labelme(image_path=image_path, precision=precision).encode()
    report = result.report
    report["input"] = input
    if stats is not None:
        outputs[os.fspath(stats)] = (json.dumps(report, indent=2) + "\n").encode()
    _curvesmooth._write_files(outputs)
    return {"input": input, "output": output, "contours": len(result.contours), "seconds": report["seconds"]}
