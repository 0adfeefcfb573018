"""01_mapping — Mapping a texture onto a surface (cylinder and sphere maps, tiling): what grading knows about it (autograder/assignments/__init__.py lists the files)."""

NAME = "01_mapping"
