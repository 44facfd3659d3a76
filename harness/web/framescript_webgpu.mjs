// framescript_webgpu.mjs: the WebGPU FrameScript interpreter (docs/framescript.md), for every
// WebGPU in JavaScript: Dawn under Node (harness/dawn/exec_dawn.mjs, runtime dawn-wgsl) and a
// browser's navigator.gpu (page.mjs, runtime chromium-webgpu). No Node or DOM API here.
//
// Contract
//   openDevice(gpu, { featureLevel = 'core', label, powerPreference }) ->
//       Promise<{ device, adapter, adapterInfo: {vendor, architecture, device, description},
//                 features: [...], featureLevel }>
//       `gpu` is navigator.gpu or the object Dawn's `webgpu.create([...])` returns. Asks for
//       all of the adapter's limits and, where the adapter has it, 'timestamp-query'. Fails
//       (ScriptError) with a located message when there is no adapter.
//   createRunner(device, loaded, { featureLevel, validation, trace, onLost }) -> Promise<runner>
//       builds every texture, sampler, buffer, shader module, layout and pipeline of the loaded
//       script (framescript_common.loadScript(io, 'wgsl')). The runner implements the interface
//       runFrames needs (writeBuffer, runPass, readOutput, endFrame) and has
//         runner.pipelineCreateMs, runner.startup ({first_pipeline_ms, pipelines_ms}),
//         runner.rewrites (WGSL rewrites made, compat only), runner.messages (compilation
//         warnings, bindings the WGSL lacks, uncaptured errors),
//         runner.outputTexture(name) -> GPUTexture (e.g. to copy into a canvas texture),
//         runner.destroy().
//   execute(device, loaded, { featureLevel, validation, trace, onLost, onFrame, onPass }) ->
//       Promise<{ timings: {pipeline_create_ms, frames}, startup, wgsl_rewrites,
//                 validation_messages, runner }>: createRunner + runFrames (onFrame, onPass as
//       there); the caller destroys res.runner (and so the device) when done.
//   presentFrame(runner, name, context) : after a frame, copies output texture `name` into a
//       canvas context configured with format 'rgba8unorm' and usage COPY_DST (for a page that
//       shows a frame, such as a gallery; run the frame first with runFrames or runner.runPass).
//
// Semantics (verified bit-exactly against exec_vulkan, glslang's SPIR-V on lavapipe, on Dawn):
// each shader module's "wgsl" entry is used: naga's WGSL (y-up NDC, as WebGPU wants).
// FrameScript set/binding = WGSL @group/@binding. Bind group layouts are explicit, built from
// the @group/@binding declarations in the pipeline's WGSL modules that its draws bind (the
// union over the script, as exec_vulkan does; the bound resource decides float vs
// unfilterable-float and filtering vs non-filtering); every group below the highest one used
// gets a layout, an empty one where the shaders declare nothing, and a bind group. Besides
// FrameScript v1 it runs the compute extension ("kind": "compute" passes with "dispatches",
// pipelines {"compute": key}, storage buffers / storage textures) and push constants
// (WGSL var<immediate>: pipeline layout immediateSize, setImmediates).
// Each pass is encoded into its own command buffer, submitted and waited for inside its own
// error scope (an error names its pass). Timings: pipeline_create_ms = shader modules, layouts
// and pipelines together; per pass cpu_ms = encode + submit + wait; gpu_ms from timestamp
// queries where the device has them (else null); frame_ms = buffer uploads to the end of the
// readback (copyTextureToBuffer, bytesPerRow aligned to 256, padding stripped).
// Orientation: with naga's WGSL the texture read back has row 0 = the top of the image (Vulkan
// NDC y = -1), texture data given top to bottom (row 0 = v = 0) samples as on Vulkan,
// @builtin(position) has its origin at the top left, "ccw" front faces and culling agree:
// nothing is flipped. featureLevel 'compatibility' (Dawn's GLES backend) rewrites
// `@interpolate(flat)` to `@interpolate(flat, either)` (exec_dawn.mjs lists what compat
// refuses).

import { ScriptError, fail, oneLine, now, usagesOf, workItems, tightRows, clearColor, runFrames }
  from './framescript_common.mjs';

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

function viewDim(s) {
  return { '2d': '2d', '2d_array': '2d-array', cube: 'cube', cube_array: 'cube-array',
    '3d': '3d', '1d': '1d' }[s] || '2d';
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

// --- the device -------------------------------------------------------------------------------

export async function openDevice(gpu, { featureLevel = 'core', label = 'toonflect', powerPreference } = {}) {
  if (!gpu) fail('no WebGPU (navigator.gpu is undefined: not a secure context, or WebGPU is off)');
  const adapter = await gpu.requestAdapter({ featureLevel, ...(powerPreference ? { powerPreference } : {}) });
  if (!adapter) fail(`no WebGPU adapter (featureLevel ${featureLevel})`);
  const info = adapter.info || {};
  const adapterInfo = { vendor: info.vendor || '', architecture: info.architecture || '',
    device: info.device || '', description: info.description || '' };
  const features = [];
  if (adapter.features.has('timestamp-query')) features.push('timestamp-query');
  // Ask for everything the adapter has: a compatibility device otherwise gets the compat
  // defaults (4 colour attachments, 32 colour bytes per sample, 16 KiB uniform bindings,
  // 4096 px textures, no storage buffers in vertex shaders) even where the adapter has more.
  const requiredLimits = {};
  for (const k in adapter.limits) {
    if (typeof adapter.limits[k] === 'number') requiredLimits[k] = adapter.limits[k];
  }
  const device = await adapter.requestDevice({ requiredFeatures: features, requiredLimits, label });
  return { device, adapter, adapterInfo, features: [...adapter.features].sort(), featureLevel };
}

// --- the runner -------------------------------------------------------------------------------

export async function createRunner(device, loaded, { featureLevel = 'core', trace = null, onLost = null } = {}) {
  const { script, W, H } = loaded;
  const textures = script.textures || {}, samplers = script.samplers || {};
  const buffers = script.buffers || {}, modules = script.shader_modules || {};
  const pipelines = script.pipelines || {}, frames = script.frames || [];
  const messages = [];
  const uncaptured = [];
  let destroyed = false, lost = null;
  device.addEventListener('uncapturederror', (ev) => uncaptured.push(oneLine(ev.error.message)));
  device.lost.then((l) => {
    if (destroyed) return;
    lost = `device lost (${l.reason}): ${oneLine(l.message)}`;
    if (onLost) onLost(lost);
  });

  // Runs fn inside validation + out-of-memory + internal error scopes; the first error fails
  // with `what` in front.
  async function scoped(what, fn) {
    if (trace) trace(what);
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
    if (lost) fail(`${what}: ${lost}`);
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
      if (outputs.has(name)) usage |= U.COPY_SRC;
      if (!usage) usage = U.TEXTURE_BINDING;
      // a cube: 6 array layers (+X -X +Y -Y +Z -Z), viewed as a cube (compatibility mode
      // fixes the view dimension at creation)
      const faces = d.cube ? 6 : 1;
      const tex = await scoped(`texture '${name}'`, () => device.createTexture({ label: name,
        size: [d.width, d.height, faces], format: d.format, usage,
        ...(d.cube ? { textureBindingViewDimension: 'cube' } : {}) }));
      if (d.data) {
        if (f.depth) fail(`texture '${name}': depth32float cannot be given data (WebGPU cannot copy into the depth aspect of depth32float)`);
        const bytes = loaded.blob(d.data);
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
  function writeBuffer(name, bytes) {
    const d = buffers[name];
    if (bytes.length > d.size) fail(`buffer '${name}': data has ${bytes.length} bytes, size is ${d.size}`);
    const padded = new Uint8Array(Math.ceil(bytes.length / 4) * 4);
    padded.set(bytes);
    device.queue.writeBuffer(gpuBuffers[name], 0, padded);
  }
  for (const [name, d] of Object.entries(buffers)) {
    let usage = 0;
    for (const u of usagesOf(d)) {
      const bit = { vertex: B.VERTEX, index: B.INDEX, uniform: B.UNIFORM, storage: B.STORAGE }[u];
      if (!bit) fail(`buffer '${name}': unsupported usage ${u}`);
      usage |= bit;
    }
    const size = Math.max(16, Math.ceil(d.size / 16) * 16);
    gpuBuffers[name] = await scoped(`buffer '${name}'`, () => device.createBuffer({ label: name, size,
      usage: usage | B.COPY_DST }));
    if (d.data) writeBuffer(name, loaded.blob(d.data));
  }

  // --- pipelines: shader modules, explicit layouts from the WGSL declarations
  const tPipelines = now();
  const pipeTimes = {};
  const gpuModules = {}, wgslDecls = {}, rewrites = [];
  async function shaderModule(key) {
    if (gpuModules[key]) return gpuModules[key];
    const { path, code: shipped } = loaded.shaderText(key);
    let code = shipped;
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
    const mod = await scoped(`shader module '${key}' (${path})`, async () => {
      const sm = device.createShaderModule({ label: key, code });
      const ci = await sm.getCompilationInfo();
      for (const msg of ci.messages) {
        const text = `shader module '${key}' (${path}):${msg.lineNum}:${msg.linePos}: ${msg.type}: ${oneLine(msg.message)}`;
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
      await shaderModule(p[stage]);
      for (const decl of wgslDecls[p[stage]]) {
        // A declaration no draw binds stays out of the layout (naga keeps every declaration
        // of the source, used or not); if the entry point does use it, the pipeline error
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
    // push constants: WGSL var<immediate>, WebGPU's immediate data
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
    if (d.push_constants) pe.setImmediates(0, loaded.blob(d.push_constants));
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

  const bytesPerRow = Math.ceil(W * 4 / 256) * 256;
  const readback = device.createBuffer({ label: 'readback', size: bytesPerRow * H,
    usage: B.MAP_READ | B.COPY_DST });

  return {
    pipelineCreateMs, rewrites, messages,
    startup: { first_pipeline_ms: firstPipelineMs, pipelines_ms: pipeTimes },
    writeBuffer: (name, bytes) => writeBuffer(name, bytes),
    // Each pass: encoded into its own command buffer, submitted and waited for, inside its
    // own error scope (so an error names its pass; cpu_ms is comparable to exec_vulkan's).
    runPass: async (p, fi, pi, where, last) => ({ gpu_ms: null, cpu_ms: await scoped(where, async () => {
      const tp = now();
      const enc = device.createCommandEncoder({ label: `${p.name} (frame ${fi})` });
      encodePass(enc, p, pi, fi, where);
      if (qs) {
        enc.resolveQuerySet(qs, 2 * pi, 2, qsResolve, 256 * pi);
        if (last) enc.copyBufferToBuffer(qsResolve, 0, qsRead, 0, 256 * (pi + 1));
      }
      device.queue.submit([enc.finish()]);
      await device.queue.onSubmittedWorkDone();
      return now() - tp;
    }) }),
    readOutput: async (name, fi) => {
      await scoped(`frame ${fi} readback of '${name}'`, async () => {
        const enc = device.createCommandEncoder({ label: `readback (frame ${fi})` });
        enc.copyTextureToBuffer({ texture: gpuTextures[name] }, { buffer: readback, bytesPerRow, rowsPerImage: H }, [W, H]);
        device.queue.submit([enc.finish()]);
        await readback.mapAsync(GPUMapMode.READ);
      });
      const img = tightRows(new Uint8Array(readback.getMappedRange()), bytesPerRow, W, H);
      readback.unmap();
      return img;
    },
    endFrame: async (fi, passTimes) => {
      if (!qs || !passTimes.length) return;
      await qsRead.mapAsync(GPUMapMode.READ);
      const ts = new BigUint64Array(qsRead.getMappedRange().slice(0));
      qsRead.unmap();
      passTimes.forEach((pt, i) => {
        const t0 = ts[32 * i], t1 = ts[32 * i + 1];
        pt.gpu_ms = t0 && t1 >= t0 ? Number(t1 - t0) / 1e6 : null;
      });
    },
    outputTexture: (name) => gpuTextures[name],
    uncaptured,
    destroy: () => {
      destroyed = true;
      device.destroy();
    },
  };
}

export async function execute(device, loaded, { featureLevel = 'core', validation = false, trace = null,
  onLost = null, onFrame = null, onPass = null } = {}) {
  const runner = await createRunner(device, loaded, { featureLevel, validation, trace, onLost });
  const frames = await runFrames(runner, loaded, { onFrame, onPass });
  return {
    timings: { pipeline_create_ms: runner.pipelineCreateMs, frames },
    startup: runner.startup,
    wgsl_rewrites: runner.rewrites,
    validation_messages: [...runner.messages, ...runner.uncaptured],
    runner,
  };
}

export function presentFrame(runner, name, context) {
  const device = context.getConfiguration ? context.getConfiguration().device : null;
  if (!device) fail('presentFrame: the canvas context is not configured');
  const src = runner.outputTexture(name);
  const enc = device.createCommandEncoder({ label: 'present' });
  enc.copyTextureToTexture({ texture: src }, { texture: context.getCurrentTexture() }, [src.width, src.height]);
  device.queue.submit([enc.finish()]);
}
