"""Image comparison with OpenImageIO, judged by a rule in idiff's terms, with a diff image every time.

`ImageBufAlgo.compare(A, B, failthresh, warnthresh)` gives mean, RMS, max error, PSNR and the number of pixels
with a channel over the fail threshold; idiff passes when nfail ≤ failpercent % of the pixels and the max error
≤ hardfail. FLIP (`ImageBufAlgo.FLIP_diff`, OpenImageIO ≥ 3.1) is reported, not judged, where present.
"""

from __future__ import annotations

from dataclasses import asdict, dataclass, field

import numpy as np
import OpenImageIO as oiio

SENTINEL = np.array([1.0, 0.0, 1.0, 1.0], dtype=np.float32)  # hook_support.glsl's TEXGL_SENTINEL, opaque
DIFF_SCALE = 16.0  # Blender's render tests show diffs ×16


@dataclass(frozen=True)
class Rule:
    """idiff's terms: a pixel fails when a channel differs by more than `failthresh` (warns over
    `warnthresh`); the image fails when more than `failpercent` % of its pixels fail, or when any channel of
    any pixel differs by more than `hardfail`."""

    failthresh: float
    failpercent: float
    hardfail: float = float("inf")
    warnthresh: float | None = None
    reason: str = ""


@dataclass
class Comparison:
    passed: bool
    meanerror: float
    rms_error: float
    psnr: float
    maxerror: float
    maxx: int
    maxy: int
    nfail: int
    nwarn: int
    npixels: int
    failpercent: float
    flip_mean: float | None
    flip_max: float | None
    sentinel_pixels: int  # magenta stub pixels in the student's image that are not in the reference
    rule: Rule
    diff: np.ndarray = field(repr=False)  # (H, W, 4) float32: |a − b| × DIFF_SCALE, alpha 1

    def metrics(self) -> dict:
        d = asdict(self)
        d.pop("diff")
        d["rule"] = asdict(self.rule)
        return d

    def summary(self) -> str:
        text = (f"{self.nfail} of {self.npixels} pixels over {self.rule.failthresh:g} "
                f"({self.failpercent:.3g} %, allowed {self.rule.failpercent:g} %); max error {self.maxerror:.4g} "
                f"at ({self.maxx}, {self.maxy})")
        if np.isfinite(self.rule.hardfail):
            text += f" (hard fail over {self.rule.hardfail:g})"
        text += f"; mean {self.meanerror:.3g}, RMS {self.rms_error:.3g}"
        if self.flip_mean is not None:
            text += f"; FLIP mean {self.flip_mean:.3g}"
        return text


def _buf(pixels: np.ndarray) -> oiio.ImageBuf:
    return oiio.ImageBuf(np.ascontiguousarray(pixels, dtype=np.float32))


def compare(student: np.ndarray, reference: np.ndarray, rule: Rule) -> Comparison:
    """Both (H, W, 4) float32 linear, top row first."""
    if student.shape != reference.shape:
        raise ValueError(f"image sizes differ: {student.shape} vs {reference.shape}")
    a, b = _buf(student), _buf(reference)
    warn = rule.warnthresh if rule.warnthresh is not None else rule.failthresh / 2
    res = oiio.ImageBufAlgo.compare(a, b, rule.failthresh, warn)
    npixels = student.shape[0] * student.shape[1]
    # NaN and inf never pass (compare treats NaN oddly): count them as failing with an infinite error
    bad = ~np.isfinite(student).all(axis=2)
    nfail = int(res.nfail) + int(bad.sum())
    maxerror = float("inf") if bad.any() else float(res.maxerror)
    failpercent = 100.0 * nfail / npixels
    flip_mean = flip_max = None
    if hasattr(oiio.ImageBufAlgo, "FLIP_diff") and not bad.any():
        rgb = lambda p: oiio.ImageBuf(np.ascontiguousarray(np.clip(p[..., :3], 0, None), np.float32))  # noqa
        flip = oiio.ImageBufAlgo.FLIP_diff(rgb(reference), rgb(student), hdr=0)
        if not flip.has_error:
            flip_mean = float(flip.spec().get_float_attribute("FLIP:meanerror", 0.0))
            flip_max = float(flip.spec().get_float_attribute("FLIP:maxerror", 0.0))
    sentinel = (np.all(student == SENTINEL, axis=2) & ~np.all(reference == SENTINEL, axis=2)).sum()
    diff = np.abs(np.nan_to_num(student, nan=1.0, posinf=1.0, neginf=1.0) - reference) * DIFF_SCALE
    diff[..., 3] = 1.0
    passed = failpercent <= rule.failpercent and maxerror <= rule.hardfail and not bad.any()
    return Comparison(passed=passed, meanerror=float(res.meanerror), rms_error=float(res.rms_error),
                      psnr=float(res.PSNR), maxerror=maxerror, maxx=int(res.maxx), maxy=int(res.maxy),
                      nfail=nfail, nwarn=int(res.nwarn), npixels=npixels, failpercent=failpercent,
                      flip_mean=flip_mean, flip_max=flip_max, sentinel_pixels=int(sentinel), rule=rule,
                      diff=np.clip(diff, 0.0, 1.0).astype(np.float32))
