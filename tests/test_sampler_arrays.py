"""Property-based check of the texture-array pass (toolchain/native/src/sampler_arrays.rs):
generated fragment stages with arrays of combined samplers (2D, cube, 2D array, 2D shadow)
and of separate textures (with one sampler), of sizes 1 to 5, indexed by constants, a uniform block, push constants, a loop counter, a
flat varying and computed values, used by samples (implicit and explicit LOD, with bias),
fetches, size queries and calls. For each one: every target compiles and validates (no
binding arrays), and the SPIR-V naga read after the passes is valid (spirv-val). The render
proof of the pass is tests/test_render_combined.py ("arrays")."""
from __future__ import annotations

import base64
import os
import struct
import subprocess
import sys
from pathlib import Path

import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT / "toolchain"))
from toonflect import native  # noqa: E402

TARGETS = ["wgsl", "hlsl", "glsl300es", "glsl310es"]
# kind -> (GLSL type, coordinate of a sample, what a use may be)
KINDS = {
    "2d": ("sampler2D", "v_uv", ("texture", "lod", "bias", "fetch", "size", "call")),
    "cube": ("samplerCube", "vec3(v_uv, 1.0)", ("texture", "lod", "bias", "size")),
    "array": ("sampler2DArray", "vec3(v_uv, 1.0)", ("texture", "lod", "fetch", "size")),
    "shadow": ("sampler2DShadow", "vec3(v_uv, 0.5)", ("texture", "size")),
    "separate": ("texture2D", "v_uv", ("texture", "lod", "fetch", "size")),   # with `sampler smp`
}
INDICES = ("const", "ubo", "push", "loop", "flat", "computed")


def _index(kind: str, n: int, k: int) -> str:
    return {"const": str(k % n), "ubo": "u.idx", "push": "pc.idx", "loop": "i", "flat": "v_idx",
            "computed": f"(u.idx + int(v_uv.x * 4.0)) % {n}"}[kind]


def _use(name: str, kind: str, use: str, idx: str) -> str:
    glsl_type, coord, _ = KINDS[kind]
    e = f"{name}[{idx}]"
    s = f"sampler2D({e}, smp)" if kind == "separate" else e
    return {
        "texture": f"vec4(texture({s}, {coord}))",
        "lod": f"vec4(textureLod({s}, {coord}, 0.0))",
        "bias": f"vec4(texture({s}, {coord}, 0.5))",
        "fetch": f"texelFetch({e}, {'ivec3(1)' if kind == 'array' else 'ivec2(1)'}, 0)",
        "size": f"vec4(textureSize({e}, 0).xy, 0.0, 0.0)",
        "call": f"through({e}, v_uv)",
    }[use]


@st.composite
def stages(draw):
    arrays = draw(st.lists(st.tuples(st.sampled_from(sorted(KINDS)), st.integers(1, 5)), min_size=1, max_size=3))
    lines, uses = [], []
    for a, (kind, n) in enumerate(arrays):
        lines.append(f"layout(set = 0, binding = {a}) uniform {KINDS[kind][0]} arr{a}[{n}];")
        for _ in range(draw(st.integers(1, 3))):
            use = draw(st.sampled_from(KINDS[kind][2]))
            idx = draw(st.sampled_from(INDICES))
            uses.append((idx, _use(f"arr{a}", kind, use, _index(idx, n, draw(st.integers(0, 4))))))
    body = []
    for idx, expr in uses:
        if idx == "loop":
            n = next(n for (k, n), a in zip(arrays, range(len(arrays))) if f"arr{a}[i]" in expr)
            body.append(f"    for (int i = 0; i < {n}; i++) o += {expr};")
        else:
            body.append(f"    o += {expr};")
    src = "\n".join([
        "#version 450",
        "#extension GL_EXT_samplerless_texture_functions : require",
        *lines,
        f"layout(set = 0, binding = {len(arrays)}) uniform U {{ int idx; }} u;",
        f"layout(set = 0, binding = {len(arrays) + 1}) uniform sampler smp;",
        "layout(push_constant) uniform P { int idx; } pc;",
        "layout(location = 0) in vec2 v_uv;",
        "layout(location = 1) flat in int v_idx;",
        "layout(location = 0) out vec4 o;",
        "vec4 through(sampler2D s, vec2 c) { return textureLod(s, c, 0.0); }",
        "void main() {",
        "    o = vec4(0.0);",
        *body,
        "}",
    ]) + "\n"
    return src


def _fnv(spirv: bytes) -> str:
    h = 0xCBF29CE484222325
    for (w,) in struct.iter_unpack("<I", spirv):
        h = ((h ^ w) * 0x100000001B3) & 0xFFFFFFFFFFFFFFFF
    return f"{h:016x}"


def test_generated_texture_arrays_compile_to_every_target_and_valid_spirv(tmp_path, monkeypatch):
    if not native.native_binary().exists():
        pytest.fail("toonflect-native is missing: run `make setup`")
    dump = tmp_path / "naga_input"
    dump.mkdir()
    monkeypatch.setenv("TOONFLECT_NATIVE_DUMP_NAGA_INPUT", str(dump))
    with native.NativePool(1) as pool:

        @settings(max_examples=60, deadline=None, derandomize=True,
                  suppress_health_check=[HealthCheck.too_slow, HealthCheck.function_scoped_fixture])
        @given(stages())
        def check(src):
            spv = pool.call({"op": "glsl_to_spirv", "source": src, "stage": "frag", "name": "gen.frag",
                             "target_env": "vulkan1.1"})
            assert spv["ok"], (src, spv["log"])
            r = pool.call({"op": "naga_translate", "spirv": spv["spirv"], "stage": "frag", "targets": TARGETS})
            assert r["ok"], (src, r["log"])
            for t in TARGETS:
                assert r["outputs"][t]["ok"], (src, t, r["outputs"][t]["log"], r["outputs"][t]["unsupported"])
                assert "binding_array" not in r["outputs"][t]["text"]
            assert "texture_arrays" in r["gap_fills"]
            words = base64.b64decode(spv["spirv"])
            v = subprocess.run(["spirv-val", "--target-env", "vulkan1.1", dump / f"{_fnv(words)}.spv"],
                               capture_output=True, text=True)
            assert v.returncode == 0, (src, v.stdout + v.stderr)

        check()
    assert os.listdir(dump)
