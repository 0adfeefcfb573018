"""02_reconstruction, reconstruction (nearest, bilinear and Hermite samplers, wrap modes): what grading knows of it
(the files: autograder/assignments/__init__.py)."""
