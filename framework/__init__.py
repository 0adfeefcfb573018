"""texgl: a headless OpenGL teaching framework for the "Textures and aliasing" chapter."""

__version__ = "0.1.0"
