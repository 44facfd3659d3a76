// gallery.mjs: the live gallery page (harness/toonflect_harness/gallery.py builds the folder).
//
// For each scene of gallery.json: its FrameScript (scenes/<name>/frame.json, every frame of the
// camera path) is run by the same executors as the chromium-webgl2 / chromium-webgpu runtimes
// (web/framescript_webgl2.mjs, web/framescript_webgpu.mjs) on the shipped pack's files, and the
// frames play in a loop beside the reference runtime's frames and their difference.
// Controls (gallery.json "controls", found by gallery.py):
//   direct   the slider / colour / checkbox value is written as float32, uint32 or int32 into
//            the listed uniform words ({buffer, frame, offset, type, component}) of the loaded
//            script before it runs (frame -1: the buffer's static data);
//   discrete one prepared FrameScript per value (scenes/<name>/alt/<id>/<value>/); one discrete
//            control at a time is away from its default, direct ones apply on top.
// The page computes nothing about a scene: the planner did, the page only writes its numbers.
//
// For tests (tests/test_gallery.py): window.gallery = { ready: Promise, api,
//   frames(scene) -> [base64 H x W x 4, row 0 = top], stats(scene) -> [{differing, max_abs}],
//   set(scene, id, value) -> Promise (resolves once the scene has rendered with it) }.

import { loadScript, ScriptError, oneLine } from './web/framescript_common.mjs';

const $ = (sel, el = document) => el.querySelector(sel);
const h = (tag, attrs = {}, ...kids) => {
  const el = document.createElement(tag);
  for (const [k, v] of Object.entries(attrs)) {
    if (k === 'class') el.className = v;
    else if (k.startsWith('on')) el.addEventListener(k.slice(2), v);
    else el.setAttribute(k, v);
  }
  for (const k of kids) el.append(k);
  return el;
};
const toBase64 = (u8) => u8.toBase64();

// ------------------------------------------------------------------ io: fetch with a cache
const fetched = new Map();
function io(base) {
  const get = async (p) => {
    const url = new URL(p, base).href;
    if (!fetched.has(url)) {
      fetched.set(url, fetch(url).then(async (r) => {
        if (!r.ok) {
          const e = new Error(`HTTP ${r.status} for ${url}`);
          e.code = `HTTP ${r.status}`;
          throw e;
        }
        return new Uint8Array(await r.arrayBuffer());
      }));
    }
    return (await fetched.get(url)).slice();     // a copy: the page writes controls into it
  };
  return { bytes: get, text: async (p) => new TextDecoder().decode(await get(p)) };
}

// ------------------------------------------------------------------ the APIs
const apis = {
  async webgl2() {
    const m = await import('./web/framescript_webgl2.mjs');
    const ctx = m.openContext(new OffscreenCanvas(1, 1));
    return {
      name: 'webgl2', target: 'glsl300es', about: ctx.renderer,
      run: async (loaded, onFrame) => {
        const res = await m.execute(ctx.gl, loaded, { target: 'glsl300es', onFrame });
        res.runner.destroy();
        if (ctx.gl.isContextLost()) throw new ScriptError('the WebGL 2 context was lost');
      },
    };
  },
  async webgpu() {
    const m = await import('./web/framescript_webgpu.mjs');
    const opened = await m.openDevice(navigator.gpu, { featureLevel: 'core', label: 'toonflect gallery' });
    const info = opened.adapterInfo;
    opened.device.destroy();
    return {
      name: 'webgpu', target: 'wgsl', about: `${info.vendor} ${info.architecture} ${info.description || ''}`.trim(),
      run: async (loaded, onFrame) => {
        // a device per render: destroying the runner destroys its device
        const dev = await m.openDevice(navigator.gpu, { featureLevel: 'core', label: 'toonflect gallery' });
        const res = await m.execute(dev.device, loaded, { featureLevel: 'core', onFrame });
        res.runner.destroy();
      },
    };
  },
};

async function webgpuOffered() {
  try {
    return !!(navigator.gpu && await navigator.gpu.requestAdapter());
  } catch {
    return false;
  }
}

// ------------------------------------------------------------------ one scene
class SceneView {
  constructor(doc) {
    this.doc = doc;
    this.values = Object.fromEntries(doc.controls.map((c) => [c.id, c.default]));
    this.frames = [];
    this.stats = [];
    this.frame = 0;
    this.pending = null;
    this.rendering = Promise.resolve();
    const [W, H] = doc.size;
    const canvas = () => h('canvas', { width: W, height: H });
    this.live = canvas();
    this.ref = canvas();
    this.diff = canvas();
    this.info = h('div', { class: 'info' }, 'rendering…');
    this.el = h('section', { class: 'scene', id: `scene-${doc.name}` },
      h('h2', {}, doc.name),
      h('div', { class: 'views', style: `--w:${W * 1.5}px` },
        h('figure', {}, this.live, h('figcaption', {}, 'live, in this browser')),
        h('figure', {}, this.ref, h('figcaption', {}, `reference (${gallery.referenceRuntime})`)),
        h('figure', {}, this.diff, h('figcaption', {}, 'difference (magenta: differs)'))),
      this.info,
      this.controlsEl(),
      this.notOffered());
    this.refs = [];
    this.references = Promise.all(doc.references.map((rel) => this.image(`scenes/${doc.name}/${rel}`)))
      .then((refs) => { this.refs = refs; return refs; });
  }

  async image(url) {
    const r = await fetch(url);
    if (!r.ok) throw new Error(`HTTP ${r.status} for ${url}`);
    const bmp = await createImageBitmap(await r.blob(), { colorSpaceConversion: 'none', premultiplyAlpha: 'none' });
    const c = new OffscreenCanvas(bmp.width, bmp.height);
    const g = c.getContext('2d', { colorSpace: 'srgb' });
    g.drawImage(bmp, 0, 0);
    return g.getImageData(0, 0, bmp.width, bmp.height).data;
  }

  controlsEl() {
    const box = h('div', { class: 'controls' });
    this.shows = {};
    this.box = box;
    for (const c of this.doc.controls) {
      let input;
      const out = h('output', {});
      const show = () => { out.textContent = c.kind === 'rgb' || c.mode === 'discrete' ? '' : String(this.values[c.id]); };
      if (c.mode === 'discrete') {
        input = h('select', {}, ...c.values.map((v) => h('option', { value: String(v) }, String(v))));
        input.value = String(c.default);
      } else if (c.kind === 'rgb') {
        input = h('input', { type: 'color', value: rgbHex(c.default) });
      } else if (c.kind === 'bool') {
        input = h('input', { type: 'checkbox' });
        input.checked = !!c.default;
      } else {
        input = h('input', { type: 'range', min: c.min, max: c.max, step: c.step, value: c.default });
      }
      input.dataset.control = c.id;
      input.title = `${c.doc} (objects: ${c.objects.join(', ')})`;
      input.addEventListener('input', () => this.change(c, valueOf(c, input)));
      this.shows[c.id] = show;
      show();
      box.append(h('label', {}, h('span', {}, c.label), input, out));
    }
    return box;
  }

  notOffered() {
    if (!this.doc.not_offered.length) return '';
    return h('details', { class: 'not-offered' }, h('summary', {}, `${this.doc.not_offered.length} parameters not offered`),
      h('ul', {}, ...this.doc.not_offered.map((n) => h('li', {}, `${n.id}: ${n.why}`))));
  }

  // A control moved to `value` (from its input, or from set()): one discrete control at a time
  // is away from its default, then the scene renders again.
  change(c, value) {
    this.values[c.id] = value;
    if (c.mode === 'discrete' && String(value) !== String(c.default)) {
      for (const o of this.doc.controls) {
        if (o.mode === 'discrete' && o.id !== c.id) {
          this.values[o.id] = o.default;
          $(`[data-control="${o.id}"]`, this.box).value = String(o.default);
        }
      }
    }
    this.shows[c.id]();
    this.schedule();
  }

  set(id, value) {
    const c = this.doc.controls.find((x) => x.id === id);
    const input = $(`[data-control="${id}"]`, this.el);
    if (!c || !input) throw new Error(`scene ${this.doc.name}: no control ${id}`);
    if (input.type === 'checkbox') input.checked = !!value;
    else if (input.type === 'color') input.value = rgbHex(value);
    else input.value = String(value);
    this.change(c, value);             // the exact value (a colour input rounds to 1/255)
    return this.settled();
  }

  schedule() {
    clearTimeout(this.timer);
    this.pending = new Promise((resolve) => {
      this.timer = setTimeout(() => { this.rendering = this.rendering.then(() => this.render()).then(resolve); }, 120);
    });
  }

  async settled() {
    while (this.pending) {
      const p = this.pending;
      await p;
      if (this.pending === p) this.pending = null;
    }
    await this.rendering;
  }

  scriptBase() {
    const alt = this.doc.controls.find((c) => c.mode === 'discrete' && String(this.values[c.id]) !== String(c.default));
    const rel = alt ? `alt/${alt.id}/${this.values[alt.id]}/` : '';
    return new URL(`scenes/${this.doc.name}/${rel}`, location.href).href;
  }

  async render() {
    const api = gallery.current;
    const t0 = performance.now();
    try {
      const loaded = await loadScript(io(this.scriptBase()), api.target);
      for (const c of this.doc.controls) {
        if (c.mode === 'direct') write(loaded, c, this.values[c.id]);
      }
      const frames = [];
      await api.run(loaded, (fi, img) => frames.push(img.slice()));
      this.frames = frames;
      const refs = await this.references;
      this.stats = frames.map((img, i) => difference(img, refs[i]));
      this.diffImages = frames.map((img, i) => diffImage(img, refs[i]));
      const ms = performance.now() - t0;
      const bad = this.stats.filter((s) => s.differing > 0).length;
      this.info.className = 'info';
      this.info.textContent = `${api.name}: ${frames.length} frames in ${ms.toFixed(0)} ms (load + run); `
        + this.stats.map((s, i) => `frame ${i}: ${s.differing} px differ (max ${s.max_abs})`).join(', ')
        + (bad ? '' : ' — equal to the reference');
      this.el.classList.remove('failed');
      this.show(this.frame);
    } catch (e) {
      const msg = e instanceof ScriptError ? e.message : `internal error: ${oneLine(e && e.stack || e)}`;
      this.info.className = 'info bad';
      this.info.textContent = `${api.name}: ${msg}`;
      this.el.classList.add('failed');
      console.error(`gallery: ${this.doc.name}: ${msg}`);
    }
  }

  show(i) {
    if (!this.frames.length) return;
    this.frame = i % this.frames.length;
    const [W, H] = this.doc.size;
    put(this.live, this.frames[this.frame], W, H);
    if (this.refs[this.frame]) put(this.ref, this.refs[this.frame], W, H);
    if (this.diffImages && this.diffImages[this.frame]) put(this.diff, this.diffImages[this.frame], W, H);
  }
}

function rgbHex(v) {
  return '#' + v.map((x) => Math.round(Math.min(1, Math.max(0, x)) * 255).toString(16).padStart(2, '0')).join('');
}

function valueOf(c, input) {
  if (c.mode === 'discrete') return c.values.find((v) => String(v) === input.value);
  if (c.kind === 'rgb') return [1, 3, 5].map((i) => parseInt(input.value.slice(i, i + 2), 16) / 255);
  if (c.kind === 'bool') return input.checked;
  return Number(input.value);
}

// A direct control's value into the loaded script's uniform words (as gallery.py found them).
function write(loaded, c, value) {
  const comps = c.kind === 'rgb' ? value : [c.kind === 'bool' ? (value ? 1 : 0) : value];
  for (const t of c.targets) {
    const s = loaded.script;
    const rel = t.frame >= 0 ? s.frames[t.frame].buffers[t.buffer] : s.buffers[t.buffer] && s.buffers[t.buffer].data;
    const bytes = rel && loaded.blob(rel);
    if (!bytes) throw new ScriptError(`control ${c.id}: no buffer '${t.buffer}' in frame ${t.frame}`);
    const dv = new DataView(bytes.buffer, bytes.byteOffset, bytes.byteLength);
    const v = comps[t.component];
    if (t.type === 'f32') dv.setFloat32(t.offset, v, true);
    else if (t.type === 'u32') dv.setUint32(t.offset, Math.round(v), true);
    else dv.setInt32(t.offset, Math.round(v), true);
  }
}

function difference(img, ref) {
  if (!ref) return { differing: -1, max_abs: -1 };
  let differing = 0, maxAbs = 0;
  for (let p = 0; p < img.length; p += 4) {
    let d = 0;
    for (let k = 0; k < 4; k++) d = Math.max(d, Math.abs(img[p + k] - ref[p + k]));
    if (d > 0) differing++;
    maxAbs = Math.max(maxAbs, d);
  }
  return { differing, max_abs: maxAbs };
}

function diffImage(img, ref) {
  const out = new Uint8ClampedArray(img.length);
  for (let p = 0; p < img.length; p += 4) {
    let d = 0;
    for (let k = 0; k < 3; k++) d = Math.max(d, Math.abs(img[p + k] - (ref ? ref[p + k] : 0)));
    const grey = (img[p] + img[p + 1] + img[p + 2]) / 12 + 160;      // a faint copy of the frame
    out.set(d > 0 ? [255, 0, 255, 255] : [grey, grey, grey, 255], p);
  }
  return out;
}

function put(canvas, rgba, W, H) {
  const px = new Uint8ClampedArray(rgba.length);
  px.set(rgba);
  for (let p = 3; p < px.length; p += 4) px[p] = 255;      // shown opaque (the frames' alpha is data)
  canvas.getContext('2d').putImageData(new ImageData(px, W, H), 0, 0);
}

// ------------------------------------------------------------------ the page
const gallery = {
  referenceRuntime: 'vulkan-spirv', views: {}, current: null, api: null,
  frames: (name) => gallery.views[name].frames.map(toBase64),
  stats: (name) => gallery.views[name].stats,
  set: (name, id, value) => gallery.views[name].set(id, value),
  settled: (name) => gallery.views[name].settled(),
};
window.gallery = gallery;

async function useApi(name) {
  const status = $('#status');
  status.textContent = `opening ${name}…`;
  gallery.current = await apis[name]();
  gallery.api = name;
  status.textContent = `${name}: ${gallery.current.about}`;
  for (const v of Object.values(gallery.views)) await (v.rendering = v.rendering.then(() => v.render()));
}

async function main() {
  const doc = await (await fetch('gallery.json')).json();
  gallery.referenceRuntime = doc.reference_runtime;
  const main = $('#scenes');
  for (const s of doc.scenes) {
    const v = new SceneView(s);
    gallery.views[s.name] = v;
    main.append(v.el);
  }
  const sel = $('#api');
  if (await webgpuOffered()) sel.append(h('option', { value: 'webgpu' }, 'WebGPU (WGSL)'));
  const wanted = new URLSearchParams(location.search).get('api');
  if (wanted && [...sel.options].some((o) => o.value === wanted)) sel.value = wanted;
  sel.addEventListener('change', () => { gallery.ready = useApi(sel.value); });
  await useApi(sel.value);
  let tick = 0;
  setInterval(() => {
    if (!$('#play').checked) return;
    tick++;
    for (const v of Object.values(gallery.views)) v.show(tick);
  }, 400);
}

gallery.ready = main().catch((e) => {
  $('#status').textContent = `failed: ${oneLine(e && e.message || e)}`;
  console.error(`gallery: ${oneLine(e && e.stack || e)}`);
  throw e;
});
