"""04_bump's unit: a height field on a surface (`[objects.material.bump]`), as a bump map (the normal perturbed by
the student's `bump_normal`) or, with `displace`, a displacement map (the vertices moved by `displace` on a mesh
tessellated to the scene's density, shaded with the displaced mesh's own normal, which the vertex piece differences
through `displace`). Only an object with a bump table gets its attributes (tangents; a displacement's normal
derivatives too), its defines, its pieces and its resources (the height texture; the gradient texture for a bump
map's `precomputed`)."""

from framework.features.bump.unit import BumpMap  # noqa: F401
