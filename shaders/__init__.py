"""GLSL sources for the G-buffer and UV-space passes (package data; see roompainter.render.gl.shader_source)."""
