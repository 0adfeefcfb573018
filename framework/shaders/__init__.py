"""GLSL sources: `.glsl` pieces in `glsl/`, composed by `compose` with true `#line` numbers."""
