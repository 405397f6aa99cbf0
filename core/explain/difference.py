"""How far a method's image is from the float64 robust reference: per pixel, the largest channel
difference in 8-bit levels (1/255), as a heat map with a legend, and the count of pixels off.

A difference of 1 level is rounding (float32 arithmetic near a half level); more is the method
failing: a hit missed, a shadow ray hitting its own surface (acne), a root off by a radius.
"""
import numpy as np

# (lowest level, highest level, color, what it means) in steps of 1/255
LEVELS = [(0, 0, (0, 0, 0), "0: the same"),
          (1, 1, (40, 70, 160), "1/255: rounding"),
          (2, 3, (40, 170, 90), "2 to 3/255"),
          (4, 15, (240, 200, 40), "4 to 15/255"),
          (16, 255, (230, 40, 40), "16/255 and more")]


def difference(image, reference):
    """The largest of the three channels' |image - reference|, per pixel, in levels (uint8)."""
    return np.abs(image.astype(np.int16) - reference.astype(np.int16)).max(axis=2).astype(np.uint8)


def heat(diff):
    """The heat map of a difference: one color per band of LEVELS."""
    out = np.zeros(diff.shape + (3,), np.uint8)
    for lo, hi, color, _ in LEVELS:
        out[(diff >= lo) & (diff <= hi)] = color
    return out


def off(diff):
    """(pixels off by more than 1/255, all pixels, the largest difference)."""
    return int((diff > 1).sum()), int(diff.size), int(diff.max()) if diff.size else 0


def summary(diff, method):
    n, total, worst = off(diff)
    return (f"{method} against float64 robust: {n} of {total} pixels off by more than 1/255 "
            f"({100.0 * n / max(1, total):.2f} %), the largest {worst}/255")


def legend():
    return [(tuple(c / 255 for c in color), text) for _, _, color, text in LEVELS]
