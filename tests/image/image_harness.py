"""Comparing pictures of dump image: the same deck rendered by LAMMPS and by pylmp. LAMMPS
here is built without PNG support and its JPEG is lossy, so the reference pictures are PPM;
``read_picture`` reads any format Pillow reads. ``compare`` measures what the tests assert:
the size, the framing (the bounding box of the pixels that differ from the background), the
most common colours (flat regions: background, box, the lit centres of spheres) and the mean
absolute difference per pixel and channel."""

from __future__ import annotations

import sys
from dataclasses import dataclass
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).parents[1] / "setup"))

from setup_harness import lammps_runs, pylmp_run  # noqa: F401


def read_picture(path: Path) -> np.ndarray:
    from PIL import Image
    with Image.open(path) as picture:
        return np.asarray(picture.convert("RGB")).astype(np.int64)


def framing(picture: np.ndarray, background) -> tuple[int, int, int, int]:
    """(top, bottom, left, right) of the pixels that are not the background."""
    drawn = np.any(picture != np.asarray(background), axis=2)
    rows, cols = np.flatnonzero(drawn.any(axis=1)), np.flatnonzero(drawn.any(axis=0))
    if len(rows) == 0:
        return (0, 0, 0, 0)
    return (int(rows[0]), int(rows[-1]), int(cols[0]), int(cols[-1]))


def common_colors(picture: np.ndarray, n: int = 4) -> set[tuple[int, int, int]]:
    flat = picture.reshape(-1, 3)
    colors, counts = np.unique(flat, axis=0, return_counts=True)
    return {tuple(int(v) for v in colors[i]) for i in np.argsort(-counts)[:n]}


@dataclass
class Comparison:
    shape: tuple
    frame_ref: tuple
    frame_got: tuple
    mean_abs: float        # per pixel and channel, 0..255
    differing: float       # fraction of pixels with any channel different
    colors_ref: set
    colors_got: set

    def frame_offset(self) -> int:
        return max(abs(a - b) for a, b in zip(self.frame_ref, self.frame_got))


def compare(ref: np.ndarray, got: np.ndarray) -> Comparison:
    assert ref.shape == got.shape, f"picture sizes differ: LAMMPS {ref.shape}, pylmp {got.shape}"
    background = tuple(int(v) for v in ref[0, 0])
    diff = np.abs(ref - got)
    return Comparison(ref.shape, framing(ref, background), framing(got, background),
                      float(diff.mean()), float(np.any(diff > 0, axis=2).mean()),
                      common_colors(ref), common_colors(got))


def assert_pictures_agree(ref_path: Path, got_path: Path, mean_abs: float = 0.5,
                          differing: float = 0.01, colors: bool = True) -> Comparison:
    ref, got = read_picture(ref_path), read_picture(got_path)
    result = compare(ref, got)
    assert result.frame_offset() <= 1, (result.frame_ref, result.frame_got)
    if colors:
        assert result.colors_ref == result.colors_got, (result.colors_ref, result.colors_got)
    assert result.mean_abs <= mean_abs, result
    assert result.differing <= differing, result
    return result
