"""06_antialiasing — Antialiasing (supersampling patterns, reconstruction filters, adaptive sampling): what grading knows about it (autograder/assignments/__init__.py lists the files)."""

NAME = "06_antialiasing"
