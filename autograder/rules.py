"""The image rules the tests use, each with the reason for its numbers.

References are rendered on llvmpipe from the solutions; a correct submission differs from them only by
float32 rounding in its own arithmetic (another formula: atan instead of acos, r = length(p) or sqrt(...)):
texture coordinates within ~1e-6, so
- through a continuous filter (GL_LINEAR on an RGBA32F texture, exact to ~2e-5 on llvmpipe, or the
  bilinear/Hermite hooks, whose weights move by ~1e-6 · texture size): every channel within 1e-3 of the
  reference. 0.01 (2.5/255, invisible) leaves a factor 10 and stays far under any real mistake (half a
  texel off moves an edge by half a texel: errors ~0.5 on a checkerboard);
- through a discontinuous one (GL_NEAREST, the nearest or tiling hooks): where u·n falls within rounding of
  an integer either texel is legal (GL 4.6 §8.14: the spec fixes no precision for the coordinate), so a few
  pixels along texel edges may take the neighbour's whole colour. Up to 0.5 % of the pixels (82 of a 128²
  frame: a one-pixel line along one edge) may fail; no hard fail (the neighbour's colour is legal);
- at the cylinder's and sphere's seam, the mesh's vertices carry u = 0 and u = 1 alike and the hook's
  per-fragment u may round to either side: same allowance as nearest.
"""

from autograder.compare import Rule

CONTINUOUS = Rule(failthresh=0.01, failpercent=0.0, hardfail=0.02,
                  reason="a continuous filter: float32 rounding of the coordinates moves a colour by < 1e-3")
DISCONTINUOUS = Rule(failthresh=0.01, failpercent=0.5,
                     reason="texel edges: either texel is legal where u·n rounds to an integer")
SEAM = Rule(failthresh=0.01, failpercent=0.5, reason="the seam: u may round to 0 or 1 on its line")
