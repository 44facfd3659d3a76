"""The runtimes: each target rendered by something that really runs it.

| runtime          | target     | how                                                               |
| vulkan-spirv     | spirv      | exec_vulkan on lavapipe (the reference)                           |
| vulkan-wgsl      | wgsl       | the WGSL compiled back to SPIR-V by naga, exec_vulkan              |
| wgpu-wgsl        | wgsl       | exec_wgpu: wgpu-native through wgpu-py, on lavapipe               |
| dawn-wgsl        | wgsl       | exec_dawn: Dawn (npm webgpu, tint inside), GLES backend            |
| vulkan-hlsl      | hlsl       | the HLSL compiled to SPIR-V by glslang's HLSL front end, exec_vulkan |
| gles-glsl300es   | glsl300es  | exec_gles: OpenGL ES 3.2 through EGL, the text as shipped         |
| gles-glsl310es   | glsl310es  | exec_gles, as above                                               |
| chromium-webgpu  | wgsl       | exec_chromium: headless Chromium's WebGPU (SwiftShader), Playwright |
| chromium-webgl2  | glsl300es  | exec_chromium: headless Chromium's WebGL 2 (ANGLE on SwiftShader) |

`prepare(runtime, script_dir, out_dir)` writes the FrameScript that runtime executes: the
same resources and passes, with each shader module reduced to that runtime's entry, and
each binding as the non-SPIR-V targets have it (`naga_bindings`: a combined image sampler
split into texture and sampler, an input attachment a texture, an array element at its own
binding; the passes' `inputs` dropped). For the
two round trips (vulkan-wgsl, vulkan-hlsl) the SPIR-V is made here, through the native
compiler, with the rewrites docs/targets/hlsl.md lists applied on the way in only.
"""
from __future__ import annotations

import base64
import hashlib
import importlib
import inspect
import json
from dataclasses import dataclass, field
from pathlib import Path

REFERENCE = "vulkan-spirv"


@dataclass(frozen=True)
class Runtime:
    name: str
    target: str
    executor: str
    roundtrip: str | None = None            # native op that turns the target into SPIR-V
    kwargs: dict = field(default_factory=dict)
    # renders every canonical frame bit-exactly like the reference (within the 5 pixels in a
    # million of the GL-backed ones at other sizes); the browser runtimes on SwiftShader do not
    # (thresholds.toml says how far): `EXACT` lists the others, for tests that demand it
    bit_exact: bool = True

    def module(self):
        return importlib.import_module(f"toonflect_harness.{self.executor}")

    def available(self) -> tuple[bool, str]:
        try:
            mod = self.module()
        except Exception as e:  # a missing optional dependency is a reason, not a crash
            return False, f"cannot import {self.executor}: {e}"
        # the kwargs available() takes too (exec_chromium's api: one module, two runtimes)
        params = inspect.signature(mod.available).parameters
        return mod.available(**{k: v for k, v in self.kwargs.items() if k in params})


RUNTIMES = {r.name: r for r in [
    Runtime("vulkan-spirv", "spirv", "exec_vulkan"),
    Runtime("vulkan-wgsl", "wgsl", "exec_vulkan", roundtrip="wgsl_to_spirv"),
    Runtime("wgpu-wgsl", "wgsl", "exec_wgpu"),
    Runtime("dawn-wgsl", "wgsl", "exec_dawn"),
    Runtime("vulkan-hlsl", "hlsl", "exec_vulkan", roundtrip="hlsl_to_spirv"),
    Runtime("gles-glsl300es", "glsl300es", "exec_gles", kwargs={"glsl": "glsl300es"}),
    Runtime("gles-glsl310es", "glsl310es", "exec_gles", kwargs={"glsl": "glsl310es"}),
    Runtime("chromium-webgpu", "wgsl", "exec_chromium", kwargs={"api": "webgpu"}, bit_exact=False),
    Runtime("chromium-webgl2", "glsl300es", "exec_chromium", kwargs={"api": "webgl2"}, bit_exact=False),
]}
EXACT = [name for name, r in RUNTIMES.items() if r.bit_exact]


def _native_stage(stage: str) -> str:
    return {"vertex": "vert", "fragment": "frag", "compute": "comp"}[stage]


def prepare(rt: Runtime, script: dict, script_dir: Path, out_dir: Path, pool=None, cache=None) -> Path:
    """Write `out_dir/frame.json` for runtime `rt` (blob paths made absolute)."""
    s = json.loads(json.dumps(script))
    for section in ("textures", "buffers"):
        for res in s[section].values():
            if res.get("data"):
                res["data"] = str((script_dir / res["data"]).resolve())
    for fr in s["frames"]:
        fr["buffers"] = {k: str((script_dir / v).resolve()) for k, v in fr["buffers"].items()}
        for p in fr.get("passes", []):
            for d in p.get("draws", []):
                if d.get("push_constants"):
                    d["push_constants"] = str((script_dir / d["push_constants"]).resolve())
                if rt.target != "spirv":
                    d["bindings"] = naga_bindings(d.get("bindings", []))
            if rt.target != "spirv":
                p.pop("inputs", None)        # input attachments: textures there (the gap fill)
    todo = []
    for key, mod in s["shader_modules"].items():
        entry = mod.get(rt.target)
        if entry is None:
            raise RuntimeError(f"shader module {key} has no {rt.target} output in the pack")
        if rt.roundtrip:
            todo.append((key, mod, entry))
        else:
            s["shader_modules"][key] = {"stage": mod["stage"], ("spirv" if rt.target == "spirv" else rt.target): entry}
    if todo:
        _roundtrip(rt, todo, s, out_dir, pool, cache)
    out_dir.mkdir(parents=True, exist_ok=True)
    (out_dir / "frame.json").write_text(json.dumps(s, indent=1) + "\n")
    return out_dir


def naga_bindings(bindings: list) -> list:
    """The bindings as every target but SPIR-V has them (toonflect compile's passes for
    naga). An `input_attachment`: a `texture` at its set/binding, read with a texel fetch at
    the fragment (the subpass_input gap fill). A `combined_image_sampler`: the
    texture at its set/binding and the sampler at `sampler_binding` (toonflect compile's
    split; GLSL ES executors combine the two again through the module's samplers table).
    An element of an array (`array_element`): at its own `element_binding` (toonflect
    compile gave each element a variable: the manifest's texture_arrays)."""
    out = []
    for b in bindings:
        if "array_element" in b:
            b = {k: v for k, v in b.items() if k not in ("array_element", "element_binding")} | \
                {"binding": b.get("element_binding", b["binding"])}
        if b.get("kind") == "input_attachment":
            b = dict(b, kind="texture")
        if b.get("kind") != "combined_image_sampler":
            out.append(b)
            continue
        out.append({"set": b["set"], "binding": b["binding"], "kind": "texture", "resource": b["resource"]})
        out.append({"set": b["set"], "binding": b["sampler_binding"], "kind": "sampler", "resource": b["sampler"]})
    return out


def _roundtrip(rt: Runtime, todo, s, out_dir: Path, pool, cache) -> None:
    from toonflect.cache import key_of
    from toonflect import native
    reqs, keys = [], []
    for key, mod, entry in todo:
        text = Path(entry["path"]).read_text()
        req = {"op": rt.roundtrip, "source": text, "stage": _native_stage(mod["stage"])}
        if rt.roundtrip == "hlsl_to_spirv":
            req.update(entry=entry["entry"], invert_y=True)
        ck = key_of({"req": req, "tools": native.versions(), "native_build": native.build_id()})
        keys.append(ck)
        reqs.append(req)
    results = [cache.get(k) if cache else None for k in keys]
    missing = [i for i, r in enumerate(results) if r is None]
    if missing:
        own = pool is None
        pool = pool or native.NativePool()
        try:
            resps = pool.run([reqs[i] for i in missing])
        finally:
            if own:
                pool.close()
        for i, resp in zip(missing, resps):
            if not resp.get("ok"):
                raise RuntimeError(f"{rt.name}: {rt.roundtrip} failed for {todo[i][0]}: {resp.get('log') or resp.get('error')}")
            results[i] = {"spirv": resp["spirv"], "rewrites": resp.get("rewrites", [])}
            if cache:
                cache.put(keys[i], results[i])
    mod_dir = out_dir / "modules"
    mod_dir.mkdir(parents=True, exist_ok=True)
    for (key, mod, entry), res in zip(todo, results):
        data = base64.b64decode(res["spirv"])
        p = mod_dir / (hashlib.sha256(key.encode()).hexdigest()[:16] + ".spv")
        p.write_bytes(data)
        s["shader_modules"][key] = {"stage": mod["stage"], "spirv": {"path": str(p.resolve()), "entry": "main" if rt.roundtrip == "wgsl_to_spirv" else entry["entry"]}}
