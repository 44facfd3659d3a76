// exec_dawn.mjs: runs one FrameScript (docs/framescript.md) on WebGPU through Dawn
// (npm `webgpu` 0.6.2, Dawn for Node), for the `dawn-wgsl` runtime.
//
//   node exec_dawn.mjs SCRIPT_DIR OUT_DIR [--backend=opengles|vulkan] [--adapter=SUBSTRING]
//                                         [--validation]
//
// Writes OUT_DIR/frame_<i>.rgba (H x W x 4 bytes, row 0 = top of the image, as on Vulkan) for
// each frame and OUT_DIR/result.json:
//   {device, backend, feature_level, timings: {pipeline_create_ms, frames: [{frame_ms,
//    passes: [{name, gpu_ms|null, cpu_ms}]}]}, startup: {...}, wgsl_rewrites: [...],
//    validation_messages: [...]}   (WGSL compilation warnings, bindings the WGSL lacks)
// --validation is recorded in result.json; WebGPU validation itself is always on in Dawn and
// any validation error fails the run. `--probe` only opens the device and prints its name.
// On any failure: exit code 1 and one line on stderr starting with "exec_dawn: " that names
// the pass / pipeline / resource. TOONFLECT_DAWN_TRACE=1 adds the JavaScript stack.
// (Dawn itself prints a few "Warning: ..." lines on stderr; callers take the "exec_dawn: " one.)
//
// Each shader module's "wgsl" entry is used: naga's WGSL (y-up NDC, as WebGPU wants).
// FrameScript set/binding = WGSL @group/@binding. Bind group layouts are explicit, built from
// the @group/@binding declarations in the pipeline's WGSL modules that its draws bind (the
// union over the script, as exec_vulkan does; the bound resource decides
// float vs unfilterable-float and filtering vs non-filtering); every group below the highest
// one used gets a layout, an empty one where the shaders declare nothing, and a bind group.
// Besides FrameScript v1 it runs the compute extension exec_vulkan.py runs ("kind": "compute"
// passes with "dispatches", pipelines {"compute": key}, storage buffers / storage textures).
//
// Each pass is encoded into its own command buffer, submitted and waited for inside its own
// error scope (an error names its pass). Timings: pipeline_create_ms = shader modules, layouts
// and pipelines together; per pass cpu_ms = encode + submit + wait; gpu_ms from timestamp
// queries where the device has them (never on GLES: null); frame_ms = buffer uploads to the
// end of the readback (copyTextureToBuffer, bytesPerRow aligned to 256, padding stripped).
//
// Backend: by default `backend=opengles` with featureLevel "compatibility" (Dawn -> tint GLSL ES
// writer -> Mesa GLES 3.2, llvmpipe): Dawn refuses lavapipe's Vulkan adapter ("Vulkan
// shaderUniform*ArrayDynamicIndexing required"). `--backend=vulkan` asks for a core adapter
// (a real GPU's Vulkan driver; not tried here). EGL_PLATFORM defaults to "surfaceless".
//
// Compatibility mode (GLES backend): what was found, each verified on this Dawn + Mesa 22.3.6.
//   * All colour targets of a pipeline must have the same blend state and the same write mask
//     ("targets[0].blend has a blend state but targets[1].blend does not", "targets[1].writeMask
//     ... does not match targets[0].writeMask"). So an MRT pipeline cannot blend its rgba8
//     target while its r32uint/rg32uint target (integer formats never blend) stays unblended,
//     nor mask targets differently. Reported as a pipeline error; not emulated.
//   * WGSL `@interpolate(flat)` means sampling "first", which compat refuses; naga writes it for
//     every GLSL `flat` varying. This executor rewrites it to `@interpolate(flat, either)`
//     (listed in result.json "wgsl_rewrites"); GLES then takes the LAST vertex of a triangle,
//     Vulkan the first: flat varyings agree with Vulkan only when constant per primitive.
//   * Device limits default to the compat defaults (4 colour attachments, 32 colour bytes per
//     sample, 16 KiB uniform bindings, 4096 px textures, 15 inter-stage variables, no storage
//     buffers in vertex shaders), lower than the adapter's (8, 128, 64 KiB, 16384, 16, 16):
//     the device here asks for all of the adapter's limits.
//   * At most 16 texture+sampler combinations per entry point (GL has combined samplers only).
//   * Depth textures: textureLoad on texture_depth_2d and textureSample of texture_depth_2d
//     with a non-comparison sampler are refused; texture_2d<f32> on a depth32float texture
//     ("unfilterable-float", nearest sampler) works. Copying into depth32float is refused
//     (WebGPU in general), so a depth texture with "data" fails.
//   * Compat refuses views of one texture with different ranges in one draw; this executor
//     makes one whole-texture view per texture and uses it everywhere, so it never meets that.
//   * No timestamp queries on GLES (gpu_ms = null).
//   Dawn's messages name more compat limits not exercised here: @builtin(vertex_index) /
//   instance_index each take a vertex attribute slot, no sample_mask / sample_index, no fine
//   derivatives, no "linear" interpolation or "sample" sampling, depthBiasClamp must be 0,
//   texture views must use all layers and the texture's textureBindingViewDimension.
// Not compat-specific but met with naga's output: tint (any WebGPU) refuses textureSample in
// control flow that depends on a texel or varying value ("must only be called from uniform
// control flow"), which GLSL and naga accept: sample before branching.
//
// Orientation (verified against exec_vulkan, glslang's SPIR-V on lavapipe, bit-exactly): with
// naga's WGSL the texture read back with copyTextureToBuffer has row 0 = the top of the image
// (Vulkan NDC y = -1), as on Vulkan; texture data given top to bottom (row 0 = v = 0) samples
// the same as on Vulkan; @builtin(position) has its origin at the top left; "ccw" front faces
// and culling agree. Dawn's GL backend hides GL's bottom-up convention, so nothing is flipped.

import fs from 'node:fs';
import path from 'node:path';
import { fileURLToPath } from 'node:url';

const HERE = path.dirname(fileURLToPath(import.meta.url));
const TRACE = !!process.env.TOONFLECT_DAWN_TRACE;

const KEEP_ALIVE = [];

class ScriptError extends Error {}

// With TOONFLECT_DAWN_TRACE set: each step on stderr (finds where Dawn itself crashes).
function step(msg) {
  if (TRACE) process.stderr.write(`exec_dawn.trace: ${msg}\n`);
}

function fail(msg) {
  throw new ScriptError(msg);
}

// Dawn's messages are several lines ("error", " - While ...", "    at Fn (file.cpp:12)"):
// one line, without the C++ source locations.
function oneLine(s) {
  return String(s).split('\n').map((l) => l.trim().replace(/^- /, ''))
    .filter((l) => l && !/^at .*\.(cpp|h):\d+\)?$/.test(l)).join(' ');
}

const now = () => performance.now();

// --- FrameScript vocabulary -> WebGPU ---------------------------------------------------------

const FORMATS = {
  rgba8unorm: { bytes: 4, sample: 'float', color: true },
  r32uint: { bytes: 4, sample: 'uint', color: true, uint: true },
  rg32uint: { bytes: 8, sample: 'uint', color: true, uint: true },
  depth32float: { bytes: 4, sample: 'unfilterable-float', depth: true },
};
const ADDRESS = { clamp: 'clamp-to-edge', repeat: 'repeat', mirror: 'mirror-repeat' };
const FACTORS = new Set(['zero', 'one', 'src-alpha', 'one-minus-src-alpha', 'dst-alpha',
  'one-minus-dst-alpha', 'src', 'one-minus-src', 'dst', 'one-minus-dst', 'constant',
  'one-minus-constant', 'src-alpha-saturated']);
const BLEND_OPS = new Set(['add', 'subtract', 'reverse-subtract', 'min', 'max']);
const DEPTH_TESTS = new Set(['never', 'less', 'equal', 'less-equal', 'greater', 'not-equal',
  'greater-equal', 'always']);

function parseArgs(argv) {
  const opts = { backend: 'opengles', adapter: null, validation: false, probe: false,
    positional: [] };
  for (const a of argv) {
    if (a.startsWith('--backend=')) opts.backend = a.slice(10);
    else if (a === '--probe') opts.probe = true;
    else if (a.startsWith('--adapter=')) opts.adapter = a.slice(10);
    else if (a === '--validation') opts.validation = true;
    else if (a.startsWith('--')) fail(`unknown option ${a}`);
    else opts.positional.push(a);
  }
  if (opts.positional.length !== (opts.probe ? 0 : 2)) {
    fail('usage: node exec_dawn.mjs SCRIPT_DIR OUT_DIR [--backend=opengles|vulkan] ' +
      '[--adapter=SUBSTRING] [--validation]   or   node exec_dawn.mjs --probe [--backend=...]');
  }
  return opts;
}

// --- WGSL reflection: the resource declarations naga writes --------------------------------------
// naga writes one declaration per line: `@group(1) @binding(2) \nvar name: type;` (the attributes
// may sit on their own line). This is all a bind group layout needs.
const DECL = /@group\((\d+)\)\s*@binding\((\d+)\)\s*var(?:<([^>]*)>)?\s+(\w+)\s*:\s*([^;]+);/g;

function reflectWgsl(code) {
  const out = [];
  for (const m of code.matchAll(DECL)) {
    out.push({ group: +m[1], binding: +m[2], space: (m[3] || '').replace(/\s/g, ''),
      name: m[4], type: m[5].replace(/\s/g, '') });
  }
  return out;
}

// The layout entry for one declaration; `res` (the FrameScript resource bound there, if any)
// chooses between float / unfilterable-float and filtering / non-filtering.
function layoutEntry(decl, visibility, res, where) {
  const e = { binding: decl.binding, visibility };
  const t = decl.type;
  if (decl.space.startsWith('uniform')) {
    e.buffer = { type: 'uniform' };
  } else if (decl.space.startsWith('storage')) {
    e.buffer = { type: decl.space.includes('read_write') ? 'storage' : 'read-only-storage' };
  } else if (t === 'sampler') {
    e.sampler = { type: res && res.filter === 'linear' ? 'filtering' : 'non-filtering' };
  } else if (t === 'sampler_comparison') {
    e.sampler = { type: 'comparison' };
  } else if (t.startsWith('texture_storage_')) {
    const m = /^texture_storage_(\w+)<(\w+),(\w+)>$/.exec(t);
    if (!m) fail(`${where}: cannot read storage texture type ${t}`);
    e.storageTexture = { format: m[2], viewDimension: m[1].replace('_', '-'),
      access: { read: 'read-only', write: 'write-only', read_write: 'read-write' }[m[3]] };
  } else if (t.startsWith('texture_depth_')) {
    e.texture = { sampleType: 'depth', viewDimension: viewDim(t.slice(14)),
      multisampled: t.includes('multisampled') };
  } else if (t.startsWith('texture_')) {
    const m = /^texture_(multisampled_)?(\w+)<(\w+)>$/.exec(t);
    if (!m) fail(`${where}: cannot read texture type ${t}`);
    let sampleType = { f32: 'float', u32: 'uint', i32: 'sint' }[m[3]];
    if (sampleType === 'float' && res && res.format && FORMATS[res.format] &&
        FORMATS[res.format].sample === 'unfilterable-float') sampleType = 'unfilterable-float';
    e.texture = { sampleType, viewDimension: viewDim(m[2]), multisampled: !!m[1] };
  } else {
    fail(`${where}: unsupported resource type ${decl.space ? `var<${decl.space}>` : ''} ${t}`);
  }
  return e;
}

function viewDim(s) {
  return { '2d': '2d', '2d_array': '2d-array', cube: 'cube', cube_array: 'cube-array',
    '3d': '3d', '1d': '1d' }[s] || '2d';
}

// The adapter and device: backend=opengles -> featureLevel "compatibility", else "core".
async function openDevice(opts, startup) {
  let t = now();
  process.env.EGL_PLATFORM ??= 'surfaceless';
  let webgpu;
  try {
    webgpu = await import(path.join(HERE, 'node_modules', 'webgpu', 'index.js'));
  } catch (e) {
    fail(`npm package webgpu is not installed in ${HERE} (run \`make setup\` or ` +
      `\`npm ci --prefix harness/dawn\`): ${oneLine(e.message)}`);
  }
  Object.assign(globalThis, webgpu.globals);
  startup.module_load_ms = now() - t;
  t = now();
  const createOpts = [`backend=${opts.backend}`];
  if (opts.adapter) createOpts.push(`adapter=${opts.adapter}`);
  const featureLevel = opts.backend === 'opengles' || opts.backend === 'opengl'
    ? 'compatibility' : 'core';
  let gpu, adapter;
  try {
    gpu = webgpu.create(createOpts);
    adapter = await gpu.requestAdapter({ featureLevel });
  } catch (e) {
    fail(`no WebGPU adapter for ${createOpts.join(' ')}: ${oneLine(e.message)}`);
  }
  if (!adapter) {
    fail(`no WebGPU adapter for backend=${opts.backend} featureLevel=${featureLevel}` +
      (opts.adapter ? ` adapter=${opts.adapter}` : ''));
  }
  startup.adapter_ms = now() - t;
  t = now();
  const info = adapter.info;
  const deviceName = `Dawn ${opts.backend}: ${info.device || info.vendor || 'adapter'}` +
    (info.description ? ` (${info.description})` : '');
  const features = [];
  if (adapter.features.has('timestamp-query')) features.push('timestamp-query');
  // Ask for everything the adapter has: a compatibility device otherwise gets the compat
  // defaults (4 colour attachments, 32 colour bytes per sample, 16 KiB uniform bindings,
  // 4096 px textures, no storage buffers in vertex shaders) even where the adapter has more.
  const requiredLimits = {};
  for (const k in adapter.limits) {
    if (typeof adapter.limits[k] === 'number') requiredLimits[k] = adapter.limits[k];
  }
  const device = await adapter.requestDevice({ requiredFeatures: features, requiredLimits,
    label: 'toonflect dawn-wgsl' });
  startup.device_ms = now() - t;
  // Keep the GPU instance and adapter reachable: when the GC collects dawn.node's instance
  // while its device lives, the next Dawn call crashes (pthread mutex assertion, segfault).
  KEEP_ALIVE.push(gpu, adapter, device);
  return { device, deviceName, featureLevel };
}

// --- the executor -------------------------------------------------------------------------------

async function main() {
  const opts = parseArgs(process.argv.slice(2));
  const [scriptDir, outDir] = opts.positional.map((p) => path.resolve(p));
  const startup = {};
  const messages = [];
  if (opts.probe) {
    const { device, deviceName, featureLevel } = await openDevice(opts, startup);
    process.stdout.write(JSON.stringify({ device: deviceName, backend: opts.backend,
      feature_level: featureLevel, startup }) + '\n');
    device.destroy();
    return;
  }

  // The script first: a broken frame.json fails before any GPU work.
  let script;
  const framePath = path.join(scriptDir, 'frame.json');
  try {
    script = JSON.parse(fs.readFileSync(framePath, 'utf8'));
  } catch (e) {
    fail(`cannot read ${framePath}: ${oneLine(e.message)}`);
  }
  if (script.version !== 1) fail(`frame.json: version ${script.version} (this executor reads 1)`);
  const W = script.width, H = script.height;
  const blob = (rel, what) => {
    const p = path.isAbsolute(rel) ? rel : path.join(scriptDir, rel);
    try {
      return fs.readFileSync(p);
    } catch (e) {
      fail(`${what}: cannot read ${rel}: ${e.code || oneLine(e.message)}`);
    }
  };
  const textures = script.textures || {}, samplers = script.samplers || {};
  const buffers = script.buffers || {}, modules = script.shader_modules || {};
  const pipelines = script.pipelines || {}, frames = script.frames || [];
  checkReferences(script);

  const { device, deviceName, featureLevel } = await openDevice(opts, startup);
  let destroyed = false;
  const uncaptured = [];
  device.addEventListener('uncapturederror', (ev) => uncaptured.push(oneLine(ev.error.message)));
  device.lost.then((l) => {
    if (!destroyed) {
      process.stderr.write(`exec_dawn: device lost (${l.reason}): ${oneLine(l.message)}\n`);
      process.exit(1);
    }
  });
  // Runs fn inside validation + out-of-memory + internal error scopes; the first error fails
  // with `what` in front.
  async function scoped(what, fn) {
    step(what);
    device.pushErrorScope('internal');
    device.pushErrorScope('out-of-memory');
    device.pushErrorScope('validation');
    let value, thrown;
    try {
      value = await fn();
    } catch (e) {
      thrown = e;
    }
    const errs = [await device.popErrorScope(), await device.popErrorScope(),
      await device.popErrorScope()].filter((e) => e);
    if (thrown instanceof ScriptError) throw thrown;
    if (errs.length) fail(`${what}: ${oneLine(errs[0].message)}`);
    if (thrown) fail(`${what}: ${oneLine(thrown.message)}`);
    if (uncaptured.length) fail(`${what}: ${uncaptured[0]}`);
    return value;
  }

  // --- resources
  const U = GPUTextureUsage, B = GPUBufferUsage;
  const outputs = new Set(frames.map((f) => f.output));
  const gpuTextures = {};
  await scoped('creating textures', async () => {
    for (const [name, d] of Object.entries(textures)) {
      const f = FORMATS[d.format];
      if (!f) fail(`texture '${name}': unsupported format ${d.format}`);
      let usage = 0;
      if (d.sampled) usage |= U.TEXTURE_BINDING;
      if (d.storage) usage |= U.STORAGE_BINDING;
      if (d.render_target) usage |= U.RENDER_ATTACHMENT;
      if (d.data) usage |= U.COPY_DST;
      if (outputs.has(name)) {
        if (d.format !== 'rgba8unorm') fail(`texture '${name}': output must be rgba8unorm, not ${d.format}`);
        usage |= U.COPY_SRC;
      }
      if (!usage) usage = U.TEXTURE_BINDING;
      // a cube: 6 array layers (+X -X +Y -Y +Z -Z), viewed as a cube (compatibility mode
      // fixes the view dimension at creation)
      const faces = d.cube ? 6 : 1;
      const tex = await scoped(`texture '${name}'`, () => device.createTexture({ label: name,
        size: [d.width, d.height, faces], format: d.format, usage,
        ...(d.cube ? { textureBindingViewDimension: 'cube' } : {}) }));
      if (d.data) {
        if (f.depth) fail(`texture '${name}': depth32float cannot be given data (WebGPU cannot copy into the depth aspect of depth32float)`);
        const bytes = blob(d.data, `texture '${name}'`);
        const need = faces * d.width * d.height * f.bytes;
        if (bytes.length < need) {
          fail(`texture '${name}': ${d.data} has ${bytes.length} bytes, ${d.width}x${d.height}${d.cube ? ' x 6 faces' : ''} ${d.format} needs ${need}`);
        }
        await scoped(`texture '${name}' upload`, () => device.queue.writeTexture({ texture: tex },
          bytes, { bytesPerRow: d.width * f.bytes, rowsPerImage: d.height }, [d.width, d.height, faces]));
      }
      gpuTextures[name] = tex;
    }
  });
  const gpuSamplers = {};
  for (const [name, d] of Object.entries(samplers)) {
    const a = ADDRESS[d.address];
    if (!a || !['nearest', 'linear'].includes(d.filter)) {
      fail(`sampler '${name}': unsupported filter/address ${d.filter}/${d.address}`);
    }
    gpuSamplers[name] = await scoped(`sampler '${name}'`, () => device.createSampler({ label: name,
      magFilter: d.filter, minFilter: d.filter, mipmapFilter: d.filter,
      addressModeU: a, addressModeV: a, addressModeW: a }));
  }
  const gpuBuffers = {};
  for (const [name, d] of Object.entries(buffers)) {
    let usage = 0;
    for (const u of usagesOf(d)) {
      const bit = { vertex: B.VERTEX, index: B.INDEX, uniform: B.UNIFORM, storage: B.STORAGE }[u];
      if (!bit) fail(`buffer '${name}': unsupported usage ${u}`);
      usage |= bit;
    }
    const size = Math.max(16, Math.ceil(d.size / 16) * 16);
    const buf = await scoped(`buffer '${name}'`, () => device.createBuffer({ label: name, size,
      usage: usage | B.COPY_DST }));
    if (d.data) writeBuffer(buf, name, d, blob(d.data, `buffer '${name}'`));
    gpuBuffers[name] = buf;
  }
  function writeBuffer(buf, name, d, bytes) {
    if (bytes.length > d.size) fail(`buffer '${name}': data has ${bytes.length} bytes, size is ${d.size}`);
    const padded = new Uint8Array(Math.ceil(bytes.length / 4) * 4);
    padded.set(bytes);
    device.queue.writeBuffer(buf, 0, padded);
  }

  // --- pipelines: shader modules, explicit layouts from the WGSL declarations
  const tPipelines = now();
  const pipeTimes = {};
  const gpuModules = {}, wgslDecls = {}, rewrites = [];
  async function shaderModule(key) {
    if (gpuModules[key]) return gpuModules[key];
    const m = modules[key];
    if (!m.wgsl || !m.wgsl.path) fail(`shader module '${key}': no "wgsl" entry`);
    let code = blob(m.wgsl.path, `shader module '${key}'`).toString('utf8');
    if (featureLevel === 'compatibility') {
      // WGSL's `@interpolate(flat)` means sampling "first" (Vulkan's provoking vertex), which
      // compatibility mode refuses; "either" lets GL use its own provoking vertex.
      const n = code.split('@interpolate(flat)').length - 1;
      if (n) {
        code = code.replaceAll('@interpolate(flat)', '@interpolate(flat, either)');
        rewrites.push(`shader module '${key}': @interpolate(flat) -> @interpolate(flat, either) (${n}x)`);
      }
    }
    wgslDecls[key] = reflectWgsl(code);
    const mod = await scoped(`shader module '${key}' (${m.wgsl.path})`, async () => {
      const sm = device.createShaderModule({ label: key, code });
      const ci = await sm.getCompilationInfo();
      for (const msg of ci.messages) {
        const text = `shader module '${key}' (${m.wgsl.path}):${msg.lineNum}:${msg.linePos}: ${msg.type}: ${oneLine(msg.message)}`;
        if (msg.type === 'error') fail(text);
        messages.push(text);
      }
      return sm;
    });
    gpuModules[key] = mod;
    return mod;
  }
  // The resource bound at (set, binding) by the first draw of each pipeline (chooses
  // filtering / unfilterable where the WGSL type alone does not say), and which
  // (set, binding)s the draws of each pipeline bind at all.
  const firstBinding = {};
  const boundBy = {};
  for (const fr of frames) {
    for (const p of fr.passes || []) {
      for (const d of workItems(p)) {
        for (const b of d.bindings || []) {
          (boundBy[d.pipeline] ??= new Set()).add(`${b.set}/${b.binding}`);
          const k = `${d.pipeline}/${b.set}/${b.binding}`;
          if (!(k in firstBinding)) {
            firstBinding[k] = b.kind === 'sampler' ? samplers[b.resource]
              : b.kind === 'texture' ? textures[b.resource] : null;
          }
        }
      }
    }
  }
  const gpuPipelines = {}; // name -> {groups: [{layout, entries}], pipeline}
  let firstPipelineMs = null;
  for (const [name, p] of Object.entries(pipelines)) {
    const t0 = now();
    const stages = p.compute ? [['compute', GPUShaderStage.COMPUTE]]
      : [['vertex', GPUShaderStage.VERTEX], ['fragment', GPUShaderStage.FRAGMENT]];
    const byGroup = new Map();
    for (const [stage, vis] of stages) {
      if (!p[stage]) continue;
      if (!modules[p[stage]]) fail(`pipeline '${name}': unknown ${stage} shader module '${p[stage]}'`);
      await shaderModule(p[stage]);
      for (const decl of wgslDecls[p[stage]]) {
        // A declaration no draw binds stays out of the layout (naga keeps every declaration
        // of the source, used or not); if the entry point does use it, Dawn's pipeline error
        // names it.
        if (!(boundBy[name] ?? new Set()).has(`${decl.group}/${decl.binding}`)) continue;
        const g = byGroup.get(decl.group) ?? new Map();
        byGroup.set(decl.group, g);
        const prev = g.get(decl.binding);
        if (prev) prev.visibility |= vis;
        else g.set(decl.binding, { decl, visibility: vis });
      }
    }
    const nGroups = byGroup.size ? Math.max(...byGroup.keys()) + 1 : 0;
    const groups = [];
    const bgls = await scoped(`pipeline '${name}' bind group layouts`, async () => {
      const out = [];
      for (let gi = 0; gi < nGroups; gi++) {
        const entries = [...(byGroup.get(gi) ?? new Map()).values()]
          .sort((a, b) => a.decl.binding - b.decl.binding)
          .map(({ decl, visibility }) => layoutEntry(decl, visibility,
            firstBinding[`${name}/${gi}/${decl.binding}`], `pipeline '${name}' @group(${gi}) @binding(${decl.binding}) ${decl.name}`));
        const bgl = device.createBindGroupLayout({ label: `${name} group ${gi}`, entries });
        groups.push({ layout: bgl, entries });
        out.push(bgl);
      }
      return out;
    });
    // push constants: WGSL var<immediate>, Dawn's immediate data (not core WebGPU)
    const layout = device.createPipelineLayout({ label: name, bindGroupLayouts: bgls,
      immediateSize: (p.push_constants && p.push_constants.size) || 0 });
    let desc;
    if (p.compute) {
      desc = { label: name, layout, compute: { module: gpuModules[p.compute],
        entryPoint: modules[p.compute].wgsl.entry || 'main' } };
    } else {
      const vl = p.vertex_layout;
      const color = (p.color || []).map((c, i) => {
        const target = { format: c.format, writeMask: writeMask(c.write_mask ?? 'rgba', name) };
        if (c.blend) {
          target.blend = { color: blendComp(c.blend.color, name, i), alpha: blendComp(c.blend.alpha, name, i) };
        }
        return target;
      });
      desc = {
        label: name, layout,
        vertex: { module: gpuModules[p.vertex], entryPoint: modules[p.vertex].wgsl.entry || 'main',
          buffers: vl ? [{ arrayStride: vl.stride, stepMode: 'vertex',
            attributes: vl.attributes.map((x) => ({ shaderLocation: x.location, format: x.format, offset: x.offset })) }] : [] },
        fragment: p.fragment ? { module: gpuModules[p.fragment],
          entryPoint: modules[p.fragment].wgsl.entry || 'main', targets: color } : undefined,
        primitive: { topology: p.topology || 'triangle-list', cullMode: p.cull || 'none',
          frontFace: p.front_face || 'ccw' },
      };
      if (p.depth) {
        if (!DEPTH_TESTS.has(p.depth.test)) fail(`pipeline '${name}': unsupported depth test ${p.depth.test}`);
        desc.depthStencil = { format: p.depth.format || 'depth32float', depthCompare: p.depth.test,
          depthWriteEnabled: !!p.depth.write };
      }
    }
    const pipeline = await scoped(`pipeline '${name}'`, async () => {
      try {
        return await (p.compute ? device.createComputePipelineAsync(desc)
          : device.createRenderPipelineAsync(desc));
      } catch (e) {
        fail(`pipeline '${name}': ${oneLine(e.message)}`);
      }
    });
    gpuPipelines[name] = { groups, pipeline };
    pipeTimes[name] = now() - t0;
    if (firstPipelineMs === null) firstPipelineMs = pipeTimes[name];
  }
  const pipelineCreateMs = now() - tPipelines;

  // One view per texture, used by every binding and attachment (compatibility mode refuses
  // different views of one texture in a draw; one view also saves the objects).
  const views = {};
  const textureView = (name) => (views[name] ??= gpuTextures[name].createView({ label: name,
    ...(textures[name].cube ? { dimension: 'cube' } : {}) }));

  // --- bind groups, cached by (pipeline, group, resources): built once, reused every frame
  const bgCache = new Map();
  function bindGroup(pipeName, gi, bindings, where) {
    const g = gpuPipelines[pipeName].groups[gi];
    const key = `${pipeName}/${gi}/` + g.entries.map((e) => {
      const b = bindings.get(`${gi}/${e.binding}`);
      return b ? `${b.kind}:${b.resource}` : '-';
    }).join(',');
    if (bgCache.has(key)) return bgCache.get(key);
    const entries = g.entries.map((e) => {
      const b = bindings.get(`${gi}/${e.binding}`);
      if (!b) fail(`${where}: pipeline '${pipeName}' needs set ${gi} binding ${e.binding}, the draw binds nothing there`);
      const want = e.buffer ? (e.buffer.type === 'uniform' ? 'uniform_buffer' : 'storage_buffer')
        : e.sampler ? 'sampler' : e.storageTexture ? 'storage_texture' : 'texture';
      if (b.kind !== want) fail(`${where}: set ${gi} binding ${e.binding} is a ${want} in the shader, the draw binds a ${b.kind}`);
      let resource;
      if (b.kind === 'uniform_buffer' || b.kind === 'storage_buffer') resource = { buffer: gpuBuffers[b.resource] };
      else if (b.kind === 'sampler') resource = gpuSamplers[b.resource];
      else resource = textureView(b.resource);
      return { binding: e.binding, resource };
    });
    const bg = device.createBindGroup({ label: `${pipeName} group ${gi}`, layout: g.layout, entries });
    bgCache.set(key, bg);
    return bg;
  }

  // --- timestamps (only where the adapter has them: not on GLES)
  const maxPasses = Math.max(0, ...frames.map((f) => (f.passes || []).length));
  let qs = null, qsResolve = null, qsRead = null;
  if (device.features.has('timestamp-query') && maxPasses) {
    qs = device.createQuerySet({ type: 'timestamp', count: 2 * maxPasses });
    // resolveQuerySet wants 256-byte aligned offsets: one 256-byte slot per pass
    qsResolve = device.createBuffer({ size: 256 * maxPasses, usage: B.QUERY_RESOLVE | B.COPY_SRC });
    qsRead = device.createBuffer({ size: 256 * maxPasses, usage: B.MAP_READ | B.COPY_DST });
  }

  // Binds every group of the pipeline's layout (empty groups too) for one draw or dispatch.
  function bindAll(pe, d, w) {
    const gp = gpuPipelines[d.pipeline];
    const bmap = new Map((d.bindings || []).map((b) => [`${b.set}/${b.binding}`, b]));
    for (const b of d.bindings || []) {
      const g = gp.groups[b.set];
      if (!g || !g.entries.some((e) => e.binding === b.binding)) {
        const m = `${w}: set ${b.set} binding ${b.binding} ('${b.resource}') is not declared by pipeline '${d.pipeline}''s WGSL; not bound`;
        if (!messages.includes(m)) messages.push(m);
      }
    }
    pe.setPipeline(gp.pipeline);
    gp.groups.forEach((_, gi) => pe.setBindGroup(gi, bindGroup(d.pipeline, gi, bmap, w)));
    if (d.push_constants) {
      const data = blob(d.push_constants, `${w} push_constants`);
      pe.setImmediates(0, new Uint8Array(data.buffer, data.byteOffset, data.byteLength));
    }
  }

  function encodePass(enc, p, pi, fi, where) {
    const timestampWrites = qs ? { querySet: qs, beginningOfPassWriteIndex: 2 * pi,
      endOfPassWriteIndex: 2 * pi + 1 } : undefined;
    if ((p.kind ?? 'render') === 'compute') {
      const cp = enc.beginComputePass({ label: `${p.name} (frame ${fi})`, timestampWrites });
      (p.dispatches || []).forEach((d, di) => {
        bindAll(cp, d, `${where} dispatch ${di}`);
        cp.dispatchWorkgroups(...d.groups);
      });
      cp.end();
      return;
    }
    const desc = {
      label: `${p.name} (frame ${fi})`, timestampWrites,
      colorAttachments: p.color.map((c, ci) => {
        const att = { view: textureView(c.texture), loadOp: c.clear == null ? 'load' : 'clear',
          storeOp: 'store' };
        if (c.clear != null) {
          att.clearValue = clearColor(c.clear, FORMATS[textures[c.texture].format].uint, `${where} color ${ci}`);
        }
        return att;
      }),
    };
    if (p.depth) {
      desc.depthStencilAttachment = { view: textureView(p.depth.texture),
        depthLoadOp: p.depth.clear == null ? 'load' : 'clear', depthStoreOp: 'store' };
      if (p.depth.clear != null) desc.depthStencilAttachment.depthClearValue = p.depth.clear;
    }
    const rp = enc.beginRenderPass(desc);
    p.draws.forEach((d, di) => {
      bindAll(rp, d, `${where} draw ${di}`);
      if (d.vertex_buffer) rp.setVertexBuffer(0, gpuBuffers[d.vertex_buffer]);
      if (d.index_buffer) {
        rp.setIndexBuffer(gpuBuffers[d.index_buffer], 'uint32');
        rp.drawIndexed(d.count);
      } else {
        rp.draw(d.count, d.instance_count ?? 1, d.first_vertex ?? 0, d.first_instance ?? 0);
      }
    });
    rp.end();
  }

  // --- frames
  fs.mkdirSync(outDir, { recursive: true });
  const bytesPerRow = Math.ceil(W * 4 / 256) * 256;
  const readback = device.createBuffer({ label: 'readback', size: bytesPerRow * H,
    usage: B.MAP_READ | B.COPY_DST });
  const frameTimings = [];
  for (let fi = 0; fi < frames.length; fi++) {
    const fr = { ...frames[fi], passes: frames[fi].passes || [] };
    const tf = now();
    for (const [name, rel] of Object.entries(fr.buffers || {})) {
      writeBuffer(gpuBuffers[name], name, buffers[name], blob(rel, `frame ${fi} buffer '${name}'`));
    }
    const passTimes = [];
    const out = gpuTextures[fr.output];
    const ot = textures[fr.output];
    if (ot.width !== W || ot.height !== H) fail(`frame ${fi}: output '${fr.output}' is ${ot.width}x${ot.height}, frame is ${W}x${H}`);
    for (let pi = 0; pi < fr.passes.length; pi++) {
      // Each pass: encoded into its own command buffer, submitted and waited for, inside its
      // own error scope (so an error names its pass; cpu_ms is comparable to exec_vulkan's).
      const p = fr.passes[pi];
      const where = `frame ${fi} pass '${p.name}'`;
      const cpuMs = await scoped(where, async () => {
        const tp = now();
        const enc = device.createCommandEncoder({ label: `${p.name} (frame ${fi})` });
        encodePass(enc, p, pi, fi, where);
        if (qs) {
          enc.resolveQuerySet(qs, 2 * pi, 2, qsResolve, 256 * pi);
          if (pi === fr.passes.length - 1) enc.copyBufferToBuffer(qsResolve, 0, qsRead, 0, 256 * fr.passes.length);
        }
        device.queue.submit([enc.finish()]);
        await device.queue.onSubmittedWorkDone();
        return now() - tp;
      });
      passTimes.push({ name: p.name, gpu_ms: null, cpu_ms: cpuMs });
    }
    await scoped(`frame ${fi} readback of '${fr.output}'`, async () => {
      const enc = device.createCommandEncoder({ label: `readback (frame ${fi})` });
      enc.copyTextureToBuffer({ texture: out }, { buffer: readback, bytesPerRow, rowsPerImage: H }, [W, H]);
      device.queue.submit([enc.finish()]);
      await readback.mapAsync(GPUMapMode.READ);
    });
    const mapped = new Uint8Array(readback.getMappedRange());
    const img = Buffer.alloc(W * H * 4);
    for (let y = 0; y < H; y++) img.set(mapped.subarray(y * bytesPerRow, y * bytesPerRow + W * 4), y * W * 4);
    readback.unmap();
    const frameMs = now() - tf;
    fs.writeFileSync(path.join(outDir, `frame_${fi}.rgba`), img);
    if (qs && fr.passes.length) {
      await qsRead.mapAsync(GPUMapMode.READ);
      const ts = new BigUint64Array(qsRead.getMappedRange().slice(0));
      qsRead.unmap();
      passTimes.forEach((pt, i) => {
        const t0 = ts[32 * i], t1 = ts[32 * i + 1];
        pt.gpu_ms = t0 && t1 >= t0 ? Number(t1 - t0) / 1e6 : null;
      });
    }
    frameTimings.push({ frame_ms: frameMs, passes: passTimes });
  }
  messages.push(...uncaptured);

  const result = {
    device: deviceName, backend: opts.backend, feature_level: featureLevel,
    validation: opts.validation,
    timings: { pipeline_create_ms: pipelineCreateMs, frames: frameTimings },
    startup: { ...startup, first_pipeline_ms: firstPipelineMs, pipelines_ms: pipeTimes },
    wgsl_rewrites: rewrites,
    validation_messages: messages,
  };
  fs.writeFileSync(path.join(outDir, 'result.json'), JSON.stringify(result, null, 1));
  destroyed = true;
  device.destroy();

  // --- helpers that need the script
  // Every name resolved and every shape checked before any GPU work, so a broken script
  // fails with the frame / pass / draw and the name at fault.
  function checkReferences(s) {
    const need = (table, name, what) => {
      if (!(name in table)) {
        const known = Object.keys(table).sort().join(', ') || 'none';
        fail(`${what}: unknown ${tableName(table)} '${name}' (known: ${known})`);
      }
    };
    const tableName = (t) => (t === textures ? 'texture' : t === samplers ? 'sampler'
      : t === buffers ? 'buffer' : t === pipelines ? 'pipeline' : 'shader module');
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
}

function usagesOf(d) {
  return typeof d.usage === 'string' ? [d.usage] : [...(d.usage || [])];
}

function workItems(p) {
  return (p.kind ?? 'render') === 'compute' ? (p.dispatches || []) : (p.draws || []);
}

function writeMask(s, name) {
  let m = 0;
  for (const ch of s) {
    const bit = { r: 1, g: 2, b: 4, a: 8 }[ch];
    if (!bit) fail(`pipeline '${name}': bad write_mask '${s}'`);
    m |= bit;
  }
  return m;
}

function blendComp(c, name, i) {
  if (!c || !BLEND_OPS.has(c.op)) fail(`pipeline '${name}' color ${i}: unsupported blend op ${c && c.op}`);
  if (c.op === 'min' || c.op === 'max') return { operation: c.op, srcFactor: 'one', dstFactor: 'one' };
  for (const f of [c.src, c.dst]) if (!FACTORS.has(f)) fail(`pipeline '${name}' color ${i}: unsupported blend factor ${f}`);
  return { operation: c.op, srcFactor: c.src, dstFactor: c.dst };
}

function clearColor(c, uint, where) {
  if (!Array.isArray(c) || c.length !== 4 || !c.every((x) => typeof x === 'number')) {
    fail(`${where}: clear must be 4 numbers, not ${JSON.stringify(c)}`);
  }
  // Integer targets: the numbers are used as unsigned integers (Dawn converts the doubles
  // exactly, so values up to 2^32 - 1 survive).
  const [r, g, b, a] = uint ? c.map((x) => Math.max(0, Math.round(x))) : c;
  return { r, g, b, a };
}

main().then(() => process.exit(0), (e) => {
  const msg = e instanceof ScriptError ? e.message : `internal error: ${oneLine(e && e.message || e)}`;
  process.stderr.write(`exec_dawn: ${msg}\n`);
  if (TRACE && e && e.stack) process.stderr.write(e.stack + '\n');
  process.exit(1);
});
