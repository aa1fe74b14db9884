#!/usr/bin/python3
"""Reference SSIM values from scikit-image for StructuralSimilarityTest.

Run with the system Python that has scikit-image (0.19):

    /usr/bin/python3 tests/compare/ssim_reference.py            # rewrites data/ssim/
    /usr/bin/python3 tests/compare/ssim_reference.py --live DIR SEED

The default mode writes the committed pairs and reference.json under
tests/compare/data/ssim/. --live writes one fresh random pair (from SEED) and its
reference.json into DIR, for the test that runs scikit-image at test time.

Image file (.bin): the bytes "SSIMRGB1", then width and height as little-endian
uint32, then width x height x 3 little-endian float32 (R, G, B per pixel, row-major,
row 0 first). Values are rounded to float32 before scikit-image sees them, and
scikit-image is given them as float64, so the reference is the exact definition
evaluated in double on the very values the C++ side reads.
"""
import json
import os
import struct
import sys

import numpy as np
import skimage
from scipy import ndimage
from skimage.metrics import structural_similarity

MAGIC = b"SSIMRGB1"


def write_image(path, rgb):
    height, width, channels = rgb.shape
    assert channels == 3
    with open(path, "wb") as f:
        f.write(MAGIC)
        f.write(struct.pack("<II", width, height))
        f.write(np.ascontiguousarray(rgb, dtype="<f4").tobytes())


def ssim_per_channel(a, b):
    """scikit-image's SSIM of each channel, with the settings of Wang et al. 2004, and
    the full SSIM image averaged over the channels."""
    values = []
    maps = []
    for c in range(3):
        value, full = structural_similarity(
            a[:, :, c].astype(np.float64),
            b[:, :, c].astype(np.float64),
            gaussian_weights=True,
            sigma=1.5,
            use_sample_covariance=False,
            data_range=1.0,
            full=True,
        )
        values.append(float(value))
        maps.append(full)
    return values, np.mean(maps, axis=0)


def pairs():
    rng = np.random.default_rng(20261215)
    out = []

    def f32(x):
        return np.asarray(x, dtype=np.float32)

    # Independent uniform noise: SSIM near 0.
    out.append(("noise_37x23", f32(rng.random((23, 37, 3))), f32(rng.random((23, 37, 3)))))

    # Noise and a noisier copy of it: correlated, SSIM in between.
    a = rng.random((48, 64, 3))
    b = np.clip(a + rng.normal(0.0, 0.1, a.shape), 0.0, 1.0)
    out.append(("noise_correlated_64x48", f32(a), f32(b)))

    # A smooth colour gradient vs a blurred, shifted by one pixel and brightened copy.
    y, x = np.mgrid[0:37, 0:48].astype(np.float64)
    g = np.stack(
        [x / 47.0, y / 36.0, 0.5 + 0.4 * np.sin(x / 6.0) * np.cos(y / 5.0)], axis=2
    )
    blurred = ndimage.gaussian_filter(g, sigma=(1.2, 1.2, 0.0), mode="nearest")
    shifted = np.roll(blurred, shift=1, axis=1)
    out.append(("gradient_48x37", f32(g), f32(np.clip(shifted * 1.05 + 0.03, 0.0, 1.0))))

    # A checkerboard of 3-pixel squares vs noise.
    y, x = np.mgrid[0:23, 0:37]
    checker = ((x // 3 + y // 3) % 2).astype(np.float64)
    out.append(
        ("checker_vs_noise_37x23", f32(np.repeat(checker[:, :, None], 3, axis=2)),
         f32(rng.random((23, 37, 3))))
    )

    # A constant pair: SSIM exactly 1.
    const = np.empty((23, 37, 3))
    const[:] = (0.2, 0.5, 0.9)
    out.append(("constant_37x23", f32(const), f32(const)))

    # The smallest size scikit-image accepts: the border crop leaves one pixel.
    out.append(("noise_11x11", f32(rng.random((11, 11, 3))), f32(rng.random((11, 11, 3)))))

    # Narrow in one direction, with a dark and a bright region (means near 0 and 1).
    a = rng.random((40, 12, 3)) * 0.05
    a[20:] += 0.93
    b = np.clip(a + rng.normal(0.0, 0.02, a.shape), 0.0, 1.0)
    out.append(("dark_bright_12x40", f32(a), f32(b)))
    return out


def write_reference(directory, named_pairs):
    os.makedirs(directory, exist_ok=True)
    entries = []
    for name, a, b in named_pairs:
        write_image(os.path.join(directory, name + "_a.bin"), a)
        write_image(os.path.join(directory, name + "_b.bin"), b)
        per_channel, full = ssim_per_channel(a, b)
        entry = {
            "name": name,
            "a": name + "_a.bin",
            "b": name + "_b.bin",
            "width": int(a.shape[1]),
            "height": int(a.shape[0]),
            "per_channel": per_channel,
            "ssim": float(np.mean(per_channel)),
        }
        # The mirrored border only reaches the map's outer 5 pixels (the mean leaves them
        # out), so small pairs carry the whole map, row-major, to check the border mode.
        if full.size <= 500:
            entry["map"] = [float(v) for v in full.ravel()]
        entries.append(entry)
    reference = {
        "generator": "tests/compare/ssim_reference.py",
        "scikit_image": skimage.__version__,
        "settings": "structural_similarity(gaussian_weights=True, sigma=1.5, "
        "use_sample_covariance=False, data_range=1.0) per channel, float64, mean over R, G, B",
        "pairs": entries,
    }
    with open(os.path.join(directory, "reference.json"), "w") as f:
        json.dump(reference, f, indent=1)
        f.write("\n")


def main(argv):
    if len(argv) == 4 and argv[1] == "--live":
        rng = np.random.default_rng(int(argv[3]))
        width, height = int(rng.integers(11, 80)), int(rng.integers(11, 80))
        a = rng.random((height, width, 3))
        b = np.clip(0.7 * a + 0.3 * rng.random(a.shape), 0.0, 1.0)
        write_reference(argv[2], [("live", a.astype(np.float32), b.astype(np.float32))])
        return 0
    if len(argv) != 1:
        sys.stderr.write(__doc__)
        return 2
    here = os.path.dirname(os.path.abspath(__file__))
    write_reference(os.path.join(here, "data", "ssim"), pairs())
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
