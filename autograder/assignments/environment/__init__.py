"""05_environment — Environment reflection (cube and sphere maps): what grading knows about it (autograder/assignments/__init__.py lists the files)."""

NAME = "05_environment"
