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
# log2(max(m_u, m_v)) … log2(m_u + m_v) (dEQP's bounds, which the probes accept), and nearest-mip may round either
# way at k + ½. Measured at 128² against the references (solution's λ = log2 of length(), its pyramid) on llvmpipe
# (Mesa 22.3.6, LLVM 15, an AVX-512 Xeon, 2026-12-15), by tests/prefiltering/test_variants.py's correct variants at
# both ends (% of pixels over 0.05, max error) and by mutants (test_mutants.py prints each one's, pytest -s; λ − 1
# was measured the same way, it is not in the suite):
#                        lower end max(m_u,m_v)  upper end m_u + m_v  λ + 1       λ − 1       log2 ρ²     no blend    nearest +1  nearest ⌊λ⌋
#   trilinear_plane      0.02 %, 0.06            7.8 %, 0.13          22 %, 0.34  16 %, 0.40  17 %, 0.48  9.6 %, 0.39  —           —
#   mip_debug_levels     7.0 %, 0.14             35.8 %, 0.41         46 %, 1.0   32 %, 1.0   31 %, 1.0   30 %, 1.0    —           —
#   mip_nearest_plane    0.24 %, 0.24            6.1 %, 0.34          20 %, 0.37  15 %, 0.48  14 %, 0.50  —            24 %, 0.37  7.8 %, 0.46
#   mip_debug_nearest    0.59 %, 0.65            11.3 %, 1.0          38 %, 1.0   27 %, 1.0   26 %, 1.0   —            50 %, 1.0   15 %, 1.0
# (⌊λ + ½⌋ and round(λ) for nearest-mip, ½·log2 ρ², the SAT and RIP variants: identical to the references.)
# The legal upper end covers more pixels of mip_debug_levels than three mutants do: there the pixel count cannot
# tell them apart, the hard fail does (a legal λ blends two neighbouring colours, < 0.41; a wrong one shows a whole
# other colour, 1.0). Elsewhere the allowance sits between the legal maximum and the nearest mutant; pixels differ
# across CPUs and Mesa builds by ~1e-7, which moves a handful of pixels (< 0.1 %), well inside these margins. The
# probes, which know the legal interval per input, are what name the finer mistakes.
PREFILTERED = Rule(failthresh=0.05, failpercent=3.0, hardfail=0.5,
                   reason="RIP and SAT planes: no λ freedom (their footprints are fixed by the contract); float32 only")
TRILINEAR_PLANE = Rule(failthresh=0.05, failpercent=9.0, hardfail=0.25,
                       reason="a legal λ may differ by up to ½ level (7.8 % of pixels, < 0.13); a wrong level or a "
                              "missing blend moves a colour by > 0.34")
LEVEL_COLOURS = Rule(failthresh=0.05, failpercent=40.0, hardfail=0.6,
                     reason="mip_debug's colours show λ itself: a legal λ shifts the blend of two neighbouring level "
                            "colours (35.8 % of pixels, < 0.41); a missing blend or a wrong level shows a whole other "
                            "colour (1.0)")
NEAREST_PLANE = Rule(failthresh=0.05, failpercent=7.0,
                     reason="nearest-mip: the level switches where λ crosses k + ½, which a legal λ moves (6.1 % of "
                            "pixels); a level off by one moves 14 % or more")
NEAREST_LEVEL_COLOURS = Rule(failthresh=0.05, failpercent=13.5,
                             reason="nearest-mip on the level colours: a legal λ moves each colour's border (11.3 % of "
                                    "pixels); a level off by one or ⌊λ⌋ for ⌈λ + ½⌉ − 1 moves 15 % or more")

# 04_bump: a bump map's renders are smooth functions of the hooks' outputs (correct variants differ by float32
# rounding, < 1e-5), so CONTINUOUS; with a shadow map, a depth comparison may flip at a shadow's edge when the
# displaced positions round otherwise, which changes a few edge pixels by a PCF step (1/9 of the light).
SHADOWED = Rule(failthresh=0.01, failpercent=0.5, hardfail=0.2,
                reason="a shadow's edge: a depth test may flip where positions round otherwise (one 3×3 PCF step)")
