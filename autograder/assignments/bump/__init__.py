"""04_bump — Bump and displacement maps: what grading knows about it (autograder/assignments/__init__.py lists the files)."""

NAME = "04_bump"
