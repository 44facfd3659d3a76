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
// The interpreter itself is harness/web/framescript_webgpu.mjs (shared with the browser's
// chromium-webgpu runtime; its top comment is the contract: bindings, layouts, passes, timings,
// orientation), the script loading and frame loop harness/web/framescript_common.mjs. This file
// is the Node side only: arguments, Dawn's adapter, files in and out, the error line.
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
import { ScriptError, fail, oneLine, now, loadScript } from '../web/framescript_common.mjs';
import { openDevice, execute } from '../web/framescript_webgpu.mjs';

const HERE = path.dirname(fileURLToPath(import.meta.url));
const TRACE = !!process.env.TOONFLECT_DAWN_TRACE;

const KEEP_ALIVE = [];

// With TOONFLECT_DAWN_TRACE set: each step on stderr (finds where Dawn itself crashes).
function step(msg) {
  if (TRACE) process.stderr.write(`exec_dawn.trace: ${msg}\n`);
}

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

// The adapter and device: backend=opengles -> featureLevel "compatibility", else "core".
async function openDawn(opts, startup) {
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
  let gpu;
  try {
    gpu = webgpu.create(createOpts);
  } catch (e) {
    fail(`no WebGPU adapter for ${createOpts.join(' ')}: ${oneLine(e.message)}`);
  }
  let opened;
  try {
    opened = await openDevice(gpu, { featureLevel, label: 'toonflect dawn-wgsl' });
  } catch (e) {
    if (e instanceof ScriptError) {
      fail(`no WebGPU adapter for backend=${opts.backend} featureLevel=${featureLevel}` +
        (opts.adapter ? ` adapter=${opts.adapter}` : ''));
    }
    fail(`no WebGPU adapter for ${createOpts.join(' ')}: ${oneLine(e.message)}`);
  }
  startup.adapter_ms = now() - t;
  const info = opened.adapterInfo;
  const deviceName = `Dawn ${opts.backend}: ${info.device || info.vendor || 'adapter'}` +
    (info.description ? ` (${info.description})` : '');
  // Keep the GPU instance and adapter reachable: when the GC collects dawn.node's instance
  // while its device lives, the next Dawn call crashes (pthread mutex assertion, segfault).
  KEEP_ALIVE.push(gpu, opened.adapter, opened.device);
  return { device: opened.device, deviceName, featureLevel };
}

async function main() {
  const opts = parseArgs(process.argv.slice(2));
  const [scriptDir, outDir] = opts.positional.map((p) => path.resolve(p));
  const startup = {};
  if (opts.probe) {
    const { device, deviceName, featureLevel } = await openDawn(opts, startup);
    process.stdout.write(JSON.stringify({ device: deviceName, backend: opts.backend,
      feature_level: featureLevel, startup }) + '\n');
    device.destroy();
    return;
  }
  // The script first: a broken frame.json or a missing blob fails before any GPU work.
  const resolve = (rel) => (path.isAbsolute(rel) ? rel : path.join(scriptDir, rel));
  const io = {
    bytes: async (rel) => new Uint8Array(fs.readFileSync(resolve(rel))),
    text: async (rel) => fs.readFileSync(resolve(rel), 'utf8'),
  };
  let loaded;
  try {
    loaded = await loadScript(io, 'wgsl');
  } catch (e) {
    if (e instanceof ScriptError && e.message.startsWith('cannot read frame.json')) {
      fail(`cannot read ${path.join(scriptDir, 'frame.json')}${e.message.slice('cannot read frame.json'.length)}`);
    }
    throw e;
  }
  const { device, deviceName, featureLevel } = await openDawn(opts, startup);
  fs.mkdirSync(outDir, { recursive: true });
  const res = await execute(device, loaded, {
    featureLevel, validation: opts.validation, trace: TRACE ? step : null,
    onLost: (msg) => {
      process.stderr.write(`exec_dawn: ${msg}\n`);
      process.exit(1);
    },
    onFrame: (fi, img) => fs.writeFileSync(path.join(outDir, `frame_${fi}.rgba`), img),
  });
  const result = {
    device: deviceName, backend: opts.backend, feature_level: featureLevel,
    validation: opts.validation,
    timings: res.timings,
    startup: { ...startup, ...res.startup },
    wgsl_rewrites: res.wgsl_rewrites,
    validation_messages: res.validation_messages,
  };
  fs.writeFileSync(path.join(outDir, 'result.json'), JSON.stringify(result, null, 1));
  res.runner.destroy();
}

main().then(() => process.exit(0), (e) => {
  const msg = e instanceof ScriptError ? e.message : `internal error: ${oneLine(e && e.message || e)}`;
  process.stderr.write(`exec_dawn: ${msg}\n`);
  if (TRACE && e && e.stack) process.stderr.write(e.stack + '\n');
  process.exit(1);
});
