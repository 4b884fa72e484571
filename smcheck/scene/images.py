"""Image files as textures: the checks a scene loader needs, without numpy.

:func:`probe_image` opens a file with Pillow and checks what the texture unit needs (a readable
image, power-of-two sides) so that ``smcheck budget --scene`` can validate a scene without
importing numpy; :func:`read_rgba8` returns the pixels for the texture builder.
"""

from __future__ import annotations

import warnings
from pathlib import Path


MAX_SIDE = 4096  # the largest texture side a scene may use (scene.MAX_TEXTURE_SIZE)


class ImageError(ValueError):
    """An image file that cannot be a texture; the message says why."""


def probe_image(path: str | Path) -> tuple[int, int]:
    """(width, height) of a readable image with power-of-two sides, else :class:`ImageError`."""
    from PIL import Image, UnidentifiedImageError

    if Path(path).is_dir():
        raise ImageError("is a folder, expected an image file")
    try:
        with warnings.catch_warnings():
            warnings.simplefilter("ignore", Image.DecompressionBombWarning)  # the size check below says it
            with Image.open(path) as image:
                image.verify()
                width, height = image.size
    except FileNotFoundError:
        raise ImageError("no such file") from None
    except Image.DecompressionBombError:  # Pillow refuses to open it at all
        raise ImageError(f"image is too large (textures are at most {MAX_SIDE}×{MAX_SIDE})") from None
    except (UnidentifiedImageError, OSError, ValueError, SyntaxError) as exc:
        raise ImageError(f"not a valid image: {exc}") from None
    if not (is_power_of_two(width) and is_power_of_two(height)):
        raise ImageError(f"image is {width}×{height}; width and height must be powers of two")
    if max(width, height) > MAX_SIDE:
        raise ImageError(f"image is {width}×{height}; textures are at most {MAX_SIDE}×{MAX_SIDE}")
    return width, height


def read_rgba8(path: str | Path):
    """The image as an RGBA8 numpy array (height, width, 4), top row first, after :func:`probe_image`."""
    import numpy as np
    from PIL import Image

    probe_image(path)
    try:
        with Image.open(path) as image:
            return np.asarray(image.convert("RGBA"), np.uint8)
    except (OSError, ValueError, SyntaxError, Image.DecompressionBombError) as exc:  # truncated data that verify() let through
        raise ImageError(f"not a valid image: {exc}") from None


def is_power_of_two(n: int) -> bool:
    """True for 1, 2, 4, ...: the texture sides the texture unit accepts."""
    return n > 0 and n & (n - 1) == 0
