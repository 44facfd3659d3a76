"""toonflect: a toon-shading shader pack and the toolchain that cross-compiles it.

`toonflect build` compiles every technique in shaders/ to every target in targets/ (SPIR-V,
WGSL, HLSL, GLSL ES 3.00 and 3.10), validates every output and writes one manifest;
`toonflect compile` does the same for standalone stage files. See docs/toolchain.md.
"""
__version__ = "0.1.0"
