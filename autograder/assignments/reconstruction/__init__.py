"""02_reconstruction — Reconstruction (nearest, bilinear and Hermite samplers, wrap modes): what grading knows about it (autograder/assignments/__init__.py lists the files)."""

NAME = "02_reconstruction"
