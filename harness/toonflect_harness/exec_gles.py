"""Run a FrameScript (docs/framescript.md) on OpenGL ES 3.2: Mesa llvmpipe through EGL, headless.

    available() -> (ok, reason)
    execute(script_dir, *, device=None, validation=False, glsl="glsl300es") -> Result

`glsl` picks which shader_modules entry runs: "glsl300es" or "glsl310es". The GLSL ES text is
compiled exactly as shipped (naga's GLSL writer output). naga writes no binding layouts, so:

* uniform blocks are found by name (the entry's `uniform_blocks[].name`: the GL block name such
  as `Object_block_0Fragment`, which naga's reflection reports; also accepted: the block's
  instance name, or the name of naga's single block member, `_group_0_binding_0_fs`) and bound
  with glUniformBlockBinding to one buffer binding point per (set, binding);
* combined samplers are found by name (`samplers[].name`, e.g. `_group_1_binding_0_fs`) and
  given a texture unit with glUniform1i; the unit gets the texture named by `texture`
  [set, binding] and a GL sampler object for `sampler` [set, binding] (filter, address).
  `sampler` may be null or absent (texelFetch-only textures): the unit then has no sampler object
  and the texture's own nearest/clamp parameters apply;
* vertex attributes use the locations of the FrameScript (naga writes layout(location));
* push constants: naga writes them as one plain struct uniform (the entry's
  `push_constant.name`, e.g. `_immediates_binding_fs`); each of `push_constant.members`
  (`name`, `offset`, `type` as in the manifest: f32/i32/u32 scalars and vectors,
  mat4x4<f32>) is set with glUniform* from the draw's `push_constants` bytes at its offset.

Orientation. naga's GLSL writer keeps the Vulkan clip-space y (it undoes the y flip of its SPIR-V
reader) and remaps z to [-1, 1]. So GL window y equals the Vulkan framebuffer row: glReadPixels
row 0 is Vulkan row 0 (the top), gl_FragCoord.y is the Vulkan row, and a texture uploaded with
FrameScript row 0 first is read by texelFetch(ivec2(x, 0)) and texture(uv with v near 0) at
FrameScript row 0, exactly as on Vulkan. No flips anywhere, neither on upload nor on readback.
The one thing that changes is winding: seen in GL's y-up window a Vulkan counter-clockwise
triangle is clockwise, so front_face "ccw" becomes glFrontFace(GL_CW).

Timings: gpu_ms from GL_EXT_disjoint_timer_query (GL_TIME_ELAPSED_EXT, one query per pass,
begun after the pass's clears because llvmpipe loses a query begun before a full clear; None
when the extension is missing, the GPU reported a disjoint event, or the result is longer than
the pass's wall time); cpu_ms is the wall
time of the pass up to glFinish; frame_ms is the wall time of the frame from the uniform
rewrites to the end of the readback (as exec_vulkan counts it); pipeline_create_ms is the time
of all shader compiles and program links. validation=True creates a debug context, enables
KHR_debug output and collects messages of severity medium and high into validation_messages.

Every failure raises ExecutorError naming the resource or call; a shader compile or link
failure carries the info log and the file.
"""
from __future__ import annotations

import ctypes
import os
import re
import time
from pathlib import Path

import numpy as np

from . import framescript
from .result import ExecutorError, Result

GLSL_VARIANTS = ("glsl300es", "glsl310es")

_EGL_PLATFORM_SURFACELESS_MESA = 0x31DD
_GL_TIME_ELAPSED_EXT = 0x88BF
_GL_QUERY_RESULT_EXT = 0x8866
_GL_GPU_DISJOINT_EXT = 0x8FBB
_GL_DEBUG_OUTPUT = 0x92E0
_GL_DEBUG_OUTPUT_SYNCHRONOUS = 0x8242
_GL_DEBUG_SEVERITY = {0x9146: "high", 0x9147: "medium", 0x9148: "low", 0x826B: "notification"}
_GL_DEBUG_TYPE = {0x824C: "error", 0x824D: "deprecated", 0x824E: "undefined-behaviour",
                  0x824F: "portability", 0x8250: "performance", 0x8251: "other",
                  0x8268: "marker", 0x8269: "push-group", 0x826A: "pop-group"}
_GL_INVALID_INDEX = 0xFFFFFFFF

_mods = None          # (EGL module, GLES3 module, ctypes entry points) once imported
_display = None       # the initialised EGL display (kept for the process: others may share it)


# ----------------------------------------------------------------------------- GL loading

def _gl_modules():
    """Import PyOpenGL on its EGL platform (PYOPENGL_PLATFORM must be set before the import)."""
    global _mods
    if _mods is not None:
        return _mods
    os.environ.setdefault("PYOPENGL_PLATFORM", "egl")
    try:
        import OpenGL  # noqa: F401
        import OpenGL.platform as glplatform
    except Exception as e:  # pragma: no cover - depends on the machine
        raise ExecutorError(f"gles: cannot import PyOpenGL: {e}") from e
    if type(glplatform.PLATFORM).__name__ != "EGLPlatform":
        raise ExecutorError(
            "gles: PyOpenGL was already imported with platform "
            f"{type(glplatform.PLATFORM).__name__}; set PYOPENGL_PLATFORM=egl before importing OpenGL")
    try:
        from OpenGL import EGL
        from OpenGL import GLES3
    except Exception as e:  # pragma: no cover
        raise ExecutorError(f"gles: cannot load EGL / GLES 3 through PyOpenGL: {e}") from e
    libgles = glplatform.PLATFORM.GLES3
    if libgles is None:
        raise ExecutorError("gles: libGLESv2 not found (install libgles2)")
    libegl = glplatform.PLATFORM.EGL
    get_proc = libegl.eglGetProcAddress
    get_proc.restype = ctypes.c_void_p
    get_proc.argtypes = [ctypes.c_char_p]

    class _Ext:
        """GLES 3.2 and extension entry points PyOpenGL's GLES3 module lacks, through ctypes.
        Extension functions are not exported by libGLESv2 (glvnd): eglGetProcAddress finds them."""

    u, i, p, ub = ctypes.c_uint, ctypes.c_int, ctypes.c_void_p, ctypes.c_ubyte
    for name, args in (("glEnablei", [u, u]), ("glDisablei", [u, u]),
                       ("glBlendEquationSeparatei", [u, u, u]),
                       ("glBlendFuncSeparatei", [u, u, u, u, u]),
                       ("glColorMaski", [u, ub, ub, ub, ub]),
                       ("glDebugMessageCallback", [p, p]),
                       ("glDebugMessageControl", [u, u, u, i, p, ub]),
                       ("glGenQueriesEXT", [i, ctypes.POINTER(u)]),
                       ("glDeleteQueriesEXT", [i, ctypes.POINTER(u)]),
                       ("glBeginQueryEXT", [u, u]),
                       ("glEndQueryEXT", [u]),
                       ("glGetQueryObjectui64vEXT", [u, u, ctypes.POINTER(ctypes.c_uint64)])):
        addr = get_proc(name.encode())
        if not addr:
            try:
                addr = ctypes.cast(getattr(libgles, name), ctypes.c_void_p).value
            except AttributeError:
                addr = None
        if addr:
            setattr(_Ext, name, staticmethod(ctypes.CFUNCTYPE(None, *args)(addr)))
    lib = _Ext
    _mods = (EGL, GLES3, lib)
    return _mods


def _gl_string(gl, name) -> str:
    ptr = gl.glGetString(name)
    return ctypes.cast(ptr, ctypes.c_char_p).value.decode(errors="replace") if ptr else ""


class _Context:
    """An EGL OpenGL ES 3.2 context, current on this thread while in use (surfaceless)."""

    def __init__(self, device: str | None, debug: bool):
        global _display
        EGL, gl, lib = _gl_modules()
        self.EGL = EGL
        want = device or "llvmpipe"
        if "llvmpipe" in want.lower() or "softpipe" in want.lower():
            # Mesa reads this when the display is initialised: pick its software rasteriser even
            # where a GPU render node exists.
            os.environ.setdefault("LIBGL_ALWAYS_SOFTWARE", "1")
        if _display is None:
            try:
                dpy = EGL.eglGetPlatformDisplay(_EGL_PLATFORM_SURFACELESS_MESA, EGL.EGL_DEFAULT_DISPLAY, None)
            except Exception:  # EGL < 1.5 or no surfaceless platform: the default display
                dpy = None
            if not dpy:
                dpy = EGL.eglGetDisplay(EGL.EGL_DEFAULT_DISPLAY)
            if not dpy:
                raise ExecutorError("gles: no EGL display (surfaceless or default)")
            major, minor = EGL.EGLint(), EGL.EGLint()
            try:
                ok = EGL.eglInitialize(dpy, ctypes.pointer(major), ctypes.pointer(minor))
            except Exception as e:
                raise ExecutorError(f"gles: eglInitialize failed: {e}") from e
            if not ok:
                raise ExecutorError("gles: eglInitialize failed")
            _display = dpy
        self.dpy = _display
        if not EGL.eglBindAPI(EGL.EGL_OPENGL_ES_API):
            raise ExecutorError("gles: eglBindAPI(EGL_OPENGL_ES_API) failed")
        exts = (EGL.eglQueryString(self.dpy, EGL.EGL_EXTENSIONS) or b"").decode()
        surfaceless = "EGL_KHR_surfaceless_context" in exts.split()
        # (EGL_SURFACE_TYPE defaults to EGL_WINDOW_BIT, which a surfaceless display has none of)
        attrs = [EGL.EGL_RENDERABLE_TYPE, EGL.EGL_OPENGL_ES3_BIT,
                 EGL.EGL_SURFACE_TYPE, EGL.EGL_PBUFFER_BIT, EGL.EGL_NONE]
        cfg, n = EGL.EGLConfig(), EGL.EGLint()
        if not EGL.eglChooseConfig(self.dpy, (EGL.EGLint * len(attrs))(*attrs), ctypes.pointer(cfg), 1,
                                   ctypes.pointer(n)) or n.value < 1:
            raise ExecutorError("gles: no EGL config with EGL_OPENGL_ES3_BIT")
        cattrs = [EGL.EGL_CONTEXT_MAJOR_VERSION, 3, EGL.EGL_CONTEXT_MINOR_VERSION, 2]
        if debug:
            cattrs += [EGL.EGL_CONTEXT_OPENGL_DEBUG, 1]
        cattrs += [EGL.EGL_NONE]
        self.ctx = EGL.eglCreateContext(self.dpy, cfg, EGL.EGL_NO_CONTEXT,
                                        (EGL.EGLint * len(cattrs))(*cattrs))
        if not self.ctx:
            raise ExecutorError(f"gles: eglCreateContext (ES 3.2) failed: 0x{EGL.eglGetError():x}")
        self.surface = EGL.EGL_NO_SURFACE
        if not surfaceless:
            pattrs = (EGL.EGLint * 5)(EGL.EGL_WIDTH, 16, EGL.EGL_HEIGHT, 16, EGL.EGL_NONE)
            self.surface = EGL.eglCreatePbufferSurface(self.dpy, cfg, pattrs)
        if not EGL.eglMakeCurrent(self.dpy, self.surface, self.surface, self.ctx):
            self.close()
            raise ExecutorError("gles: eglMakeCurrent failed")
        self.renderer = _gl_string(gl, gl.GL_RENDERER)
        self.version = _gl_string(gl, gl.GL_VERSION)
        n_ext = int(gl.glGetIntegerv(gl.GL_NUM_EXTENSIONS))
        self.extensions = set()
        for i in range(n_ext):
            p = gl.glGetStringi(gl.GL_EXTENSIONS, i)
            self.extensions.add(ctypes.cast(p, ctypes.c_char_p).value.decode())
        if want.lower() not in self.renderer.lower():
            name = self.renderer
            self.close()
            raise ExecutorError(f"gles: renderer is {name!r}, not {want!r}")

    def close(self):
        EGL = self.EGL
        if getattr(self, "ctx", None):
            EGL.eglMakeCurrent(self.dpy, EGL.EGL_NO_SURFACE, EGL.EGL_NO_SURFACE, EGL.EGL_NO_CONTEXT)
            if self.surface:
                EGL.eglDestroySurface(self.dpy, self.surface)
            EGL.eglDestroyContext(self.dpy, self.ctx)
            self.ctx = None
            EGL.eglReleaseThread()


def available() -> tuple[bool, str]:
    try:
        ctx = _Context(None, False)
    except ExecutorError as e:
        return False, str(e)
    except Exception as e:  # pragma: no cover
        return False, f"gles: {type(e).__name__}: {e}"
    try:
        return True, f"{ctx.renderer} / {ctx.version}"
    finally:
        ctx.close()


# ----------------------------------------------------------------------------- tables

def _tables(gl):
    tex_formats = {   # format -> (internal format, format, type, bytes per texel)
        "rgba8unorm": (gl.GL_RGBA8, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE, 4),
        "r32uint": (gl.GL_R32UI, gl.GL_RED_INTEGER, gl.GL_UNSIGNED_INT, 4),
        "rg32uint": (gl.GL_RG32UI, gl.GL_RG_INTEGER, gl.GL_UNSIGNED_INT, 8),
        "depth32float": (gl.GL_DEPTH_COMPONENT32F, gl.GL_DEPTH_COMPONENT, gl.GL_FLOAT, 4),
    }
    attr_formats = {  # format -> (components, type, normalized, integer)
        "float32": (1, gl.GL_FLOAT, False, False), "float32x2": (2, gl.GL_FLOAT, False, False),
        "float32x3": (3, gl.GL_FLOAT, False, False), "float32x4": (4, gl.GL_FLOAT, False, False),
        "uint32": (1, gl.GL_UNSIGNED_INT, False, True), "uint32x2": (2, gl.GL_UNSIGNED_INT, False, True),
        "uint32x3": (3, gl.GL_UNSIGNED_INT, False, True), "uint32x4": (4, gl.GL_UNSIGNED_INT, False, True),
        "sint32": (1, gl.GL_INT, False, True), "sint32x2": (2, gl.GL_INT, False, True),
        "sint32x3": (3, gl.GL_INT, False, True), "sint32x4": (4, gl.GL_INT, False, True),
        "unorm8x4": (4, gl.GL_UNSIGNED_BYTE, True, False), "unorm8x2": (2, gl.GL_UNSIGNED_BYTE, True, False),
    }
    factors = {"zero": gl.GL_ZERO, "one": gl.GL_ONE, "src-alpha": gl.GL_SRC_ALPHA,
               "one-minus-src-alpha": gl.GL_ONE_MINUS_SRC_ALPHA, "dst-alpha": gl.GL_DST_ALPHA,
               "one-minus-dst-alpha": gl.GL_ONE_MINUS_DST_ALPHA, "src": gl.GL_SRC_COLOR,
               "one-minus-src": gl.GL_ONE_MINUS_SRC_COLOR, "dst": gl.GL_DST_COLOR,
               "one-minus-dst": gl.GL_ONE_MINUS_DST_COLOR}
    ops = {"add": gl.GL_FUNC_ADD, "max": gl.GL_MAX, "min": gl.GL_MIN,
           "subtract": gl.GL_FUNC_SUBTRACT, "reverse-subtract": gl.GL_FUNC_REVERSE_SUBTRACT}
    depth_tests = {"less": gl.GL_LESS, "less-equal": gl.GL_LEQUAL, "always": gl.GL_ALWAYS,
                   "greater": gl.GL_GREATER, "greater-equal": gl.GL_GEQUAL, "equal": gl.GL_EQUAL,
                   "never": gl.GL_NEVER, "not-equal": gl.GL_NOTEQUAL}
    topologies = {"triangle-list": gl.GL_TRIANGLES, "triangle-strip": gl.GL_TRIANGLE_STRIP,
                  "line-list": gl.GL_LINES, "line-strip": gl.GL_LINE_STRIP, "point-list": gl.GL_POINTS}
    address = {"clamp": gl.GL_CLAMP_TO_EDGE, "repeat": gl.GL_REPEAT, "mirror": gl.GL_MIRRORED_REPEAT}
    filters = {"nearest": gl.GL_NEAREST, "linear": gl.GL_LINEAR}
    return dict(tex=tex_formats, attr=attr_formats, factor=factors, op=ops, depth=depth_tests,
                topology=topologies, address=address, filter=filters)


def _lookup(table: dict, key, what: str):
    try:
        return table[key]
    except KeyError:
        raise ExecutorError(f"gles: unsupported {what} {key!r} (supported: {sorted(table)})") from None


# ----------------------------------------------------------------------------- executor

# naga writes `layout(std140) uniform Object_block_0Fragment { Object _group_0_binding_0_fs; };`:
# a block without an instance name whose one member carries the group/binding name.
_BLOCK_RE = re.compile(r"uniform\s+(\w+)\s*\{([^}]*)\}\s*(\w*)\s*;")


def _block_names(src: str) -> dict:
    """{block name, its instance name, or its single member's name: block name}."""
    names = {}
    for m in _BLOCK_RE.finditer(src):
        block, body, inst = m.group(1), m.group(2), m.group(3)
        names[block] = block
        if inst:
            names[inst] = block
        members = [d.split()[-1].split("[")[0] for d in body.split(";") if d.strip()]
        if len(members) == 1:
            names.setdefault(members[0], block)
    return names


# push constant member type (manifest spelling) -> (glUniform* setter, element dtype, count)
_PUSH_SETTERS = {
    **{f"vec{n}<{t}>" if n > 1 else t: (f"glUniform{n}{c}v", d, n)
       for n in (1, 2, 3, 4) for t, c, d in (("f32", "f", "<f4"), ("i32", "i", "<i4"), ("u32", "ui", "<u4"))},
    "mat4x4<f32>": ("glUniformMatrix4fv", "<f4", 16),
}


class _Program:
    def __init__(self, handle, ubo_points, units, push=()):
        self.handle = handle
        self.push = list(push)            # [(location, type, offset)] of push constant members
        self.ubo_points = ubo_points      # [(point, (set, binding))]
        self.units = units                # [(unit, (set, binding) texture, (set, binding) | None sampler)]


class _GlesRun:
    def __init__(self, script_dir: Path, device: str | None, validation: bool, glsl: str):
        if glsl not in GLSL_VARIANTS:
            raise ExecutorError(f"gles: glsl must be one of {GLSL_VARIANTS}, not {glsl!r}")
        self.dir = Path(script_dir)
        self.fs = framescript.load(self.dir, "gles")
        self.glsl = glsl
        self.validation = validation
        self.messages: list[str] = []
        self.ctx = _Context(device, validation)
        _, self.gl, self.lib = _gl_modules()
        self.t = _tables(self.gl)
        self._debug_cb = None
        self.objects = {"tex": [], "smp": [], "buf": [], "fbo": [], "vao": [], "prog": [], "query": []}

    # --- helpers
    def blob(self, rel) -> bytes:
        return framescript.blob(self.dir, rel, "gles")

    def check(self, what: str):
        err = self.gl.glGetError()
        if err:
            raise ExecutorError(f"gles: GL error 0x{int(err):x} after {what}")

    # --- debug output
    def enable_debug(self):
        lib = self.lib
        if "GL_KHR_debug" not in self.ctx.extensions and not self.ctx.version.startswith("OpenGL ES 3.2"):
            self.messages.append("gles: KHR_debug unavailable; no debug messages collected")
            return
        proto = ctypes.CFUNCTYPE(None, ctypes.c_uint, ctypes.c_uint, ctypes.c_uint, ctypes.c_uint,
                                 ctypes.c_int, ctypes.c_char_p, ctypes.c_void_p)

        def callback(source, typ, ident, severity, length, message, user):
            if _GL_DEBUG_SEVERITY.get(severity) in ("high", "medium"):
                text = message[:length].decode(errors="replace") if length >= 0 else message.decode(errors="replace")
                self.messages.append(
                    f"gl {_GL_DEBUG_SEVERITY[severity]} {_GL_DEBUG_TYPE.get(typ, hex(typ))}: {text}")

        self._debug_cb = proto(callback)
        self.gl.glEnable(_GL_DEBUG_OUTPUT)
        self.gl.glEnable(_GL_DEBUG_OUTPUT_SYNCHRONOUS)
        lib.glDebugMessageCallback(ctypes.cast(self._debug_cb, ctypes.c_void_p), None)
        lib.glDebugMessageControl(self.gl.GL_DONT_CARE, self.gl.GL_DONT_CARE, self.gl.GL_DONT_CARE,
                                  0, None, 1)
        self.check("glDebugMessageCallback")

    # --- resources
    def create_textures(self):
        gl = self.gl
        self.textures = {}
        gl.glPixelStorei(gl.GL_UNPACK_ALIGNMENT, 1)
        gl.glPixelStorei(gl.GL_PACK_ALIGNMENT, 1)
        for name, t in self.fs.get("textures", {}).items():
            ifmt, fmt, typ, bpp = _lookup(self.t["tex"], t["format"], f"texture format of {name!r}")
            w, h = int(t["width"]), int(t["height"])
            # a cube: GL_TEXTURE_CUBE_MAP, face i of the data (+X -X +Y -Y +Z -Z, Vulkan's
            # order) to GL_TEXTURE_CUBE_MAP_POSITIVE_X + i, the same face and (s, t) math
            target = gl.GL_TEXTURE_CUBE_MAP if t.get("cube") else gl.GL_TEXTURE_2D
            faces = 6 if t.get("cube") else 1
            tex = int(gl.glGenTextures(1))
            self.objects["tex"].append(tex)
            gl.glBindTexture(target, tex)
            gl.glTexStorage2D(target, 1, ifmt, w, h)
            # Complete without a sampler object (integer and depth textures need nearest).
            gl.glTexParameteri(target, gl.GL_TEXTURE_MIN_FILTER, gl.GL_NEAREST)
            gl.glTexParameteri(target, gl.GL_TEXTURE_MAG_FILTER, gl.GL_NEAREST)
            gl.glTexParameteri(target, gl.GL_TEXTURE_WRAP_S, gl.GL_CLAMP_TO_EDGE)
            gl.glTexParameteri(target, gl.GL_TEXTURE_WRAP_T, gl.GL_CLAMP_TO_EDGE)
            gl.glTexParameteri(target, gl.GL_TEXTURE_MAX_LEVEL, 0)
            if t.get("data"):
                data = self.blob(t["data"])
                if len(data) != faces * w * h * bpp:
                    raise ExecutorError(f"gles: texture {name!r}: data is {len(data)} bytes, "
                                        f"{t['format']} {w}x{h}{' x 6 faces' if faces == 6 else ''} "
                                        f"needs {faces * w * h * bpp}")
            else:
                data = bytes(faces * w * h * bpp)   # glTexStorage2D leaves it undefined: zeros, as elsewhere
            # FrameScript rows are top to bottom, row 0 = v 0; GL's first row is t 0: as is.
            # A typed array matching `typ`, so PyOpenGL passes the bytes through unconverted.
            dtype = {gl.GL_UNSIGNED_BYTE: np.uint8, gl.GL_UNSIGNED_INT: np.uint32,
                     gl.GL_FLOAT: np.float32}[typ]
            face = w * h * bpp
            for i in range(faces):
                gl.glTexSubImage2D(gl.GL_TEXTURE_CUBE_MAP_POSITIVE_X + i if faces == 6 else gl.GL_TEXTURE_2D,
                                   0, 0, 0, w, h, fmt, typ, np.frombuffer(data[i * face:(i + 1) * face], dtype).copy())
            self.check(f"creating texture {name!r}")
            self.textures[name] = (tex, t)

    def create_samplers(self):
        gl = self.gl
        self.samplers = {}
        for name, s in self.fs.get("samplers", {}).items():
            f = _lookup(self.t["filter"], s.get("filter", "nearest"), f"filter of sampler {name!r}")
            a = _lookup(self.t["address"], s.get("address", "clamp"), f"address of sampler {name!r}")
            smp = int(gl.glGenSamplers(1))
            self.objects["smp"].append(smp)
            gl.glSamplerParameteri(smp, gl.GL_TEXTURE_MIN_FILTER, f)
            gl.glSamplerParameteri(smp, gl.GL_TEXTURE_MAG_FILTER, f)
            for wrap in (gl.GL_TEXTURE_WRAP_S, gl.GL_TEXTURE_WRAP_T, gl.GL_TEXTURE_WRAP_R):
                gl.glSamplerParameteri(smp, wrap, a)
            self.check(f"creating sampler {name!r}")
            self.samplers[name] = smp

    def create_buffers(self):
        gl = self.gl
        self.buffers = {}
        for name, b in self.fs.get("buffers", {}).items():
            data = self.blob(b["data"]) if b.get("data") else b""
            size = max(int(b.get("size", len(data))), len(data), 4)
            buf = int(gl.glGenBuffers(1))
            self.objects["buf"].append(buf)
            usage = gl.GL_DYNAMIC_DRAW if b.get("usage") == "uniform" else gl.GL_STATIC_DRAW
            # Upload through COPY_WRITE so no VAO's element binding changes.
            gl.glBindBuffer(gl.GL_COPY_WRITE_BUFFER, buf)
            init = np.zeros(size, np.uint8)
            init[:len(data)] = np.frombuffer(data, np.uint8)
            gl.glBufferData(gl.GL_COPY_WRITE_BUFFER, size, init, usage)
            gl.glBindBuffer(gl.GL_COPY_WRITE_BUFFER, 0)
            self.check(f"creating buffer {name!r}")
            self.buffers[name] = (buf, size)

    def write_buffer(self, name, rel):
        gl = self.gl
        if name not in self.buffers:
            raise ExecutorError(f"gles: frame rewrites unknown buffer {name!r}")
        buf, size = self.buffers[name]
        data = self.blob(rel)
        if len(data) > size:
            raise ExecutorError(f"gles: buffer {name!r}: rewrite of {len(data)} bytes exceeds size {size}")
        gl.glBindBuffer(gl.GL_COPY_WRITE_BUFFER, buf)
        gl.glBufferSubData(gl.GL_COPY_WRITE_BUFFER, 0, len(data), np.frombuffer(data, np.uint8))
        gl.glBindBuffer(gl.GL_COPY_WRITE_BUFFER, 0)
        self.check(f"rewriting buffer {name!r}")

    # --- programs
    def module(self, key):
        return framescript.module_text(self.fs, self.dir, key, self.glsl, "gles")

    def compile(self, key, cache):
        if key in cache:
            return cache[key]
        gl = self.gl
        m, entry, path, src = self.module(key)
        stage = {"vertex": gl.GL_VERTEX_SHADER, "fragment": gl.GL_FRAGMENT_SHADER}.get(m.get("stage"))
        if stage is None:
            raise ExecutorError(f"gles: shader module {key!r}: stage {m.get('stage')!r} is not "
                                "supported (vertex and fragment only)")
        sh = gl.glCreateShader(stage)
        gl.glShaderSource(sh, src)
        gl.glCompileShader(sh)
        if not gl.glGetShaderiv(sh, gl.GL_COMPILE_STATUS):
            log = gl.glGetShaderInfoLog(sh)
            log = log.decode(errors="replace") if isinstance(log, bytes) else str(log)
            gl.glDeleteShader(sh)
            raise ExecutorError(f"gles: compiling {self.glsl} shader {key!r} ({path}) failed:\n{log}")
        cache[key] = (sh, entry, path, src)
        return cache[key]

    def link(self, pname, p, cache) -> _Program:
        gl = self.gl
        vs = self.compile(p["vertex"], cache)
        fsh = self.compile(p["fragment"], cache)
        prog = gl.glCreateProgram()
        self.objects["prog"].append(prog)
        gl.glAttachShader(prog, vs[0])
        gl.glAttachShader(prog, fsh[0])
        gl.glLinkProgram(prog)
        if not gl.glGetProgramiv(prog, gl.GL_LINK_STATUS):
            log = gl.glGetProgramInfoLog(prog)
            log = log.decode(errors="replace") if isinstance(log, bytes) else str(log)
            raise ExecutorError(f"gles: linking pipeline {pname!r} ({vs[2]} + {fsh[2]}) failed:\n{log}")
        gl.glUseProgram(prog)
        points: dict = {}
        units: dict = {}
        push = []
        for sh, entry, path, src in (vs, fsh):
            pc = entry.get("push_constant")
            for m in (pc or {}).get("members", []):
                if m["type"] not in _PUSH_SETTERS:
                    raise ExecutorError(f"gles: pipeline {pname!r}: push constant member {m['name']!r} has "
                                        f"type {m['type']}, not one of {', '.join(_PUSH_SETTERS)}")
                loc = gl.glGetUniformLocation(prog, f"{pc['name']}.{m['name']}")
                if loc >= 0:
                    push.append((loc, m["type"], int(m["offset"])))
            blocks = _block_names(src)
            for ub in entry.get("uniform_blocks", []):
                name = ub["name"]
                block = blocks.get(name)
                if block is None:
                    raise ExecutorError(f"gles: pipeline {pname!r}: no uniform block {name!r} is "
                                        f"declared in {path} (blocks: {sorted(set(blocks.values()))})")
                idx = gl.glGetUniformBlockIndex(prog, block)
                if idx == _GL_INVALID_INDEX:
                    continue  # declared but not active
                sb = (int(ub["set"]), int(ub["binding"]))
                point = points.setdefault(sb, len(points))
                gl.glUniformBlockBinding(prog, idx, point)
            for s in entry.get("samplers", []):
                name = s["name"]
                if not re.search(rf"\b{re.escape(name)}\b", src):
                    raise ExecutorError(f"gles: pipeline {pname!r}: sampler {name!r} is not "
                                        f"declared in {path}")
                loc = gl.glGetUniformLocation(prog, name)
                if loc < 0:
                    continue
                tex_sb = tuple(int(v) for v in s["texture"])
                smp_sb = tuple(int(v) for v in s["sampler"]) if s.get("sampler") is not None else None
                unit = units.setdefault((tex_sb, smp_sb), len(units))
                gl.glUniform1i(loc, unit)
        gl.glUseProgram(0)
        self.check(f"linking pipeline {pname!r}")
        return _Program(prog, [(pt, sb) for sb, pt in points.items()],
                        [(u, t, s) for (t, s), u in units.items()], push)

    def create_programs(self):
        cache: dict = {}
        self.programs = {}
        t0 = time.perf_counter()
        for pname, p in self.fs.get("pipelines", {}).items():
            self.programs[pname] = self.link(pname, p, cache)
        self.pipeline_create_ms = (time.perf_counter() - t0) * 1000.0
        for sh, *_ in cache.values():
            self.gl.glDeleteShader(sh)

    # --- passes
    def framebuffer(self, pdesc):
        gl = self.gl
        key = (tuple(c["texture"] for c in pdesc.get("color", [])),
               (pdesc.get("depth") or {}).get("texture"))
        if key in self.fbos:
            return self.fbos[key]
        fbo = int(gl.glGenFramebuffers(1))
        self.objects["fbo"].append(fbo)
        gl.glBindFramebuffer(gl.GL_FRAMEBUFFER, fbo)
        size = None
        for i, tname in enumerate(key[0]):
            tex, t = self.texture(tname, f"colour attachment {i} of pass {pdesc.get('name')!r}")
            gl.glFramebufferTexture2D(gl.GL_FRAMEBUFFER, gl.GL_COLOR_ATTACHMENT0 + i, gl.GL_TEXTURE_2D, tex, 0)
            size = size or (int(t["width"]), int(t["height"]))
        if key[1]:
            tex, t = self.texture(key[1], f"depth attachment of pass {pdesc.get('name')!r}")
            gl.glFramebufferTexture2D(gl.GL_FRAMEBUFFER, gl.GL_DEPTH_ATTACHMENT, gl.GL_TEXTURE_2D, tex, 0)
            size = size or (int(t["width"]), int(t["height"]))
        bufs = [gl.GL_COLOR_ATTACHMENT0 + i for i in range(len(key[0]))] or [gl.GL_NONE]
        gl.glDrawBuffers(len(bufs), np.array(bufs, np.uint32))
        status = gl.glCheckFramebufferStatus(gl.GL_FRAMEBUFFER)
        if status != gl.GL_FRAMEBUFFER_COMPLETE:
            raise ExecutorError(f"gles: framebuffer of pass {pdesc.get('name')!r} incomplete (0x{int(status):x})")
        size = size or (int(self.fs["width"]), int(self.fs["height"]))
        self.fbos[key] = (fbo, size)
        return self.fbos[key]

    def texture(self, name, what):
        if name not in self.textures:
            raise ExecutorError(f"gles: {what}: unknown texture {name!r}")
        return self.textures[name]

    def vao(self, pipe, vb, ib):
        gl = self.gl
        key = (id(pipe), vb, ib)
        if key in self.vaos:
            return self.vaos[key]
        vao = int(gl.glGenVertexArrays(1))
        self.objects["vao"].append(vao)
        gl.glBindVertexArray(vao)
        layout = pipe.get("vertex_layout")
        if layout:
            if vb is None:
                raise ExecutorError("gles: pipeline has a vertex_layout but the draw has no vertex_buffer")
            gl.glBindBuffer(gl.GL_ARRAY_BUFFER, self.buffers[vb][0])
            stride = int(layout["stride"])
            for a in layout["attributes"]:
                n, typ, norm, integer = _lookup(self.t["attr"], a["format"], "vertex format")
                loc, off = int(a["location"]), ctypes.c_void_p(int(a["offset"]))
                gl.glEnableVertexAttribArray(loc)
                if integer:
                    gl.glVertexAttribIPointer(loc, n, typ, stride, off)
                else:
                    gl.glVertexAttribPointer(loc, n, typ, gl.GL_TRUE if norm else gl.GL_FALSE, stride, off)
            gl.glBindBuffer(gl.GL_ARRAY_BUFFER, 0)
        if ib is not None:
            gl.glBindBuffer(gl.GL_ELEMENT_ARRAY_BUFFER, self.buffers[ib][0])
        gl.glBindVertexArray(0)
        self.check("creating vertex array")
        self.vaos[key] = vao
        return vao

    def set_pipeline_state(self, pipe, n_targets):
        gl, lib = self.gl, self.lib
        depth = pipe.get("depth")
        if depth:
            gl.glEnable(gl.GL_DEPTH_TEST)
            gl.glDepthFunc(_lookup(self.t["depth"], depth.get("test", "less"), "depth test"))
            gl.glDepthMask(gl.GL_TRUE if depth.get("write", True) else gl.GL_FALSE)
        else:
            gl.glDisable(gl.GL_DEPTH_TEST)
            gl.glDepthMask(gl.GL_FALSE)
        cull = pipe.get("cull", "none")
        if cull == "none":
            gl.glDisable(gl.GL_CULL_FACE)
        else:
            gl.glEnable(gl.GL_CULL_FACE)
            gl.glCullFace(_lookup({"back": gl.GL_BACK, "front": gl.GL_FRONT}, cull, "cull mode"))
        # Vulkan's counter-clockwise is clockwise in GL's y-up window (see the module docstring).
        gl.glFrontFace(_lookup({"ccw": gl.GL_CW, "cw": gl.GL_CCW}, pipe.get("front_face", "ccw"), "front face"))
        colors = pipe.get("color", [])
        if len(colors) != n_targets:
            raise ExecutorError(f"gles: pipeline has {len(colors)} colour targets, the pass {n_targets}")
        for i, c in enumerate(colors):
            blend = c.get("blend")
            if blend and c.get("format", "rgba8unorm") == "rgba8unorm":
                lib.glEnablei(gl.GL_BLEND, i)
                cb, ab = blend["color"], blend["alpha"]
                lib.glBlendEquationSeparatei(i, _lookup(self.t["op"], cb["op"], "blend op"),
                                             _lookup(self.t["op"], ab["op"], "blend op"))
                lib.glBlendFuncSeparatei(i, _lookup(self.t["factor"], cb.get("src", "one"), "blend factor"),
                                         _lookup(self.t["factor"], cb.get("dst", "zero"), "blend factor"),
                                         _lookup(self.t["factor"], ab.get("src", "one"), "blend factor"),
                                         _lookup(self.t["factor"], ab.get("dst", "zero"), "blend factor"))
            else:
                lib.glDisablei(gl.GL_BLEND, i)
            m = c.get("write_mask", "rgba")
            lib.glColorMaski(i, *(1 if ch in m else 0 for ch in "rgba"))
        self.check("setting pipeline state")

    def bind_resources(self, prog: _Program, draw, pname):
        gl = self.gl
        table = {(int(b["set"]), int(b["binding"])): b for b in draw.get("bindings", [])}

        def get(sb, kind):
            b = table.get(sb)
            if b is None:
                raise ExecutorError(f"gles: draw of pipeline {pname!r} has no binding at set {sb[0]} "
                                    f"binding {sb[1]}, which the shader uses")
            if b["kind"] != kind:
                raise ExecutorError(f"gles: draw of pipeline {pname!r}: set {sb[0]} binding {sb[1]} is "
                                    f"a {b['kind']}, the shader uses a {kind}")
            return b["resource"]

        for point, sb in prog.ubo_points:
            res = get(sb, "uniform_buffer")
            if res not in self.buffers:
                raise ExecutorError(f"gles: unknown uniform buffer {res!r}")
            gl.glBindBufferBase(gl.GL_UNIFORM_BUFFER, point, self.buffers[res][0])
        for unit, tex_sb, smp_sb in prog.units:
            tname = get(tex_sb, "texture")
            tex, _ = self.texture(tname, f"binding of pipeline {pname!r}")
            gl.glActiveTexture(gl.GL_TEXTURE0 + unit)
            gl.glBindTexture(gl.GL_TEXTURE_CUBE_MAP if self.textures[tname][1].get("cube") else gl.GL_TEXTURE_2D, tex)
            if smp_sb is not None:
                sname = get(smp_sb, "sampler")
                if sname not in self.samplers:
                    raise ExecutorError(f"gles: unknown sampler {sname!r}")
                gl.glBindSampler(unit, self.samplers[sname])
            else:
                gl.glBindSampler(unit, 0)
        gl.glActiveTexture(gl.GL_TEXTURE0)

    def set_push_constants(self, prog: _Program, draw, pname):
        if not prog.push:
            return
        if not draw.get("push_constants"):
            raise ExecutorError(f"gles: draw of pipeline {pname!r} gives no push_constants, which the shader uses")
        data = self.blob(draw["push_constants"])
        for loc, ty, off in prog.push:
            fn, dtype, n = _PUSH_SETTERS[ty]
            if off + 4 * n > len(data):
                raise ExecutorError(f"gles: draw of pipeline {pname!r}: push_constants has {len(data)} bytes, "
                                    f"a {ty} member at offset {off} needs {off + 4 * n}")
            vals = np.frombuffer(data, dtype, n, off)
            if fn == "glUniformMatrix4fv":
                self.gl.glUniformMatrix4fv(loc, 1, False, vals)
            else:
                getattr(self.gl, fn)(loc, 1, vals)

    def run_pass(self, pdesc, timer):
        gl, lib = self.gl, self.lib
        name = pdesc.get("name", "")
        t0 = time.perf_counter()
        fbo, (w, h) = self.framebuffer(pdesc)
        gl.glBindFramebuffer(gl.GL_FRAMEBUFFER, fbo)
        gl.glViewport(0, 0, w, h)
        # Clears obey the masks: open them all first.
        gl.glDisable(gl.GL_SCISSOR_TEST)
        for i in range(len(pdesc.get("color", []))):
            lib.glColorMaski(i, 1, 1, 1, 1)
        gl.glDepthMask(gl.GL_TRUE)
        for i, c in enumerate(pdesc.get("color", [])):
            if c.get("clear") is None:
                continue
            fmt = self.textures[c["texture"]][1]["format"]
            vals = list(c["clear"]) + [0] * (4 - len(c["clear"]))
            if fmt.endswith("uint"):
                gl.glClearBufferuiv(gl.GL_COLOR, i, np.array([int(v) for v in vals], np.uint32))
            else:
                gl.glClearBufferfv(gl.GL_COLOR, i, np.array(vals, np.float32))
        d = pdesc.get("depth")
        if d and d.get("clear") is not None:
            gl.glClearBufferfv(gl.GL_DEPTH, 0, np.array([float(d["clear"])], np.float32))
        self.check(f"clearing pass {name!r}")
        # The time query starts after the clears: llvmpipe drops a query begun before a clear of
        # the whole target (the clear discards the scene's bins; the result is then about the
        # machine's uptime). So gpu_ms covers the draws of the pass, not its clears.
        q = None
        if timer:
            q = ctypes.c_uint()
            lib.glGenQueriesEXT(1, ctypes.byref(q))
            self.objects["query"].append(q.value)
            lib.glBeginQueryEXT(_GL_TIME_ELAPSED_EXT, q.value)
        for k, draw in enumerate(pdesc.get("draws", [])):
            pname = draw["pipeline"]
            if pname not in self.programs:
                raise ExecutorError(f"gles: pass {name!r} draw {k}: unknown pipeline {pname!r}")
            pipe = self.fs["pipelines"][pname]
            prog = self.programs[pname]
            for bname in (draw.get("vertex_buffer"), draw.get("index_buffer")):
                if bname is not None and bname not in self.buffers:
                    raise ExecutorError(f"gles: pass {name!r} draw {k}: unknown buffer {bname!r}")
            self.set_pipeline_state(pipe, len(pdesc.get("color", [])))
            gl.glUseProgram(prog.handle)
            self.bind_resources(prog, draw, pname)
            self.set_push_constants(prog, draw, pname)
            gl.glBindVertexArray(self.vao(pipe, draw.get("vertex_buffer"), draw.get("index_buffer")))
            mode = _lookup(self.t["topology"], pipe.get("topology", "triangle-list"), "topology")
            count = int(draw["count"])
            if draw.get("index_buffer") is not None:
                gl.glDrawElements(mode, count, gl.GL_UNSIGNED_INT, ctypes.c_void_p(0))
            else:
                if draw.get("first_instance"):
                    raise ExecutorError(f"gles: pass {name!r} draw {k}: first_instance {draw['first_instance']}: "
                                        "OpenGL ES has no base-instance draws (gl_InstanceID starts at 0)")
                gl.glDrawArraysInstanced(mode, int(draw.get("first_vertex", 0)), count,
                                         int(draw.get("instance_count", 1)))
            gl.glBindVertexArray(0)
            self.check(f"pass {name!r} draw {k} (pipeline {pname!r})")
        if q is not None:
            lib.glEndQueryEXT(_GL_TIME_ELAPSED_EXT)
        gl.glFinish()
        cpu_ms = (time.perf_counter() - t0) * 1000.0
        gpu_ms = None
        if q is not None:
            ns = ctypes.c_uint64()
            lib.glGetQueryObjectui64vEXT(q.value, _GL_QUERY_RESULT_EXT, ctypes.byref(ns))
            disjoint = int(gl.glGetIntegerv(_GL_GPU_DISJOINT_EXT))
            gpu_ms = None if disjoint else ns.value / 1e6
            if gpu_ms is not None and gpu_ms > cpu_ms:
                gpu_ms = None   # impossible (longer than the pass's wall time): a lost query
        self.check(f"finishing pass {name!r}")
        return {"name": name, "gpu_ms": gpu_ms, "cpu_ms": cpu_ms}

    def read_output(self, tname) -> np.ndarray:
        gl = self.gl
        tex, t = self.texture(tname, "frame output")
        if t["format"] != "rgba8unorm":
            raise ExecutorError(f"gles: frame output {tname!r} is {t['format']}, not rgba8unorm")
        w, h = int(t["width"]), int(t["height"])
        fbo = int(gl.glGenFramebuffers(1))
        self.objects["fbo"].append(fbo)
        gl.glBindFramebuffer(gl.GL_READ_FRAMEBUFFER, fbo)
        gl.glFramebufferTexture2D(gl.GL_READ_FRAMEBUFFER, gl.GL_COLOR_ATTACHMENT0, gl.GL_TEXTURE_2D, tex, 0)
        gl.glReadBuffer(gl.GL_COLOR_ATTACHMENT0)
        img = np.zeros((h, w, 4), np.uint8)
        gl.glReadPixels(0, 0, w, h, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE, img)
        gl.glBindFramebuffer(gl.GL_READ_FRAMEBUFFER, 0)
        self.check(f"reading back {tname!r}")
        # GL window row 0 is Vulkan framebuffer row 0 (module docstring): rows used as they are.
        return img

    def run(self) -> Result:
        gl = self.gl
        if self.validation:
            self.enable_debug()
        gl.glDisable(gl.GL_DITHER)
        self.fbos, self.vaos = {}, {}
        self.create_textures()
        self.create_samplers()
        self.create_buffers()
        self.create_programs()
        timer = "GL_EXT_disjoint_timer_query" in self.ctx.extensions and hasattr(self.lib, "glBeginQueryEXT")
        if timer:
            gl.glGetIntegerv(_GL_GPU_DISJOINT_EXT)  # reset the disjoint flag
        images, frames = [], []
        for fi, frame in enumerate(self.fs.get("frames", [])):
            t0 = time.perf_counter()
            for bname, rel in (frame.get("buffers") or {}).items():
                self.write_buffer(bname, rel)
            passes = [self.run_pass(p, timer) for p in frame.get("passes", [])]
            if not frame.get("output"):
                raise ExecutorError(f"gles: frame {fi} has no output texture")
            images.append(self.read_output(frame["output"]))
            frame_ms = (time.perf_counter() - t0) * 1000.0
            frames.append({"frame_ms": frame_ms, "passes": passes})
        return Result(images=images,
                      timings={"pipeline_create_ms": self.pipeline_create_ms, "frames": frames},
                      device=f"{self.ctx.renderer} / {self.ctx.version} / {self.glsl}",
                      validation_messages=list(self.messages))

    def close(self):
        gl = self.gl
        try:
            if self.objects["prog"]:
                for p in self.objects["prog"]:
                    gl.glDeleteProgram(p)
            for kind, fn in (("tex", gl.glDeleteTextures), ("smp", gl.glDeleteSamplers),
                             ("buf", gl.glDeleteBuffers), ("fbo", gl.glDeleteFramebuffers),
                             ("vao", gl.glDeleteVertexArrays)):
                if self.objects[kind]:
                    fn(len(self.objects[kind]), np.array(self.objects[kind], np.uint32))
            if self.objects["query"] and hasattr(self.lib, "glDeleteQueriesEXT"):
                arr = (ctypes.c_uint * len(self.objects["query"]))(*self.objects["query"])
                self.lib.glDeleteQueriesEXT(len(self.objects["query"]), arr)
            if self._debug_cb is not None:
                self.lib.glDebugMessageCallback(None, None)
        except Exception:
            pass  # the context goes away next; its objects with it
        finally:
            self.ctx.close()


def execute(script_dir: Path, *, device: str | None = None, validation: bool = False,
            glsl: str = "glsl300es", **kw) -> Result:
    """Run the FrameScript in script_dir on OpenGL ES 3.2 with the `glsl` shader entries."""
    run = _GlesRun(Path(script_dir), device, validation, glsl)
    try:
        return run.run()
    except ExecutorError:
        raise
    except Exception as e:
        raise ExecutorError(f"gles: {type(e).__name__}: {e}") from e
    finally:
        run.close()
