// framescript_common.mjs: what every JavaScript FrameScript backend shares (docs/framescript.md).
// Environment-agnostic: no Node or DOM API here, so Node (harness/dawn/exec_dawn.mjs), the
// browser page (page.mjs) and any other page (a gallery) import the same code.
//
// Contract
//   io = { bytes(path) -> Promise<Uint8Array>, text(path) -> Promise<string> }
//        `path` is as the script writes it (absolute, or relative to the script's folder): io
//        resolves it. A failed read throws an Error whose `code` (or message) says why
//        ("ENOENT", "HTTP 404").
//   loadScript(io, target) -> Promise<Loaded>
//        reads frame.json, checks the version and every reference (checkScript), then reads
//        every blob the script names and the `target` text ("wgsl", "glsl300es", ...) of every
//        shader module a pipeline uses. Loaded = { script, W, H, blob(path) -> Uint8Array,
//        shaderText(key) -> {entry, path, code} }: synchronous from then on.
//   runFrames(runner, loaded, { onFrame(fi, rgba), onPass(where) }) -> Promise<[{frame_ms, passes}]>
//        the frame loop every backend runs: per frame the uniform / buffer rewrites
//        (runner.writeBuffer(name, bytes, where)), every pass in order
//        (runner.runPass(pass, fi, pi, where, last) -> {cpu_ms, gpu_ms}), the readback of the
//        output (runner.readOutput(texture, fi) -> Uint8Array, H x W x 4, row 0 = the top of
//        the image as on Vulkan), then runner.endFrame(fi, passTimes) (optional: fills gpu_ms
//        from timestamp queries). frame_ms runs from the rewrites to the end of the readback.
//        onPass(where) is called before each pass (a page logs it, to place console messages).
//   ScriptError / fail(msg): a failure of the script or the API, with a message that names the
//        frame / pass / draw / pipeline / resource; anything else thrown is an internal error.
//   oneLine(s): an API's multi-line message on one line (without C++ source locations).
//   tightRows(mapped, bytesPerRow, W, H): rows padded to bytesPerRow -> tightly packed.

export class ScriptError extends Error {}

export function fail(msg) {
  throw new ScriptError(msg);
}

export function oneLine(s) {
  return String(s).split('\n').map((l) => l.trim().replace(/^- /, ''))
    .filter((l) => l && !/^at .*\.(cpp|h):\d+\)?$/.test(l)).join(' ');
}

export const now = () => performance.now();

export function usagesOf(d) {
  return typeof d.usage === 'string' ? [d.usage] : [...(d.usage || [])];
}

export function workItems(p) {
  return (p.kind ?? 'render') === 'compute' ? (p.dispatches || []) : (p.draws || []);
}

export function tightRows(mapped, bytesPerRow, W, H) {
  const img = new Uint8Array(W * H * 4);
  for (let y = 0; y < H; y++) img.set(mapped.subarray(y * bytesPerRow, y * bytesPerRow + W * 4), y * W * 4);
  return img;
}

export function clearColor(c, uint, where) {
  if (!Array.isArray(c) || c.length !== 4 || !c.every((x) => typeof x === 'number')) {
    fail(`${where}: clear must be 4 numbers, not ${JSON.stringify(c)}`);
  }
  // Integer targets: the numbers are used as unsigned integers (values up to 2^32 - 1 survive).
  const [r, g, b, a] = uint ? c.map((x) => Math.max(0, Math.round(x))) : c;
  return { r, g, b, a };
}

async function read(io, kind, rel, what) {
  try {
    return await io[kind](rel);
  } catch (e) {
    fail(`${what}: cannot read ${rel}: ${(e && e.code) || oneLine(e && e.message || e)}`);
  }
}

export async function loadScript(io, target) {
  let script;
  try {
    script = JSON.parse(await io.text('frame.json'));
  } catch (e) {
    fail(`cannot read frame.json: ${(e && e.code) || oneLine(e && e.message || e)}`);
  }
  if (!script || script.version !== 1) fail(`frame.json: version ${script && script.version} (this executor reads 1)`);
  checkScript(script);
  // Every read is started at once (a page's fetches overlap); the first failure in script
  // order is the one reported.
  const wanted = new Map();   // path -> what names it first
  const want = (rel, what) => { if (rel && !wanted.has(rel)) wanted.set(rel, what); };
  for (const [name, d] of Object.entries(script.textures || {})) want(d.data, `texture '${name}'`);
  for (const [name, d] of Object.entries(script.buffers || {})) want(d.data, `buffer '${name}'`);
  for (const [fi, fr] of (script.frames || []).entries()) {
    for (const [name, rel] of Object.entries(fr.buffers || {})) want(rel, `frame ${fi} buffer '${name}'`);
    for (const p of fr.passes || []) {
      for (const [di, d] of workItems(p).entries()) {
        const item = (p.kind ?? 'render') === 'compute' ? 'dispatch' : 'draw';
        want(d.push_constants, `frame ${fi} pass '${p.name}' ${item} ${di} push_constants`);
      }
    }
  }
  const modules = script.shader_modules || {};
  const shaderKeys = [];
  for (const p of Object.values(script.pipelines || {})) {
    for (const st of ['vertex', 'fragment', 'compute']) {
      const key = p[st];
      if (!key || shaderKeys.includes(key)) continue;
      const entry = modules[key][target];
      if (!entry || !entry.path) fail(`shader module '${key}': no "${target}" entry`);
      shaderKeys.push(key);
    }
  }
  const settle = (promises) => Promise.all(promises.map((p) => p.then((v) => ({ v }), (e) => ({ e }))));
  const got = await settle([...wanted].map(([rel, what]) => read(io, 'bytes', rel, what)));
  const gotShaders = await settle(shaderKeys.map((key) => read(io, 'bytes', modules[key][target].path, `shader module '${key}'`)));
  for (const r of [...got, ...gotShaders]) if (r.e) throw r.e;
  const blobs = new Map([...wanted.keys()].map((rel, i) => [rel, got[i].v]));
  const texts = new Map(shaderKeys.map((key, i) => [key, { entry: modules[key][target],
    path: modules[key][target].path, code: new TextDecoder().decode(gotShaders[i].v) }]));
  return {
    script, W: script.width, H: script.height,
    blob: (rel) => blobs.get(rel),
    shaderText: (key) => texts.get(key),
  };
}

export async function runFrames(runner, loaded, { onFrame = null, onPass = null } = {}) {
  const { script, W, H } = loaded;
  const textures = script.textures || {};
  const timings = [];
  for (let fi = 0; fi < script.frames.length; fi++) {
    const fr = { ...script.frames[fi], passes: script.frames[fi].passes || [] };
    const tf = now();
    for (const [name, rel] of Object.entries(fr.buffers || {})) {
      runner.writeBuffer(name, loaded.blob(rel), `frame ${fi} buffer '${name}'`);
    }
    const ot = textures[fr.output];
    if (ot.width !== W || ot.height !== H) fail(`frame ${fi}: output '${fr.output}' is ${ot.width}x${ot.height}, frame is ${W}x${H}`);
    const passTimes = [];
    for (let pi = 0; pi < fr.passes.length; pi++) {
      const p = fr.passes[pi];
      if (onPass) onPass(`frame ${fi} pass '${p.name}'`);
      const t = await runner.runPass(p, fi, pi, `frame ${fi} pass '${p.name}'`, pi === fr.passes.length - 1);
      passTimes.push({ name: p.name, gpu_ms: t.gpu_ms ?? null, cpu_ms: t.cpu_ms });
    }
    const img = await runner.readOutput(fr.output, fi);
    const frameMs = now() - tf;
    if (onFrame) await onFrame(fi, img);
    if (runner.endFrame) await runner.endFrame(fi, passTimes);
    timings.push({ frame_ms: frameMs, passes: passTimes });
  }
  return timings;
}

// Every name resolved and every shape checked before any GPU work, so a broken script fails
// with the frame / pass / draw and the name at fault.
export function checkScript(s) {
  const textures = s.textures || {}, samplers = s.samplers || {}, buffers = s.buffers || {};
  const modules = s.shader_modules || {}, pipelines = s.pipelines || {}, frames = s.frames || [];
  const tableName = (t) => (t === textures ? 'texture' : t === samplers ? 'sampler'
    : t === buffers ? 'buffer' : t === pipelines ? 'pipeline' : 'shader module');
  const need = (table, name, what) => {
    if (!(name in table)) {
      const known = Object.keys(table).sort().join(', ') || 'none';
      fail(`${what}: unknown ${tableName(table)} '${name}' (known: ${known})`);
    }
  };
  if (!Number.isInteger(s.width) || !Number.isInteger(s.height) || s.width < 1 || s.height < 1) {
    fail(`frame.json: width/height ${s.width}x${s.height}`);
  }
  for (const [name, p] of Object.entries(pipelines)) {
    const stages = p.compute ? ['compute'] : ['vertex', 'fragment'];
    for (const st of stages) {
      if (!p[st]) continue;
      need(modules, p[st], `pipeline '${name}' ${st}`);
      if (modules[p[st]].stage && modules[p[st]].stage !== st) {
        fail(`pipeline '${name}': module '${p[st]}' is a ${modules[p[st]].stage} shader, used as ${st}`);
      }
    }
    if (!p.compute && !p.vertex) fail(`pipeline '${name}': no vertex shader module`);
  }
  if (!frames.length) fail('frame.json: no frames');
  frames.forEach((fr, fi) => {
    for (const b of Object.keys(fr.buffers || {})) need(buffers, b, `frame ${fi} buffers`);
    need(textures, fr.output, `frame ${fi} output`);
    if (textures[fr.output].format !== 'rgba8unorm') {
      fail(`texture '${fr.output}': output must be rgba8unorm, not ${textures[fr.output].format}`);
    }
    (fr.passes || []).forEach((p, pi) => {
      const where = `frame ${fi} pass '${p.name ?? pi}'`;
      const kind = p.kind ?? 'render';
      if (kind !== 'render' && kind !== 'compute') fail(`${where}: unknown pass kind '${kind}'`);
      const compute = kind === 'compute';
      (p.color || []).forEach((c, ci) => need(textures, c.texture, `${where} color ${ci}`));
      if (p.depth) need(textures, p.depth.texture, `${where} depth`);
      const items = compute ? (p.dispatches || []) : (p.draws || []);
      items.forEach((d, di) => {
        const w = `${where} ${compute ? 'dispatch' : 'draw'} ${di}`;
        need(pipelines, d.pipeline, w);
        const pl = pipelines[d.pipeline];
        if (!!pl.compute !== compute) {
          fail(`${w}: pipeline '${d.pipeline}' is a ${pl.compute ? 'compute' : 'render'} pipeline`);
        }
        if (compute) {
          if (!Array.isArray(d.groups) || d.groups.length !== 3 || !d.groups.every((g) => Number.isInteger(g) && g >= 0)) {
            fail(`${w}: groups must be [x, y, z] non-negative integers`);
          }
        } else {
          if (d.vertex_buffer) need(buffers, d.vertex_buffer, `${w} vertex_buffer`);
          if (d.index_buffer) need(buffers, d.index_buffer, `${w} index_buffer`);
          if (!Number.isInteger(d.count) || d.count < 0) fail(`${w}: count must be a non-negative integer`);
          if (!!pl.vertex_layout !== !!d.vertex_buffer) {
            fail(`${w}: pipeline '${d.pipeline}' ` + (pl.vertex_layout ? 'has a vertex layout but the draw has no vertex buffer'
              : 'has no vertex layout but the draw binds a vertex buffer'));
          }
          const passColors = (p.color || []).map((c) => textures[c.texture].format);
          const pipeColors = (pl.color || []).map((c) => c.format);
          if (passColors.join() !== pipeColors.join()) {
            fail(`${w}: pipeline '${d.pipeline}' writes colour formats [${pipeColors}], the pass has attachments [${passColors}]`);
          }
          const passDepth = p.depth ? textures[p.depth.texture].format : null;
          const pipeDepth = pl.depth ? (pl.depth.format || 'depth32float') : null;
          if (passDepth !== pipeDepth) {
            fail(`${w}: pipeline '${d.pipeline}' has depth ${pipeDepth}, the pass has depth attachment ${passDepth}`);
          }
        }
        for (const b of d.bindings || []) {
          const table = { uniform_buffer: buffers, storage_buffer: buffers, texture: textures,
            storage_texture: textures, sampler: samplers }[b.kind];
          if (!table) fail(`${w}: binding set ${b.set} binding ${b.binding}: unknown kind '${b.kind}'`);
          need(table, b.resource, `${w} set ${b.set} binding ${b.binding}`);
        }
      });
    });
  });
}
