"""Scale-out on Dask: many image files smoothed across workers, one task per file.

    from dask.distributed import Client
    import curvesmooth.dask
    client = Client("scheduler:8786")            # or LocalCluster(); without a client, Dask's own scheduler
    summaries = curvesmooth.dask.smooth_files(sorted(glob.glob("masks/*.png")), "smoothed", radius=4)

Each task is curvesmooth.smooth_file, so every output is the single-process (and the command line's) output
byte for byte: the solver is deterministic, whatever worker or thread runs it. Workers need curvesmooth
importable and the files reachable under the same paths (a shared file system).
"""

import os

import dask.bag

from .files import smooth_file

# The command line's folder mode takes the same image files.
_IMAGE_EXTENSIONS = (".png", ".jpg", ".jpeg", ".jpe", ".tif", ".tiff", ".bmp", ".dib", ".pbm", ".pgm", ".ppm",
                     ".pnm", ".pxm", ".webp", ".jp2", ".exr", ".hdr", ".pic", ".sr", ".ras")


def _input_paths(paths):
    if isinstance(paths, (str, os.PathLike)):
        folder = os.fspath(paths)
        if not os.path.isdir(folder):
            raise ValueError(f"{folder}: not a folder (give a folder or a list of files)")
        return sorted(os.path.join(folder, name) for name in os.listdir(folder)
                      if name.lower().endswith(_IMAGE_EXTENSIONS) and os.path.isfile(os.path.join(folder, name)))
    return [os.fspath(path) for path in paths]


def output_names(paths, out_dir, contours="json", stats=True, coco=False, labelme=False):
    """The jobs smooth_files runs: one dict per input with the file names it writes, named as the command
    line's folder mode names them: STEM.png, STEM.contours.FORMAT, STEM.stats.json (and STEM.coco.json,
    STEM.labelme.json) in out_dir, with the whole file name instead of the stem when two inputs share a stem."""
    inputs = _input_paths(paths)
    stems = [os.path.splitext(os.path.basename(path))[0] for path in inputs]
    jobs = []
    for path, stem in zip(inputs, stems):
        base = os.path.basename(path) if stems.count(stem) > 1 else stem
        job = {"input": path, "output": os.path.join(out_dir, base + ".png")}
        if contours:
            job["contours"] = os.path.join(out_dir, f"{base}.contours.{contours}")
        if stats:
            job["stats"] = os.path.join(out_dir, base + ".stats.json")
        if coco:
            job["coco"] = os.path.join(out_dir, base + ".coco.json")
        if labelme:
            job["labelme"] = os.path.join(out_dir, base + ".labelme.json")
        jobs.append(job)
    if len({job["output"] for job in jobs}) != len(jobs):
        raise ValueError("two inputs have the same file name in different folders; their outputs would collide")
    return jobs


def _run(job, keywords, on_error):
    try:
        return smooth_file(job["input"], job["output"], contours=job.get("contours"), stats=job.get("stats"),
                           coco=job.get("coco"), labelme=job.get("labelme"), **keywords)
    except Exception as error:  # noqa: BLE001 - one bad file must not stop the others when asked
        if on_error == "raise":
            raise
        return {"input": job["input"], "error": f"{type(error).__name__}: {error}"}


def smooth_files(paths, out_dir, *, contours="json", stats=True, coco=False, labelme=False, on_error="raise",
                 npartitions=None, scheduler=None, **keywords):
    """Smooths image files on Dask (a dask.bag, one file per task) and returns one summary dict per input.

    paths: a list of image files, or a folder (its image files, sorted). out_dir: created if missing.
    contours: 'json', 'geojson', 'svg' or None; stats, coco, labelme: write STEM.stats.json, STEM.coco.json,
    STEM.labelme.json.
    on_error: 'raise' (the first failure stops the computation) or 'report' (a failed file's summary has
    an 'error' entry and the others go on, as in the command line's folder mode).
    npartitions: the bag's partitions (default one per file). scheduler: passed to compute(); the default is
    the active distributed Client if there is one, else Dask's default for bags (processes).
    Other keywords go to smooth_file: labels, threshold, invert, blur, and smooth()'s keywords.
    """
    if on_error not in ("raise", "report"):
        raise ValueError(f"on_error must be 'raise' or 'report', got {on_error!r}")
    if contours not in (None, "json", "geojson", "svg"):
        raise ValueError(f"contours must be 'json', 'geojson', 'svg' or None, got {contours!r}")
    out_dir = os.fspath(out_dir)
    jobs = output_names(paths, out_dir, contours, stats, coco, labelme)
    if not jobs:
        return []
    os.makedirs(out_dir, exist_ok=True)
    bag = dask.bag.from_sequence(jobs, npartitions=npartitions or len(jobs))
    return bag.map(_run, keywords, on_error).compute(scheduler=scheduler)
