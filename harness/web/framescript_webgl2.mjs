// framescript_webgl2.mjs: the WebGL 2 FrameScript interpreter (docs/framescript.md), for the
// chromium-webgl2 runtime (page.mjs) and any page that renders the shipped GLSL ES 3.00 (a
// gallery). No Node API here; the GL context comes from the caller.
//
// Contract
//   openContext(canvas) -> { gl, renderer, vendor, version, extensions }
//       a WebGL 2 context on `canvas` (an OffscreenCanvas or a <canvas>) with antialias,
//       depth and stencil off (every pass renders into framebuffer objects; the canvas's own
//       framebuffer is only for presentFrame). `renderer` is WEBGL_debug_renderer_info's
//       UNMASKED_RENDERER_WEBGL where the browser exposes it.
//   createRunner(gl, loaded, { target = 'glsl300es' }) -> runner
//       builds every texture, sampler, buffer, program and vertex array of the loaded script
//       (framescript_common.loadScript(io, 'glsl300es')). The runner implements the interface
//       runFrames needs (writeBuffer, runPass, readOutput) and has runner.pipelineCreateMs,
//       runner.messages (shader compiler / linker warnings: info logs of programs that did
//       compile), runner.framebufferOf(texture) -> WebGLFramebuffer, runner.destroy().
//   execute(gl, loaded, { target, onFrame, onPass }) -> Promise<{ timings,
//       validation_messages, runner }>: createRunner + runFrames (onFrame(fi, rgba) gets each
//       frame's H x W x 4 bytes, row 0 = the top; onPass(where) before each pass).
//   presentFrame(runner, name, gl): after a frame, blits output texture `name` into the
//       canvas's framebuffer, flipped so the canvas shows row 0 at its top.
//
// Semantics: those of harness/toonflect_harness/exec_gles.py (its top comment), in WebGL 2:
// * the GLSL ES text is compiled exactly as shipped (naga's GLSL writer, `#version 300 es`);
// * uniform blocks are bound by name: each `uniform_blocks[].name` of the module entry (the
//   block name, its instance name, or naga's single member `_group_0_binding_0_fs`) ->
//   uniformBlockBinding to one binding point per (set, binding);
// * combined samplers by name (`samplers[].name`): a texture unit per (texture, sampler) pair,
//   with the texture at `texture` [set, binding] and a sampler object for `sampler`
//   [set, binding] (null or absent: no sampler object; the texture's nearest / clamp apply);
// * push constants: naga's struct uniform `push_constant.name`, each member set with uniform*
//   from the draw's push_constants bytes at its offset;
// * vertex attributes at the FrameScript's locations (naga writes layout(location)).
// Orientation: naga keeps Vulkan's clip-space y, so GL window y = the Vulkan framebuffer row:
// every pass renders into a framebuffer object, readPixels row 0 (GL's y = 0) is Vulkan row 0
// (the top), texture row 0 is v = 0: nothing is flipped. The one change is winding: Vulkan's
// counter-clockwise is clockwise in GL's y-up window, so front_face "ccw" -> frontFace(CW).
// (WebGL's readPixels of the canvas's own framebuffer is bottom-up too; it is never read.)
// Per-attachment blend state and write masks need OES_draw_buffers_indexed (ANGLE has it);
// without it a pipeline whose attachments differ is an error. Blending is off for integer
// attachments. WebGL 2 has no base-instance draws: a first_instance other than 0 is an error,
// as on GLES. No compute passes and no storage resources (WebGL 2 has none).
// Timings: cpu_ms is the time of the pass up to gl.finish(); gpu_ms is null (headless
// Chromium offers no EXT_disjoint_timer_query_webgl2); frame_ms as runFrames counts it;
// pipeline_create_ms is every compile and link (with their status queries). Any GL error
// (getError after the clears and after each draw) fails the pass that made it.

import { fail, now, usagesOf, runFrames } from './framescript_common.mjs';

const GL = WebGL2RenderingContext;
const TEX = {   // format -> internal format, format, type, bytes per texel, typed array
  rgba8unorm: [GL.RGBA8, GL.RGBA, GL.UNSIGNED_BYTE, 4, Uint8Array],
  r32uint: [GL.R32UI, GL.RED_INTEGER, GL.UNSIGNED_INT, 4, Uint32Array],
  rg32uint: [GL.RG32UI, GL.RG_INTEGER, GL.UNSIGNED_INT, 8, Uint32Array],
  depth32float: [GL.DEPTH_COMPONENT32F, GL.DEPTH_COMPONENT, GL.FLOAT, 4, Float32Array],
};
const ATTR = {  // format -> components, type, normalized, integer
  float32: [1, GL.FLOAT, false, false], float32x2: [2, GL.FLOAT, false, false],
  float32x3: [3, GL.FLOAT, false, false], float32x4: [4, GL.FLOAT, false, false],
  uint32: [1, GL.UNSIGNED_INT, false, true], uint32x2: [2, GL.UNSIGNED_INT, false, true],
  uint32x3: [3, GL.UNSIGNED_INT, false, true], uint32x4: [4, GL.UNSIGNED_INT, false, true],
  sint32: [1, GL.INT, false, true], sint32x2: [2, GL.INT, false, true],
  sint32x3: [3, GL.INT, false, true], sint32x4: [4, GL.INT, false, true],
  unorm8x4: [4, GL.UNSIGNED_BYTE, true, false], unorm8x2: [2, GL.UNSIGNED_BYTE, true, false],
};
const FACTOR = { zero: GL.ZERO, one: GL.ONE, 'src-alpha': GL.SRC_ALPHA,
  'one-minus-src-alpha': GL.ONE_MINUS_SRC_ALPHA, 'dst-alpha': GL.DST_ALPHA,
  'one-minus-dst-alpha': GL.ONE_MINUS_DST_ALPHA, src: GL.SRC_COLOR, 'one-minus-src': GL.ONE_MINUS_SRC_COLOR,
  dst: GL.DST_COLOR, 'one-minus-dst': GL.ONE_MINUS_DST_COLOR };
const OP = { add: GL.FUNC_ADD, max: GL.MAX, min: GL.MIN, subtract: GL.FUNC_SUBTRACT,
  'reverse-subtract': GL.FUNC_REVERSE_SUBTRACT };
const DEPTH = { less: GL.LESS, 'less-equal': GL.LEQUAL, always: GL.ALWAYS, greater: GL.GREATER,
  'greater-equal': GL.GEQUAL, equal: GL.EQUAL, never: GL.NEVER, 'not-equal': GL.NOTEQUAL };
const TOPOLOGY = { 'triangle-list': GL.TRIANGLES, 'triangle-strip': GL.TRIANGLE_STRIP,
  'line-list': GL.LINES, 'line-strip': GL.LINE_STRIP, 'point-list': GL.POINTS };
const ADDRESS = { clamp: GL.CLAMP_TO_EDGE, repeat: GL.REPEAT, mirror: GL.MIRRORED_REPEAT };
const FILTER = { nearest: GL.NEAREST, linear: GL.LINEAR };
// push constant member type (manifest spelling) -> [uniform setter, typed array, count]
const PUSH = { 'mat4x4<f32>': ['uniformMatrix4fv', Float32Array, 16] };
for (const n of [1, 2, 3, 4]) {
  for (const [t, c, A] of [['f32', 'f', Float32Array], ['i32', 'i', Int32Array], ['u32', 'ui', Uint32Array]]) {
    PUSH[n > 1 ? `vec${n}<${t}>` : t] = [`uniform${n}${c}v`, A, n];
  }
}
const GL_ERRORS = { 0x500: 'INVALID_ENUM', 0x501: 'INVALID_VALUE', 0x502: 'INVALID_OPERATION',
  0x505: 'OUT_OF_MEMORY', 0x506: 'INVALID_FRAMEBUFFER_OPERATION', 0x9242: 'CONTEXT_LOST_WEBGL' };

function lookup(table, key, what) {
  if (!(key in table)) fail(`unsupported ${what} ${JSON.stringify(key)} (supported: ${Object.keys(table).sort().join(', ')})`);
  return table[key];
}

// naga writes `layout(std140) uniform Object_block_0Fragment { Object _group_0_binding_0_fs; };`:
// a block without an instance name whose one member carries the group/binding name.
const BLOCK = /uniform\s+(\w+)\s*\{([^}]*)\}\s*(\w*)\s*;/g;

function blockNames(src) {
  const names = new Map();
  for (const m of src.matchAll(BLOCK)) {
    const [, block, body, inst] = m;
    names.set(block, block);
    if (inst) names.set(inst, block);
    const members = body.split(';').filter((d) => d.trim()).map((d) => d.trim().split(/\s+/).pop().split('[')[0]);
    if (members.length === 1 && !names.has(members[0])) names.set(members[0], block);
  }
  return names;
}

export function openContext(canvas) {
  const gl = canvas.getContext('webgl2', { antialias: false, depth: false, stencil: false,
    alpha: true, premultipliedAlpha: false, preserveDrawingBuffer: true, powerPreference: 'high-performance' });
  if (!gl) fail('no WebGL 2 context (canvas.getContext("webgl2") returned null)');
  const dbg = gl.getExtension('WEBGL_debug_renderer_info');
  return {
    gl,
    renderer: dbg ? gl.getParameter(dbg.UNMASKED_RENDERER_WEBGL) : gl.getParameter(gl.RENDERER),
    vendor: dbg ? gl.getParameter(dbg.UNMASKED_VENDOR_WEBGL) : gl.getParameter(gl.VENDOR),
    version: gl.getParameter(gl.VERSION),
    extensions: gl.getSupportedExtensions() || [],
  };
}

export function createRunner(gl, loaded, { target = 'glsl300es' } = {}) {
  const { script, W, H } = loaded;
  const textures = script.textures || {}, samplers = script.samplers || {};
  const buffers = script.buffers || {}, pipelines = script.pipelines || {};
  const messages = [];
  const objects = [];
  const keep = (kind, o) => (objects.push([kind, o]), o);
  const check = (what) => {
    const e = gl.getError();
    if (e) fail(`GL error ${GL_ERRORS[e] || `0x${e.toString(16)}`} after ${what}`);
  };
  const indexed = gl.getExtension('OES_draw_buffers_indexed');
  gl.disable(gl.DITHER);
  gl.pixelStorei(gl.UNPACK_ALIGNMENT, 1);
  gl.pixelStorei(gl.PACK_ALIGNMENT, 1);

  // --- textures (WebGL zero-fills storage: no upload without data)
  const glTextures = {};
  for (const [name, t] of Object.entries(textures)) {
    const [ifmt, fmt, typ, bpp, Arr] = lookup(TEX, t.format, `texture format of '${name}'`);
    if (t.storage) fail(`texture '${name}': storage textures need compute shaders, which WebGL 2 has not`);
    const bind = t.cube ? gl.TEXTURE_CUBE_MAP : gl.TEXTURE_2D;
    const faces = t.cube ? 6 : 1;
    const tex = keep('texture', gl.createTexture());
    gl.bindTexture(bind, tex);
    gl.texStorage2D(bind, 1, ifmt, t.width, t.height);
    // complete without a sampler object (integer and depth textures need nearest)
    gl.texParameteri(bind, gl.TEXTURE_MIN_FILTER, gl.NEAREST);
    gl.texParameteri(bind, gl.TEXTURE_MAG_FILTER, gl.NEAREST);
    gl.texParameteri(bind, gl.TEXTURE_WRAP_S, gl.CLAMP_TO_EDGE);
    gl.texParameteri(bind, gl.TEXTURE_WRAP_T, gl.CLAMP_TO_EDGE);
    gl.texParameteri(bind, gl.TEXTURE_MAX_LEVEL, 0);
    if (t.data) {
      const bytes = loaded.blob(t.data);
      const face = t.width * t.height * bpp;
      if (bytes.length !== faces * face) {
        fail(`texture '${name}': data is ${bytes.length} bytes, ${t.format} ${t.width}x${t.height}` +
          `${faces === 6 ? ' x 6 faces' : ''} needs ${faces * face}`);
      }
      // FrameScript rows are top to bottom, row 0 = v 0; GL's first row is t 0: as is.
      const copy = bytes.slice();   // aligned for the typed array
      for (let i = 0; i < faces; i++) {
        gl.texSubImage2D(faces === 6 ? gl.TEXTURE_CUBE_MAP_POSITIVE_X + i : gl.TEXTURE_2D, 0, 0, 0,
          t.width, t.height, fmt, typ, new Arr(copy.buffer, i * face, face / Arr.BYTES_PER_ELEMENT));
      }
    }
    check(`creating texture '${name}'`);
    glTextures[name] = { tex, bind };
  }
  // --- samplers
  const glSamplers = {};
  for (const [name, s] of Object.entries(samplers)) {
    const f = lookup(FILTER, s.filter ?? 'nearest', `filter of sampler '${name}'`);
    const a = lookup(ADDRESS, s.address ?? 'clamp', `address of sampler '${name}'`);
    const smp = keep('sampler', gl.createSampler());
    gl.samplerParameteri(smp, gl.TEXTURE_MIN_FILTER, f);
    gl.samplerParameteri(smp, gl.TEXTURE_MAG_FILTER, f);
    for (const w of [gl.TEXTURE_WRAP_S, gl.TEXTURE_WRAP_T, gl.TEXTURE_WRAP_R]) gl.samplerParameteri(smp, w, a);
    check(`creating sampler '${name}'`);
    glSamplers[name] = smp;
  }
  // --- buffers. WebGL 2: a buffer that was once an ELEMENT_ARRAY_BUFFER can never be bound to
  // another target (nor the other way round), so index buffers are written through that target
  // (with no vertex array bound), every other buffer through COPY_WRITE_BUFFER.
  const glBuffers = {};
  const targetOf = (name) => (usagesOf(buffers[name]).includes('index') ? gl.ELEMENT_ARRAY_BUFFER : gl.COPY_WRITE_BUFFER);
  for (const [name, b] of Object.entries(buffers)) {
    const us = usagesOf(b);
    for (const u of us) if (!['vertex', 'index', 'uniform'].includes(u)) fail(`buffer '${name}': unsupported usage ${u} (WebGL 2 has vertex, index and uniform buffers)`);
    if (us.includes('index') && us.length > 1) fail(`buffer '${name}': an index buffer cannot also be ${us.filter((u) => u !== 'index').join(', ')} in WebGL 2`);
    const data = b.data ? loaded.blob(b.data) : new Uint8Array(0);
    const size = Math.max(b.size ?? data.length, data.length, 4);
    const init = new Uint8Array(size);
    init.set(data);
    const buf = keep('buffer', gl.createBuffer());
    gl.bindVertexArray(null);
    gl.bindBuffer(targetOf(name), buf);
    gl.bufferData(targetOf(name), init, us.includes('uniform') ? gl.DYNAMIC_DRAW : gl.STATIC_DRAW);
    gl.bindBuffer(targetOf(name), null);
    check(`creating buffer '${name}'`);
    glBuffers[name] = { buf, size };
  }
  function writeBuffer(name, bytes, where) {
    const { buf, size } = glBuffers[name];
    if (bytes.length > size) fail(`${where}: rewrite of ${bytes.length} bytes exceeds size ${size}`);
    gl.bindVertexArray(null);
    gl.bindBuffer(targetOf(name), buf);
    gl.bufferSubData(targetOf(name), 0, bytes);
    gl.bindBuffer(targetOf(name), null);
    check(`rewriting buffer '${name}'`);
  }

  // --- programs: compile and link, then bind by name from the module entries
  const t0 = now();
  const shaders = new Map();
  function compile(key) {
    if (shaders.has(key)) return shaders.get(key);
    const m = script.shader_modules[key];
    const { entry, path, code } = loaded.shaderText(key);
    const stage = { vertex: gl.VERTEX_SHADER, fragment: gl.FRAGMENT_SHADER }[m.stage];
    if (!stage) fail(`shader module '${key}': stage ${m.stage} is not supported (vertex and fragment only)`);
    const sh = keep('shader', gl.createShader(stage));
    gl.shaderSource(sh, code);
    gl.compileShader(sh);
    const log = (gl.getShaderInfoLog(sh) || '').trim();
    if (!gl.getShaderParameter(sh, gl.COMPILE_STATUS)) {
      fail(`compiling ${target} shader '${key}' (${path}) failed: ${log.replace(/\s*\n\s*/g, ' | ') || '(no log)'}`);
    }
    if (log) messages.push(`shader module '${key}' (${path}): ${log.replace(/\s*\n\s*/g, ' | ')}`);
    const s = { sh, entry, path, code };
    shaders.set(key, s);
    return s;
  }
  const programs = {};
  for (const [pname, p] of Object.entries(pipelines)) {
    if (p.compute) fail(`pipeline '${pname}': compute pipelines need compute shaders, which WebGL 2 has not`);
    if (!p.fragment) fail(`pipeline '${pname}': no fragment shader module`);
    const vs = compile(p.vertex), fs = compile(p.fragment);
    const prog = keep('program', gl.createProgram());
    gl.attachShader(prog, vs.sh);
    gl.attachShader(prog, fs.sh);
    gl.linkProgram(prog);
    if (!gl.getProgramParameter(prog, gl.LINK_STATUS)) {
      fail(`linking pipeline '${pname}' (${vs.path} + ${fs.path}) failed: ${(gl.getProgramInfoLog(prog) || '').trim().replace(/\s*\n\s*/g, ' | ')}`);
    }
    gl.useProgram(prog);
    const points = new Map(), units = new Map(), push = [];
    for (const { entry, path, code } of [vs, fs]) {
      const pc = entry.push_constant;
      for (const m of (pc && pc.members) || []) {
        if (!PUSH[m.type]) fail(`pipeline '${pname}': push constant member '${m.name}' has type ${m.type}, not one of ${Object.keys(PUSH).join(', ')}`);
        const loc = gl.getUniformLocation(prog, `${pc.name}.${m.name}`);
        if (loc !== null) push.push([loc, m.type, m.offset | 0]);
      }
      const blocks = blockNames(code);
      for (const ub of entry.uniform_blocks || []) {
        const block = blocks.get(ub.name);
        if (block === undefined) {
          fail(`pipeline '${pname}': no uniform block '${ub.name}' is declared in ${path} (blocks: ${[...new Set(blocks.values())].sort().join(', ')})`);
        }
        const idx = gl.getUniformBlockIndex(prog, block);
        if (idx === gl.INVALID_INDEX) continue;   // declared but not active
        const sb = `${ub.set}/${ub.binding}`;
        if (!points.has(sb)) points.set(sb, points.size);
        gl.uniformBlockBinding(prog, idx, points.get(sb));
      }
      for (const s of entry.samplers || []) {
        if (!new RegExp(`\\b${s.name}\\b`).test(code)) fail(`pipeline '${pname}': sampler '${s.name}' is not declared in ${path}`);
        const loc = gl.getUniformLocation(prog, s.name);
        if (loc === null) continue;
        const key = `${s.texture.join('/')}|${s.sampler == null ? '-' : s.sampler.join('/')}`;
        if (!units.has(key)) units.set(key, { unit: units.size, tex: s.texture.join('/'), smp: s.sampler == null ? null : s.sampler.join('/') });
        gl.uniform1i(loc, units.get(key).unit);
      }
    }
    gl.useProgram(null);
    check(`linking pipeline '${pname}'`);
    programs[pname] = { prog, points: [...points.entries()], units: [...units.values()], push };
  }
  const pipelineCreateMs = now() - t0;

  // --- framebuffers (one per set of attachments) and vertex arrays (one per pipeline + buffers)
  const fbos = new Map();
  function framebuffer(p, where) {
    const key = JSON.stringify([(p.color || []).map((c) => c.texture), p.depth ? p.depth.texture : null]);
    if (fbos.has(key)) return fbos.get(key);
    const fbo = keep('framebuffer', gl.createFramebuffer());
    gl.bindFramebuffer(gl.FRAMEBUFFER, fbo);
    let size = null;
    (p.color || []).forEach((c, i) => {
      gl.framebufferTexture2D(gl.FRAMEBUFFER, gl.COLOR_ATTACHMENT0 + i, gl.TEXTURE_2D, glTextures[c.texture].tex, 0);
      size ??= [textures[c.texture].width, textures[c.texture].height];
    });
    if (p.depth) {
      gl.framebufferTexture2D(gl.FRAMEBUFFER, gl.DEPTH_ATTACHMENT, gl.TEXTURE_2D, glTextures[p.depth.texture].tex, 0);
      size ??= [textures[p.depth.texture].width, textures[p.depth.texture].height];
    }
    const n = (p.color || []).length;
    gl.drawBuffers(n ? [...Array(n).keys()].map((i) => gl.COLOR_ATTACHMENT0 + i) : [gl.NONE]);
    const status = gl.checkFramebufferStatus(gl.FRAMEBUFFER);
    if (status !== gl.FRAMEBUFFER_COMPLETE) fail(`${where}: framebuffer incomplete (0x${status.toString(16)})`);
    const f = { fbo, size: size ?? [W, H] };
    fbos.set(key, f);
    return f;
  }
  const vaos = new Map();
  function vertexArray(pname, vb, ib) {
    const key = `${pname}|${vb}|${ib}`;
    if (vaos.has(key)) return vaos.get(key);
    const vao = keep('vertexArray', gl.createVertexArray());
    gl.bindVertexArray(vao);
    const layout = pipelines[pname].vertex_layout;
    if (layout) {
      gl.bindBuffer(gl.ARRAY_BUFFER, glBuffers[vb].buf);
      for (const a of layout.attributes) {
        const [n, typ, norm, integer] = lookup(ATTR, a.format, 'vertex format');
        gl.enableVertexAttribArray(a.location);
        if (integer) gl.vertexAttribIPointer(a.location, n, typ, layout.stride, a.offset);
        else gl.vertexAttribPointer(a.location, n, typ, norm, layout.stride, a.offset);
      }
      gl.bindBuffer(gl.ARRAY_BUFFER, null);
    }
    if (ib) gl.bindBuffer(gl.ELEMENT_ARRAY_BUFFER, glBuffers[ib].buf);
    gl.bindVertexArray(null);
    vaos.set(key, vao);
    return vao;
  }

  function setPipelineState(pname, nTargets, where) {
    const pipe = pipelines[pname];
    const depth = pipe.depth;
    if (depth) {
      gl.enable(gl.DEPTH_TEST);
      gl.depthFunc(lookup(DEPTH, depth.test ?? 'less', 'depth test'));
      gl.depthMask(depth.write ?? true);
    } else {
      gl.disable(gl.DEPTH_TEST);
      gl.depthMask(false);
    }
    const cull = pipe.cull ?? 'none';
    if (cull === 'none') gl.disable(gl.CULL_FACE);
    else {
      gl.enable(gl.CULL_FACE);
      gl.cullFace(lookup({ back: gl.BACK, front: gl.FRONT }, cull, 'cull mode'));
    }
    // Vulkan's counter-clockwise is clockwise in GL's y-up window (see the top comment).
    gl.frontFace(lookup({ ccw: gl.CW, cw: gl.CCW }, pipe.front_face ?? 'ccw', 'front face'));
    const colors = pipe.color || [];
    if (colors.length !== nTargets) fail(`${where}: pipeline '${pname}' has ${colors.length} colour targets, the pass ${nTargets}`);
    const states = colors.map((c) => {
      const b = c.blend && (c.format ?? 'rgba8unorm') === 'rgba8unorm' ? c.blend : null;
      const mask = [...'rgba'].map((ch) => (c.write_mask ?? 'rgba').includes(ch));
      if (!b) return { on: false, mask };
      return { on: true, mask, eq: [lookup(OP, b.color.op, 'blend op'), lookup(OP, b.alpha.op, 'blend op')],
        fn: [lookup(FACTOR, b.color.src ?? 'one', 'blend factor'), lookup(FACTOR, b.color.dst ?? 'zero', 'blend factor'),
          lookup(FACTOR, b.alpha.src ?? 'one', 'blend factor'), lookup(FACTOR, b.alpha.dst ?? 'zero', 'blend factor')] };
    });
    if (indexed) {
      states.forEach((s, i) => {
        if (s.on) {
          indexed.enableiOES(gl.BLEND, i);
          indexed.blendEquationSeparateiOES(i, ...s.eq);
          indexed.blendFuncSeparateiOES(i, ...s.fn);
        } else indexed.disableiOES(gl.BLEND, i);
        indexed.colorMaskiOES(i, ...s.mask);
      });
    } else if (states.length) {
      if (states.some((s) => JSON.stringify(s) !== JSON.stringify(states[0]))) {
        fail(`${where}: pipeline '${pname}' has different blend states or write masks per colour target, which WebGL 2 needs OES_draw_buffers_indexed for`);
      }
      const s = states[0];
      if (s.on) {
        gl.enable(gl.BLEND);
        gl.blendEquationSeparate(...s.eq);
        gl.blendFuncSeparate(...s.fn);
      } else gl.disable(gl.BLEND);
      gl.colorMask(...s.mask);
    }
  }

  function bindResources(pr, d, pname, where) {
    const table = new Map((d.bindings || []).map((b) => [`${b.set}/${b.binding}`, b]));
    const get = (sb, kind) => {
      const b = table.get(sb);
      const [s, n] = sb.split('/');
      if (!b) fail(`${where}: pipeline '${pname}' needs set ${s} binding ${n}, the draw binds nothing there`);
      if (b.kind !== kind) fail(`${where}: set ${s} binding ${n} is a ${kind} in the shader, the draw binds a ${b.kind}`);
      return b.resource;
    };
    for (const [sb, point] of pr.points) gl.bindBufferBase(gl.UNIFORM_BUFFER, point, glBuffers[get(sb, 'uniform_buffer')].buf);
    for (const u of pr.units) {
      const t = glTextures[get(u.tex, 'texture')];
      gl.activeTexture(gl.TEXTURE0 + u.unit);
      gl.bindTexture(t.bind, t.tex);
      gl.bindSampler(u.unit, u.smp == null ? null : glSamplers[get(u.smp, 'sampler')]);
    }
    gl.activeTexture(gl.TEXTURE0);
    if (pr.push.length) {
      if (!d.push_constants) fail(`${where}: pipeline '${pname}' has push constants; the draw gives no "push_constants" blob`);
      const data = loaded.blob(d.push_constants);
      for (const [loc, ty, off] of pr.push) {
        const [fn, Arr, n] = PUSH[ty];
        if (off + 4 * n > data.length) fail(`${where}: push_constants has ${data.length} bytes, a ${ty} member at offset ${off} needs ${off + 4 * n}`);
        const vals = new Arr(data.slice(off, off + 4 * n).buffer);
        if (fn === 'uniformMatrix4fv') gl.uniformMatrix4fv(loc, false, vals);
        else gl[fn](loc, vals);
      }
    }
  }

  function runPass(p, fi, pi, where) {
    if ((p.kind ?? 'render') !== 'render') fail(`${where}: compute passes need compute shaders, which WebGL 2 has not`);
    const tp = now();
    const { fbo, size } = framebuffer(p, where);
    gl.bindFramebuffer(gl.FRAMEBUFFER, fbo);
    gl.viewport(0, 0, size[0], size[1]);
    // Clears obey the masks: open them all first.
    gl.disable(gl.SCISSOR_TEST);
    (p.color || []).forEach((_, i) => (indexed ? indexed.colorMaskiOES(i, true, true, true, true) : gl.colorMask(true, true, true, true)));
    gl.depthMask(true);
    (p.color || []).forEach((c, i) => {
      if (c.clear == null) return;
      const v = [...c.clear, 0, 0, 0, 0].slice(0, 4);
      if (textures[c.texture].format.endsWith('uint')) gl.clearBufferuiv(gl.COLOR, i, new Uint32Array(v.map((x) => Math.max(0, Math.round(x)))));
      else gl.clearBufferfv(gl.COLOR, i, new Float32Array(v));
    });
    if (p.depth && p.depth.clear != null) gl.clearBufferfv(gl.DEPTH, 0, new Float32Array([p.depth.clear]));
    check(`${where}: clears`);
    (p.draws || []).forEach((d, di) => {
      const w = `${where} draw ${di}`;
      const pr = programs[d.pipeline];
      setPipelineState(d.pipeline, (p.color || []).length, w);
      gl.useProgram(pr.prog);
      bindResources(pr, d, d.pipeline, w);
      gl.bindVertexArray(vertexArray(d.pipeline, d.vertex_buffer, d.index_buffer));
      const mode = lookup(TOPOLOGY, pipelines[d.pipeline].topology ?? 'triangle-list', 'topology');
      if (d.index_buffer) gl.drawElements(mode, d.count, gl.UNSIGNED_INT, 0);
      else {
        if (d.first_instance) fail(`${w}: first_instance ${d.first_instance}: WebGL 2 has no base-instance draws (gl_InstanceID starts at 0)`);
        gl.drawArraysInstanced(mode, d.first_vertex ?? 0, d.count, d.instance_count ?? 1);
      }
      gl.bindVertexArray(null);
      check(`${w} (pipeline '${d.pipeline}')`);
    });
    gl.finish();
    return { cpu_ms: now() - tp, gpu_ms: null };
  }

  let readFbo = null;
  function framebufferOf(name) {
    readFbo ??= keep('framebuffer', gl.createFramebuffer());
    gl.bindFramebuffer(gl.READ_FRAMEBUFFER, readFbo);
    gl.framebufferTexture2D(gl.READ_FRAMEBUFFER, gl.COLOR_ATTACHMENT0, gl.TEXTURE_2D, glTextures[name].tex, 0);
    gl.readBuffer(gl.COLOR_ATTACHMENT0);
    return readFbo;
  }
  function readOutput(name, fi) {
    framebufferOf(name);
    const img = new Uint8Array(W * H * 4);
    gl.readPixels(0, 0, W, H, gl.RGBA, gl.UNSIGNED_BYTE, img);
    gl.bindFramebuffer(gl.READ_FRAMEBUFFER, null);
    check(`frame ${fi} readback of '${name}'`);
    // GL window row 0 is Vulkan framebuffer row 0 (top comment): rows used as they are.
    return img;
  }

  return {
    pipelineCreateMs, messages, framebufferOf, size: [W, H],
    writeBuffer, runPass: async (...a) => runPass(...a), readOutput: async (...a) => readOutput(...a),
    destroy: () => {
      for (const [kind, o] of objects.reverse()) gl[`delete${kind[0].toUpperCase()}${kind.slice(1)}`](o);
      objects.length = 0;
    },
  };
}

export async function execute(gl, loaded, { target = 'glsl300es', onFrame = null, onPass = null } = {}) {
  const runner = createRunner(gl, loaded, { target });
  const frames = await runFrames(runner, loaded, { onFrame, onPass });
  return { timings: { pipeline_create_ms: runner.pipelineCreateMs, frames },
    validation_messages: [...runner.messages], runner };
}

export function presentFrame(runner, name, gl) {
  const { width: cw, height: ch } = gl.canvas;
  const [w, h] = runner.size;
  runner.framebufferOf(name);
  gl.bindFramebuffer(gl.DRAW_FRAMEBUFFER, null);
  // The image's row 0 is its top; the canvas framebuffer's row 0 is its bottom: flip.
  gl.blitFramebuffer(0, 0, w, h, 0, ch, cw, 0, gl.COLOR_BUFFER_BIT, gl.NEAREST);
  gl.bindFramebuffer(gl.READ_FRAMEBUFFER, null);
}
