"""Which glslang tables each native worker builds first (standard library only: toonflect's
entry point imports it to start the workers of a cold build before the toolchain is imported).

glslang builds its built-in symbol tables once per process and language (their cost per
language: docs/figures/tools.md). With two workers the work is split so that each
language's tables are built in one process only and the two workers' busy times are close
(docs/figures/build.md, per worker): worker 0 compiles GLSL (and spirv-vals it), then checks
WGSL, ES 3.00 and ES 3.10; worker 1 checks HLSL, glslang's costliest validation. (More
workers share the phases freely; the two first ones are warmed the same way.)
"""
SPLIT = {0: ["wgsl", "glsl300es", "glsl310es"], 1: ["hlsl"]}
_V = "void main() { gl_Position = vec4(0.0); }"
_F = "layout(location = 0) out vec4 o; void main() { o = vec4(1.0); }"
WARMUP = {
    "glsl": [{"op": "glsl_to_spirv", "source": f"#version 450\n{_V}\n", "stage": "vert", "name": "warmup", "target_env": "vulkan1.1"},
             {"op": "glsl_to_spirv", "source": f"#version 450\n{_F}\n", "stage": "frag", "name": "warmup", "target_env": "vulkan1.1"}],
    "glsl300es": [{"op": "glsl_es_check", "source": f"#version 300 es\nprecision highp float;\n{s}\n", "stage": st}
                  for s, st in ((_V, "vert"), (_F, "frag"))],
    "glsl310es": [{"op": "glsl_es_check", "source": f"#version 310 es\nprecision highp float;\n{s}\n", "stage": st}
                  for s, st in ((_V, "vert"), (_F, "frag"))],
    "hlsl": [{"op": "hlsl_to_spirv", "source": "float4 main() : SV_Position { return 0; }\n", "stage": "vert", "entry": "main", "invert_y": False},
             {"op": "hlsl_to_spirv", "source": "float4 main() : SV_Target0 { return 1; }\n", "stage": "frag", "entry": "main", "invert_y": False}],
}


def plan(workers: int, targets) -> list[list[dict]]:
    """The warm-up requests of each worker (a list per worker that gets any)."""
    if workers == 1:
        return [WARMUP["glsl"] + [r for t in targets if t in WARMUP for r in WARMUP[t]]]
    return [WARMUP["glsl"] + [r for t in SPLIT[0] if t in targets for r in WARMUP.get(t, [])],
            [r for t in SPLIT[1] if t in targets for r in WARMUP.get(t, [])]]
