"""07_solid — Solid textures (noise, turbulence, marble and wood, filtering by frequency clamping): what grading knows about it (autograder/assignments/__init__.py lists the files)."""

NAME = "07_solid"
