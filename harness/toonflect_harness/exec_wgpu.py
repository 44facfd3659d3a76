"""Run a FrameScript (docs/framescript.md) through WebGPU: wgpu-py (wgpu-native) on lavapipe.

    available() -> (ok, reason)
    execute(script_dir, *, device=None, validation=False) -> Result

Runs the WGSL target: each shader module's "wgsl" entry (path, entry). The adapter is the
Vulkan-backend adapter whose name contains `device` (default "llvmpipe", i.e. lavapipe); wgpu
also offers llvmpipe through its OpenGL backend, which is never picked.

Mapping of the FrameScript onto WebGPU:
* bind group layouts come from the draws' bindings: group = set, binding = binding, visibility
  vertex | fragment. Groups missing below the highest used one get empty layouts and empty bind
  groups. Texture sample types follow the bound texture's format (rgba8unorm "float",
  r32uint / rg32uint "uint", depth32float "unfilterable-float"); samplers are "filtering" when
  linear, "non-filtering" when nearest. A pipeline used by draws with different layouts gets one
  WebGPU pipeline per layout;
* textures: rgba8unorm, r32uint, rg32uint, depth32float; initial data through
  queue.write_texture as it is (row 0 = v 0, as on Vulkan). WebGPU cannot copy into a
  depth32float texture, so initial depth data goes through an r32float texture and a small
  full-screen pass that writes frag_depth;
* blend op "max" is sent with factors one/one (WebGPU requires it; the factors do not matter);
* readback with copy_texture_to_buffer (bytes_per_row padded to 256, padding stripped).

Orientation: naga's WGSL is in WebGPU's y-up clip space and WebGPU's framebuffer row 0 is the
top, so the image is the Vulkan image row for row and front_face means the same as on Vulkan.

Timings: gpu_ms from "timestamp-query" (timestamp_writes at the beginning and end of each
pass, resolved after each frame, in ns times the queue's timestamp period), else None; cpu_ms
is the wall time of encoding, submitting and waiting for one pass; frame_ms the wall time of
the frame from the uniform rewrites to the end of the readback (as exec_vulkan counts it);
pipeline_create_ms the time of all shader module and render pipeline creation. Textures
without data start as zeros (WebGPU zero-initialises).

validation=True collects everything wgpu reports through its logger (WebGPU validation errors
not raised by a call, wgpu-core and Vulkan warnings) into validation_messages. WebGPU
validation is always on: an invalid call raises, and becomes an ExecutorError naming it.
"""
from __future__ import annotations

import logging
import struct
import time
from pathlib import Path

import numpy as np

from . import framescript
from .result import ExecutorError, Result

TEX_FORMATS = {   # FrameScript format -> (bytes per texel, sample type)
    "rgba8unorm": (4, "float"),
    "r32uint": (4, "uint"),
    "rg32uint": (8, "uint"),
    "depth32float": (4, "unfilterable-float"),
}
_ADDRESS = {"clamp": "clamp-to-edge", "repeat": "repeat", "mirror": "mirror-repeat"}

_DEPTH_UPLOAD_WGSL = """
@group(0) @binding(0) var src: texture_2d<f32>;
@vertex fn vs(@builtin(vertex_index) i: u32) -> @builtin(position) vec4<f32> {
    let p = vec2<f32>(f32((i << 1u) & 2u), f32(i & 2u));
    return vec4<f32>(p * 2.0 - 1.0, 0.0, 1.0);
}
@fragment fn fs(@builtin(position) p: vec4<f32>) -> @builtin(frag_depth) f32 {
    return textureLoad(src, vec2<i32>(p.xy), 0).r;
}
"""


def _wgpu():
    # wgpu-native probes its OpenGL backend too (never used here), and EGL then prints
    # "XDG_RUNTIME_DIR is invalid" once per probe when the variable is unset (CI, cron):
    # give it a private one.
    import os
    import tempfile
    if not os.environ.get("XDG_RUNTIME_DIR"):
        os.environ["XDG_RUNTIME_DIR"] = tempfile.mkdtemp(prefix="toonflect-xdg-")
    try:
        import wgpu
    except Exception as e:  # pragma: no cover - depends on the machine
        raise ExecutorError(f"wgpu: cannot import wgpu-py: {e}") from e
    return wgpu


def _pick_adapter(device: str | None):
    wgpu = _wgpu()
    want = (device or "llvmpipe").lower()
    try:
        adapters = wgpu.gpu.enumerate_adapters_sync()
    except Exception as e:
        raise ExecutorError(f"wgpu: enumerating adapters failed: {e}") from e
    seen = []
    for a in adapters:
        info = a.info
        seen.append(f"{info.get('device')} ({info.get('backend_type')})")
        if info.get("backend_type") != "Vulkan":
            continue
        if want in str(info.get("device", "")).lower() or want in a.summary.lower():
            return a
    raise ExecutorError(f"wgpu: no Vulkan adapter matching {want!r}; adapters: {seen}")


def available() -> tuple[bool, str]:
    try:
        a = _pick_adapter(None)
    except ExecutorError as e:
        return False, str(e)
    except Exception as e:  # pragma: no cover
        return False, f"wgpu: {type(e).__name__}: {e}"
    return True, a.summary


class _LogCollector(logging.Handler):
    def __init__(self):
        super().__init__(logging.WARNING)
        self.messages: list[str] = []

    def emit(self, record):
        self.messages.append(f"wgpu {record.levelname.lower()}: {record.getMessage()}")


class _WgpuRun:
    def __init__(self, script_dir: Path, device: str | None, validation: bool):
        self.wgpu = _wgpu()
        self.dir = Path(script_dir)
        self.fs = framescript.load(self.dir, "wgpu")
        self.validation = validation
        self.adapter = _pick_adapter(device)
        features = []
        self.timestamps = "timestamp-query" in self.adapter.features
        if self.timestamps:
            features.append("timestamp-query")
        limits = {}
        push = max((int((p.get("push_constants") or {}).get("size", 0)) for p in self.fs["pipelines"].values()), default=0)
        if push:               # var<immediate>: wgpu's native immediates (not core WebGPU)
            if "immediates" not in self.adapter.features:
                raise ExecutorError("wgpu: the script uses push constants; the adapter has no 'immediates' feature")
            features.append("immediates")
            limits["max-immediate-size"] = push
        self.device = self.adapter.request_device_sync(required_features=features, required_limits=limits,
                                                       label="toonflect exec_wgpu")
        self.queue = self.device.queue
        self.period = 1.0
        try:  # wgpu-native reports raw ticks; the queue's period turns them into ns
            from wgpu.backends.wgpu_native._ffi import lib as _lib
            self.period = float(_lib.wgpuQueueGetTimestampPeriod(self.queue._internal)) or 1.0
        except Exception:
            pass

    # --- helpers
    def blob(self, rel) -> bytes:
        return framescript.blob(self.dir, rel, "wgpu")

    def call(self, what, fn, *a, **kw):
        """Run one wgpu call; a raised wgpu error becomes an ExecutorError naming the call."""
        try:
            return fn(*a, **kw)
        except ExecutorError:
            raise
        except Exception as e:
            raise ExecutorError(f"wgpu: {what} failed: {type(e).__name__}: {e}") from e

    # --- resources
    def create_textures(self):
        wgpu = self.wgpu
        U = wgpu.TextureUsage
        self.textures = {}
        for name, t in self.fs.get("textures", {}).items():
            fmt = t["format"]
            if fmt not in TEX_FORMATS:
                raise ExecutorError(f"wgpu: texture {name!r}: unsupported format {fmt!r} "
                                    f"(supported: {sorted(TEX_FORMATS)})")
            bpp = TEX_FORMATS[fmt][0]
            w, h = int(t["width"]), int(t["height"])
            faces = 6 if t.get("cube") else 1         # a cube: 6 array layers, a cube view
            usage = U.TEXTURE_BINDING | U.RENDER_ATTACHMENT | U.COPY_SRC
            if fmt != "depth32float":
                usage |= U.COPY_DST
            tex = self.call(f"creating texture {name!r}", self.device.create_texture, label=name,
                            size=(w, h, faces), format=fmt, usage=usage, dimension="2d",
                            mip_level_count=1, sample_count=1)
            view = tex.create_view(dimension="cube") if faces == 6 else tex.create_view()
            self.textures[name] = (tex, view, t)
            if t.get("data"):
                data = self.blob(t["data"])
                if len(data) != faces * w * h * bpp:
                    raise ExecutorError(f"wgpu: texture {name!r}: data is {len(data)} bytes, "
                                        f"{fmt} {w}x{h}{' x 6 faces' if faces == 6 else ''} needs {faces * w * h * bpp}")
                if fmt == "depth32float":
                    self.upload_depth(name, tex, w, h, data)
                else:
                    # FrameScript rows are top to bottom with row 0 = v 0, as WebGPU's: as is.
                    self.call(f"uploading texture {name!r}", self.queue.write_texture,
                              {"texture": tex, "mip_level": 0, "origin": (0, 0, 0)}, data,
                              {"offset": 0, "bytes_per_row": w * bpp, "rows_per_image": h}, (w, h, faces))

    def upload_depth(self, name, tex, w, h, data):
        """WebGPU cannot copy into depth32float: draw the values with frag_depth instead."""
        wgpu, dev = self.wgpu, self.device
        src = dev.create_texture(size=(w, h, 1), format="r32float",
                                 usage=wgpu.TextureUsage.TEXTURE_BINDING | wgpu.TextureUsage.COPY_DST)
        self.queue.write_texture({"texture": src, "mip_level": 0, "origin": (0, 0, 0)}, data,
                                 {"offset": 0, "bytes_per_row": w * 4, "rows_per_image": h}, (w, h, 1))
        mod = dev.create_shader_module(code=_DEPTH_UPLOAD_WGSL)
        bgl = dev.create_bind_group_layout(entries=[{
            "binding": 0, "visibility": wgpu.ShaderStage.FRAGMENT,
            "texture": {"sample_type": "unfilterable-float", "view_dimension": "2d"}}])
        pipe = dev.create_render_pipeline(
            layout=dev.create_pipeline_layout(bind_group_layouts=[bgl]),
            vertex={"module": mod, "entry_point": "vs", "buffers": []},
            primitive={"topology": "triangle-list"},
            depth_stencil={"format": "depth32float", "depth_write_enabled": True,
                           "depth_compare": "always"},
            fragment={"module": mod, "entry_point": "fs", "targets": []})
        bg = dev.create_bind_group(layout=bgl, entries=[{"binding": 0, "resource": src.create_view()}])
        enc = dev.create_command_encoder()
        rp = enc.begin_render_pass(color_attachments=[], depth_stencil_attachment={
            "view": tex.create_view(), "depth_clear_value": 0.0, "depth_load_op": "clear",
            "depth_store_op": "store"})
        rp.set_pipeline(pipe)
        rp.set_bind_group(0, bg)
        rp.draw(3)
        rp.end()
        self.call(f"uploading depth texture {name!r}", self.queue.submit, [enc.finish()])

    def create_samplers(self):
        self.samplers = {}
        for name, s in self.fs.get("samplers", {}).items():
            f = s.get("filter", "nearest")
            a = s.get("address", "clamp")
            if f not in ("nearest", "linear") or a not in _ADDRESS:
                raise ExecutorError(f"wgpu: sampler {name!r}: unsupported filter {f!r} or address {a!r}")
            smp = self.call(f"creating sampler {name!r}", self.device.create_sampler, label=name,
                            mag_filter=f, min_filter=f, mipmap_filter="nearest",
                            address_mode_u=_ADDRESS[a], address_mode_v=_ADDRESS[a],
                            address_mode_w=_ADDRESS[a])
            self.samplers[name] = (smp, f)

    def create_buffers(self):
        BU = self.wgpu.BufferUsage
        usages = {"vertex": BU.VERTEX, "index": BU.INDEX, "uniform": BU.UNIFORM}
        self.buffers = {}
        for name, b in self.fs.get("buffers", {}).items():
            if b.get("usage") not in usages:
                raise ExecutorError(f"wgpu: buffer {name!r}: unsupported usage {b.get('usage')!r}")
            data = self.blob(b["data"]) if b.get("data") else b""
            size = max(int(b.get("size", len(data))), len(data), 16)
            size = (size + 3) // 4 * 4
            init = bytearray(size)
            init[:len(data)] = data
            buf = self.call(f"creating buffer {name!r}", self.device.create_buffer_with_data,
                            label=name, data=bytes(init), usage=usages[b["usage"]] | BU.COPY_DST)
            self.buffers[name] = (buf, size)

    def write_buffer(self, name, rel):
        if name not in self.buffers:
            raise ExecutorError(f"wgpu: frame rewrites unknown buffer {name!r}")
        buf, size = self.buffers[name]
        data = self.blob(rel)
        if len(data) > size:
            raise ExecutorError(f"wgpu: buffer {name!r}: rewrite of {len(data)} bytes exceeds size {size}")
        data += b"\0" * (-len(data) % 4)
        self.call(f"rewriting buffer {name!r}", self.queue.write_buffer, buf, 0, data)

    # --- layouts and pipelines
    def layout_signature(self, draw, where):
        """((set, binding, kind, detail), ...) for a draw: what its bind group layouts need."""
        sig = []
        for b in draw.get("bindings", []):
            kind, res = b["kind"], b["resource"]
            if kind == "uniform_buffer":
                if res not in self.buffers:
                    raise ExecutorError(f"wgpu: {where}: unknown uniform buffer {res!r}")
                detail = None
            elif kind == "texture":
                if res not in self.textures:
                    raise ExecutorError(f"wgpu: {where}: unknown texture {res!r}")
                tdesc = self.textures[res][2]
                detail = (TEX_FORMATS[tdesc["format"]][1], "cube" if tdesc.get("cube") else "2d")
            elif kind == "sampler":
                if res not in self.samplers:
                    raise ExecutorError(f"wgpu: {where}: unknown sampler {res!r}")
                detail = "filtering" if self.samplers[res][1] == "linear" else "non-filtering"
            else:
                raise ExecutorError(f"wgpu: {where}: unsupported binding kind {kind!r}")
            sig.append((int(b["set"]), int(b["binding"]), kind, detail))
        sig.sort()
        for a, b in zip(sig, sig[1:]):
            if a[:2] == b[:2]:
                raise ExecutorError(f"wgpu: {where}: two bindings at set {a[0]} binding {a[1]}")
        return tuple(sig)

    def bind_group_layouts(self, sig):
        if sig in self.bgl_cache:
            return self.bgl_cache[sig]
        S = self.wgpu.ShaderStage
        n_groups = max((s for s, *_ in sig), default=-1) + 1
        layouts = []
        for g in range(n_groups):
            entries = []
            for s, b, kind, detail in sig:
                if s != g:
                    continue
                e = {"binding": b, "visibility": S.VERTEX | S.FRAGMENT}
                if kind == "uniform_buffer":
                    e["buffer"] = {"type": "uniform", "has_dynamic_offset": False, "min_binding_size": 0}
                elif kind == "texture":
                    e["texture"] = {"sample_type": detail[0], "view_dimension": detail[1], "multisampled": False}
                else:
                    e["sampler"] = {"type": detail}
                entries.append(e)
            layouts.append(self.call(f"creating bind group layout {g}",
                                     self.device.create_bind_group_layout, entries=entries))
        self.bgl_cache[sig] = layouts
        return layouts

    def shader(self, key):
        if key in self.modules:
            return self.modules[key]
        _, entry, path, code = framescript.module_text(self.fs, self.dir, key, "wgsl", "wgpu")
        mod = self.call(f"creating shader module {key!r} ({path})", self.device.create_shader_module,
                        label=key, code=code)
        self.modules[key] = (mod, entry.get("entry", "main"), path)
        return self.modules[key]

    def pipeline(self, pname, sig):
        key = (pname, sig)
        if key in self.pipelines:
            return self.pipelines[key]
        p = self.fs["pipelines"][pname]
        vs, vs_entry, _ = self.shader(p["vertex"])
        fsm, fs_entry, _ = self.shader(p["fragment"])
        layouts = self.bind_group_layouts(sig)
        playout = self.call(f"creating pipeline layout of {pname!r}", self.device.create_pipeline_layout,
                            bind_group_layouts=layouts,
                            immediate_size=int((p.get("push_constants") or {}).get("size", 0)))
        buffers = []
        vl = p.get("vertex_layout")
        if vl:
            buffers.append({"array_stride": int(vl["stride"]), "step_mode": "vertex",
                            "attributes": [{"format": a["format"], "offset": int(a["offset"]),
                                            "shader_location": int(a["location"])}
                                           for a in vl["attributes"]]})
        targets = []
        CW = self.wgpu.ColorWrite
        for c in p.get("color", []):
            t = {"format": c["format"]}
            m = c.get("write_mask", "rgba")
            t["write_mask"] = ((CW.RED if "r" in m else 0) | (CW.GREEN if "g" in m else 0)
                               | (CW.BLUE if "b" in m else 0) | (CW.ALPHA if "a" in m else 0))
            blend = c.get("blend")
            if blend:
                def comp(x):
                    if x["op"] in ("max", "min"):
                        return {"operation": x["op"], "src_factor": "one", "dst_factor": "one"}
                    return {"operation": x["op"], "src_factor": x.get("src", "one"),
                            "dst_factor": x.get("dst", "zero")}
                t["blend"] = {"color": comp(blend["color"]), "alpha": comp(blend["alpha"])}
            targets.append(t)
        depth = p.get("depth")
        ds = None
        if depth:
            ds = {"format": depth.get("format", "depth32float"),
                  "depth_write_enabled": bool(depth.get("write", True)),
                  "depth_compare": depth.get("test", "less")}
        cull = p.get("cull", "none")
        pipe = self.call(
            f"creating render pipeline {pname!r}", self.device.create_render_pipeline,
            label=pname, layout=playout,
            vertex={"module": vs, "entry_point": vs_entry, "buffers": buffers},
            primitive={"topology": p.get("topology", "triangle-list"),
                       "front_face": p.get("front_face", "ccw"), "cull_mode": cull},
            depth_stencil=ds,
            multisample={"count": 1, "mask": 0xFFFFFFFF, "alpha_to_coverage_enabled": False},
            fragment={"module": fsm, "entry_point": fs_entry, "targets": targets})
        self.pipelines[key] = (pipe, layouts)
        return self.pipelines[key]

    def create_pipelines(self):
        self.modules, self.pipelines, self.bgl_cache = {}, {}, {}
        self.draw_sig = {}
        t0 = time.perf_counter()
        for fi, frame in enumerate(self.fs.get("frames", [])):
            for pi, pdesc in enumerate(frame.get("passes", [])):
                for di, draw in enumerate(pdesc.get("draws", [])):
                    where = f"frame {fi} pass {pdesc.get('name')!r} draw {di}"
                    pname = draw["pipeline"]
                    if pname not in self.fs.get("pipelines", {}):
                        raise ExecutorError(f"wgpu: {where}: unknown pipeline {pname!r}")
                    sig = self.layout_signature(draw, where)
                    self.draw_sig[(fi, pi, di)] = sig
                    self.pipeline(pname, sig)
        self.pipeline_create_ms = (time.perf_counter() - t0) * 1000.0

    def bind_groups(self, draw, layouts):
        by_group: dict = {}
        for b in draw.get("bindings", []):
            kind, res = b["kind"], b["resource"]
            if kind == "uniform_buffer":
                buf, size = self.buffers[res]
                r = {"buffer": buf, "offset": 0, "size": size}
            elif kind == "texture":
                r = self.textures[res][1]
            else:
                r = self.samplers[res][0]
            by_group.setdefault(int(b["set"]), []).append({"binding": int(b["binding"]), "resource": r})
        groups = []
        for g, layout in enumerate(layouts):
            groups.append(self.call(f"creating bind group {g}", self.device.create_bind_group,
                                    layout=layout, entries=by_group.get(g, [])))
        return groups

    def wait_idle(self):
        """Block until the queue has finished everything submitted.
        wgpu-py 0.32's queue.on_submitted_work_done_sync fails against its own wgpu-native
        (callback type mismatch), so poll the device with wait=true (wgpuDevicePoll)."""
        poll = getattr(self.device, "_poll_wait", None)
        if poll is not None:
            poll()
        else:  # pragma: no cover - other wgpu-py versions
            self.queue.on_submitted_work_done_sync()

    # --- frames
    def run_pass(self, fi, pi, pdesc, qset):
        name = pdesc.get("name", "")
        t0 = time.perf_counter()
        enc = self.device.create_command_encoder()
        colors = []
        for c in pdesc.get("color", []):
            if c["texture"] not in self.textures:
                raise ExecutorError(f"wgpu: pass {name!r}: unknown colour texture {c['texture']!r}")
            tex, view, t = self.textures[c["texture"]]
            a = {"view": view, "resolve_target": None, "store_op": "store"}
            if c.get("clear") is None:
                a["load_op"] = "load"
            else:
                vals = list(c["clear"]) + [0] * (4 - len(c["clear"]))
                if t["format"].endswith("uint"):
                    vals = [int(v) for v in vals]
                a["load_op"], a["clear_value"] = "clear", tuple(vals)
            colors.append(a)
        depth = None
        d = pdesc.get("depth")
        if d:
            if d["texture"] not in self.textures:
                raise ExecutorError(f"wgpu: pass {name!r}: unknown depth texture {d['texture']!r}")
            depth = {"view": self.textures[d["texture"]][1], "depth_store_op": "store"}
            if d.get("clear") is None:
                depth["depth_load_op"] = "load"
            else:
                depth["depth_load_op"], depth["depth_clear_value"] = "clear", float(d["clear"])
        kw = {}
        if qset is not None:
            kw["timestamp_writes"] = {"query_set": qset, "beginning_of_pass_write_index": 2 * pi,
                                      "end_of_pass_write_index": 2 * pi + 1}
        rp = self.call(f"beginning pass {name!r}", enc.begin_render_pass, color_attachments=colors,
                       depth_stencil_attachment=depth, label=name, **kw)
        for di, draw in enumerate(pdesc.get("draws", [])):
            where = f"pass {name!r} draw {di}"
            pipe, layouts = self.pipelines[(draw["pipeline"], self.draw_sig[(fi, pi, di)])]
            rp.set_pipeline(pipe)
            for g, bg in enumerate(self.bind_groups(draw, layouts)):
                rp.set_bind_group(g, bg)
            if draw.get("push_constants"):
                data = framescript.blob(self.dir, draw["push_constants"], "wgpu")
                rp.set_immediates(0, data, 0, len(data))
            vb, ib = draw.get("vertex_buffer"), draw.get("index_buffer")
            for bname in (vb, ib):
                if bname is not None and bname not in self.buffers:
                    raise ExecutorError(f"wgpu: {where}: unknown buffer {bname!r}")
            if vb is not None:
                rp.set_vertex_buffer(0, self.buffers[vb][0])
            count = int(draw["count"])
            if ib is not None:
                rp.set_index_buffer(self.buffers[ib][0], "uint32")
                rp.draw_indexed(count)
            else:
                rp.draw(count, int(draw.get("instance_count", 1)), int(draw.get("first_vertex", 0)),
                        int(draw.get("first_instance", 0)))
        self.call(f"ending pass {name!r}", rp.end)
        self.call(f"submitting pass {name!r}", self.queue.submit, [enc.finish()])
        self.call(f"waiting for pass {name!r}", self.wait_idle)
        return {"name": name, "gpu_ms": None, "cpu_ms": (time.perf_counter() - t0) * 1000.0}

    def read_output(self, tname) -> np.ndarray:
        if tname not in self.textures:
            raise ExecutorError(f"wgpu: frame output: unknown texture {tname!r}")
        tex, _, t = self.textures[tname]
        if t["format"] != "rgba8unorm":
            raise ExecutorError(f"wgpu: frame output {tname!r} is {t['format']}, not rgba8unorm")
        w, h = int(t["width"]), int(t["height"])
        bpr = (w * 4 + 255) // 256 * 256
        BU = self.wgpu.BufferUsage
        buf = self.device.create_buffer(size=bpr * h, usage=BU.COPY_DST | BU.MAP_READ)
        enc = self.device.create_command_encoder()
        enc.copy_texture_to_buffer({"texture": tex, "mip_level": 0, "origin": (0, 0, 0)},
                                   {"buffer": buf, "offset": 0, "bytes_per_row": bpr, "rows_per_image": h},
                                   (w, h, 1))
        self.call(f"reading back {tname!r}", self.queue.submit, [enc.finish()])
        self.call(f"mapping readback of {tname!r}", buf.map_sync, "READ")
        raw = bytes(buf.read_mapped())
        buf.unmap()
        buf.destroy()
        rows = np.frombuffer(raw, np.uint8).reshape(h, bpr)[:, :w * 4]
        return rows.reshape(h, w, 4).copy()

    def run(self) -> Result:
        self.create_textures()
        self.create_samplers()
        self.create_buffers()
        self.create_pipelines()
        images, frames = [], []
        BU = self.wgpu.BufferUsage
        for fi, frame in enumerate(self.fs.get("frames", [])):
            passes_desc = frame.get("passes", [])
            qset = resolve = None
            if self.timestamps and passes_desc:
                n = 2 * len(passes_desc)
                qset = self.device.create_query_set(type="timestamp", count=n)
                resolve = self.device.create_buffer(size=max(8 * n, 256),
                                                    usage=BU.QUERY_RESOLVE | BU.COPY_SRC)
            t0 = time.perf_counter()
            for bname, rel in (frame.get("buffers") or {}).items():
                self.write_buffer(bname, rel)
            passes = [self.run_pass(fi, pi, p, qset) for pi, p in enumerate(passes_desc)]
            if not frame.get("output"):
                raise ExecutorError(f"wgpu: frame {fi} has no output texture")
            images.append(self.read_output(frame["output"]))
            frame_ms = (time.perf_counter() - t0) * 1000.0
            if qset is not None:
                enc = self.device.create_command_encoder()
                enc.resolve_query_set(qset, 0, 2 * len(passes_desc), resolve, 0)
                self.call("resolving timestamps", self.queue.submit, [enc.finish()])
                ticks = struct.unpack(f"<{2 * len(passes_desc)}Q",
                                      bytes(self.queue.read_buffer(resolve, 0, 16 * len(passes_desc))))
                for i, p in enumerate(passes):
                    begin, end = ticks[2 * i], ticks[2 * i + 1]
                    p["gpu_ms"] = (end - begin) * self.period / 1e6 if end >= begin else None
                qset.destroy()
                resolve.destroy()
            frames.append({"frame_ms": frame_ms, "passes": passes})
        return Result(images=images,
                      timings={"pipeline_create_ms": self.pipeline_create_ms, "frames": frames},
                      device=f"{self.adapter.summary} / wgpu-py {self.wgpu.__version__}")

    def close(self):
        try:
            for tex, _, _ in getattr(self, "textures", {}).values():
                tex.destroy()
            for buf, _ in getattr(self, "buffers", {}).values():
                buf.destroy()
            self.device.destroy()
        except Exception:
            pass


def execute(script_dir: Path, *, device: str | None = None, validation: bool = False, **kw) -> Result:
    """Run the FrameScript in script_dir through wgpu-py on the lavapipe Vulkan adapter."""
    _wgpu()  # first: wgpu-py insists on creating its "wgpu" logger itself
    wgpu_logger = logging.getLogger("wgpu")
    collector = _LogCollector() if validation else None
    if collector:
        wgpu_logger.addHandler(collector)
    run = None
    try:
        run = _WgpuRun(Path(script_dir), device, validation)
        result = run.run()
        if collector:
            result.validation_messages = list(collector.messages)
        return result
    except ExecutorError:
        raise
    except Exception as e:
        raise ExecutorError(f"wgpu: {type(e).__name__}: {e}") from e
    finally:
        if run is not None:
            run.close()
        if collector:
            wgpu_logger.removeHandler(collector)
