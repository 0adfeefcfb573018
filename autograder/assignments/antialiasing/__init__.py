"""06_antialiasing, antialiasing (sample patterns, reconstruction filters, adaptive supersampling): what grading knows of it
(the files: autograder/assignments/__init__.py)."""
