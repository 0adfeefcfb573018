"""03_prefiltering, prefiltering (mip pyramids, level selection, RIP maps, summed-area tables): what grading knows of it
(the files: autograder/assignments/__init__.py)."""
