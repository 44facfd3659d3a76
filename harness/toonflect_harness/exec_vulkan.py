"""Vulkan executor: runs a FrameScript (docs/framescript.md) on any Vulkan device.

This is the reference runtime of toonflect. It is written to be read top to bottom, like
Sascha Willems' "renderheadless" sample:

    0. the script is loaded and checked (pure Python; every name is resolved here, so a broken
       script fails before any Vulkan object exists),
    1. instance (+ validation layer and debug messenger) and device,
    2. resources: textures, samplers, buffers, with their initial data uploaded through one
       staging buffer,
    3. pipelines: shader modules, descriptor set layouts, render passes, pipelines,
    4. frames: every pass recorded into its own command buffer, submitted and waited for,
    5. readback of the frame's output texture (and of its "readback" textures),
    6. teardown: every object is destroyed (the validation layer reports leaks otherwise).

Contract
--------
``available() -> (bool, reason)`` and
``execute(script_dir, *, device=None, validation=False) -> Result`` (result.py).

* ``device``: case-insensitive substring of the physical device name. Default: the first
  device whose name contains "llvmpipe" (Mesa lavapipe), else the first device. If the caller
  has set neither ``VK_ICD_FILENAMES`` nor ``VK_DRIVER_FILES`` and no other device was asked
  for, both are pointed at the lavapipe ICD while the instance is created (and restored
  afterwards), so no other driver is even loaded.
* ``validation=True``: VK_LAYER_KHRONOS_validation (with synchronization validation) and a
  VK_EXT_debug_utils messenger; every warning and error message lands in
  ``Result.validation_messages``. A correct script gives none.
* Frames run in order; each frame runs fully (every pass submitted and waited for, then the
  output texture and the frame's ``"readback"`` textures read back, in one submission) before
  the next one starts. ``Result.readbacks`` has one dict per frame (empty when the frame lists
  none): rgba8unorm H x W x 4 uint8, rg32uint H x W x 2 uint32, r32uint H x W uint32,
  depth32float H x W float32, row 0 the top row. Uniform buffers are rewritten from the
  frame's ``"buffers"`` map before the frame is recorded.
* Timings: ``pipeline_create_ms`` is the summed wall time of the vkCreate*Pipelines calls;
  per pass ``cpu_ms`` is the host time to record, submit and wait for that pass's command
  buffer and ``gpu_ms`` the difference of two timestamps written around it (``None`` when
  the queue has no timestamps); ``frame_ms`` runs from the uniform upload to the end of the
  readback.
* Everything the script does not fix is fixed here, deterministically: textures without data
  are cleared to zero, storage buffers without data are filled with zeros, viewport and
  scissor cover the pass's attachments.
* Beyond docs/framescript.md v1 this executor runs the compute extension described in its
  "Compute passes" section (compute pipelines, ``"kind": "compute"`` passes, storage buffers
  and storage textures).
* Any failure raises ``ExecutorError`` naming the frame, pass, pipeline or resource involved.

Descriptor set layouts come from the script: a pipeline's layout is the union of the bindings
of every draw or dispatch that uses it, with empty layouts for unused set numbers below the
highest one. The SPIR-V is read only to check the script against it: the entry points exist,
every draw or dispatch binds each resource its shaders statically use (with the right kind),
and the vertex layout provides every vertex shader input. Lavapipe segfaults on the first two
mismatches and silently reads zeros on the third; WebGPU refuses all three. Synchronisation is a small state tracker: each texture and buffer
remembers its layout and its accesses since the last barrier, and a barrier is recorded before
a pass (or dispatch) whenever a layout changes or a write is involved.
"""
from __future__ import annotations

import contextlib
import glob
import json
import os
import struct
import time
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from .result import ExecutorError, Result

try:  # the cffi bindings load libvulkan.so.1 on import
    import vulkan as vk
    _IMPORT_ERROR = ""
except Exception as exc:  # noqa: BLE001 - any import failure means "not available"
    vk = None
    _IMPORT_ERROR = f"{type(exc).__name__}: {exc}"

WHOLE_SIZE = (1 << 64) - 1          # VK_WHOLE_SIZE as a VkDeviceSize (the binding says -1)
VALIDATION_LAYER = "VK_LAYER_KHRONOS_validation"
LAVAPIPE_ICD_GLOBS = ("/usr/share/vulkan/icd.d/lvp_icd*.json",
                      "/usr/local/share/vulkan/icd.d/lvp_icd*.json",
                      "/etc/vulkan/icd.d/lvp_icd*.json")


# ---------------------------------------------------------------------------------------------
# FrameScript vocabulary -> Vulkan enums
# ---------------------------------------------------------------------------------------------
@dataclass(frozen=True)
class _Format:
    vk_name: str
    texel_bytes: int
    kind: str                    # "float" (normalised/float colour), "uint", "depth"

    @property
    def vk(self) -> int:
        return getattr(vk, self.vk_name)


TEXTURE_FORMATS = {
    "rgba8unorm": _Format("VK_FORMAT_R8G8B8A8_UNORM", 4, "float"),
    "r32uint": _Format("VK_FORMAT_R32_UINT", 4, "uint"),
    "rg32uint": _Format("VK_FORMAT_R32G32_UINT", 8, "uint"),
    "depth32float": _Format("VK_FORMAT_D32_SFLOAT", 4, "depth"),
}

# format -> (NumPy dtype, channels) of a texture read back to the host
READBACK_LAYOUT = {"rgba8unorm": ("<u1", 4), "r32uint": ("<u4", 1), "rg32uint": ("<u4", 2),
                   "depth32float": ("<f4", 1)}

VERTEX_FORMATS = {  # WebGPU vertex format names
    "float32": "VK_FORMAT_R32_SFLOAT", "float32x2": "VK_FORMAT_R32G32_SFLOAT",
    "float32x3": "VK_FORMAT_R32G32B32_SFLOAT", "float32x4": "VK_FORMAT_R32G32B32A32_SFLOAT",
    "uint32": "VK_FORMAT_R32_UINT", "uint32x2": "VK_FORMAT_R32G32_UINT",
    "uint32x3": "VK_FORMAT_R32G32B32_UINT", "uint32x4": "VK_FORMAT_R32G32B32A32_UINT",
    "sint32": "VK_FORMAT_R32_SINT", "sint32x2": "VK_FORMAT_R32G32_SINT",
    "sint32x3": "VK_FORMAT_R32G32B32_SINT", "sint32x4": "VK_FORMAT_R32G32B32A32_SINT",
    "unorm8x4": "VK_FORMAT_R8G8B8A8_UNORM", "snorm8x4": "VK_FORMAT_R8G8B8A8_SNORM",
    "uint8x4": "VK_FORMAT_R8G8B8A8_UINT", "float16x2": "VK_FORMAT_R16G16_SFLOAT",
    "float16x4": "VK_FORMAT_R16G16B16A16_SFLOAT", "unorm16x2": "VK_FORMAT_R16G16_UNORM",
    "unorm16x4": "VK_FORMAT_R16G16B16A16_UNORM",
}

TOPOLOGIES = {
    "triangle-list": "VK_PRIMITIVE_TOPOLOGY_TRIANGLE_LIST",
    "triangle-strip": "VK_PRIMITIVE_TOPOLOGY_TRIANGLE_STRIP",
    "line-list": "VK_PRIMITIVE_TOPOLOGY_LINE_LIST",
    "line-strip": "VK_PRIMITIVE_TOPOLOGY_LINE_STRIP",
    "point-list": "VK_PRIMITIVE_TOPOLOGY_POINT_LIST",
}
CULL_MODES = {"none": "VK_CULL_MODE_NONE", "back": "VK_CULL_MODE_BACK_BIT",
              "front": "VK_CULL_MODE_FRONT_BIT"}
FRONT_FACES = {"ccw": "VK_FRONT_FACE_COUNTER_CLOCKWISE", "cw": "VK_FRONT_FACE_CLOCKWISE"}
COMPARE_OPS = {
    "never": "VK_COMPARE_OP_NEVER", "less": "VK_COMPARE_OP_LESS",
    "equal": "VK_COMPARE_OP_EQUAL", "less-equal": "VK_COMPARE_OP_LESS_OR_EQUAL",
    "greater": "VK_COMPARE_OP_GREATER", "not-equal": "VK_COMPARE_OP_NOT_EQUAL",
    "greater-equal": "VK_COMPARE_OP_GREATER_OR_EQUAL", "always": "VK_COMPARE_OP_ALWAYS",
}
BLEND_OPS = {"add": "VK_BLEND_OP_ADD", "subtract": "VK_BLEND_OP_SUBTRACT",
             "reverse-subtract": "VK_BLEND_OP_REVERSE_SUBTRACT",
             "min": "VK_BLEND_OP_MIN", "max": "VK_BLEND_OP_MAX"}
BLEND_FACTORS = {
    "zero": "VK_BLEND_FACTOR_ZERO", "one": "VK_BLEND_FACTOR_ONE",
    "src": "VK_BLEND_FACTOR_SRC_COLOR", "one-minus-src": "VK_BLEND_FACTOR_ONE_MINUS_SRC_COLOR",
    "src-alpha": "VK_BLEND_FACTOR_SRC_ALPHA",
    "one-minus-src-alpha": "VK_BLEND_FACTOR_ONE_MINUS_SRC_ALPHA",
    "dst": "VK_BLEND_FACTOR_DST_COLOR", "one-minus-dst": "VK_BLEND_FACTOR_ONE_MINUS_DST_COLOR",
    "dst-alpha": "VK_BLEND_FACTOR_DST_ALPHA",
    "one-minus-dst-alpha": "VK_BLEND_FACTOR_ONE_MINUS_DST_ALPHA",
    "src-alpha-saturated": "VK_BLEND_FACTOR_SRC_ALPHA_SATURATE",
}
FILTERS = {"nearest": "VK_FILTER_NEAREST", "linear": "VK_FILTER_LINEAR"}
ADDRESS_MODES = {"clamp": "VK_SAMPLER_ADDRESS_MODE_CLAMP_TO_EDGE",
                 "repeat": "VK_SAMPLER_ADDRESS_MODE_REPEAT",
                 "mirror": "VK_SAMPLER_ADDRESS_MODE_MIRRORED_REPEAT"}
BUFFER_USAGES = ("vertex", "index", "uniform", "storage")
SHADER_STAGES = {"vertex": "VK_SHADER_STAGE_VERTEX_BIT",
                 "fragment": "VK_SHADER_STAGE_FRAGMENT_BIT",
                 "compute": "VK_SHADER_STAGE_COMPUTE_BIT"}
SPIRV_EXECUTION_MODELS = {"vertex": 0, "fragment": 4, "compute": 5}

# binding kind -> (descriptor type, resource table, the usage / texture flag it needs)
BINDING_KINDS = {
    "uniform_buffer": ("VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER", "buffers", "uniform"),
    "storage_buffer": ("VK_DESCRIPTOR_TYPE_STORAGE_BUFFER", "buffers", "storage"),
    "texture": ("VK_DESCRIPTOR_TYPE_SAMPLED_IMAGE", "textures", "sampled"),
    "storage_texture": ("VK_DESCRIPTOR_TYPE_STORAGE_IMAGE", "textures", "storage"),
    "sampler": ("VK_DESCRIPTOR_TYPE_SAMPLER", "samplers", None),
    # a texture and its "sampler" in one descriptor (GLSL sampler2D & co.)
    "combined_image_sampler": ("VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER", "textures", "sampled"),
    # one of the render pass's "inputs" (GLSL subpassInput), read at the fragment's position
    "input_attachment": ("VK_DESCRIPTOR_TYPE_INPUT_ATTACHMENT", "textures", "sampled"),
}

# Device features a shader may need; each is enabled when the device has it.
OPTIONAL_FEATURES = ("independentBlend", "fragmentStoresAndAtomics",
                     "vertexPipelineStoresAndAtomics", "shaderStorageImageExtendedFormats",
                     "shaderStorageImageReadWithoutFormat",
                     "shaderStorageImageWriteWithoutFormat")


def _vertex_format_bytes(name: str, where: str) -> int:
    """"float32x3" -> 12, "unorm8x4" -> 4, "uint32" -> 4."""
    if name not in VERTEX_FORMATS:
        _enum(VERTEX_FORMATS, name, f"{where} vertex attribute")
    base, _, n = name.partition("x")
    bits = int("".join(ch for ch in base if ch.isdigit()))
    return bits // 8 * int(n or 1)


def _enum(table: dict, value, what: str) -> int:
    if value not in table:
        raise ExecutorError(f"{what}: unknown value {value!r} (expected one of "
                            f"{', '.join(map(repr, table))})")
    return getattr(vk, table[value])


# ---------------------------------------------------------------------------------------------
# 0. The script, loaded and checked (no Vulkan here)
# ---------------------------------------------------------------------------------------------
@dataclass
class _Use:
    """How one pass (or dispatch) touches one resource; the sync tracker turns it into barriers."""
    layout: int                   # image layout needed (0 for buffers)
    stages: int                   # VkPipelineStageFlags
    access: int                   # VkAccessFlags
    write: bool


@dataclass
class _PipelineInfo:
    name: str
    desc: dict
    compute: bool
    bindings: dict = field(default_factory=dict)   # (set, binding) -> kind, from the draws
    shader_uses: dict = field(default_factory=dict)  # (set, binding) -> (kind, module key)
    array_sizes: dict = field(default_factory=dict)  # (set, binding) -> descriptor count, > 1 only
    input_index: dict = field(default_factory=dict)  # (set, binding) -> input_attachment_index
    inputs: tuple | None = None                    # formats of its render pass's inputs
    used_by: str = ""                              # first draw/dispatch using it (messages)


class _Script:
    """frame.json with every reference resolved; raises ExecutorError on the first problem."""

    def __init__(self, script_dir: Path):
        self.dir = Path(script_dir)
        path = self.dir / "frame.json"
        try:
            self.json = json.loads(path.read_text())
        except FileNotFoundError:
            raise ExecutorError(f"no FrameScript at {path}") from None
        except (OSError, ValueError) as exc:
            raise ExecutorError(f"cannot read {path}: {exc}") from None
        self.where = "the top level"      # what is being checked, for malformed-entry errors
        self._blobs: dict = {}
        try:
            self._check(path)
        except (KeyError, TypeError, ValueError, AttributeError, IndexError) as exc:
            raise ExecutorError(f"{path}: malformed entry in {self.where} "
                                f"({type(exc).__name__}: {exc})") from None

    def _check(self, path: Path):
        j = self.json
        if j.get("version") != 1:
            raise ExecutorError(f"{path}: unsupported FrameScript version {j.get('version')!r}")
        int(j["width"]), int(j["height"])    # required; attachments carry their own sizes
        self.textures: dict = j.get("textures", {})
        self.samplers: dict = j.get("samplers", {})
        self.buffers: dict = j.get("buffers", {})
        self.modules: dict = j.get("shader_modules", {})
        self.frames: list = j.get("frames", [])
        if not self.frames:
            raise ExecutorError(f"{path}: the script has no frames")
        self.pipelines = {n: _PipelineInfo(n, d, compute="compute" in d)
                          for n, d in j.get("pipelines", {}).items()}
        self._check_resources()
        self.spirv: dict = {}                 # module key -> (code, _Spirv)
        self._check_pipelines()
        self.max_passes = 0
        self.input_textures: set = set()      # textures some render pass reads as an input
        for fi, frame in enumerate(self.frames):
            self._check_frame(fi, frame)
        self._descriptor_budget()

    # -- helpers ------------------------------------------------------------------------------
    def blob(self, rel: str, where: str) -> bytes:
        path = Path(rel) if Path(rel).is_absolute() else self.dir / rel
        if path not in self._blobs:
            try:
                self._blobs[path] = path.read_bytes()
            except OSError as exc:
                raise ExecutorError(f"{where}: cannot read data file {rel!r}: {exc}") from None
        return self._blobs[path]

    @staticmethod
    def work_items(p: dict) -> list:
        """The draws of a render pass, or the dispatches of a compute pass."""
        return p.get("dispatches", []) if p.get("kind") == "compute" else p.get("draws", [])

    def buffer_usages(self, name: str) -> set:
        usage = self.buffers[name].get("usage")
        return {usage} if isinstance(usage, str) else set(usage or ())

    def lookup(self, table: str, name, where: str) -> dict:
        entries = getattr(self, table)
        if name not in entries:
            known = ", ".join(sorted(entries)) or "none"
            raise ExecutorError(f"{where}: unknown {table[:-1]} {name!r} (known: {known})")
        return entries[name]

    # -- resources ----------------------------------------------------------------------------
    def _check_resources(self):
        for name, t in self.textures.items():
            where = self.where = f"texture {name!r}"
            if t.get("format") not in TEXTURE_FORMATS:
                raise ExecutorError(f"{where}: unsupported format {t.get('format')!r} "
                                    f"(expected one of {', '.join(TEXTURE_FORMATS)})")
            width, height = int(t["width"]), int(t["height"])
            if width <= 0 or height <= 0:
                raise ExecutorError(f"{where}: width and height must be positive")
            faces = 6 if t.get("cube") else 1
            if t.get("cube") and (width != height or t.get("render_target") or t.get("storage")
                                  or TEXTURE_FORMATS[t["format"]].kind == "depth"):
                raise ExecutorError(f"{where}: a cube texture is square, sampled only and not depth")
            if t.get("data") is not None:
                size = len(self.blob(t["data"], where))
                expected = faces * width * height * TEXTURE_FORMATS[t["format"]].texel_bytes
                if size != expected:
                    raise ExecutorError(f"{where}: {t['data']!r} has {size} bytes, "
                                        f"{width}x{height} {t['format']} needs {expected}")
        for name, s in self.samplers.items():
            self.where = f"sampler {name!r}"
            _enum(FILTERS, s.get("filter", "nearest"), f"sampler {name!r} filter")
            _enum(ADDRESS_MODES, s.get("address", "clamp"), f"sampler {name!r} address")
        for name, b in self.buffers.items():
            where = self.where = f"buffer {name!r}"
            usages = self.buffer_usages(name)
            if not usages or not usages <= set(BUFFER_USAGES):
                raise ExecutorError(f"{where}: usage {b.get('usage')!r} must be one of "
                                    f"{', '.join(BUFFER_USAGES)} (or a list of them)")
            if int(b["size"]) <= 0:
                raise ExecutorError(f"{where}: size must be positive")
            if b.get("data") is not None and len(self.blob(b["data"], where)) > int(b["size"]):
                raise ExecutorError(f"{where}: {b['data']!r} has "
                                    f"{len(self.blob(b['data'], where))} bytes, size is "
                                    f"{b['size']}")

    # -- frames, passes, draws ----------------------------------------------------------------
    def _check_frame(self, fi: int, frame: dict):
        self.where = f"frame {fi}"
        for name, rel in frame.get("buffers", {}).items():
            where = f"frame {fi} buffers"
            buf = self.lookup("buffers", name, where)
            if "uniform" not in self.buffer_usages(name):
                raise ExecutorError(f"{where}: buffer {name!r} is not a uniform buffer; only "
                                    "uniform buffers are rewritten per frame")
            size = len(self.blob(rel, f"{where} {name!r}"))
            if size > int(buf["size"]):
                raise ExecutorError(f"{where}: {rel!r} has {size} bytes, buffer {name!r} only "
                                    f"{buf['size']}")
        passes = frame.get("passes", [])
        self.max_passes = max(self.max_passes, len(passes))
        for pi, p in enumerate(passes):
            where = self.where = f"frame {fi} pass {pi} ({p.get('name', '?')!r})"
            kind = p.get("kind", "render")
            if kind == "render":
                attachments = self._check_attachments(where, p)
                work = [(f"{where} draw {di}", d, False) for di, d in enumerate(p.get("draws", []))]
            elif kind == "compute":
                attachments = set()
                work = [(f"{where} dispatch {di}", d, True)
                        for di, d in enumerate(p.get("dispatches", []))]
            else:
                raise ExecutorError(f"{where}: unknown pass kind {kind!r} "
                                    "(expected 'render' or 'compute')")
            for wwhere, item, compute in work:
                self.where = wwhere
                self._check_work_item(wwhere, p, item, compute, attachments)
        self.where = f"frame {fi}"
        out = frame.get("output")
        tex = self.lookup("textures", out, f"frame {fi} output")
        if tex["format"] != "rgba8unorm":
            raise ExecutorError(f"frame {fi} output: texture {out!r} is {tex['format']}, "
                                "the output must be rgba8unorm")
        readback = frame.get("readback", [])
        if not (isinstance(readback, list) and all(isinstance(n, str) for n in readback)):
            raise ExecutorError(f"frame {fi} readback: expected a list of texture names, "
                                f"got {readback!r}")
        if len(set(readback)) != len(readback):
            raise ExecutorError(f"frame {fi} readback: a texture is listed twice ({readback})")
        for name in readback:
            self.lookup("textures", name, f"frame {fi} readback")

    def _descriptor_budget(self):
        """Descriptor sets and descriptors of the largest frame (each draw and dispatch
        allocates one set per set number of its pipeline's layout)."""
        self.max_descriptors: dict = {}                           # descriptor type -> count
        self.max_sets = 0
        for frame in self.frames:
            sets, counts = 0, {}
            for p in frame.get("passes", []):
                for item in self.work_items(p):
                    pipe = self.pipelines[item["pipeline"]]
                    sets += 1 + max((s for s, _ in pipe.bindings), default=-1)
                    for key, kind in pipe.bindings.items():
                        dtype = BINDING_KINDS[kind][0]
                        counts[dtype] = counts.get(dtype, 0) + pipe.array_sizes.get(key, 1)
            self.max_sets = max(self.max_sets, sets)
            for dtype, n in counts.items():
                self.max_descriptors[dtype] = max(self.max_descriptors.get(dtype, 0), n)

    def _check_attachments(self, where: str, p: dict) -> set:
        names, sizes = set(), set()
        colors = p.get("color", [])
        for ci, c in enumerate(colors):
            awhere = f"{where} color attachment {ci}"
            t = self.lookup("textures", c.get("texture"), awhere)
            if TEXTURE_FORMATS[t["format"]].kind == "depth":
                raise ExecutorError(f"{awhere}: texture {c['texture']!r} is a depth texture")
            clear = c.get("clear")
            if clear is not None and len(clear) != 4:
                raise ExecutorError(f"{awhere}: clear must have 4 components")
            names.add(c["texture"])
            sizes.add((t["width"], t["height"]))
        depth = p.get("depth")
        if depth is not None:
            t = self.lookup("textures", depth.get("texture"), f"{where} depth attachment")
            if TEXTURE_FORMATS[t["format"]].kind != "depth":
                raise ExecutorError(f"{where} depth attachment: texture {depth['texture']!r} "
                                    f"is {t['format']}, not a depth format")
            names.add(depth["texture"])
            sizes.add((t["width"], t["height"]))
        if not names:
            raise ExecutorError(f"{where}: a render pass needs at least one attachment")
        if len(names) != len(colors) + (depth is not None):
            raise ExecutorError(f"{where}: a texture is attached twice")
        if len(sizes) != 1:
            raise ExecutorError(f"{where}: attachments differ in size {sorted(sizes)}")
        for n in names:
            if not self.textures[n].get("render_target"):
                raise ExecutorError(f"{where}: texture {n!r} is attached but not declared "
                                    "\"render_target\": true")
        inputs = p.get("inputs", [])
        if not isinstance(inputs, list):
            raise ExecutorError(f"{where}: inputs must be a list of {{\"texture\": name}}")
        for ii, inp in enumerate(inputs):
            iwhere = f"{where} input {ii}"
            t = self.lookup("textures", inp.get("texture") if isinstance(inp, dict) else None, iwhere)
            if TEXTURE_FORMATS[t["format"]].kind == "depth":
                raise ExecutorError(f"{iwhere}: texture {inp['texture']!r} is a depth texture")
            if inp["texture"] in names:
                raise ExecutorError(f"{iwhere}: texture {inp['texture']!r} is also an attachment")
            if not t.get("sampled"):
                raise ExecutorError(f"{iwhere}: texture {inp['texture']!r} is not declared "
                                    "\"sampled\": true (naga's targets sample it)")
            if (t["width"], t["height"]) not in sizes:
                raise ExecutorError(f"{iwhere}: texture {inp['texture']!r} is "
                                    f"{t['width']}x{t['height']}, the attachments {sorted(sizes)}")
            self.input_textures.add(inp["texture"])
        if len({i["texture"] for i in inputs}) != len(inputs):
            raise ExecutorError(f"{where}: a texture is an input twice")
        return names

    def _check_work_item(self, where, p, item, compute, attachments) -> _PipelineInfo:
        pname = item.get("pipeline")
        if pname not in self.pipelines:
            known = ", ".join(sorted(self.pipelines)) or "none"
            raise ExecutorError(f"{where}: unknown pipeline {pname!r} (known: {known})")
        pipe = self.pipelines[pname]
        pipe.used_by = pipe.used_by or where
        if pipe.compute != compute:
            raise ExecutorError(f"{where}: pipeline {pname!r} is a "
                                f"{'compute' if pipe.compute else 'graphics'} pipeline")
        if compute:
            groups = item.get("groups")
            if not (isinstance(groups, list) and len(groups) == 3
                    and all(isinstance(g, int) and g >= 0 for g in groups)):
                raise ExecutorError(f"{where}: groups must be [x, y, z] non-negative integers")
        else:
            self._check_draw(where, p, item, pipe)
        bound: dict = {}                 # (set, binding) -> kind
        elements: dict = {}              # (set, binding) -> array elements bound
        for bi, b in enumerate(item.get("bindings", [])):
            bwhere = f"{where} binding {bi} (set {b.get('set')}, binding {b.get('binding')})"
            kind = b.get("kind")
            if kind not in BINDING_KINDS:
                raise ExecutorError(f"{bwhere}: unknown kind {kind!r} "
                                    f"(expected one of {', '.join(BINDING_KINDS)})")
            if not (isinstance(b.get("set"), int) and isinstance(b.get("binding"), int)
                    and b["set"] >= 0 and b["binding"] >= 0):
                raise ExecutorError(f"{bwhere}: set and binding must be non-negative integers")
            _dtype, table, need = BINDING_KINDS[kind]
            res = self.lookup(table, b.get("resource"), bwhere)
            if kind == "combined_image_sampler":
                self.lookup("samplers", b.get("sampler"), f"{bwhere} sampler")
            if kind == "input_attachment":
                inputs = [i["texture"] for i in p.get("inputs", [])]
                if compute or b.get("resource") not in inputs:
                    raise ExecutorError(f"{bwhere}: texture {b.get('resource')!r} is not one of "
                                        f"the pass's inputs {inputs}")
                idx = pipe.input_index.get((b["set"], b["binding"]))
                if idx is not None and inputs.index(b["resource"]) != idx:
                    raise ExecutorError(f"{bwhere}: the shader reads input_attachment_index "
                                        f"{idx} there; {b['resource']!r} is the pass's input "
                                        f"{inputs.index(b['resource'])}")
            if table == "buffers" and need not in self.buffer_usages(b["resource"]):
                raise ExecutorError(f"{bwhere}: buffer {b['resource']!r} lacks usage {need!r}")
            if table == "textures":
                if not res.get(need):
                    raise ExecutorError(f"{bwhere}: texture {b['resource']!r} is bound as "
                                        f"{kind} but not declared \"{need}\": true")
                if b["resource"] in attachments:
                    raise ExecutorError(f"{bwhere}: texture {b['resource']!r} is also an "
                                        "attachment of this pass")
            key = (b["set"], b["binding"])
            n, el = pipe.array_sizes.get(key, 1), b.get("array_element", 0)
            if not (isinstance(el, int) and not isinstance(el, bool) and 0 <= el < n):
                raise ExecutorError(f"{bwhere}: array_element {el!r} is not an element of the "
                                    f"shader's {'array of ' + str(n) if n > 1 else 'single descriptor'}")
            if el in elements.setdefault(key, set()):
                raise ExecutorError(f"{bwhere}: set {key[0]} binding {key[1]}"
                                    f"{f' element {el}' if n > 1 else ''} is bound twice")
            elements[key].add(el)
            if bound.setdefault(key, kind) != kind:
                raise ExecutorError(f"{bwhere}: set {key[0]} binding {key[1]} is bound as "
                                    f"{bound[key]} and as {kind}")
            if pipe.bindings.setdefault(key, kind) != kind:
                raise ExecutorError(f"{bwhere}: pipeline {pname!r} has set {key[0]} binding "
                                    f"{key[1]} as {pipe.bindings[key]} elsewhere, here {kind}")
        if not compute:
            formats = tuple(self.textures[i["texture"]]["format"] for i in p.get("inputs", []))
            if pipe.inputs is None:
                pipe.inputs = formats
            elif pipe.inputs != formats:
                raise ExecutorError(f"{where}: pipeline {pname!r} is used in passes with "
                                    f"different inputs ({list(pipe.inputs)} and {list(formats)})")
        for key, (kind, module) in sorted(pipe.shader_uses.items()):
            missing = sorted(set(range(pipe.array_sizes.get(key, 1))) - elements.get(key, set()))
            if bound.get(key) == kind and missing:
                raise ExecutorError(f"{where}: shader {module!r} of pipeline {pname!r} uses "
                                    f"set {key[0]} binding {key[1]}, an array of "
                                    f"{pipe.array_sizes[key]}; the {'dispatch' if compute else 'draw'} "
                                    f"does not bind element(s) {missing}")
            if bound.get(key) != kind:
                got = f"binds it as {bound[key]}" if key in bound else "does not bind it"
                raise ExecutorError(f"{where}: shader {module!r} of pipeline {pname!r} uses "
                                    f"set {key[0]} binding {key[1]} as {kind}; the "
                                    f"{'dispatch' if compute else 'draw'} {got}")
        return pipe

    def _check_draw(self, where, p, draw, pipe: _PipelineInfo):
        desc, pname = pipe.desc, pipe.name
        pass_colors = [self.textures[c["texture"]]["format"] for c in p.get("color", [])]
        pipe_colors = [c.get("format") for c in desc.get("color", [])]
        if pass_colors != pipe_colors:
            raise ExecutorError(f"{where}: pipeline {pname!r} writes colour formats "
                                f"{pipe_colors}, the pass has attachments {pass_colors}")
        pass_depth = (self.textures[p["depth"]["texture"]]["format"]
                      if p.get("depth") is not None else None)
        pipe_depth = (desc["depth"].get("format", "depth32float")
                      if desc.get("depth") is not None else None)
        if pass_depth != pipe_depth:
            raise ExecutorError(f"{where}: pipeline {pname!r} has depth {pipe_depth}, the "
                                f"pass has depth attachment {pass_depth}")
        for key, usage in (("vertex_buffer", "vertex"), ("index_buffer", "index")):
            if draw.get(key) is not None:
                self.lookup("buffers", draw[key], f"{where} {key}")
                if usage not in self.buffer_usages(draw[key]):
                    raise ExecutorError(f"{where}: {key} {draw[key]!r} lacks usage {usage!r}")
        if (draw.get("vertex_buffer") is None) != (desc.get("vertex_layout") is None):
            raise ExecutorError(f"{where}: pipeline {pname!r} "
                                + ("has a vertex layout but the draw has no vertex buffer"
                                   if draw.get("vertex_buffer") is None else
                                   "has no vertex layout but the draw binds a vertex buffer"))
        pc = desc.get("push_constants")
        if pc is not None:
            size = pc.get("size") if isinstance(pc, dict) else None
            if not (isinstance(size, int) and 0 < size <= 128 and size % 4 == 0):
                raise ExecutorError(f"pipeline {pname!r}: push_constants.size must be a multiple "
                                    "of 4 in 4..128")
            if not isinstance(draw.get("push_constants"), str):
                raise ExecutorError(f"{where}: pipeline {pname!r} has push constants; the draw "
                                    "gives no \"push_constants\" blob")
            got = len(self.blob(draw["push_constants"], f"{where} push_constants"))
            if got != size:
                raise ExecutorError(f"{where}: push_constants blob has {got} bytes, the "
                                    f"pipeline's size is {size}")
        elif draw.get("push_constants") is not None:
            raise ExecutorError(f"{where}: the draw gives push constants; pipeline {pname!r} "
                                "declares none")
        for key, low in (("first_vertex", 0), ("first_instance", 0), ("instance_count", 1)):
            v = draw.get(key, low)
            if not isinstance(v, int) or v < low:
                raise ExecutorError(f"{where}: {key} must be an integer >= {low}")
        if draw.get("index_buffer") is not None and (draw.get("first_vertex") or draw.get("first_instance")
                                                     or draw.get("instance_count", 1) != 1):
            raise ExecutorError(f"{where}: first_vertex, first_instance and instance_count are for "
                                "draws without an index buffer")
        count = draw.get("count")
        if not isinstance(count, int) or count < 0:
            raise ExecutorError(f"{where}: count must be a non-negative integer")
        self._check_draw_range(where, draw, desc.get("vertex_layout"), count)

    def _check_draw_range(self, where, draw, layout, count):
        """Reads past the end of a vertex or index buffer are undefined behaviour (a crash on
        some drivers): refuse them where the script's numbers show them."""
        vertices = count                      # how many vertices the draw fetches
        index_name = draw.get("index_buffer")
        if index_name is not None:
            ib = self.buffers[index_name]
            if 4 * count > int(ib["size"]):
                raise ExecutorError(f"{where}: {count} indices, index buffer {index_name!r} "
                                    f"holds {int(ib['size']) // 4}")
            vertices = None                   # unknown unless the indices are known
            if ib.get("data") is not None and "storage" not in self.buffer_usages(index_name):
                data = self.blob(ib["data"], f"buffer {index_name!r}")[:4 * count]
                indices = np.frombuffer(data[:len(data) // 4 * 4], "<u4")
                vertices = int(indices.max()) + 1 if len(indices) else 0
                if len(indices) < count:      # indices past the data are zeros
                    vertices = max(vertices, 1)
        if layout is None or not vertices:
            return
        vb_name = draw["vertex_buffer"]
        stride = int(layout["stride"])
        end = max((int(a["offset"]) + _vertex_format_bytes(a["format"], where)
                   for a in layout["attributes"]), default=0)
        need = (vertices - 1) * stride + end
        if need > int(self.buffers[vb_name]["size"]):
            raise ExecutorError(f"{where}: fetches {vertices} vertices ({need} bytes at stride "
                                f"{stride}), vertex buffer {vb_name!r} has "
                                f"{self.buffers[vb_name]['size']}")

    def _check_shader(self, pipe: _PipelineInfo, key: str, stage: str):
        spirv = self.modules[key]["spirv"]
        entry = spirv.get("entry", "main")
        where = f"shader module {key!r} ({spirv['path']})"
        if key not in self.spirv:
            code = self.blob(spirv["path"], f"shader module {key!r}")
            try:
                self.spirv[key] = (code, _Spirv(code))
            except (ValueError, struct.error, UnicodeDecodeError) as exc:
                raise ExecutorError(f"{where}: {exc}") from None
        module = self.spirv[key][1]
        if (SPIRV_EXECUTION_MODELS[stage], entry) not in module.entry_points:
            have = ", ".join(f"{n!r}" for _, n in module.entry_points) or "none"
            raise ExecutorError(f"{where}: no {stage} entry point {entry!r} (has {have})")
        if stage == "vertex":          # WebGPU refuses a layout that misses a shader input too
            reads = module.input_locations[(SPIRV_EXECUTION_MODELS[stage], entry)]
            layout = pipe.desc.get("vertex_layout")
            given = {a["location"] for a in layout["attributes"]} if layout else set()
            if set(reads) - given:
                raise ExecutorError(f"pipeline {pipe.name!r}: vertex shader {key!r} reads "
                                    f"location(s) {sorted(set(reads) - given)}, the vertex "
                                    f"layout provides {sorted(given) or 'none'}")
        for binding, kind in module.used_resources(stage, entry).items():
            if binding is None:
                if not pipe.desc.get("push_constants"):
                    raise ExecutorError(f"{where}: uses push constants; pipeline {pipe.name!r} "
                                        "declares no \"push_constants\": {\"size\": N}")
                continue
            if kind not in BINDING_KINDS:
                raise ExecutorError(f"{where}: set {binding[0]} binding {binding[1]} is a "
                                    f"{kind}, which FrameScripts do not support")
            if binding in module.input_index:
                pipe.input_index[binding] = module.input_index[binding]
            n = module.array_sizes.get(binding, 1)
            if pipe.array_sizes.setdefault(binding, n) != n:
                raise ExecutorError(f"pipeline {pipe.name!r}: set {binding[0]} binding "
                                    f"{binding[1]} is an array of {pipe.array_sizes[binding]} "
                                    f"in one stage, of {n} in {key!r}")
            other = pipe.shader_uses.setdefault(binding, (kind, key))
            if other[0] != kind:
                raise ExecutorError(f"pipeline {pipe.name!r}: set {binding[0]} binding "
                                    f"{binding[1]} is a {other[0]} in {other[1]!r}, a {kind} "
                                    f"in {key!r}")

    def _check_pipelines(self):
        for name, pipe in self.pipelines.items():
            where = self.where = f"pipeline {name!r}"
            stages = ("compute",) if pipe.compute else ("vertex", "fragment")
            for stage in stages:
                key = pipe.desc.get(stage)
                if key is None and stage == "fragment":
                    continue          # depth-only pipeline
                m = self.lookup("modules", key, f"{where} {stage} shader")
                if m.get("stage", stage) != stage:
                    raise ExecutorError(f"{where}: module {key!r} is a {m.get('stage')} shader, "
                                        f"used as {stage}")
                if not m.get("spirv"):
                    raise ExecutorError(f"{where}: shader module {key!r} has no \"spirv\" entry")
                self._check_shader(pipe, key, stage)
            if pipe.compute:
                continue
            for ci, c in enumerate(pipe.desc.get("color", [])):
                cw = f"{where} color {ci}"
                fmt = TEXTURE_FORMATS.get(c.get("format"))
                if fmt is None or fmt.kind == "depth":
                    raise ExecutorError(f"{cw}: bad colour format {c.get('format')!r}")
                if c.get("blend") is not None and fmt.kind == "uint":
                    raise ExecutorError(f"{cw}: integer format {c['format']} cannot blend")
                if set(c.get("write_mask", "rgba")) - set("rgba"):
                    raise ExecutorError(f"{cw}: write_mask {c['write_mask']!r} is not a subset "
                                        "of 'rgba'")


class _Spirv:
    """Just enough of a SPIR-V module to check a script against it before the driver sees it
    (lavapipe crashes, rather than failing, on a layout that lacks a binding the shader uses):
    the entry points, and per entry point the (set, binding) -> kind of every resource it
    statically uses. Not a layout source: layouts come from the script."""

    # opcode -> operand word indices that hold a pointer (how a function body uses a variable)
    POINTER_OPERANDS = {61: (3,), 62: (1,), 63: (1, 2), 64: (1, 2), 65: (3,), 66: (3,),
                        67: (3,), 70: (3,), 68: (3,), 60: (3,), 83: (3,), 228: (1,),
                        319: (1,), **{op: (3,) for op in (227, *range(229, 243), 318, 5614,
                                                          5615, 6035)}}

    def __init__(self, code: bytes):
        if len(code) < 20 or len(code) % 4 or struct.unpack_from("<I", code)[0] != 0x07230203:
            raise ValueError("not a little-endian SPIR-V binary")
        words = struct.unpack(f"<{len(code) // 4}I", code)
        self.entry_points = {}            # (execution model, name) -> function id
        interfaces = {}                   # (execution model, name) -> interface variable ids
        decorations: dict = {}            # id -> {decoration: literal}
        types: dict = {}                  # type id -> instruction words
        variables: dict = {}              # global variable id -> (pointer type id, class)
        calls: dict = {}                  # function id -> called function ids
        uses: dict = {}                   # function id -> global ids used as pointers
        constants: dict = {}              # OpConstant id -> its (first) word
        function, i = None, 5
        while i < len(words):
            count, op = words[i] >> 16, words[i] & 0xFFFF
            if count == 0 or i + count > len(words):
                raise ValueError("malformed SPIR-V instruction stream")
            w = words[i:i + count]
            if op == 15:                                           # OpEntryPoint
                raw = struct.pack(f"<{count - 3}I", *w[3:])
                name_bytes = raw.index(b"\0")
                key = (w[1], raw[:name_bytes].decode())
                self.entry_points[key] = w[2]
                interfaces[key] = w[3 + name_bytes // 4 + 1:]
            elif op == 71 and count >= 3:                          # OpDecorate
                decorations.setdefault(w[1], {})[w[2]] = w[3] if count > 3 else None
            elif op in (25, 26, 27, 28, 29, 30, 32):               # image .. struct, pointer
                types[w[1]] = w
            elif op == 59 and function is None:                    # global OpVariable
                variables[w[2]] = (w[1], w[3])
            elif op == 43 and count >= 4:                          # OpConstant
                constants[w[2]] = w[3]
            elif op == 54:                                         # OpFunction
                function = w[2]
                calls[function], uses[function] = set(), set()
            elif op == 56:                                         # OpFunctionEnd
                function = None
            elif function is not None:
                if op == 57:                                       # OpFunctionCall
                    calls[function].add(w[3])
                    uses[function].update(w[4:])
                for k in self.POINTER_OPERANDS.get(op, ()):
                    if k < count:
                        uses[function].add(w[k])
            i += count
        self._calls, self._uses = calls, uses
        self.input_locations = {           # entry point -> Location of every non-builtin input
            key: sorted(decorations[v][30] for v in ids
                        if variables.get(v, (0, None))[1] == 1 and 30 in decorations.get(v, {}))
            for key, ids in interfaces.items()}
        self.resources = {}                # variable id -> ((set, binding), kind)
        self.array_sizes = {}              # (set, binding) -> element count of an array
        self.input_index = {}              # (set, binding) -> InputAttachmentIndex
        for var, (ptr, storage) in variables.items():
            deco = decorations.get(var, {})
            if storage == 9:                                       # PushConstant
                self.resources[var] = (None, "push constant block")
            elif 34 in deco and 33 in deco:                        # DescriptorSet, Binding
                pointee = types.get(ptr, (0, 0, 0, 0))[3]
                self.resources[var] = ((deco[34], deco[33]),
                                       self._kind(pointee, storage, types, decorations))
                t = types.get(pointee)
                if t is not None and t[0] & 0xFFFF == 28 and t[3] in constants:  # OpTypeArray
                    self.array_sizes[(deco[34], deco[33])] = constants[t[3]]
                if 43 in deco:                                     # InputAttachmentIndex
                    self.input_index[(deco[34], deco[33])] = deco[43]

    @staticmethod
    def _kind(type_id, storage, types, decorations) -> str:
        t = types.get(type_id)
        while t is not None and t[0] & 0xFFFF in (28, 29):          # arrays of resources
            t = types.get(t[2])
        op = t[0] & 0xFFFF if t is not None else None
        if op == 25:                                               # OpTypeImage
            if t[3] == 6:                                          # Dim SubpassData
                return "input_attachment"
            return "storage_texture" if t[7] == 2 else "texture"
        if op == 26:
            return "sampler"
        if op == 27:
            return "combined_image_sampler"
        if op == 30:                                               # a block
            if storage == 12 or 3 in decorations.get(t[1], {}):      # StorageBuffer/BufferBlock
                return "storage_buffer"
            return "uniform_buffer"
        return "unknown resource"

    def used_resources(self, stage: str, entry: str) -> dict:
        """(set, binding) -> kind of the resources the entry point's call tree uses (a used
        push constant block appears under the key None)."""
        todo = [self.entry_points[(SPIRV_EXECUTION_MODELS[stage], entry)]]
        seen, used = set(), {}
        while todo:
            fn = todo.pop()
            if fn in seen:
                continue
            seen.add(fn)
            todo.extend(self._calls.get(fn, ()))
            for var in self._uses.get(fn, ()):
                if var in self.resources:
                    key, kind = self.resources[var]
                    used[key] = kind
        return used


# ---------------------------------------------------------------------------------------------
# Driver selection and availability
# ---------------------------------------------------------------------------------------------
def _lavapipe_icd() -> str | None:
    for pattern in LAVAPIPE_ICD_GLOBS:
        found = sorted(glob.glob(pattern))
        if found:
            return found[0]
    return None


@contextlib.contextmanager
def _driver_env(device: str | None):
    """Point the loader at lavapipe unless the caller chose drivers or another device."""
    caller_chose = "VK_ICD_FILENAMES" in os.environ or "VK_DRIVER_FILES" in os.environ
    wants_other = device is not None and not any(
        s in device.lower() for s in ("llvmpipe", "lavapipe"))
    icd = None if caller_chose or wants_other else _lavapipe_icd()
    if icd is None:
        yield
        return
    os.environ["VK_ICD_FILENAMES"] = os.environ["VK_DRIVER_FILES"] = icd
    try:
        yield
    finally:
        del os.environ["VK_ICD_FILENAMES"], os.environ["VK_DRIVER_FILES"]


def available() -> tuple[bool, str]:
    if vk is None:
        return False, f"the vulkan Python package cannot be loaded ({_IMPORT_ERROR})"
    try:
        with _driver_env(None):
            app = vk.VkApplicationInfo(apiVersion=vk.VK_MAKE_VERSION(1, 1, 0))
            instance = vk.vkCreateInstance(vk.VkInstanceCreateInfo(pApplicationInfo=app), None)
        try:
            names = [vk.vkGetPhysicalDeviceProperties(pd).deviceName
                     for pd in vk.vkEnumeratePhysicalDevices(instance)]
        finally:
            vk.vkDestroyInstance(instance, None)
    except Exception as exc:  # noqa: BLE001
        return False, f"no Vulkan instance ({type(exc).__name__}: {exc})"
    if not names:
        return False, "the Vulkan loader found no physical device"
    return True, "Vulkan devices: " + "; ".join(names)


# ---------------------------------------------------------------------------------------------
# The executor
# ---------------------------------------------------------------------------------------------
@dataclass
class _Texture:
    name: str
    desc: dict
    fmt: _Format
    width: int
    height: int
    image: object = None
    view: object = None
    layout: int = 0               # the sync tracker's state: current layout ...
    stages: int = 0               # ... and the stages/accesses since the last barrier
    access: int = 0
    written: bool = False

    @property
    def layers(self) -> int:          # a cube texture has its 6 faces as array layers
        return 6 if self.desc.get("cube") else 1

    @property
    def aspect(self) -> int:
        return (vk.VK_IMAGE_ASPECT_DEPTH_BIT if self.fmt.kind == "depth"
                else vk.VK_IMAGE_ASPECT_COLOR_BIT)


@dataclass
class _Buffer:
    name: str
    size: int
    usages: set
    buffer: object = None
    memory: object = None
    mapped: object = None         # host-visible buffers: the ffi.buffer of the mapping
    stages: int = 0
    access: int = 0
    written: bool = False


@dataclass
class _Pipeline:
    info: _PipelineInfo
    set_layouts: list
    layout: object = None
    pipeline: object = None
    push_stages: int = 0          # shader stages of the push constant range (none: 0)

    @property
    def bind_point(self) -> int:
        return (vk.VK_PIPELINE_BIND_POINT_COMPUTE if self.info.compute
                else vk.VK_PIPELINE_BIND_POINT_GRAPHICS)

    @property
    def shader_stages(self) -> int:   # pipeline stages its descriptors are read in
        return (vk.VK_PIPELINE_STAGE_COMPUTE_SHADER_BIT if self.info.compute else
                vk.VK_PIPELINE_STAGE_VERTEX_SHADER_BIT | vk.VK_PIPELINE_STAGE_FRAGMENT_SHADER_BIT)


class _VulkanRun:
    def __init__(self, script: _Script, validation: bool):
        self.s = script
        self.validation = validation
        self.messages: list[str] = []
        self._owned: list = []           # (destroy function, handle), destroyed in reverse
        self.instance = self.device = self.messenger = None
        self._debug_callback = None      # the cffi callback; must outlive the instance
        self._destroy_messenger = None
        self._staging = (None, None)
        self.textures: dict[str, _Texture] = {}
        self.samplers: dict = {}
        self.buffers: dict[str, _Buffer] = {}
        self.modules: dict = {}
        self.pipelines: dict[str, _Pipeline] = {}
        self.render_passes: dict = {}
        self.framebuffers: dict = {}
        self.readback: dict = {}
        self.query_pool = None
        self.pipeline_create_ms = 0.0

    # Every failing Vulkan call is reported as "<what we were doing>: <VkResult or error>".
    @contextlib.contextmanager
    def step(self, what: str):
        try:
            yield
        except ExecutorError:
            raise
        except Exception as exc:  # noqa: BLE001 - VkError*, cffi errors, ...
            detail = str(exc) or "(no message)"
            raise ExecutorError(f"{what}: {type(exc).__name__}: {detail}") from exc

    def own(self, destroy, handle):
        self._owned.append((destroy, handle))
        return handle

    # =========================================================================================
    # 1. Instance, debug messenger, physical device, device, queue
    # =========================================================================================
    def create_instance(self):
        layers, extensions, pnext = [], [], None
        if self.validation:
            have_layers = {p.layerName for p in vk.vkEnumerateInstanceLayerProperties()}
            if VALIDATION_LAYER not in have_layers:
                raise ExecutorError(f"validation requested but {VALIDATION_LAYER} is not "
                                    "installed (Debian: vulkan-validationlayers)")
            layers = [VALIDATION_LAYER]
            extensions = [vk.VK_EXT_DEBUG_UTILS_EXTENSION_NAME,
                          vk.VK_EXT_VALIDATION_FEATURES_EXTENSION_NAME]
            pnext = self._validation_create_infos()
        app = vk.VkApplicationInfo(pApplicationName="toonflect", pEngineName="toonflect",
                                   apiVersion=vk.VK_MAKE_VERSION(1, 3, 0))
        info = vk.VkInstanceCreateInfo(pNext=pnext, pApplicationInfo=app,
                                       ppEnabledLayerNames=layers or None,
                                       ppEnabledExtensionNames=extensions or None)
        with self.step("vkCreateInstance"):
            self.instance = vk.vkCreateInstance(info, None)
        if self.validation:
            create = vk.vkGetInstanceProcAddr(self.instance, "vkCreateDebugUtilsMessengerEXT")
            self._destroy_messenger = vk.vkGetInstanceProcAddr(
                self.instance, "vkDestroyDebugUtilsMessengerEXT")
            with self.step("vkCreateDebugUtilsMessengerEXT"):
                self.messenger = create(self.instance, self._messenger_info, None)

    def _validation_create_infos(self):
        """The pNext chain of the instance: validation features (synchronization validation
        on) -> a debug-utils messenger create info, which also covers vkCreateInstance and
        vkDestroyInstance. The same messenger info (its pNext must stay NULL) then creates the
        messenger for everything in between."""
        def on_message(severity, types, data, _user):
            try:
                text = vk.ffi.string(data.pMessage).decode("utf-8", "replace")
                name = (vk.ffi.string(data.pMessageIdName).decode("utf-8", "replace")
                        if data.pMessageIdName != vk.ffi.NULL else "")
                level = ("error" if severity & vk.VK_DEBUG_UTILS_MESSAGE_SEVERITY_ERROR_BIT_EXT
                         else "warning")
                self.messages.append(f"[{level}] {name}: {text}" if name else f"[{level}] {text}")
            except Exception as exc:  # noqa: BLE001 - never raise into the driver
                self.messages.append(f"[error] (message could not be decoded: {exc})")
            return vk.VK_FALSE

        # Kept on self: cffi frees the trampoline when this object dies, and the driver would
        # then call freed memory. self outlives vkDestroyInstance.
        self._debug_callback = vk.ffi.callback("PFN_vkDebugUtilsMessengerCallbackEXT",
                                               on_message)
        self._validation_features = vk.ffi.new(
            "VkValidationFeatureEnableEXT[1]",
            [vk.VK_VALIDATION_FEATURE_ENABLE_SYNCHRONIZATION_VALIDATION_EXT])
        self._messenger_info = vk.ffi.new("VkDebugUtilsMessengerCreateInfoEXT*", {
            "sType": vk.VK_STRUCTURE_TYPE_DEBUG_UTILS_MESSENGER_CREATE_INFO_EXT,
            "messageSeverity": (vk.VK_DEBUG_UTILS_MESSAGE_SEVERITY_WARNING_BIT_EXT
                                | vk.VK_DEBUG_UTILS_MESSAGE_SEVERITY_ERROR_BIT_EXT),
            "messageType": (vk.VK_DEBUG_UTILS_MESSAGE_TYPE_GENERAL_BIT_EXT
                            | vk.VK_DEBUG_UTILS_MESSAGE_TYPE_VALIDATION_BIT_EXT
                            | vk.VK_DEBUG_UTILS_MESSAGE_TYPE_PERFORMANCE_BIT_EXT),
            "pfnUserCallback": self._debug_callback})
        self._features_info = vk.ffi.new("VkValidationFeaturesEXT*", {
            "sType": vk.VK_STRUCTURE_TYPE_VALIDATION_FEATURES_EXT,
            "pNext": self._messenger_info,
            "enabledValidationFeatureCount": 1,
            "pEnabledValidationFeatures": self._validation_features})
        return self._features_info

    def pick_physical_device(self, wanted: str | None):
        with self.step("vkEnumeratePhysicalDevices"):
            candidates = [(pd, vk.vkGetPhysicalDeviceProperties(pd))
                          for pd in vk.vkEnumeratePhysicalDevices(self.instance)]
        if not candidates:
            raise ExecutorError("the Vulkan loader found no physical device")
        names = [props.deviceName for _, props in candidates]
        if wanted is not None:
            matches = [c for c in candidates if wanted.lower() in c[1].deviceName.lower()]
            if not matches:
                raise ExecutorError(f"no Vulkan device matches {wanted!r} (have: {names})")
        else:
            matches = [c for c in candidates if "llvmpipe" in c[1].deviceName] or candidates
        self.physical, props = matches[0]
        self.device_name = props.deviceName
        self.timestamp_period = props.limits.timestampPeriod           # ns per tick
        if props.apiVersion < vk.VK_MAKE_VERSION(1, 1, 0):
            raise ExecutorError(f"{self.device_name}: Vulkan 1.1 or newer is required")
        self.memory_props = vk.vkGetPhysicalDeviceMemoryProperties(self.physical)
        wanted_flags = vk.VK_QUEUE_GRAPHICS_BIT | vk.VK_QUEUE_COMPUTE_BIT
        for i, q in enumerate(vk.vkGetPhysicalDeviceQueueFamilyProperties(self.physical)):
            if q.queueFlags & wanted_flags == wanted_flags:
                self.queue_family, self.timestamp_bits = i, q.timestampValidBits
                break
        else:
            raise ExecutorError(f"{self.device_name}: no queue family does graphics+compute")

    def create_device(self):
        have = vk.vkGetPhysicalDeviceFeatures(self.physical)
        features = vk.VkPhysicalDeviceFeatures()
        for name in OPTIONAL_FEATURES:
            setattr(features, name, getattr(have, name))
        queue_info = vk.VkDeviceQueueCreateInfo(queueFamilyIndex=self.queue_family,
                                                queueCount=1, pQueuePriorities=[1.0])
        info = vk.VkDeviceCreateInfo(pQueueCreateInfos=[queue_info], pEnabledFeatures=features)
        with self.step(f"vkCreateDevice on {self.device_name}"):
            self.device = vk.vkCreateDevice(self.physical, info, None)
            self.queue = vk.vkGetDeviceQueue(self.device, self.queue_family, 0)
            pool_info = vk.VkCommandPoolCreateInfo(
                flags=vk.VK_COMMAND_POOL_CREATE_RESET_COMMAND_BUFFER_BIT,
                queueFamilyIndex=self.queue_family)
            self.command_pool = self.own(self._destroyer(vk.vkDestroyCommandPool),
                                         vk.vkCreateCommandPool(self.device, pool_info, None))
            alloc = vk.VkCommandBufferAllocateInfo(commandPool=self.command_pool,
                                                   level=vk.VK_COMMAND_BUFFER_LEVEL_PRIMARY,
                                                   commandBufferCount=1)
            self.cmd = vk.vkAllocateCommandBuffers(self.device, alloc)[0]
            self.fence = self.own(self._destroyer(vk.vkDestroyFence),
                                  vk.vkCreateFence(self.device, vk.VkFenceCreateInfo(), None))
            if self.timestamp_bits and self.s.max_passes:
                info = vk.VkQueryPoolCreateInfo(queryType=vk.VK_QUERY_TYPE_TIMESTAMP,
                                                queryCount=2 * self.s.max_passes)
                self.query_pool = self.own(self._destroyer(vk.vkDestroyQueryPool),
                                           vk.vkCreateQueryPool(self.device, info, None))

    def _destroyer(self, fn):
        return lambda handle: fn(self.device, handle, None)

    def submit_and_wait(self, record, what: str):
        """Record one command buffer with `record(cmd)`, submit it and wait for it."""
        with self.step(what):
            vk.vkBeginCommandBuffer(self.cmd, vk.VkCommandBufferBeginInfo(
                flags=vk.VK_COMMAND_BUFFER_USAGE_ONE_TIME_SUBMIT_BIT))
            record(self.cmd)
            vk.vkEndCommandBuffer(self.cmd)
            cmds = [self.cmd]
            vk.vkQueueSubmit(self.queue, 1, [vk.VkSubmitInfo(pCommandBuffers=cmds)], self.fence)
            vk.vkWaitForFences(self.device, 1, [self.fence], vk.VK_TRUE, vk.UINT64_MAX)
            vk.vkResetFences(self.device, 1, [self.fence])

    # =========================================================================================
    # 2. Resources
    # =========================================================================================
    def memory_type(self, type_bits: int, props: int, what: str) -> int:
        for i in range(self.memory_props.memoryTypeCount):
            if type_bits & (1 << i) and (self.memory_props.memoryTypes[i].propertyFlags & props
                                         == props):
                return i
        raise ExecutorError(f"{what}: no memory type with properties {props:#x}")

    def allocate(self, requirements, props: int, what: str):
        try:
            index = self.memory_type(requirements.memoryTypeBits, props, what)
        except ExecutorError:
            if props != vk.VK_MEMORY_PROPERTY_DEVICE_LOCAL_BIT:
                raise
            index = self.memory_type(requirements.memoryTypeBits, 0, what)
        info = vk.VkMemoryAllocateInfo(allocationSize=requirements.size, memoryTypeIndex=index)
        return self.own(self._destroyer(vk.vkFreeMemory),
                        vk.vkAllocateMemory(self.device, info, None))

    def make_buffer(self, size: int, usage: int, host_visible: bool, what: str):
        with self.step(f"creating {what}"):
            buffer = self.own(self._destroyer(vk.vkDestroyBuffer), vk.vkCreateBuffer(
                self.device, vk.VkBufferCreateInfo(size=size, usage=usage,
                                                   sharingMode=vk.VK_SHARING_MODE_EXCLUSIVE),
                None))
            props = (vk.VK_MEMORY_PROPERTY_HOST_VISIBLE_BIT
                     | vk.VK_MEMORY_PROPERTY_HOST_COHERENT_BIT if host_visible
                     else vk.VK_MEMORY_PROPERTY_DEVICE_LOCAL_BIT)
            memory = self.allocate(vk.vkGetBufferMemoryRequirements(self.device, buffer),
                                   props, what)
            vk.vkBindBufferMemory(self.device, buffer, memory, 0)
            mapped = vk.vkMapMemory(self.device, memory, 0, size, 0) if host_visible else None
        return buffer, memory, mapped

    def create_resources(self):
        uploads = []      # (offset in the staging buffer, bytes, _Texture or _Buffer)
        staging_size = 0

        def stage(data: bytes, target):
            nonlocal staging_size
            uploads.append((staging_size, data, target))
            staging_size += (len(data) + 15) & ~15      # keeps every offset texel-aligned

        for name, desc in self.s.textures.items():
            tex = self.textures[name] = self.create_texture(name, desc)
            if desc.get("data") is not None:            # size checked by _Script
                stage(self.s.blob(desc["data"], f"texture {name!r}"), tex)
        for name, desc in self.s.samplers.items():
            self.samplers[name] = self.create_sampler(name, desc)
        for name, desc in self.s.buffers.items():
            buf = self.buffers[name] = self.create_buffer(name, desc)
            data = (self.s.blob(desc["data"], f"buffer {name!r}")
                    if desc.get("data") is not None else None)
            if buf.mapped is not None:                       # uniform: written directly
                buf.mapped[0:buf.size] = bytes(buf.size)
                if data:
                    buf.mapped[0:len(data)] = data
            elif data:
                stage(data, buf)
        self.upload(uploads, staging_size)

    def create_texture(self, name: str, desc: dict) -> _Texture:
        fmt = TEXTURE_FORMATS[desc["format"]]
        tex = _Texture(name, desc, fmt, int(desc["width"]), int(desc["height"]))
        usage = vk.VK_IMAGE_USAGE_TRANSFER_SRC_BIT | vk.VK_IMAGE_USAGE_TRANSFER_DST_BIT
        need_features = 0
        if desc.get("sampled"):
            usage |= vk.VK_IMAGE_USAGE_SAMPLED_BIT
            need_features |= vk.VK_FORMAT_FEATURE_SAMPLED_IMAGE_BIT
        if name in self.s.input_textures:
            usage |= vk.VK_IMAGE_USAGE_INPUT_ATTACHMENT_BIT
        if desc.get("storage"):
            usage |= vk.VK_IMAGE_USAGE_STORAGE_BIT
            need_features |= vk.VK_FORMAT_FEATURE_STORAGE_IMAGE_BIT
        if desc.get("render_target"):
            if fmt.kind == "depth":
                usage |= vk.VK_IMAGE_USAGE_DEPTH_STENCIL_ATTACHMENT_BIT
                need_features |= vk.VK_FORMAT_FEATURE_DEPTH_STENCIL_ATTACHMENT_BIT
            else:
                usage |= vk.VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT
                need_features |= vk.VK_FORMAT_FEATURE_COLOR_ATTACHMENT_BIT
        have = vk.vkGetPhysicalDeviceFormatProperties(self.physical, fmt.vk).optimalTilingFeatures
        if have & need_features != need_features:
            raise ExecutorError(f"texture {name!r}: {self.device_name} cannot use "
                                f"{desc['format']} this way (needs format features "
                                f"{need_features:#x}, has {have:#x})")
        with self.step(f"creating texture {name!r}"):
            info = vk.VkImageCreateInfo(
                imageType=vk.VK_IMAGE_TYPE_2D, format=fmt.vk,
                extent=vk.VkExtent3D(width=tex.width, height=tex.height, depth=1),
                mipLevels=1, arrayLayers=tex.layers, samples=vk.VK_SAMPLE_COUNT_1_BIT,
                flags=vk.VK_IMAGE_CREATE_CUBE_COMPATIBLE_BIT if tex.layers == 6 else 0,
                tiling=vk.VK_IMAGE_TILING_OPTIMAL, usage=usage,
                sharingMode=vk.VK_SHARING_MODE_EXCLUSIVE,
                initialLayout=vk.VK_IMAGE_LAYOUT_UNDEFINED)
            tex.image = self.own(self._destroyer(vk.vkDestroyImage),
                                 vk.vkCreateImage(self.device, info, None))
            memory = self.allocate(vk.vkGetImageMemoryRequirements(self.device, tex.image),
                                   vk.VK_MEMORY_PROPERTY_DEVICE_LOCAL_BIT, f"texture {name!r}")
            vk.vkBindImageMemory(self.device, tex.image, memory, 0)
            view_info = vk.VkImageViewCreateInfo(
                image=tex.image, format=fmt.vk,
                viewType=vk.VK_IMAGE_VIEW_TYPE_CUBE if tex.layers == 6 else vk.VK_IMAGE_VIEW_TYPE_2D,
                subresourceRange=self.full_range(tex))
            tex.view = self.own(self._destroyer(vk.vkDestroyImageView),
                                vk.vkCreateImageView(self.device, view_info, None))
        return tex

    @staticmethod
    def full_range(tex: _Texture):
        return vk.VkImageSubresourceRange(aspectMask=tex.aspect, baseMipLevel=0, levelCount=1,
                                          baseArrayLayer=0, layerCount=tex.layers)

    def create_sampler(self, name: str, desc: dict):
        filt = _enum(FILTERS, desc.get("filter", "nearest"), f"sampler {name!r}")
        address = _enum(ADDRESS_MODES, desc.get("address", "clamp"), f"sampler {name!r}")
        info = vk.VkSamplerCreateInfo(
            magFilter=filt, minFilter=filt, mipmapMode=vk.VK_SAMPLER_MIPMAP_MODE_NEAREST,
            addressModeU=address, addressModeV=address, addressModeW=address,
            minLod=0.0, maxLod=0.0, borderColor=vk.VK_BORDER_COLOR_FLOAT_TRANSPARENT_BLACK)
        with self.step(f"creating sampler {name!r}"):
            return self.own(self._destroyer(vk.vkDestroySampler),
                            vk.vkCreateSampler(self.device, info, None))

    def create_buffer(self, name: str, desc: dict) -> _Buffer:
        usages = self.s.buffer_usages(name)
        buf = _Buffer(name, int(desc["size"]), usages)
        usage = vk.VK_BUFFER_USAGE_TRANSFER_DST_BIT | vk.VK_BUFFER_USAGE_TRANSFER_SRC_BIT
        for u, bit in (("vertex", vk.VK_BUFFER_USAGE_VERTEX_BUFFER_BIT),
                       ("index", vk.VK_BUFFER_USAGE_INDEX_BUFFER_BIT),
                       ("uniform", vk.VK_BUFFER_USAGE_UNIFORM_BUFFER_BIT),
                       ("storage", vk.VK_BUFFER_USAGE_STORAGE_BUFFER_BIT)):
            if u in usages:
                usage |= bit
        # Uniform buffers are rewritten by the host every frame: host-visible and mapped.
        host_visible = "uniform" in usages
        buf.buffer, buf.memory, buf.mapped = self.make_buffer(
            buf.size, usage, host_visible, f"buffer {name!r}")
        return buf

    def copy_to_texture(self, cmd, staging, offset: int, tex: _Texture):
        self.barriers(cmd, [(tex, _Use(vk.VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL,
                                       vk.VK_PIPELINE_STAGE_TRANSFER_BIT,
                                       vk.VK_ACCESS_TRANSFER_WRITE_BIT, True))])
        region = vk.VkBufferImageCopy(
            bufferOffset=offset, bufferRowLength=0, bufferImageHeight=0,
            imageSubresource=vk.VkImageSubresourceLayers(aspectMask=tex.aspect, mipLevel=0,
                                                         baseArrayLayer=0, layerCount=tex.layers),
            imageOffset=vk.VkOffset3D(x=0, y=0, z=0),
            imageExtent=vk.VkExtent3D(width=tex.width, height=tex.height, depth=1))
        vk.vkCmdCopyBufferToImage(cmd, staging, tex.image,
                                  vk.VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, 1, [region])

    def copy_to_buffer(self, cmd, staging, offset: int, buf: _Buffer, size: int):
        self.barriers(cmd, [(buf, _Use(0, vk.VK_PIPELINE_STAGE_TRANSFER_BIT,
                                       vk.VK_ACCESS_TRANSFER_WRITE_BIT, True))])
        vk.vkCmdCopyBuffer(cmd, staging, buf.buffer, 1,
                           [vk.VkBufferCopy(srcOffset=offset, dstOffset=0, size=size)])

    def upload(self, uploads, staging_size: int):
        """One staging buffer, one command buffer: initial data copied in, every texture
        without data cleared to zero, every device-local buffer without data zero-filled.
        The staging buffer lives for this submission only."""
        self._staging = (None, None)            # (buffer, memory), as far as created
        try:
            if staging_size:
                self.fill_staging(uploads, staging_size)
            self.submit_and_wait(lambda cmd: self.record_upload(cmd, uploads),
                                 "uploading initial data")
        finally:
            staging, memory = self._staging
            if staging is not None:
                vk.vkDestroyBuffer(self.device, staging, None)
            if memory is not None:
                vk.vkFreeMemory(self.device, memory, None)
            self._staging = (None, None)

    def fill_staging(self, uploads, staging_size: int):
        with self.step("creating the staging buffer"):
            info = vk.VkBufferCreateInfo(size=staging_size,
                                         usage=vk.VK_BUFFER_USAGE_TRANSFER_SRC_BIT,
                                         sharingMode=vk.VK_SHARING_MODE_EXCLUSIVE)
            staging = vk.vkCreateBuffer(self.device, info, None)
            self._staging = (staging, None)
            req = vk.vkGetBufferMemoryRequirements(self.device, staging)
            index = self.memory_type(req.memoryTypeBits,
                                     vk.VK_MEMORY_PROPERTY_HOST_VISIBLE_BIT
                                     | vk.VK_MEMORY_PROPERTY_HOST_COHERENT_BIT, "staging")
            memory = vk.vkAllocateMemory(self.device, vk.VkMemoryAllocateInfo(
                allocationSize=req.size, memoryTypeIndex=index), None)
            self._staging = (staging, memory)
            vk.vkBindBufferMemory(self.device, staging, memory, 0)
            mapped = vk.vkMapMemory(self.device, memory, 0, staging_size, 0)
            for offset, data, _target in uploads:
                mapped[offset:offset + len(data)] = data
            vk.vkUnmapMemory(self.device, memory)

    def record_upload(self, cmd, uploads):
        staging = self._staging[0]
        for offset, data, target in uploads:
            if isinstance(target, _Texture):
                self.copy_to_texture(cmd, staging, offset, target)
            else:
                self.copy_to_buffer(cmd, staging, offset, target, len(data))
        staged = {id(target) for _, _, target in uploads}
        to_transfer_dst = _Use(vk.VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL,
                               vk.VK_PIPELINE_STAGE_TRANSFER_BIT,
                               vk.VK_ACCESS_TRANSFER_WRITE_BIT, True)
        for tex in self.textures.values():
            if id(tex) in staged:
                continue
            self.barriers(cmd, [(tex, to_transfer_dst)])
            rng = self.full_range(tex)
            if tex.fmt.kind == "depth":
                vk.vkCmdClearDepthStencilImage(
                    cmd, tex.image, vk.VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL,
                    vk.VkClearDepthStencilValue(depth=0.0, stencil=0), 1, [rng])
            else:
                vk.vkCmdClearColorImage(
                    cmd, tex.image, vk.VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL,
                    vk.VkClearColorValue(uint32=[0, 0, 0, 0]), 1, [rng])
        for buf in self.buffers.values():
            if buf.mapped is None and id(buf) not in staged:
                self.barriers(cmd, [(buf, _Use(0, vk.VK_PIPELINE_STAGE_TRANSFER_BIT,
                                               vk.VK_ACCESS_TRANSFER_WRITE_BIT, True))])
                vk.vkCmdFillBuffer(cmd, buf.buffer, 0, WHOLE_SIZE, 0)

    # =========================================================================================
    # Synchronisation: one barrier batch before each pass / dispatch / copy
    # =========================================================================================
    def barriers(self, cmd, uses):
        """Bring each (resource, _Use) into the state the next commands need.

        A barrier is needed when the layout changes, when the resource was written since the
        last barrier (read/write after write), or when it is about to be written after reads
        (write after read). Reads after reads only accumulate into the state."""
        write_bits = (vk.VK_ACCESS_SHADER_WRITE_BIT | vk.VK_ACCESS_COLOR_ATTACHMENT_WRITE_BIT
                      | vk.VK_ACCESS_DEPTH_STENCIL_ATTACHMENT_WRITE_BIT
                      | vk.VK_ACCESS_TRANSFER_WRITE_BIT | vk.VK_ACCESS_HOST_WRITE_BIT)
        src_stages = dst_stages = 0
        image_barriers, buffer_barriers = [], []
        for res, use in uses:
            is_image = isinstance(res, _Texture)
            layout_change = is_image and res.layout != use.layout
            if not (layout_change or res.written or (use.write and res.stages)):
                res.stages |= use.stages
                res.access |= use.access
                continue
            src_stages |= res.stages or vk.VK_PIPELINE_STAGE_TOP_OF_PIPE_BIT
            dst_stages |= use.stages
            src_access = res.access & write_bits
            if is_image:
                image_barriers.append(vk.VkImageMemoryBarrier(
                    srcAccessMask=src_access, dstAccessMask=use.access,
                    oldLayout=res.layout, newLayout=use.layout,
                    srcQueueFamilyIndex=vk.VK_QUEUE_FAMILY_IGNORED,
                    dstQueueFamilyIndex=vk.VK_QUEUE_FAMILY_IGNORED,
                    image=res.image, subresourceRange=self.full_range(res)))
                res.layout = use.layout
            else:
                buffer_barriers.append(vk.VkBufferMemoryBarrier(
                    srcAccessMask=src_access, dstAccessMask=use.access,
                    srcQueueFamilyIndex=vk.VK_QUEUE_FAMILY_IGNORED,
                    dstQueueFamilyIndex=vk.VK_QUEUE_FAMILY_IGNORED,
                    buffer=res.buffer, offset=0, size=WHOLE_SIZE))
            res.stages, res.access, res.written = use.stages, use.access, use.write
        if image_barriers or buffer_barriers:
            vk.vkCmdPipelineBarrier(cmd, src_stages, dst_stages, 0, 0, None,
                                    len(buffer_barriers), buffer_barriers or None,
                                    len(image_barriers), image_barriers or None)

    def binding_uses(self, item: dict, pipe: _Pipeline) -> list:
        """The _Use of every resource a draw or dispatch binds."""
        uses = []
        stages = pipe.shader_stages
        for b in item.get("bindings", []):
            kind = b["kind"]
            if kind == "uniform_buffer":
                uses.append((self.buffers[b["resource"]],
                             _Use(0, stages, vk.VK_ACCESS_UNIFORM_READ_BIT, False)))
            elif kind == "storage_buffer":
                uses.append((self.buffers[b["resource"]], _Use(
                    0, stages, vk.VK_ACCESS_SHADER_READ_BIT | vk.VK_ACCESS_SHADER_WRITE_BIT,
                    True)))
            elif kind in ("texture", "combined_image_sampler"):
                uses.append((self.textures[b["resource"]], _Use(
                    vk.VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL, stages,
                    vk.VK_ACCESS_SHADER_READ_BIT, False)))
            elif kind == "storage_texture":
                uses.append((self.textures[b["resource"]], _Use(
                    vk.VK_IMAGE_LAYOUT_GENERAL, stages,
                    vk.VK_ACCESS_SHADER_READ_BIT | vk.VK_ACCESS_SHADER_WRITE_BIT, True)))
        return uses

    @staticmethod
    def merge_uses(uses, where: str) -> list:
        """One _Use per resource for a whole render pass (barriers cannot go inside it)."""
        merged: dict = {}
        for res, use in uses:
            if id(res) not in merged:
                merged[id(res)] = (res, _Use(use.layout, use.stages, use.access, use.write))
                continue
            m = merged[id(res)][1]
            if m.layout != use.layout:
                raise ExecutorError(f"{where}: texture {res.name!r} is bound both as a sampled "
                                    "and as a storage texture in one render pass")
            m.stages |= use.stages
            m.access |= use.access
            m.write |= use.write
        return list(merged.values())

    # =========================================================================================
    # 3. Shader modules, descriptor set layouts, render passes, pipelines
    # =========================================================================================
    def shader_module(self, key: str, stage: str):
        if key in self.modules:
            return self.modules[key]
        entry = self.s.modules[key]["spirv"].get("entry", "main")
        code = self.s.spirv[key][0]               # read and checked by _Script
        with self.step(f"creating shader module {key!r}"):
            info = vk.VkShaderModuleCreateInfo(codeSize=len(code), pCode=code)
            module = self.own(self._destroyer(vk.vkDestroyShaderModule),
                              vk.vkCreateShaderModule(self.device, info, None))
        self.modules[key] = (module, entry)
        return self.modules[key]

    def render_pass(self, colors: tuple, depth, inputs: tuple = ()):
        """colors: ((VkFormat, clear?), ...); depth: (VkFormat, clear?) or None; inputs:
        (VkFormat, ...) of the input attachments, after the others, loaded and kept in
        SHADER_READ_ONLY_OPTIMAL. Attachments stay in their attachment layout; barriers
        outside the pass do every transition."""
        key = (colors, depth, inputs)
        if key in self.render_passes:
            return self.render_passes[key]
        color_layout = vk.VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL
        depth_layout = vk.VK_IMAGE_LAYOUT_DEPTH_STENCIL_ATTACHMENT_OPTIMAL
        attachments, color_refs = [], []
        described = [(fmt, clear, color_layout) for fmt, clear in colors]
        if depth:
            described.append((depth[0], depth[1], depth_layout))
        input_layout = vk.VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL
        described += [(fmt, False, input_layout) for fmt in inputs]
        for fmt, clear, layout in described:
            attachments.append(vk.VkAttachmentDescription(
                format=fmt, samples=vk.VK_SAMPLE_COUNT_1_BIT,
                loadOp=vk.VK_ATTACHMENT_LOAD_OP_CLEAR if clear else vk.VK_ATTACHMENT_LOAD_OP_LOAD,
                storeOp=vk.VK_ATTACHMENT_STORE_OP_STORE,
                stencilLoadOp=vk.VK_ATTACHMENT_LOAD_OP_DONT_CARE,
                stencilStoreOp=vk.VK_ATTACHMENT_STORE_OP_DONT_CARE,
                initialLayout=layout, finalLayout=layout))
        for i in range(len(colors)):
            color_refs.append(vk.VkAttachmentReference(attachment=i, layout=color_layout))
        depth_ref = (vk.VkAttachmentReference(attachment=len(colors), layout=depth_layout)
                     if depth else None)
        first_input = len(colors) + (1 if depth else 0)
        input_refs = [vk.VkAttachmentReference(attachment=first_input + k, layout=input_layout)
                      for k in range(len(inputs))]
        subpass = vk.VkSubpassDescription(pipelineBindPoint=vk.VK_PIPELINE_BIND_POINT_GRAPHICS,
                                          pColorAttachments=color_refs or None,
                                          pInputAttachments=input_refs or None,
                                          pDepthStencilAttachment=depth_ref)
        subpasses = [subpass]
        info = vk.VkRenderPassCreateInfo(pAttachments=attachments, pSubpasses=subpasses)
        with self.step("creating a render pass"):
            rp = self.own(self._destroyer(vk.vkDestroyRenderPass),
                          vk.vkCreateRenderPass(self.device, info, None))
        self.render_passes[key] = rp
        return rp

    def create_pipelines(self):
        for name, info in self.s.pipelines.items():
            if not info.used_by:
                continue                       # never drawn with: its layout is unknown
            with self.step(f"creating pipeline {name!r}"):
                pipe = self.pipelines[name] = _Pipeline(info, self.set_layouts(info))
                pc = info.desc.get("push_constants")
                pc_stages = (vk.VK_SHADER_STAGE_COMPUTE_BIT if info.compute else
                             vk.VK_SHADER_STAGE_VERTEX_BIT | vk.VK_SHADER_STAGE_FRAGMENT_BIT)
                pipe.push_stages = pc_stages
                ranges = ([vk.VkPushConstantRange(stageFlags=pc_stages, offset=0,
                                                  size=pc["size"])] if pc else None)
                pipe.layout = self.own(self._destroyer(vk.vkDestroyPipelineLayout),
                                       vk.vkCreatePipelineLayout(
                                           self.device, vk.VkPipelineLayoutCreateInfo(
                                               pSetLayouts=pipe.set_layouts or None,
                                               pPushConstantRanges=ranges), None))
                if info.compute:
                    self.create_compute_pipeline(pipe)
                else:
                    self.create_graphics_pipeline(pipe)

    def set_layouts(self, info: _PipelineInfo) -> list:
        stage_flags = (vk.VK_SHADER_STAGE_COMPUTE_BIT if info.compute else
                       vk.VK_SHADER_STAGE_VERTEX_BIT | vk.VK_SHADER_STAGE_FRAGMENT_BIT)
        layouts = []
        for set_index in range(1 + max((s for s, _ in info.bindings), default=-1)):
            bindings = [vk.VkDescriptorSetLayoutBinding(
                binding=b, descriptorType=getattr(vk, BINDING_KINDS[kind][0]),
                descriptorCount=info.array_sizes.get((s, b), 1),
                stageFlags=(vk.VK_SHADER_STAGE_FRAGMENT_BIT if kind == "input_attachment"
                            else stage_flags))
                for (s, b), kind in sorted(info.bindings.items()) if s == set_index]
            layout_info = vk.VkDescriptorSetLayoutCreateInfo(pBindings=bindings or None)
            layouts.append(self.own(self._destroyer(vk.vkDestroyDescriptorSetLayout),
                                    vk.vkCreateDescriptorSetLayout(self.device, layout_info,
                                                                   None)))
        return layouts

    def timed_create(self, create, *args):
        start = time.perf_counter()
        handle = create(self.device, None, 1, *args, None)[0]
        self.pipeline_create_ms += (time.perf_counter() - start) * 1000.0
        return self.own(self._destroyer(vk.vkDestroyPipeline), handle)

    def create_compute_pipeline(self, pipe: _Pipeline):
        module, entry = self.shader_module(pipe.info.desc["compute"], "compute")
        stage = vk.VkPipelineShaderStageCreateInfo(stage=vk.VK_SHADER_STAGE_COMPUTE_BIT,
                                                   module=module, pName=entry)
        info = vk.VkComputePipelineCreateInfo(stage=stage, layout=pipe.layout)
        pipe.pipeline = self.timed_create(vk.vkCreateComputePipelines, [info])

    def create_graphics_pipeline(self, pipe: _Pipeline):
        d, where = pipe.info.desc, f"pipeline {pipe.info.name!r}"
        stages = []
        for stage in ("vertex", "fragment"):
            if d.get(stage) is None:
                continue
            module, entry = self.shader_module(d[stage], stage)
            stages.append(vk.VkPipelineShaderStageCreateInfo(
                stage=getattr(vk, SHADER_STAGES[stage]), module=module, pName=entry))

        layout = d.get("vertex_layout")
        vertex_bindings, vertex_attributes = [], []
        if layout is not None:
            vertex_bindings.append(vk.VkVertexInputBindingDescription(
                binding=0, stride=int(layout["stride"]),
                inputRate=vk.VK_VERTEX_INPUT_RATE_VERTEX))
            for a in layout["attributes"]:
                vertex_attributes.append(vk.VkVertexInputAttributeDescription(
                    location=a["location"], binding=0, offset=a["offset"],
                    format=_enum(VERTEX_FORMATS, a["format"], f"{where} vertex attribute")))
        vertex_input = vk.VkPipelineVertexInputStateCreateInfo(
            pVertexBindingDescriptions=vertex_bindings or None,
            pVertexAttributeDescriptions=vertex_attributes or None)
        input_assembly = vk.VkPipelineInputAssemblyStateCreateInfo(
            topology=_enum(TOPOLOGIES, d.get("topology", "triangle-list"), f"{where} topology"))
        viewport = vk.VkPipelineViewportStateCreateInfo(viewportCount=1, scissorCount=1)
        raster = vk.VkPipelineRasterizationStateCreateInfo(
            polygonMode=vk.VK_POLYGON_MODE_FILL, lineWidth=1.0,
            cullMode=_enum(CULL_MODES, d.get("cull", "none"), f"{where} cull"),
            frontFace=_enum(FRONT_FACES, d.get("front_face", "ccw"), f"{where} front_face"))
        multisample = vk.VkPipelineMultisampleStateCreateInfo(
            rasterizationSamples=vk.VK_SAMPLE_COUNT_1_BIT)
        depth = d.get("depth")
        depth_stencil = vk.VkPipelineDepthStencilStateCreateInfo(
            depthTestEnable=vk.VK_TRUE if depth else vk.VK_FALSE,
            depthWriteEnable=vk.VK_TRUE if depth and depth.get("write", True) else vk.VK_FALSE,
            depthCompareOp=(_enum(COMPARE_OPS, depth.get("test", "less"), f"{where} depth test")
                            if depth else vk.VK_COMPARE_OP_ALWAYS),
            minDepthBounds=0.0, maxDepthBounds=1.0)
        blend_attachments = [self.blend_state(c, f"{where} color {i}")
                             for i, c in enumerate(d.get("color", []))]
        blend = vk.VkPipelineColorBlendStateCreateInfo(pAttachments=blend_attachments or None)
        dynamic = vk.VkPipelineDynamicStateCreateInfo(
            pDynamicStates=[vk.VK_DYNAMIC_STATE_VIEWPORT, vk.VK_DYNAMIC_STATE_SCISSOR])
        render_pass = self.render_pass(
            tuple((TEXTURE_FORMATS[c["format"]].vk, False) for c in d.get("color", [])),
            (TEXTURE_FORMATS[depth.get("format", "depth32float")].vk, False) if depth else None,
            tuple(TEXTURE_FORMATS[f].vk for f in pipe.info.inputs or ()))
        info = vk.VkGraphicsPipelineCreateInfo(
            pStages=stages, pVertexInputState=vertex_input, pInputAssemblyState=input_assembly,
            pViewportState=viewport, pRasterizationState=raster, pMultisampleState=multisample,
            pDepthStencilState=depth_stencil, pColorBlendState=blend, pDynamicState=dynamic,
            layout=pipe.layout, renderPass=render_pass, subpass=0)
        pipe.pipeline = self.timed_create(vk.vkCreateGraphicsPipelines, [info])

    @staticmethod
    def blend_state(c: dict, where: str):
        mask = 0
        for ch, bit in zip("rgba", ("VK_COLOR_COMPONENT_R_BIT", "VK_COLOR_COMPONENT_G_BIT",
                                    "VK_COLOR_COMPONENT_B_BIT", "VK_COLOR_COMPONENT_A_BIT")):
            if ch in c.get("write_mask", "rgba"):
                mask |= getattr(vk, bit)
        b = c.get("blend")
        if b is None:
            return vk.VkPipelineColorBlendAttachmentState(blendEnable=vk.VK_FALSE,
                                                          colorWriteMask=mask)
        col, alpha = b["color"], b["alpha"]
        return vk.VkPipelineColorBlendAttachmentState(
            blendEnable=vk.VK_TRUE,
            srcColorBlendFactor=_enum(BLEND_FACTORS, col.get("src", "one"), f"{where} blend"),
            dstColorBlendFactor=_enum(BLEND_FACTORS, col.get("dst", "zero"), f"{where} blend"),
            colorBlendOp=_enum(BLEND_OPS, col.get("op", "add"), f"{where} blend"),
            srcAlphaBlendFactor=_enum(BLEND_FACTORS, alpha.get("src", "one"), f"{where} blend"),
            dstAlphaBlendFactor=_enum(BLEND_FACTORS, alpha.get("dst", "zero"), f"{where} blend"),
            alphaBlendOp=_enum(BLEND_OPS, alpha.get("op", "add"), f"{where} blend"),
            colorWriteMask=mask)

    def create_frame_objects(self):
        """The descriptor pool (sized for the largest frame, reset after each) and the
        readback buffers of the output textures."""
        sizes = [vk.VkDescriptorPoolSize(type=getattr(vk, t), descriptorCount=n)
                 for t, n in sorted(self.s.max_descriptors.items())]
        self.descriptor_pool = None
        if self.s.max_sets:
            info = vk.VkDescriptorPoolCreateInfo(maxSets=self.s.max_sets,
                                                 pPoolSizes=sizes or None)
            with self.step("creating the descriptor pool"):
                self.descriptor_pool = self.own(self._destroyer(vk.vkDestroyDescriptorPool),
                                                vk.vkCreateDescriptorPool(self.device, info, None))
        for frame in self.s.frames:
            for name in [frame["output"], *frame.get("readback", [])]:
                tex = self.textures[name]
                if tex.name not in self.readback:
                    size = tex.width * tex.height * tex.fmt.texel_bytes
                    buffer, memory, mapped = self.make_buffer(
                        size, vk.VK_BUFFER_USAGE_TRANSFER_DST_BIT, True,
                        f"readback buffer of {tex.name!r}")
                    self.readback[tex.name] = (buffer, memory, mapped)

    # =========================================================================================
    # 4. Frames and passes
    # =========================================================================================
    def run_frames(self):
        images, readbacks, frames = [], [], []
        for fi, frame in enumerate(self.s.frames):
            start = time.perf_counter()
            for name, rel in frame.get("buffers", {}).items():
                data = self.s.blob(rel, f"frame {fi} buffer {name!r}")
                with self.step(f"frame {fi}: rewriting uniform buffer {name!r}"):
                    self.buffers[name].mapped[0:len(data)] = data
            passes = []
            for pi, p in enumerate(frame.get("passes", [])):
                where = f"frame {fi} pass {pi} ({p.get('name', '?')!r})"
                pass_start = time.perf_counter()
                self.submit_and_wait(lambda cmd: self.record_pass(cmd, p, pi, where), where)
                cpu_ms = (time.perf_counter() - pass_start) * 1000.0
                passes.append({"name": p.get("name", f"pass{pi}"),
                               "gpu_ms": self.pass_gpu_ms(pi, where), "cpu_ms": cpu_ms})
            extra = frame.get("readback", [])
            arrays = self.read_textures(fi, [frame["output"], *extra])
            images.append(arrays[frame["output"]])
            readbacks.append({name: arrays[name] for name in extra})
            frames.append({"frame_ms": (time.perf_counter() - start) * 1000.0,
                           "passes": passes})
            if self.descriptor_pool is not None:
                with self.step(f"frame {fi}: resetting the descriptor pool"):
                    vk.vkResetDescriptorPool(self.device, self.descriptor_pool, 0)
        return images, readbacks, frames

    def record_pass(self, cmd, p: dict, pi: int, where: str):
        if self.query_pool is not None:
            vk.vkCmdResetQueryPool(cmd, self.query_pool, 2 * pi, 2)
        if p.get("kind", "render") == "compute":
            self.record_compute_pass(cmd, p, pi, where)
        else:
            self.record_render_pass(cmd, p, pi, where)
        if self.query_pool is not None:
            vk.vkCmdWriteTimestamp(cmd, vk.VK_PIPELINE_STAGE_BOTTOM_OF_PIPE_BIT,
                                   self.query_pool, 2 * pi + 1)

    def timestamp_start(self, cmd, pi: int):
        if self.query_pool is not None:
            vk.vkCmdWriteTimestamp(cmd, vk.VK_PIPELINE_STAGE_TOP_OF_PIPE_BIT,
                                   self.query_pool, 2 * pi)

    def record_render_pass(self, cmd, p: dict, pi: int, where: str):
        colors = [(self.textures[c["texture"]], c.get("clear")) for c in p.get("color", [])]
        depth = p.get("depth")
        depth = (self.textures[depth["texture"]], depth.get("clear")) if depth else None
        draws = [(d, self.pipelines[d["pipeline"]]) for d in p.get("draws", [])]
        inputs = [self.textures[i["texture"]] for i in p.get("inputs", [])]

        # Barriers: attachments into attachment layouts, bound resources into theirs.
        # (an input's load op reads it as a colour attachment too)
        uses = [(tex, _Use(vk.VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL,
                           vk.VK_PIPELINE_STAGE_FRAGMENT_SHADER_BIT
                           | vk.VK_PIPELINE_STAGE_COLOR_ATTACHMENT_OUTPUT_BIT,
                           vk.VK_ACCESS_INPUT_ATTACHMENT_READ_BIT
                           | vk.VK_ACCESS_COLOR_ATTACHMENT_READ_BIT, False)) for tex in inputs]
        for tex, _clear in colors:
            uses.append((tex, _Use(vk.VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL,
                                   vk.VK_PIPELINE_STAGE_COLOR_ATTACHMENT_OUTPUT_BIT,
                                   vk.VK_ACCESS_COLOR_ATTACHMENT_READ_BIT
                                   | vk.VK_ACCESS_COLOR_ATTACHMENT_WRITE_BIT, True)))
        if depth:
            uses.append((depth[0], _Use(vk.VK_IMAGE_LAYOUT_DEPTH_STENCIL_ATTACHMENT_OPTIMAL,
                                        vk.VK_PIPELINE_STAGE_EARLY_FRAGMENT_TESTS_BIT
                                        | vk.VK_PIPELINE_STAGE_LATE_FRAGMENT_TESTS_BIT,
                                        vk.VK_ACCESS_DEPTH_STENCIL_ATTACHMENT_READ_BIT
                                        | vk.VK_ACCESS_DEPTH_STENCIL_ATTACHMENT_WRITE_BIT, True)))
        for d, pipe in draws:
            uses += self.binding_uses(d, pipe)
            if d.get("vertex_buffer") is not None:
                uses.append((self.buffers[d["vertex_buffer"]], _Use(
                    0, vk.VK_PIPELINE_STAGE_VERTEX_INPUT_BIT,
                    vk.VK_ACCESS_VERTEX_ATTRIBUTE_READ_BIT, False)))
            if d.get("index_buffer") is not None:
                uses.append((self.buffers[d["index_buffer"]], _Use(
                    0, vk.VK_PIPELINE_STAGE_VERTEX_INPUT_BIT, vk.VK_ACCESS_INDEX_READ_BIT,
                    False)))
        self.barriers(cmd, self.merge_uses(uses, where))
        self.timestamp_start(cmd, pi)

        # Render pass + framebuffer for this combination of attachments and load ops.
        attached = colors + ([depth] if depth else []) + [(t, None) for t in inputs]
        render_pass = self.render_pass(
            tuple((t.fmt.vk, c is not None) for t, c in colors),
            (depth[0].fmt.vk, depth[1] is not None) if depth else None,
            tuple(t.fmt.vk for t in inputs))
        width, height = attached[0][0].width, attached[0][0].height
        fb_key = (render_pass, tuple(t.name for t, _ in attached))
        if fb_key not in self.framebuffers:
            fb_info = vk.VkFramebufferCreateInfo(renderPass=render_pass,
                                                 pAttachments=[t.view for t, _ in attached],
                                                 width=width, height=height, layers=1)
            self.framebuffers[fb_key] = self.own(self._destroyer(vk.vkDestroyFramebuffer),
                                                 vk.vkCreateFramebuffer(self.device, fb_info,
                                                                        None))
        clear_values = []
        for tex, clear in colors:
            clear = clear if clear is not None else [0, 0, 0, 0]
            value = (vk.VkClearColorValue(uint32=[int(v) for v in clear])
                     if tex.fmt.kind == "uint" else
                     vk.VkClearColorValue(float32=[float(v) for v in clear]))
            clear_values.append(vk.VkClearValue(color=value))
        if depth:
            clear_values.append(vk.VkClearValue(depthStencil=vk.VkClearDepthStencilValue(
                depth=float(depth[1]) if depth[1] is not None else 1.0, stencil=0)))
        area = vk.VkRect2D(offset=vk.VkOffset2D(x=0, y=0),
                           extent=vk.VkExtent2D(width=width, height=height))
        vk.vkCmdBeginRenderPass(cmd, vk.VkRenderPassBeginInfo(
            renderPass=render_pass, framebuffer=self.framebuffers[fb_key], renderArea=area,
            pClearValues=clear_values), vk.VK_SUBPASS_CONTENTS_INLINE)
        vk.vkCmdSetViewport(cmd, 0, 1, [vk.VkViewport(x=0.0, y=0.0, width=float(width),
                                                      height=float(height), minDepth=0.0,
                                                      maxDepth=1.0)])
        vk.vkCmdSetScissor(cmd, 0, 1, [area])
        for di, (d, pipe) in enumerate(draws):
            vk.vkCmdBindPipeline(cmd, vk.VK_PIPELINE_BIND_POINT_GRAPHICS, pipe.pipeline)
            self.bind_descriptors(cmd, d, pipe, f"{where} draw {di}")
            if d.get("push_constants") is not None:
                data = self.s.blob(d["push_constants"], f"{where} draw {di} push_constants")
                vk.vkCmdPushConstants(cmd, pipe.layout, pipe.push_stages, 0, len(data),
                                      vk.ffi.from_buffer(data))
            if d.get("vertex_buffer") is not None:
                vk.vkCmdBindVertexBuffers(cmd, 0, 1, [self.buffers[d["vertex_buffer"]].buffer],
                                          [0])
            if d.get("index_buffer") is not None:
                vk.vkCmdBindIndexBuffer(cmd, self.buffers[d["index_buffer"]].buffer, 0,
                                        vk.VK_INDEX_TYPE_UINT32)
                vk.vkCmdDrawIndexed(cmd, d["count"], 1, 0, 0, 0)
            else:
                vk.vkCmdDraw(cmd, d["count"], d.get("instance_count", 1), d.get("first_vertex", 0),
                             d.get("first_instance", 0))
        vk.vkCmdEndRenderPass(cmd)

    def record_compute_pass(self, cmd, p: dict, pi: int, where: str):
        self.timestamp_start(cmd, pi)
        for di, d in enumerate(p.get("dispatches", [])):
            pipe = self.pipelines[d["pipeline"]]
            dwhere = f"{where} dispatch {di}"
            self.barriers(cmd, self.merge_uses(self.binding_uses(d, pipe), dwhere))
            vk.vkCmdBindPipeline(cmd, vk.VK_PIPELINE_BIND_POINT_COMPUTE, pipe.pipeline)
            self.bind_descriptors(cmd, d, pipe, dwhere)
            vk.vkCmdDispatch(cmd, *d["groups"])

    def bind_descriptors(self, cmd, item: dict, pipe: _Pipeline, where: str):
        """Allocate this draw's descriptor sets (every set of the layout, gaps included),
        write its bindings and bind them."""
        if not pipe.set_layouts:
            return
        with self.step(f"{where}: allocating descriptor sets"):
            sets = vk.vkAllocateDescriptorSets(self.device, vk.VkDescriptorSetAllocateInfo(
                descriptorPool=self.descriptor_pool, pSetLayouts=pipe.set_layouts))
        infos, writes = [], []           # infos keeps the pointed-to structs alive
        for b in item.get("bindings", []):
            kind, res = b["kind"], b["resource"]
            write = dict(dstSet=sets[b["set"]], dstBinding=b["binding"], descriptorCount=1,
                         dstArrayElement=b.get("array_element", 0),
                         descriptorType=getattr(vk, BINDING_KINDS[kind][0]))
            if kind in ("uniform_buffer", "storage_buffer"):
                info = vk.VkDescriptorBufferInfo(buffer=self.buffers[res].buffer, offset=0,
                                                 range=WHOLE_SIZE)
                write["pBufferInfo"] = [info]
            elif kind == "sampler":
                info = vk.VkDescriptorImageInfo(sampler=self.samplers[res])
                write["pImageInfo"] = [info]
            elif kind == "combined_image_sampler":
                info = vk.VkDescriptorImageInfo(sampler=self.samplers[b["sampler"]],
                                                imageView=self.textures[res].view,
                                                imageLayout=vk.VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL)
                write["pImageInfo"] = [info]
            else:
                layout = (vk.VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL
                          if kind in ("texture", "input_attachment") else vk.VK_IMAGE_LAYOUT_GENERAL)
                info = vk.VkDescriptorImageInfo(imageView=self.textures[res].view,
                                                imageLayout=layout)
                write["pImageInfo"] = [info]
            infos.append(info)
            writes.append(vk.VkWriteDescriptorSet(**write))
        if writes:
            vk.vkUpdateDescriptorSets(self.device, len(writes), writes, 0, None)
        vk.vkCmdBindDescriptorSets(cmd, pipe.bind_point, pipe.layout, 0, len(pipe.set_layouts),
                                   sets, 0, None)

    def pass_gpu_ms(self, pi: int, where: str):
        if self.query_pool is None:
            return None
        data = vk.ffi.new("uint64_t[2]")
        with self.step(f"{where}: reading timestamps"):
            vk.vkGetQueryPoolResults(self.device, self.query_pool, 2 * pi, 2, 16, data, 8,
                                     vk.VK_QUERY_RESULT_64_BIT | vk.VK_QUERY_RESULT_WAIT_BIT)
        mask = (1 << self.timestamp_bits) - 1 if self.timestamp_bits < 64 else (1 << 64) - 1
        ticks = ((data[1] & mask) - (data[0] & mask)) & mask
        return ticks * self.timestamp_period / 1e6

    # =========================================================================================
    # 5. Readback
    # =========================================================================================
    def read_textures(self, fi: int, names: list) -> dict:
        """Copy every texture in `names` to its host-visible buffer in one submission; returns
        name -> array (row 0 = the top row): rgba8unorm H x W x 4 uint8, rg32uint
        H x W x 2 uint32, r32uint H x W uint32, depth32float H x W float32."""
        names = list(dict.fromkeys(names))
        texs = [self.textures[n] for n in names]

        def record(cmd):
            self.barriers(cmd, [(tex, _Use(vk.VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL,
                                           vk.VK_PIPELINE_STAGE_TRANSFER_BIT,
                                           vk.VK_ACCESS_TRANSFER_READ_BIT, False))
                                for tex in texs])
            host = []
            for tex in texs:
                buffer = self.readback[tex.name][0]
                region = vk.VkBufferImageCopy(
                    bufferOffset=0, bufferRowLength=0, bufferImageHeight=0,
                    imageSubresource=vk.VkImageSubresourceLayers(
                        aspectMask=tex.aspect, mipLevel=0, baseArrayLayer=0, layerCount=1),
                    imageOffset=vk.VkOffset3D(x=0, y=0, z=0),
                    imageExtent=vk.VkExtent3D(width=tex.width, height=tex.height, depth=1))
                vk.vkCmdCopyImageToBuffer(cmd, tex.image,
                                          vk.VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL,
                                          buffer, 1, [region])
                # Make the copy visible to the host (a fence alone does not).
                host.append(vk.VkBufferMemoryBarrier(
                    srcAccessMask=vk.VK_ACCESS_TRANSFER_WRITE_BIT,
                    dstAccessMask=vk.VK_ACCESS_HOST_READ_BIT,
                    srcQueueFamilyIndex=vk.VK_QUEUE_FAMILY_IGNORED,
                    dstQueueFamilyIndex=vk.VK_QUEUE_FAMILY_IGNORED,
                    buffer=buffer, offset=0, size=WHOLE_SIZE))
            vk.vkCmdPipelineBarrier(cmd, vk.VK_PIPELINE_STAGE_TRANSFER_BIT,
                                    vk.VK_PIPELINE_STAGE_HOST_BIT, 0, 0, None, len(host), host,
                                    0, None)

        self.submit_and_wait(record, f"frame {fi}: reading back {', '.join(map(repr, names))}")
        out = {}
        for tex in texs:
            mapped = self.readback[tex.name][2]
            dtype, channels = READBACK_LAYOUT[tex.desc["format"]]
            shape = (tex.height, tex.width) + ((channels,) if channels > 1 else ())
            # Row 0 of the buffer is row 0 (the top) of the Vulkan framebuffer.
            out[tex.name] = np.frombuffer(mapped, dtype=dtype).reshape(shape).copy()
        return out

    # =========================================================================================
    # 6. Teardown
    # =========================================================================================
    def destroy(self):
        """Everything, in reverse order of creation; the instance (and with it the messenger
        that calls back into this object) goes last and goes even if something before fails."""
        try:
            if self.device is not None:
                vk.vkDeviceWaitIdle(self.device)
                for _buffer, memory, _mapped in self.readback.values():
                    vk.vkUnmapMemory(self.device, memory)
                for buf in self.buffers.values():
                    if buf.mapped is not None:
                        vk.vkUnmapMemory(self.device, buf.memory)
                while self._owned:
                    destroy, handle = self._owned.pop()
                    destroy(handle)
                vk.vkDestroyDevice(self.device, None)
                self.device = None
        finally:
            try:
                if self.messenger is not None:
                    self._destroy_messenger(self.instance, self.messenger, None)
                    self.messenger = None
            finally:
                if self.instance is not None:
                    vk.vkDestroyInstance(self.instance, None)
                    self.instance = None


def execute(script_dir: Path, *, device: str | None = None, validation: bool = False) -> Result:
    if vk is None:
        raise ExecutorError(f"the vulkan Python package cannot be loaded ({_IMPORT_ERROR})")
    script = _Script(Path(script_dir))
    run = _VulkanRun(script, validation)
    try:
        with _driver_env(device):
            run.create_instance()
            run.pick_physical_device(device)
            run.create_device()
        run.create_resources()
        run.create_pipelines()
        run.create_frame_objects()
        images, readbacks, frames = run.run_frames()
    except BaseException:
        with contextlib.suppress(Exception):    # keep the original error, not a teardown one
            run.destroy()
        raise
    with run.step("teardown"):
        run.destroy()
    return Result(images=images,
                  timings={"pipeline_create_ms": run.pipeline_create_ms, "frames": frames},
                  device=run.device_name, validation_messages=list(run.messages),
                  readbacks=readbacks)
