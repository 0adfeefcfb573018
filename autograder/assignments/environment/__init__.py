"""05_environment, environment reflection (cube and sphere maps): what grading knows of it
(the files: autograder/assignments/__init__.py)."""
