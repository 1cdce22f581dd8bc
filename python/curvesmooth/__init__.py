"""curvesmooth: smooths the boundaries of segmentation masks.

    import curvesmooth
    result = curvesmooth.smooth(mask, radius=4)      # mask: (H, W) bool, integer or float array
    result.mask                                      # uint8 (H, W), 255 = foreground
    [c.points for c in result.contours]              # (N, 2) float64 (x, y) pixel coordinates

Contours are in pixel coordinates: x right, y down, pixel (col c, row r) covers [c, c+1) x [r, r+1).
napari's and scikit-image's (row, col), with pixel centres at integers, are points[:, ::-1] - 0.5.
`curvesmooth.dask.smooth_files` runs smooth_file over many files on a Dask cluster.
"""

from ._curvesmooth import (
    Contour,
    LabelResult,
    Result,
    __version__,
    read_image,
    smooth,
    smooth_labels,
    threshold_image,
)
from .files import smooth_file, write_image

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
