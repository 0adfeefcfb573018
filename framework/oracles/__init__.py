"""Float64 numpy oracles for the hooks: the second, independent implementation that the project's tests and
the autograder's probes compare a hook against, with the acceptance model of `expect.py`.

Written from the slides and the GL spec, not from the GLSL solutions: pure, vectorised functions.
"""
