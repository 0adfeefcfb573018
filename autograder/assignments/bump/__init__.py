"""04_bump, bump and displacement maps: what grading knows of it
(the files: autograder/assignments/__init__.py)."""
