"""Image comparisons that can fail: a NaN, a size mismatch or an empty image
is never a small difference (Python's max() skips a NaN that comes after a
number, and zip() cuts the longer image)."""
import math


def worst_difference(test, reference):
    """The largest |a - b| of two images as flat lists of channel values: NaN
    when either holds a NaN; ValueError when their sizes differ or both are empty."""
    if len(test) != len(reference):
        raise ValueError(f"images of {len(test)} and {len(reference)} values")
    if not test:
        raise ValueError("an empty image")
    worst = 0.0
    for a, b in zip(test, reference):
        d = abs(a - b)
        if math.isnan(d):
            return math.nan
        worst = max(worst, d)
    return worst
