"""The methods `texgl bench` compares: every filter of the scene schema that reconstructs or prefilters a texture,
GL's own and the solutions' hooks. `texels` is what one pixel fetches at most, read off the code that runs it
(GL's sampler per the GL 4.6 spec, the hooks per solutions/), so a reader can set error against work as well as time.
"""

from __future__ import annotations

from dataclasses import dataclass


@dataclass(frozen=True)
class Method:
    filter: str  # the scene schema's texture.filter
    label: str
    owner: str  # "GL", or the assignment whose solution hooks run it
    texels: int  # texels fetched per pixel, at most


METHODS: tuple[Method, ...] = (
    Method("gl_nearest", "GL_NEAREST", "GL", 1),
    Method("gl_linear", "GL_LINEAR", "GL", 4),
    Method("gl_trilinear", "LINEAR_MIPMAP_LINEAR", "GL", 8),
    Method("gl_anisotropic", "16× anisotropic", "GL", 128),  # up to 16 trilinear probes along the footprint
    Method("nearest", "sample_nearest", "02_reconstruction", 1),
    Method("bilinear", "sample_bilinear", "02_reconstruction", 4),
    Method("hermite", "sample_hermite", "02_reconstruction", 4),
    Method("mip_nearest", "sample_mip_nearest", "03_prefiltering", 1),
    Method("trilinear", "sample_trilinear", "03_prefiltering", 8),
    Method("rip", "sample_rip", "03_prefiltering", 16),  # 4 bilinear lookups in the RIP atlas
    Method("sat", "sample_sat", "03_prefiltering", 32),  # 4 corners × 2 words, × up to 4 boxes across a REPEAT edge
)

QUICK_METHODS = ("gl_nearest", "gl_linear", "gl_trilinear", "gl_anisotropic", "bilinear", "trilinear", "sat")


def by_filter(name: str) -> Method:
    return next(m for m in METHODS if m.filter == name)
