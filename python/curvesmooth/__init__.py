"""curvesmooth: smooths the boundaries of segmentation masks.

    import curvesmooth
    result = curvesmooth.smooth(mask, radius=4)      # mask: (H, W) bool, integer or float array
    result.mask                                      # uint8 (H, W), 255 = foreground
    [c.points for c in result.contours]              # (N, 2) float64 (x, y) pixel coordinates

Contours are in pixel coordinates: x right, y down, pixel (col c, row r) covers [c, c+1) x [r, r+1).
napari's and scikit-image's (row, col), with pixel centres at integers, are points[:, ::-1] - 0.5.
`curvesmooth.dask.smooth_files` runs smooth_file over many files on a Dask cluster.
"""

from . import _curvesmooth
from ._curvesmooth import Contour, LabelResult, Result, __version__
from .files import smooth_file, write_image


def _picklable(function):
    # A pybind11 function cannot be pickled (its __self__ is a PyCapsule), so dask.bag.map(curvesmooth.smooth)
    # could not ship it to other processes; a Python function of this module is pickled by its name.
    def wrapper(*args, **keywords):
        return function(*args, **keywords)

    wrapper.__name__ = wrapper.__qualname__ = function.__name__
    wrapper.__doc__ = function.__doc__
    wrapper.__module__ = __name__
    return wrapper


smooth = _picklable(_curvesmooth.smooth)
smooth_labels = _picklable(_curvesmooth.smooth_labels)
threshold_image = _picklable(_curvesmooth.threshold_image)
read_image = _picklable(_curvesmooth.read_image)

__all__ = [
    "Contour",
    "LabelResult",
    "Result",
    "__version__",
    "read_image",
    "smooth",
    "smooth_file",
    "smooth_labels",
    "threshold_image",
    "write_image",
]
