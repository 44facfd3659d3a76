// page.mjs: the one page script of the browser runtimes (chromium-webgpu, chromium-webgl2):
// runs a FrameScript in the page with framescript_webgpu.mjs or framescript_webgl2.mjs.
// harness/toonflect_harness/exec_chromium.py loads it from a fake origin it serves from disk
// (Playwright page.route), and calls
//
//   run({ api: 'webgpu' | 'webgl2', script: '/fs/ABS/SCRIPT/DIR', validation })
//     -> { ok: true, device: {...}, timings, startup, validation_messages, wgsl_rewrites,
//          frames: [base64 of H x W x 4 bytes, row 0 = the top] }
//      | { ok: false, error: 'one line naming the frame / pass / draw / resource' }
//
// io: every path of the script is fetched from `script` + '/' + path (relative paths) or
// '/fs' + path (absolute ones); a failed fetch says its HTTP status. Before each pass the page
// logs `toonflect-step: <where>` with console.debug, so the caller can say which pass a
// browser console message came from. probe() reports what the browser offers, for available().

import { ScriptError, oneLine, now, loadScript } from './framescript_common.mjs';

function pageIO(base) {
  const url = (p) => (p.startsWith('/') ? `/fs${p}` : `${base}/${p}`);
  const get = async (p) => {
    const r = await fetch(url(p));
    if (!r.ok) {
      const e = new Error(`HTTP ${r.status}`);
      e.code = `HTTP ${r.status}`;
      throw e;
    }
    return r;
  };
  return {
    bytes: async (p) => new Uint8Array(await (await get(p)).arrayBuffer()),
    text: async (p) => (await get(p)).text(),
  };
}

const toBase64 = (u8) => u8.toBase64();

// Each pass announced on the console first (see the top comment).
const hooks = (frames) => ({
  onFrame: (fi, img) => { frames.push(toBase64(img)); },
  onPass: (where) => console.debug(`toonflect-step: ${where}`),
});

async function webgpu(loaded, frames) {
  const { openDevice, execute } = await import('./framescript_webgpu.mjs');
  const t = now();
  const opened = await openDevice(navigator.gpu, { featureLevel: 'core', label: 'toonflect chromium-webgpu' });
  const device_ms = now() - t;
  const res = await execute(opened.device, loaded, { featureLevel: 'core', ...hooks(frames) });
  res.runner.destroy();
  const core = opened.device.features.has('core-features-and-limits');
  return { ...res, runner: undefined, startup: { device_ms, ...res.startup },
    device: { api: 'webgpu', ...opened.adapterInfo, feature_level: core ? 'core' : 'compatibility',
      features: opened.features } };
}

async function webgl2(loaded, frames) {
  const { openContext, execute } = await import('./framescript_webgl2.mjs');
  const t = now();
  const ctx = openContext(new OffscreenCanvas(1, 1));
  const device_ms = now() - t;
  const res = await execute(ctx.gl, loaded, { target: 'glsl300es', ...hooks(frames) });
  if (ctx.gl.isContextLost()) throw new ScriptError('the WebGL 2 context was lost');
  res.runner.destroy();
  return { ...res, runner: undefined, startup: { device_ms },
    device: { api: 'webgl2', renderer: ctx.renderer, vendor: ctx.vendor, version: ctx.version,
      extensions: ctx.extensions } };
}

export async function run({ api, script, validation = false }) {
  const frames = [];
  try {
    const t = now();
    const loaded = await loadScript(pageIO(script), api === 'webgl2' ? 'glsl300es' : 'wgsl');
    const load_ms = now() - t;
    const out = await (api === 'webgl2' ? webgl2 : webgpu)(loaded, frames);
    out.startup.load_ms = load_ms;
    return { ok: true, ...out, validation, frames };
  } catch (e) {
    const msg = e instanceof ScriptError ? e.message : `internal error: ${oneLine(e && e.message || e)}`;
    return { ok: false, error: msg };
  }
}

export async function probe() {
  const out = {};
  try {
    const a = navigator.gpu ? await navigator.gpu.requestAdapter() : null;
    out.webgpu = !navigator.gpu ? { ok: false, why: 'navigator.gpu is undefined' }
      : !a ? { ok: false, why: 'navigator.gpu.requestAdapter() returned null' }
        : { ok: true, vendor: a.info.vendor, architecture: a.info.architecture, device: a.info.device,
          description: a.info.description, core: a.features.has('core-features-and-limits') };
  } catch (e) {
    out.webgpu = { ok: false, why: oneLine(e && e.message || e) };
  }
  try {
    const { openContext } = await import('./framescript_webgl2.mjs');
    const c = openContext(new OffscreenCanvas(1, 1));
    out.webgl2 = { ok: true, renderer: c.renderer, version: c.version };
  } catch (e) {
    out.webgl2 = { ok: false, why: oneLine(e && e.message || e) };
  }
  return out;
}
