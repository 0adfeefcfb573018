"""01_mapping, mapping a texture onto a surface (cylinder and sphere maps, tiling): what grading knows of it
(the files: autograder/assignments/__init__.py)."""
