"""07_solid, solid textures (noise, turbulence, marble, wood, frequency clamping): what grading knows of it
(the files: autograder/assignments/__init__.py)."""
