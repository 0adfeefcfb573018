"""The README's pictures for 06_antialiasing, like the slides': the checker plane at 1, 2, 4 and 16 samples a
pixel; adaptive supersampling at several (min, max) levels with a map of where it spent samples; the sample
patterns drawn; the filters' shapes and spectra. `python -m framework.features.antialiasing.figures DIR` (the
solution's hooks; matplotlib, the `chart` extra)."""

from __future__ import annotations

import dataclasses
import sys
from pathlib import Path

import numpy as np

from framework.scene import load_scene
from framework.scene.schema import AA_FILTERS, Antialiasing

SCENES = Path(__file__).resolve().parents[3] / "scenes" / "06_antialiasing"
RADII = {"box": 0.5, "tent": 1.0, "gaussian": 1.5, "lanczos": 2.0}


def _render(renderer, scene, aa):
    """(pixels, the level of each pixel's samples (adaptive) or None)."""
    frame = renderer.run(dataclasses.replace(scene, antialiasing=aa))
    levels = None
    if aa is not None and aa.pattern == "adaptive":
        layout = frame.targets["aa_layout"]
        w, h = layout.size
        store = np.frombuffer(frame.targets["aa_store"].color_attachments[0].read(),
                              np.float32).reshape(h, w, 4)
        x, y, bw, bh = layout.block(0)
        levels = (store[y:y + bh, x:x + bw, 3] - 1)[::-1]
    return np.clip(frame.targets["image"].pixels[..., :3], 0, 1), levels, frame.counters


def _srgb(x):
    from framework.colour import linear_to_srgb

    return linear_to_srgb(np.clip(x, 0, 1))


def main(out: Path) -> None:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    from framework.hooks import SOLUTIONS, load_python, resolver
    from autograder.assignments.antialiasing.oracle import weight
    from framework.platforms import create_context
    from framework.renderer import Renderer

    out.mkdir(parents=True, exist_ok=True)
    renderer = Renderer(create_context(), resolver(solution=True))
    checker = dataclasses.replace(load_scene(SCENES / "checker_plane.toml"), size=(160, 120))
    crop = (slice(30, 100), slice(0, 160))

    # 1, 2, 4, 16 samples a pixel (slides "Sur-échantillonnage")
    runs = [("1 a pixel", None), ("2 a pixel (random)", Antialiasing("random", 2, seed=3)),
            ("4 a pixel (2×2)", Antialiasing("regular", 4)), ("16 a pixel (4×4)", Antialiasing("regular", 16))]
    fig, axes = plt.subplots(1, 4, figsize=(12, 2.9))
    for ax, (label, aa) in zip(axes, runs):
        ax.imshow(_srgb(_render(renderer, checker, aa)[0][crop]), interpolation="nearest")
        ax.set_title(label)
        ax.axis("off")
    fig.tight_layout()
    fig.savefig(out / "samples_per_pixel.png", dpi=90)
    plt.close(fig)

    # adaptive, (min, max) under each image, and where the samples went (slides "Échantillonnage adaptatif")
    levels = [(0, 0), (1, 2), (1, 4), (2, 4)]
    fig, axes = plt.subplots(2, 4, figsize=(12, 5.4))
    for k, (lo, hi) in enumerate(levels):
        aa = Antialiasing("adaptive", threshold=0.05, levels=(lo, hi))
        pixels, level, counters = _render(renderer, checker, aa)
        axes[0][k].imshow(_srgb(pixels[crop]), interpolation="nearest")
        axes[0][k].set_title(f"min {lo}, max {hi}: {counters['samples shaded'] / (160 * 120):.1f} spp")
        im = axes[1][k].imshow(4.0 ** level[crop], cmap="magma", interpolation="nearest",
                               norm=matplotlib.colors.LogNorm(1, 256))
        axes[1][k].set_title("samples a pixel")
        for ax in (axes[0][k], axes[1][k]):
            ax.axis("off")
    fig.colorbar(im, ax=axes[1].tolist(), shrink=0.8, ticks=[1, 4, 16, 64, 256], format="%d")
    fig.savefig(out / "adaptive.png", dpi=90)
    plt.close(fig)

    # the patterns, drawn: 3×3 pixels of each, with the strata (slides "Perturbations stochastiques")
    patterns = load_python(SOLUTIONS / "06_antialiasing" / "patterns.py")
    fig, axes = plt.subplots(1, 3, figsize=(10.5, 3.9))
    for ax, (name, n) in zip(axes, (("regular", 4), ("jittered", 4), ("random", 16))):
        pos = getattr(patterns, f"{name}_pattern")(n, 9, 5)
        for p in range(9):
            ox, oy = p % 3, p // 3
            ax.plot(ox + pos[p, :, 0], oy + pos[p, :, 1], "o", ms=3, color="C0")
        for t in np.arange(0, 3.01, 0.25):
            ax.axhline(t, color="0.85", lw=0.5)
            ax.axvline(t, color="0.85", lw=0.5)
        for t in range(4):
            ax.axhline(t, color="k", lw=1)
            ax.axvline(t, color="k", lw=1)
        ax.set_title(f"{name} ({4 * 4 if name != 'random' else n} a pixel), 3×3 pixels")
        ax.set_xlim(0, 3)
        ax.set_ylim(0, 3)
        ax.set_aspect("equal")
        ax.set_xticks([])
        ax.set_yticks([])
    fig.tight_layout()
    fig.savefig(out / "patterns.png", dpi=90)
    plt.close(fig)

    # the filters: their shape along x, and their spectra (slides "Filtres", "Filtre idéal")
    x = np.linspace(-3, 3, 1201)
    fig, (a1, a2) = plt.subplots(1, 2, figsize=(11, 3.6))
    f = np.fft.rfftfreq(8192, d=x[1] - x[0])
    for name in AA_FILTERS:
        r = RADII[name]
        w = weight(x, np.zeros_like(x), r, AA_FILTERS.index(name))
        a1.plot(x, w / w.max(), label=f"{name}, radius {r}")
        spectrum = np.abs(np.fft.rfft(w, 8192))
        a2.semilogy(f, spectrum / spectrum[0] + 1e-6, label=name)
    a1.plot(x, np.sinc(x), "k:", lw=1, label="sinc (ideal)")
    a1.axhline(0, color="0.6", lw=0.5)
    a1.set_xlabel("offset from the pixel's centre (pixels)")
    a1.set_title("shape (normalised to 1 at 0)")
    a1.legend(fontsize=8)
    a2.axvline(0.5, color="k", ls=":", lw=1)
    a2.text(0.52, 0.3, "Nyquist: ½ cycle a pixel", fontsize=8)
    a2.set_xlim(0, 3)
    a2.set_ylim(1e-4, 2)
    a2.set_xlabel("frequency (cycles a pixel)")
    a2.set_title("spectrum |F| (the ideal: 1 below ½, 0 above)")
    a2.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(out / "filters.png", dpi=90)
    plt.close(fig)

    # the zone plate: regular against jittered at 16 a pixel, the regular grid's false rings past its Nyquist limit
    zone = load_scene(SCENES / "zone_plate.toml")
    fig, axes = plt.subplots(1, 4, figsize=(13, 3.7))
    for ax, (label, aa) in zip(axes, (("1 a pixel", None), ("regular 4×4", Antialiasing("regular", 16)),
                                      ("jittered 4×4, one pattern", Antialiasing("jittered", 16, seed=3)),
                                      ("jittered 4×4, tile = 4", Antialiasing("jittered", 16, seed=3, tile=4)))):
        ax.imshow(_srgb(_render(renderer, zone, aa)[0]), interpolation="nearest")
        ax.set_title(label)
        ax.axis("off")
    fig.tight_layout()
    fig.savefig(out / "zone_plate.png", dpi=90)
    plt.close(fig)


if __name__ == "__main__":
    main(Path(sys.argv[1]))
