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

# 03_prefiltering's renders go through the submission's mip_level, whose λ GL lets lie anywhere in
# log2(max(m_u, m_v)) … log2(m_u + m_v) (dEQP's bounds, which the probes accept): a legal formula other than the
# solution's length() moves λ by up to log2 √2 = ½ level on diagonal footprints. The rules below let the two
# extremes of that interval pass and were measured at 128² against the references (solution's pyramid):
#                          upper bound (m_u + m_v)   lower bound (max)   λ + 1 (mutant)   no blend / nearest ±1
#   trilinear_plane        5.3 % > 0.05, max 0.13    0.02 %, 0.06        22 %, 0.34       9.6 %, 0.39
#   mip_debug_levels       29.5 %, max 0.41          7.0 %, 0.14         46 %, 1.0        30 %, 1.0
#   mip_nearest_plane      4.2 %                     0.24 %              20 %             25 %
#   mip_debug_nearest      8.5 %                     0.6 %               38 %             50 %
# So the images catch gross mistakes (a level off by one, no blend); the probes, which know the legal interval
# per input, are what name the finer ones.
PREFILTERED = Rule(failthresh=0.05, failpercent=3.0, hardfail=0.5,
                   reason="RIP and SAT planes: no λ freedom (their footprints are fixed by the contract); float32 only")
TRILINEAR_PLANE = Rule(failthresh=0.05, failpercent=8.0, hardfail=0.25,
                       reason="a legal λ may differ by up to ½ level: the band where the squares fade differs by < 0.13")
LEVEL_COLOURS = Rule(failthresh=0.05, failpercent=35.0, hardfail=0.6,
                     reason="mip_debug's colours show λ itself: a legal λ shifts the blend of two neighbouring level "
                            "colours (< 0.41); a missing blend or a wrong level shows a whole other colour")
NEAREST_PLANE = Rule(failthresh=0.05, failpercent=10.0,
                     reason="nearest-mip: the level switches where λ crosses k + ½, which a legal λ moves")
NEAREST_LEVEL_COLOURS = Rule(failthresh=0.05, failpercent=20.0,
                             reason="nearest-mip on the level colours: a legal λ moves each colour's border")
