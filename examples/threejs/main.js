// toonflect's shipped GLSL ES 3.00 shaders in three.js: toon objects with outlines and a planar
// mirror (the scene harness/scenes/planar-mirror.toml, exported to planar-mirror.json).
// Every shader, block name, sampler name and vertex input comes from targets/manifest.json.
import * as THREE from 'three';

const PACK = '../../targets/';
const getJSON = async (url) => (await fetch(url)).json();
const manifest = await getJSON(PACK + 'manifest.json');
const scene = await getJSON('./planar-mirror.json');
const [W, H] = scene.size;
const bytes = (b64, Type) => new Type(Uint8Array.from(atob(b64), (c) => c.charCodeAt(0)).buffer);

const renderer = new THREE.WebGLRenderer({ canvas: document.getElementById('view') });
renderer.setSize(W, H);
renderer.autoClear = false;      // each pass clears its own targets (below)
renderer.sortObjects = false;    // draw in scene order, as the reference does
const gl = renderer.getContext();

// ---- the pack: variants, programs and uniform blocks, all from the manifest -----------------
function variant(technique, features) {
  const vs = manifest.techniques[technique].variants;
  return Object.keys(vs).find((k) => Object.entries(features).every(([f, v]) => vs[k].features[f] === v));
}

async function program(technique, features, name) {
  const t = manifest.techniques[technique];
  const stages = [t.programs[name].vertex, t.programs[name].fragment]
    .map((s) => t.variants[variant(technique, features)].stages[s]);
  // three writes `#version 300 es` itself (glslVersion: GLSL3), so the shipped line goes
  const [vs, fs] = await Promise.all(stages.map(async (s) =>
    (await (await fetch(PACK + s.targets.glsl300es.path)).text()).replace(/^#version 300 es\n/, '')));
  return { stages, vs, fs };
}

// A uniform buffer: std140 bytes laid out by the manifest's members (offset, type). three
// uploads it as a UniformsGroup named after the GLSL block; the vertex and fragment stages name
// the same buffer differently, so there is one group per name. A Float32Array value is copied
// bit for bit, so the u32 members (object id, outline width) arrive intact.
class Block {
  constructor(stage, set, binding) {
    this.res = stage.resources.find((r) => r.set === set && r.binding === binding);
    this.data = new ArrayBuffer(this.res.size);
    this.groups = {};
  }
  group(name) {
    if (!this.groups[name]) {
      this.groups[name] = new THREE.UniformsGroup().setName(name);
      this.groups[name].add(new THREE.Uniform(new Float32Array(this.data)));
    }
    return this.groups[name];
  }
  set(values) {
    const f = new Float32Array(this.data), u = new Uint32Array(this.data);
    for (const m of this.res.members) {
      const v = values[m.name];
      if (v !== undefined) (m.type.includes('u32') ? u : f).set(v.isMatrix4 ? v.elements : [...v], m.offset / 4);
    }
  }
}

// A material for `prog` with `bind` = {'set/binding': Block or THREE.Texture}: uniform blocks
// and combined samplers bound by their GLSL ES names (the stage's targets.glsl300es).
function material(prog, bind, options = {}) {
  const groups = new Set(), uniforms = {};
  for (const s of prog.stages) {
    for (const b of s.targets.glsl300es.uniform_blocks) groups.add(bind[`${b.set}/${b.binding}`].group(b.name));
    for (const t of s.targets.glsl300es.samplers) uniforms[t.name] = { value: bind[t.texture.join('/')] };
  }
  const m = new THREE.RawShaderMaterial({ glslVersion: THREE.GLSL3, vertexShader: prog.vs,
    fragmentShader: prog.fs, uniforms, ...options });
  m.uniformsGroups = [...groups];
  return m;
}

// A mesh of the export (interleaved position, normal, uv) with the attributes `prog` reads: the
// manifest gives each input's location, naga's text the GLSL name at that location.
const CHANNEL = { in_position: 0, in_normal: 3, in_uv: 6 };
function geometry(mesh, prog) {
  const g = new THREE.BufferGeometry(), vb = new THREE.InterleavedBuffer(bytes(mesh.vertices, Float32Array), 8);
  const names = {};
  for (const [, loc, name] of prog.vs.matchAll(/layout\(location = (\d+)\) in \w+ (\w+);/g)) names[loc] = name;
  for (const i of prog.stages[0].inputs) {
    const size = +i.type.match(/vec(\d)/)[1];
    g.setAttribute(names[i.location], new THREE.InterleavedBufferAttribute(vb, size, CHANNEL[i.name]));
  }
  g.setIndex(new THREE.BufferAttribute(bytes(mesh.indices, Uint32Array), 1));
  g.userData.box = new THREE.Box3().setFromBufferAttribute(new THREE.InterleavedBufferAttribute(vb, 3, 0));
  return g;
}

function dataTexture({ width, height, rgba8 }, wrap = THREE.ClampToEdgeWrapping) {
  const t = new THREE.DataTexture(bytes(rgba8, Uint8Array), width, height);   // nearest, rows as given
  t.wrapS = t.wrapT = wrap;
  t.needsUpdate = true;
  return t;
}

// A view's targets: colour (rgba8) + the outline G-buffer (rg32ui) + float depth, or one rgba8.
function target(gbuffer) {
  const rt = new THREE.WebGLRenderTarget(W, H, { count: gbuffer ? 2 : 1, depthBuffer: gbuffer,
    depthTexture: gbuffer ? new THREE.DepthTexture(W, H, THREE.FloatType) : null,
    minFilter: THREE.NearestFilter, magFilter: THREE.NearestFilter });
  if (gbuffer) Object.assign(rt.textures[1], { format: THREE.RGIntegerFormat, type: THREE.UnsignedIntType });
  return rt;
}

// three's clear() would glClear the integer attachment too (an error in WebGL 2): clear each one.
function clear(rt, rgba) {
  renderer.setRenderTarget(rt);
  renderer.state.buffers.color.setMask(true);
  renderer.state.buffers.depth.setMask(true);
  gl.clearBufferfv(gl.COLOR, 0, rgba);
  if (rt.textures.length > 1) { gl.clearBufferuiv(gl.COLOR, 1, [0, 0, 0, 0]); gl.clearBufferfv(gl.DEPTH, 0, [1]); }
}

// ---- the scene --------------------------------------------------------------------------------
const maxWidth = Math.max(...scene.objects.map((o) => o.params.outline_width));
const radius = Object.entries(manifest.techniques.outline.features.radius.values)
  .sort((a, b) => a[1] - b[1]).find(([, r]) => +r >= maxWidth)[0];
const toonProg = await program('toon', { outline: 'on' }, 'shade');
const dilateProg = await program('outline', { radius }, 'dilate');
const compositeProg = await program('outline', { radius }, 'composite');
const mirrorProgs = { on: await program('mirror', { highlight: 'on', outline: 'on' }, 'surface'),
  off: await program('mirror', { highlight: 'off', outline: 'on' }, 'surface') };

const camera = new THREE.PerspectiveCamera(scene.camera.fov_y_deg, W / H, scene.camera.near, scene.camera.far);
const light = new THREE.DirectionalLight(new THREE.Color().fromArray(scene.light.color));
light.position.fromArray(scene.light.to_light);      // shines from position towards light.target (the origin)
const ramps = Object.fromEntries(Object.entries(scene.ramps).map(([n, r]) => [n, dataTexture(r)]));
const streaks = Object.fromEntries(Object.entries(scene.textures)
  .map(([n, t]) => [n, dataTexture(t, THREE.RepeatWrapping)]));

function fullscreen(m) {     // a full-screen triangle: 3 vertices, positions from gl_VertexID
  const mesh = new THREE.Mesh(new THREE.BufferGeometry(), m);
  mesh.geometry.setDrawRange(0, 3);
  mesh.frustumCulled = false;
  return mesh;
}
const mask = target(false);
const outlineStyle = new Block(dilateProg.stages[1], 0, 0);
outlineStyle.set({ color: [...scene.outline_color, 1] });   // opaque: the mask's alpha is the coverage
const composite = fullscreen(material(compositeProg, { '0/2': mask.texture }, { blending: THREE.CustomBlending,
  blendSrc: THREE.SrcAlphaFactor, blendDst: THREE.OneMinusSrcAlphaFactor, blendSrcAlpha: THREE.ZeroFactor,
  blendDstAlpha: THREE.OneFactor, depthTest: false, depthWrite: false }));
const newView = () => {
  const rt = target(true);
  return { rt, scene: new THREE.Scene(), frame: new Block(toonProg.stages[0], 0, 0),
    dilate: fullscreen(material(dilateProg, { '0/0': outlineStyle, '0/1': rt.textures[1] }, { depthTest: false })) };
};
const main = newView(), objects = [], mirrors = [];

for (const o of scene.objects) {
  if (!['toon', 'mirror'].includes(o.technique) || (o.params.reflection_scale ?? 1) !== 1) {
    throw new Error(`${o.name}: this example draws toon and full-size mirror objects only`);
  }
  const mirror = o.technique === 'mirror', prog = mirror ? mirrorProgs[o.params.highlight ? 'on' : 'off'] : toonProg;
  const block = new Block(prog.stages[0], 1, 0);
  const bind = { '0/0': main.frame, '1/0': block, '1/1': ramps[o.params.ramp] };
  const mesh = new THREE.Mesh(geometry(scene.meshes[o.mesh], prog));
  mesh.position.fromArray(o.translate);
  mesh.rotation.set(...o.rotate_deg.map(THREE.MathUtils.degToRad), 'ZYX');   // the pack's Rz Ry Rx
  mesh.scale.fromArray(o.scale);
  mesh.frustumCulled = false;
  main.scene.add(mesh);
  objects.push({ o, mesh, block });
  if (mirror) {
    const view = newView(), mblock = new Block(prog.stages[1], 1, 1);
    Object.assign(bind, { '1/1': mblock, '1/2': view.rt.textures[0], '1/4': streaks[o.params.streaks] });
    mirrors.push({ o, mesh, view, block: mblock });
  }
  mesh.material = material(prog, bind);
}
for (const m of mirrors) {    // each mirror's view: the toon objects, seen mirrored (winding swapped)
  for (const { o, mesh, block } of objects.filter((x) => x.o.technique === 'toon')) {
    const r = mesh.clone();
    const bind = { '0/0': m.view.frame, '1/0': block, '1/1': ramps[o.params.ramp] };
    r.material = material(toonProg, bind, { side: THREE.BackSide });
    m.view.scene.add(r);
  }
}
const present = fullscreen(material(compositeProg, { '0/2': main.rt.texture }, { blending: THREE.NoBlending }));

// ---- one frame --------------------------------------------------------------------------------
// The pack's clip space has depth 0..1 (naga's GLSL maps it to GL's -1..1); three's projection
// is GL's already, so the uniforms get it through this remap. y is left as three has it.
const DEPTH_0_1 = new THREE.Matrix4().set(1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 0.5, 0.5, 0, 0, 0, 1);

function reflection({ normal: n, constant: d }) {    // about the plane n.x + d = 0
  return new THREE.Matrix4().set(
    1 - 2 * n.x * n.x, -2 * n.x * n.y, -2 * n.x * n.z, -2 * d * n.x,
    -2 * n.y * n.x, 1 - 2 * n.y * n.y, -2 * n.y * n.z, -2 * d * n.y,
    -2 * n.z * n.x, -2 * n.z * n.y, 1 - 2 * n.z * n.z, -2 * d * n.z, 0, 0, 0, 1);
}

// Lengyel's oblique near plane for a depth-0..1 projection: nothing behind the mirror is drawn.
function oblique(proj, planeView) {
  const inv = proj.clone().invert(), e = proj.clone().elements;
  const c = planeView.clone().applyMatrix4(inv.clone().transpose());
  const q = new THREE.Vector4(Math.sign(c.x), Math.sign(c.y), 1, 1).applyMatrix4(inv);
  const s = (e[3] * q.x + e[7] * q.y + e[11] * q.z + e[15] * q.w) / planeView.dot(q);
  [e[2], e[6], e[10], e[14]] = [planeView.x * s, planeView.y * s, planeView.z * s, planeView.w * s];
  return new THREE.Matrix4().fromArray(e);
}

function setFrame(block, proj, view, eye) {
  const toLight = light.position.clone().sub(light.target.position).normalize();
  block.set({ view_proj: proj.clone().multiply(view), view, camera_pos: [...eye, 1], light_dir: [...toLight, 0],
    light_color: [...light.color, 0], viewport: [W, H, 1 / W, 1 / H] });
}

function drawView({ rt, scene: objects, dilate }) {     // shade, then the outline passes
  clear(rt, [...scene.background, 1]);
  renderer.render(objects, camera);
  clear(mask, [0, 0, 0, 0]);
  renderer.render(dilate, camera);
  renderer.setRenderTarget(rt);
  gl.drawBuffers([gl.COLOR_ATTACHMENT0, gl.NONE]);   // the composite writes colour only (WebGL 2 would
  renderer.render(composite, camera);               // refuse a draw that leaves the G-buffer unwritten)
  gl.drawBuffers([gl.COLOR_ATTACHMENT0, gl.COLOR_ATTACHMENT1]);   // as three set them for this target
}

// A mirror's reflection: the main camera mirrored in its plane (view x R, det -1), the near plane
// moved onto the mirror; then its block: centre and axes of its box for the streaks.
function drawMirror({ o, mesh, view, block }, proj) {
  const mw = mesh.matrixWorld;
  const plane = new THREE.Plane().setFromNormalAndCoplanarPoint(new THREE.Vector3(0, 1, 0)
    .applyNormalMatrix(new THREE.Matrix3().getNormalMatrix(mw)), new THREE.Vector3().setFromMatrixPosition(mw));
  mesh.visible = plane.distanceToPoint(camera.position) > 1e-6;     // a mirror facing away is not drawn
  if (!mesh.visible) return;
  const r = reflection(plane), mview = camera.matrixWorldInverse.clone().multiply(r);
  const pv = new THREE.Vector4(...plane.normal, plane.constant).applyMatrix4(mview.clone().invert().transpose());
  const mproj = pv.w < -1e-6 * Math.hypot(pv.x, pv.y, pv.z) ? oblique(proj, pv) : proj;
  setFrame(view.frame, mproj, mview, camera.position.clone().applyMatrix4(r));
  drawView(view);
  const box = mesh.geometry.userData.box, size = box.getSize(new THREE.Vector3());
  const u = new THREE.Vector3().setFromMatrixColumn(mw, 0), v = new THREE.Vector3().setFromMatrixColumn(mw, 2);
  block.set({ center: [...box.getCenter(new THREE.Vector3()).applyMatrix4(mw), 1],
    axis_u: [...u.clone().normalize(), u.length() * size.x], axis_v: [...v.clone().normalize(), v.length() * size.z],
    highlight: [...o.params.highlight_color, o.params.streak_weight], surface: [o.params.reflectivity, 0, 0, 0] });
}

function draw(frame) {
  const pose = scene.camera.poses[frame];
  camera.position.fromArray(pose.position);
  camera.up.fromArray(pose.up);
  camera.lookAt(...pose.target);
  main.scene.updateMatrixWorld();
  camera.updateMatrixWorld();
  const proj = DEPTH_0_1.clone().multiply(camera.projectionMatrix);
  for (const { o, mesh, block } of objects) {
    const normal = new THREE.Matrix4().setFromMatrix3(new THREE.Matrix3().getNormalMatrix(mesh.matrixWorld));
    block.set({ model: mesh.matrixWorld, normal_matrix: normal, color: [...o.params.color, 1],
      outline: [o.id, o.params.outline_width, 0, 0] });
  }
  for (const m of mirrors) drawMirror(m, proj);
  setFrame(main.frame, proj, camera.matrixWorldInverse, camera.position);
  drawView(main);
  renderer.setRenderTarget(null);
  renderer.render(present, camera);                    // the composite shader as a plain copy to the canvas
}

// The picture as the reference stores it: rows top first (GL reads the bottom row first).
function pixels() {
  const buf = new Uint8Array(W * H * 4), out = new Uint8Array(W * H * 4);
  renderer.readRenderTargetPixels(main.rt, 0, 0, W, H, buf);
  for (let y = 0; y < H; y++) out.set(buf.subarray((H - 1 - y) * W * 4, (H - y) * W * 4), y * W * 4);
  return out;
}

const slider = document.getElementById('frame');
slider.max = scene.frames - 1;
slider.oninput = () => draw(+slider.value);
draw(0);
window.toonflect = { scene, draw, pixels };     // for tests and tools
