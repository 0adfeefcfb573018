"""03_prefiltering — Prefiltering (mip pyramids and level selection, RIP maps, summed-area tables): what grading knows about it (autograder/assignments/__init__.py lists the files)."""

NAME = "03_prefiltering"
