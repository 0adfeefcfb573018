"""04_bump's unit: a height field on a surface (`[objects.material.bump]`), as a bump map (the normal perturbed by
the student's `bump_normal`) and, with `displace`, a displacement map too (the vertices moved by `displace` on a
mesh tessellated to the scene's density). Only an object with a bump table gets its tangent attribute, its
defines, its pieces and its resources (the height texture; the gradient texture when `precomputed`)."""

from framework.features.bump.unit import BumpMap  # noqa: F401
