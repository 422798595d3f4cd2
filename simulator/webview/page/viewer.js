// The swarmanoid browser viewer: draws the frames the server streams (simulator/webview/
// frames.h) with three.js instanced meshes, and sends the commands of docs/viewer.md.
import * as THREE from 'three';
import { OrbitControls } from '/OrbitControls.js';

const $ = (id) => document.getElementById(id);
const KIND_BOX = 0, KIND_CYLINDER = 1, KIND_DISC = 2, KIND_SPHERE = 3, KIND_LINE = 4;
const SOLID_BYTES = 46, ENTITY_BYTES = 28;

// --- three.js scene: z up, like the simulator ---
const renderer = new THREE.WebGLRenderer({ antialias: false, preserveDrawingBuffer: true });
renderer.setPixelRatio(1);
renderer.setSize(innerWidth, innerHeight);
$('view').appendChild(renderer.domElement);
const scene = new THREE.Scene();
scene.background = new THREE.Color(0x2a2d33);
const camera = new THREE.PerspectiveCamera(45, innerWidth / innerHeight, 0.01, 2000);
camera.up.set(0, 0, 1);
const controls = new OrbitControls(camera, renderer.domElement);
// What is drawn depends on the view (what it shows, how large robots are): moving it redraws.
controls.addEventListener('change', () => { state.dirty = true; });
scene.add(new THREE.HemisphereLight(0xffffff, 0x444455, 1.6));
const sun = new THREE.DirectionalLight(0xffffff, 1.4);
sun.position.set(3, -4, 8);
scene.add(sun);
addEventListener('resize', () => {
  renderer.setSize(innerWidth, innerHeight);
  camera.aspect = innerWidth / innerHeight;
  camera.updateProjectionMatrix();
});

// Unit solids: a box of side 1, a cylinder of radius 1 and height 1 along y (turned onto z),
// a sphere of radius 1.
// Two sets: fine, and coarse for entities a few dozen pixels wide (software WebGL pays for every
// vertex: LEDs of 63 vertices on 300 foot-bots in view took half the frame).
const units = [{
  [KIND_BOX]: new THREE.BoxGeometry(1, 1, 1),
  [KIND_CYLINDER]: new THREE.CylinderGeometry(1, 1, 1, 16),
  [KIND_SPHERE]: new THREE.SphereGeometry(1, 8, 6),
}, {
  [KIND_BOX]: new THREE.BoxGeometry(1, 1, 1),
  [KIND_CYLINDER]: new THREE.CylinderGeometry(1, 1, 1, 8),
  [KIND_SPHERE]: new THREE.SphereGeometry(1, 4, 2),
}];
const COARSE_PIXELS = 48;  // an entity narrower than this on the screen is drawn coarse
const litMaterial = new THREE.MeshLambertMaterial({ vertexColors: true });
const glowMaterial = new THREE.MeshBasicMaterial({ vertexColors: true });
const haloMaterial = new THREE.MeshBasicMaterial({ vertexColors: true, transparent: true, opacity: 0.35, blending: THREE.AdditiveBlending, depthWrite: false });
const materials = [litMaterial, glowMaterial, haloMaterial];
const markMaterial = new THREE.MeshBasicMaterial();

// --- what the server said ---
const state = {
  client: 0, scene: null, tick: 0, status: null, looks: new Map(),
  poses: [],   // per entity: { p: [x, y, z], q: [x, y, z, w], look }
  dirty: true, selected: null, fps: 0, frames: 0, lastMessage: null, messages: [],
  pinned: [],          // robots selected besides the main one (shift-click)
  inspectedById: {},   // the last inspect message of each selected robot
  fsm: { labels: [], of: new Map() },  // entity index -> label index ("machine:state")
  population: [],      // samples { tick, counts: { label: n } }, the last 300
  pinnedHistory: [],   // samples { tick, states: [label index per pinned robot] }
  trails: new Map(),   // entity index -> [x, y, z, ...] (the last 60 points)
  showTrails: false, fsmColors: false, error: null,
};
window.viewer = state;

// A look's solids, with each one's matrix in the body frame, made once per look.
const turnYtoZ = new THREE.Matrix4().makeRotationX(Math.PI / 2);
function parseLook(view, at) {
  const count = view.getUint16(at, true);
  const solids = [];
  let o = at + 2;
  for (let i = 0; i < count; i++, o += SOLID_BYTES) {
    const kind = view.getUint8(o), shading = view.getUint8(o + 1);
    const color = new THREE.Color(view.getUint8(o + 2) / 255, view.getUint8(o + 3) / 255, view.getUint8(o + 4) / 255);
    const f = (k) => view.getFloat32(o + 6 + 4 * k, true);
    const c = new THREE.Vector3(f(0), f(1), f(2)), q = new THREE.Quaternion(f(3), f(4), f(5), f(6));
    const s = [f(7), f(8), f(9)];
    const m = new THREE.Matrix4();
    let drawn = kind;
    if (kind === KIND_BOX) m.compose(c, q, new THREE.Vector3(s[0], s[1], s[2]));
    else if (kind === KIND_SPHERE) m.compose(c, q, new THREE.Vector3(s[0], s[0], s[0]));
    else if (kind === KIND_CYLINDER || kind === KIND_DISC) {
      const h = kind === KIND_DISC ? 0.002 : s[2];
      m.compose(c, q, new THREE.Vector3(1, 1, 1));
      m.multiply(new THREE.Matrix4().makeTranslation(0, 0, h / 2)).multiply(turnYtoZ)
        .multiply(new THREE.Matrix4().makeScale(s[0], h, s[0]));
      drawn = KIND_CYLINDER;
    }
    solids.push({ kind: drawn, line: kind === KIND_LINE, shading, color, matrix: m, size: Math.max(...s.map(Math.abs)),
                  a: c, b: new THREE.Vector3(s[0], s[1], s[2]) });
  }
  return lookOf(solids);
}

// A look, drawn as one merged geometry per material (lit, glow, halo), each instanced once per
// entity that has the look: an entity is one instance, not one per solid (software WebGL pays
// for every instance). Also what a robot a few pixels wide is drawn as: a dot of its extent
// (m) in its main colour (its most frequent lit LED colour, else its largest solid's).
const LED_OFF = [46, 46, 50];
function lookOf(solids) {
  const parts = [];
  for (let shading = 0; shading < 3; shading++) {
    const mine = solids.filter((x) => !x.line && x.shading === shading);
    if (mine.length) parts.push({ shading, geometry: units.map((unit) => mergedGeometry(mine, unit)) });
  }
  let radius = 0.01, largest = null;
  const glow = new Map();
  for (const x of solids) {
    if (x.line) continue;
    const e = new THREE.Vector3().setFromMatrixPosition(x.matrix);
    radius = Math.max(radius, Math.hypot(e.x, e.y) + x.size / 2);
    if (!largest || x.size > largest.size) largest = x;
    const rgb = [x.color.r, x.color.g, x.color.b].map((v) => Math.round(v * 255));
    if (x.shading === 1 && x.size < 0.05 && rgb.join() !== LED_OFF.join()) glow.set(x.color.getHexString(), (glow.get(x.color.getHexString()) || 0) + 1);
  }
  let main = largest ? largest.color : new THREE.Color(0.7, 0.7, 0.7);
  if (glow.size) main = new THREE.Color('#' + [...glow.entries()].sort((a, b) => b[1] - a[1])[0][0]);
  return { solids, parts, lines: solids.filter((x) => x.line), radius, main };
}

// The solids' unit shapes, moved into the body frame and merged, each vertex in its solid's
// colour.
function mergedGeometry(solids, unit) {
  let vertices = 0, indices = 0;
  for (const x of solids) { vertices += unit[x.kind].attributes.position.count; indices += unit[x.kind].index.count; }
  const position = new Float32Array(3 * vertices), normal = new Float32Array(3 * vertices), color = new Float32Array(3 * vertices);
  const index = new Uint32Array(indices);
  const v = new THREE.Vector3(), nm = new THREE.Matrix3();
  let at = 0, ai = 0;
  for (const x of solids) {
    const g = unit[x.kind], p = g.attributes.position, n = g.attributes.normal;
    nm.getNormalMatrix(x.matrix);
    for (let i = 0; i < g.index.count; i++) index[ai++] = at + g.index.array[i];
    for (let i = 0; i < p.count; i++, at++) {
      v.fromBufferAttribute(p, i).applyMatrix4(x.matrix).toArray(position, 3 * at);
      v.fromBufferAttribute(n, i).applyMatrix3(nm).normalize().toArray(normal, 3 * at);
      color[3 * at] = x.color.r; color[3 * at + 1] = x.color.g; color[3 * at + 2] = x.color.b;
    }
  }
  const geometry = new THREE.BufferGeometry();
  geometry.setAttribute('position', new THREE.BufferAttribute(position, 3));
  geometry.setAttribute('normal', new THREE.BufferAttribute(normal, 3));
  geometry.setAttribute('color', new THREE.BufferAttribute(color, 3));
  geometry.setIndex(new THREE.BufferAttribute(index, 1));
  return geometry;
}

// A robot's path: a point each time it moved 2 cm; every robot's in swarms of up to 2,000,
// the selected ones' in larger ones.
const TRAIL_POINTS = 60;
function addTrail(index, p) {
  const e = state.scene && state.scene.entities[index];
  if (!e || !e.robot) return;
  if (state.poses.length > 2000 && e.id !== state.selected && !state.pinned.includes(e.id)) return;
  let t = state.trails.get(index);
  if (!t) state.trails.set(index, (t = []));
  const n = t.length;
  if (n && Math.hypot(t[n - 3] - p[0], t[n - 2] - p[1]) < 0.02) return;
  if (n && Math.hypot(t[n - 3] - p[0], t[n - 2] - p[1]) > 1.0) t.length = 0;  // a jump (a move, a seek)
  t.push(p[0], p[1], p[2] + 0.005);
  if (t.length > 3 * TRAIL_POINTS) t.splice(0, 3);
}

function applyFrame(buffer) {
  const view = new DataView(buffer);
  let o = 0;
  if (view.getUint8(o) !== 1) return;
  const key = (view.getUint8(o + 1) & 1) !== 0;
  state.tick = Number(view.getBigUint64(o + 2, true));
  o = 10;
  const looks = view.getUint32(o, true); o += 4;
  for (let i = 0; i < looks; i++) {
    const id = view.getUint32(o, true), n = view.getUint32(o + 4, true);
    state.looks.set(id, parseLook(view, o + 8));
    o += 8 + n;
  }
  const n = view.getUint32(o, true); o += 4;
  for (let i = 0; i < n; i++, o += ENTITY_BYTES) {
    const index = view.getUint32(o, true);
    const p = state.poses[index] || (state.poses[index] = { p: [0, 0, 0], q: [0, 0, 0, 1], look: 0 });
    p.p[0] = view.getInt32(o + 4, true) / 1000; p.p[1] = view.getInt32(o + 8, true) / 1000; p.p[2] = view.getInt32(o + 12, true) / 1000;
    for (let k = 0; k < 4; k++) p.q[k] = view.getInt16(o + 16 + 2 * k, true) / 32767;
    p.look = view.getUint32(o + 24, true);
    if (state.showTrails) addTrail(index, p.p);
  }
  state.dirty = true;
  state.frames++;
  if (key) state.key = state.tick;
}

// --- instanced meshes, refilled when a frame changed something or the view moved ---
// Per look and detail in use: an instanced mesh per material part, and which entity each
// instance is.
const meshes = new Map();  // 2 x look id + detail (0 fine, 1 coarse) -> { parts: [InstancedMesh], owners, capacity, n }
let lines = null;
function meshesFor(key, look, count) {
  let m = meshes.get(key);
  if (!m || m.capacity < count) {
    if (m) for (const mesh of m.parts) { scene.remove(mesh); mesh.dispose(); }
    const capacity = Math.max(16, Math.ceil(count * 1.5));
    const parts = look.parts.map((part) => {
      const mesh = new THREE.InstancedMesh(part.geometry[key % 2], materials[part.shading], capacity);
      mesh.instanceMatrix.setUsage(THREE.DynamicDrawUsage);
      mesh.frustumCulled = false;
      scene.add(mesh);
      return mesh;
    });
    m = { parts, owners: new Int32Array(capacity), capacity, n: 0 };
    meshes.set(key, m);
  }
  return m;
}

// Robots a few pixels wide: one dot each, in one draw call, sized to the robot (m) in the view.
const DOT_PIXELS = 6;  // a robot narrower than this on the screen is a dot
const dotMaterial = new THREE.ShaderMaterial({
  uniforms: { scale: { value: 1 } },
  vertexShader: `attribute float extent; attribute vec3 tint; varying vec3 vTint; uniform float scale;
    void main() { vTint = tint; vec4 mv = modelViewMatrix * vec4(position, 1.0);
      gl_PointSize = max(2.0, extent * scale / -mv.z); gl_Position = projectionMatrix * mv; }`,
  fragmentShader: `varying vec3 vTint;
    void main() { vec2 d = gl_PointCoord - 0.5; if (dot(d, d) > 0.25) discard; gl_FragColor = vec4(vTint, 1.0);
      #include <colorspace_fragment>
    }`,
});
let dots = null, dotOwners = new Int32Array(0);
function dotsFor(count) {
  if (!dots || dots.userData.capacity < count) {
    if (dots) { scene.remove(dots); dots.geometry.dispose(); }
    const capacity = Math.max(64, Math.ceil(count * 1.5));
    const g = new THREE.BufferGeometry();
    g.setAttribute('position', new THREE.BufferAttribute(new Float32Array(3 * capacity), 3).setUsage(THREE.DynamicDrawUsage));
    g.setAttribute('tint', new THREE.BufferAttribute(new Float32Array(3 * capacity), 3).setUsage(THREE.DynamicDrawUsage));
    g.setAttribute('extent', new THREE.BufferAttribute(new Float32Array(capacity), 1).setUsage(THREE.DynamicDrawUsage));
    dots = new THREE.Points(g, dotMaterial);
    dots.frustumCulled = false;
    dots.userData.capacity = capacity;
    dotOwners = new Int32Array(capacity);
    scene.add(dots);
  }
  return dots;
}
// Pixels per metre at the point the camera looks at.
function pixelsPerMetre() {
  const d = camera.position.distanceTo(controls.target);
  return renderer.domElement.height / (2 * Math.max(1e-6, d) * Math.tan(THREE.MathUtils.degToRad(camera.fov / 2)));
}

// A colour per FSM state label, the same on the marks, the legend and the plot.
const palette = ['#e6194b', '#3cb44b', '#ffe119', '#4363d8', '#f58231', '#911eb4', '#46f0f0', '#f032e6',
  '#bcf60c', '#fabebe', '#008080', '#e6beff', '#9a6324', '#fffac8', '#800000', '#aaffc3'];
const labelColor = (i) => palette[i % palette.length];
const trailColor = new THREE.Color(0x2a6fc9);  // dark enough to show on the plain grey floor
let fsmMarks = null, fsmCapacity = 0;
const markGeometry = new THREE.CylinderGeometry(1, 1, 1, 20);
function drawFsmMarks() {
  const robots = state.fsmColors ? [...state.fsm.of.entries()] : [];
  if (!fsmMarks || fsmCapacity < robots.length) {
    if (fsmMarks) { scene.remove(fsmMarks); fsmMarks.dispose(); }
    fsmCapacity = Math.max(64, robots.length * 2);
    fsmMarks = new THREE.InstancedMesh(markGeometry, markMaterial, fsmCapacity);
    fsmMarks.setColorAt(0, new THREE.Color());
    fsmMarks.frustumCulled = false;
    scene.add(fsmMarks);
  }
  let n = 0;
  const c = new THREE.Color();
  for (const [index, label] of robots) {
    const pose = state.poses[index];
    if (!pose) continue;
    tmp.compose(vp.set(pose.p[0], pose.p[1], floorZ() + 0.003), turnYtoZQ, markScale);
    fsmMarks.setMatrixAt(n, tmp);
    fsmMarks.setColorAt(n, c.set(labelColor(label)));
    n++;
  }
  fsmMarks.count = n;
  fsmMarks.instanceMatrix.needsUpdate = true;
  if (fsmMarks.instanceColor) fsmMarks.instanceColor.needsUpdate = true;
}
const turnYtoZQ = new THREE.Quaternion().setFromAxisAngle(new THREE.Vector3(1, 0, 0), Math.PI / 2);
const markScale = new THREE.Vector3(0.13, 0.002, 0.13);

const bodyMatrix = new THREE.Matrix4(), tmp = new THREE.Matrix4();
const vp = new THREE.Vector3(), vq = new THREE.Quaternion(), one = new THREE.Vector3(1, 1, 1);
const frustum = new THREE.Frustum(), sphere = new THREE.Sphere(), viewProjection = new THREE.Matrix4();
const linePoints = [], lineColors = [];
function rebuild() {
  // What the view shows: entities outside it are left out (software WebGL pays for every
  // instance); robots too small to show their parts are dots.
  camera.updateMatrixWorld();
  frustum.setFromProjectionMatrix(viewProjection.multiplyMatrices(camera.projectionMatrix, camera.matrixWorldInverse));
  const ppm = pixelsPerMetre();
  dotMaterial.uniforms.scale.value = renderer.domElement.height / (2 * Math.tan(THREE.MathUtils.degToRad(camera.fov / 2)));
  for (const m of meshes.values()) m.n = 0;
  const robots = state.scene ? state.scene.entities : [];
  const d = dotsFor(state.poses.length);
  const dp = d.geometry.attributes.position.array, dt = d.geometry.attributes.tint.array, de = d.geometry.attributes.extent.array;
  let nd = 0, full = 0;
  linePoints.length = 0; lineColors.length = 0;
  const poses = state.poses;
  // Instances per look first (the meshes' sizes), then their matrices.
  const counts = new Map();
  const keyOf = (id, look) => 2 * id + (2 * look.radius * ppm < COARSE_PIXELS ? 1 : 0);
  for (let index = 0; index < poses.length; index++) {
    const pose = poses[index];
    const look = pose && state.looks.get(pose.look);
    if (look) { const key = keyOf(pose.look, look); counts.set(key, (counts.get(key) || 0) + 1); }
  }
  for (const [key, count] of counts) {
    const look = state.looks.get(Math.floor(key / 2));
    if (look.parts.length) meshesFor(key, look, count);
  }
  for (let index = 0; index < poses.length; index++) {
    const pose = poses[index];
    const look = pose && state.looks.get(pose.look);
    if (!look) continue;
    if (!frustum.intersectsSphere(sphere.set(vp.set(pose.p[0], pose.p[1], pose.p[2]), look.radius + 0.5))) continue;
    if (robots[index] && robots[index].robot && 2 * look.radius * ppm < DOT_PIXELS) {
      dp[3 * nd] = pose.p[0]; dp[3 * nd + 1] = pose.p[1]; dp[3 * nd + 2] = pose.p[2] + 0.05;
      dt[3 * nd] = look.main.r; dt[3 * nd + 1] = look.main.g; dt[3 * nd + 2] = look.main.b;
      de[nd] = 2 * look.radius;
      dotOwners[nd++] = index;
      continue;
    }
    vq.set(pose.q[0], pose.q[1], pose.q[2], pose.q[3]).normalize();
    bodyMatrix.compose(vp, vq, one);
    for (const x of look.lines) {
      linePoints.push(x.a.clone().applyMatrix4(bodyMatrix), x.b.clone().applyMatrix4(bodyMatrix));
      lineColors.push(x.color, x.color);
    }
    const m = meshes.get(keyOf(pose.look, look));
    if (!m) continue;
    for (const mesh of m.parts) mesh.setMatrixAt(m.n, bodyMatrix);
    m.owners[m.n++] = index;
    if (robots[index] && robots[index].robot) full++;
  }
  state.drawnInFull = full;
  d.geometry.setDrawRange(0, nd);
  for (const a of ['position', 'tint', 'extent']) d.geometry.attributes[a].needsUpdate = true;
  // Looks nobody has any more are let go.
  for (const [id, m] of meshes) {
    if (!counts.has(id)) {
      for (const mesh of m.parts) { scene.remove(mesh); mesh.dispose(); }
      meshes.delete(id);
      continue;
    }
    for (const mesh of m.parts) { mesh.count = m.n; mesh.instanceMatrix.needsUpdate = true; }
  }
  // Trails, and the FSM colour marks under the robots.
  if (state.showTrails) {
    for (const t of state.trails.values())
      for (let k = 3; k < t.length; k += 3) {
        linePoints.push(new THREE.Vector3(t[k - 3], t[k - 2], t[k - 1]), new THREE.Vector3(t[k], t[k + 1], t[k + 2]));
        lineColors.push(trailColor, trailColor);
      }
  }
  drawFsmMarks();
  if (lines) { scene.remove(lines); lines.geometry.dispose(); lines = null; }
  if (linePoints.length) {
    const g = new THREE.BufferGeometry().setFromPoints(linePoints);
    g.setAttribute('color', new THREE.Float32BufferAttribute(lineColors.flatMap((c) => [c.r, c.g, c.b]), 3));
    lines = new THREE.LineSegments(g, lineMaterial);
    scene.add(lines);
  }
  state.dirty = false;
}
const lineMaterial = new THREE.LineBasicMaterial({ vertexColors: true });

// --- the arena ---
let floor = null;
// The <floor> entity's colours (the scene's "floor": cells of a centimetre, row 0 at the lowest
// y), sampled to the nearest cell; a plain grey without one; unlit either way, as in the OSMesa
// frames (and a lit full-screen floor costs software WebGL more than the robots).
function floorMaterial(f) {
  if (!f) return new THREE.MeshBasicMaterial({ color: 0xbfc2c8 });
  const rgb = Uint8Array.from(atob(f.rgb), (c) => c.charCodeAt(0));
  const rgba = new Uint8Array(f.columns * f.rows * 4);
  for (let i = 0, j = 0; i < rgb.length; i += 3, j += 4) {
    rgba[j] = rgb[i]; rgba[j + 1] = rgb[i + 1]; rgba[j + 2] = rgb[i + 2]; rgba[j + 3] = 255;
  }
  const texture = new THREE.DataTexture(rgba, f.columns, f.rows, THREE.RGBAFormat);
  texture.magFilter = THREE.NearestFilter;
  texture.minFilter = THREE.NearestFilter;
  texture.colorSpace = THREE.SRGBColorSpace;
  texture.needsUpdate = true;
  return new THREE.MeshBasicMaterial({ map: texture });
}
function newScene(s) {
  state.scene = s;
  state.poses = [];
  state.looks.clear();
  // Look ids start again with a new scene: their meshes go with them.
  for (const m of meshes.values()) for (const mesh of m.parts) { scene.remove(mesh); mesh.dispose(); }
  meshes.clear();
  state.trails.clear();
  state.fsm = { labels: [], of: new Map() };
  state.population = [];
  state.pinnedHistory = [];
  showError(null);
  state.dirty = true;
  if (floor) scene.remove(floor);
  const [sx, sy] = s.arena.size, [cx, cy, cz] = s.arena.center;
  const z = cz - s.arena.size[2] / 2;
  floor = new THREE.Group();
  const plane = new THREE.Mesh(new THREE.PlaneGeometry(sx, sy), floorMaterial(s.floor));
  plane.position.set(cx, cy, z - 0.001);
  floor.add(plane);
  // A plain floor gets a grid of metres; a <floor> shows its own colours only.
  if (!s.floor) {
    const grid = new THREE.GridHelper(Math.max(sx, sy), Math.round(Math.max(sx, sy)), 0x8a8d94, 0xa6a9b0);
    grid.rotation.x = Math.PI / 2;
    grid.position.set(cx, cy, z);
    floor.add(grid);
  }
  scene.add(floor);
  floor.userData.z = z;
  topView();
  $('timeline').style.display = s.mode === 'replay' ? 'flex' : 'none';
  if (s.mode === 'replay') {
    $('scrubber').min = s.first_tick; $('scrubber').max = s.last_tick;
    for (const id of ['run', 'run-ticks', 'reset', 'seed']) $(id).style.display = 'none';
  }
}
function topView() {
  if (!state.scene) return;
  const [sx, sy] = state.scene.arena.size, [cx, cy] = state.scene.arena.center;
  const d = Math.max(sx, sy / camera.aspect) * 1.25 / (2 * Math.tan(THREE.MathUtils.degToRad(camera.fov / 2)));
  camera.position.set(cx, cy - 0.0001, d + floorZ());
  controls.target.set(cx, cy, floorZ());
  controls.update();
}
const floorZ = () => (floor ? floor.userData.z : 0);

// --- messages from the server ---
function note(kind, text) {
  state.lastMessage = { kind, text };
  state.messages.push({ kind, text });
  const div = document.createElement('div');
  div.className = kind;
  div.textContent = text;
  $('messages').appendChild(div);
  while ($('messages').children.length > 6) $('messages').firstChild.remove();
  setTimeout(() => div.remove(), 15000);
}
function showStatus(s) {
  state.status = s;
  if (state.error && s.running) showError(null);
  const parts = [`tick ${s.tick}`, `t ${Number(s.time_s).toFixed(1)} s`, `robots ${s.robots}`];
  if (s.mode !== 'replay') parts.push(`rtf ${Number(s.real_time_factor).toFixed(2)}`, `${Math.round(s.robot_steps_per_s)} robot-steps/s`);
  parts.push(s.running ? 'running' : s.finished ? 'finished' : 'paused');
  const mine = s.controller && s.controller.startsWith(`client ${state.client} `);
  parts.push(mine ? 'you control' : `watching: ${s.controller} controls`);
  $('status').textContent = parts.join(' · ');
  if (s.mode === 'replay') { $('scrubber').value = s.tick; $('tick-label').textContent = `tick ${s.tick} / ${s.last_tick}`; }
}
// The inspector: the main selected robot in full, the pinned ones in a line each.
const fmt = (v) => (typeof v === 'number' ? (Number.isInteger(v) ? String(v) : v.toFixed(3)) : JSON.stringify(v));
function deviceLine(d) {
  const fields = Object.entries(d).filter(([k]) => k !== 'name');
  if (d.shown === false) return `  ${d.name}  (not shown by the viewer)`;
  const text = fields.map(([k, v]) => {
    if (Array.isArray(v) && v.length && typeof v[0] === 'object')
      return `${k}: ${v.length}` + v.slice(0, 12).map((x) => '\n      ' + Object.entries(x).map(([a, b]) => `${a} ${Array.isArray(b) ? b.join(' ') : fmt(b)}`).join('  ')).join('');
    if (Array.isArray(v)) return `${k} ${v.map(fmt).join(' ')}`;
    return `${k} ${fmt(v)}`;
  });
  return `  ${d.name}  ${text.join('  ')}`;
}
function showInspector(m) {
  state.inspectedById[m.id] = m;
  if (m.id !== state.selected) return renderPinned();
  state.inspected = m;
  $('side').style.display = 'block';
  const lines = [`${m.id} (${m.entity_type}) at tick ${m.tick}`,
    `pose  x ${m.pose.x}  y ${m.pose.y}  z ${m.pose.z}  yaw ${m.pose.yaw}`];
  if (m.leds && m.leds.length) lines.push(`LEDs  ${m.leds.join(' ')}`);
  if (m.wheels_cm_s) lines.push(`wheels  ${m.wheels_cm_s[0]}  ${m.wheels_cm_s[1]} cm/s`);
  if (m.controller) {
    lines.push(`controller  ${m.controller}`);
    if (m.params && Object.keys(m.params).length) lines.push('parameters  ' + Object.entries(m.params).map(([k, v]) => `${k}=${v}`).join('  '));
    if (m.readings) { lines.push('sensors'); for (const d of m.readings) lines.push(deviceLine(d)); }
    else lines.push(`sensors  ${m.sensors.join(', ')}`);
    if (m.actuator_values) { lines.push('actuators (last values)'); for (const d of m.actuator_values) lines.push(deviceLine(d)); }
    else lines.push(`actuators  ${m.actuators.join(', ')}`);
  }
  if (m.fsm) for (const [machine, st] of Object.entries(m.fsm)) lines.push(`FSM ${machine}: ${st}`);
  if (m.transitions && m.transitions.length) {
    lines.push('last transitions:');
    for (const t of m.transitions) lines.push(`  ${t.tick}  ${t.machine}: ${t.from} -> ${t.to} (${t.label})`);
  }
  if (m.log && m.log.length) { lines.push('log:'); for (const l of m.log) lines.push('  ' + l); }
  $('inspector').textContent = lines.join('\n');
  drawOverlay(m.overlay || []);
  renderPinned();
}
function renderPinned() {
  const rows = state.pinned.map((id) => {
    const m = state.inspectedById[id];
    if (!m) return `${id}`;
    return `${id}  x ${m.pose.x.toFixed(3)} y ${m.pose.y.toFixed(3)}` + (m.fsm ? '  ' + Object.entries(m.fsm).map(([a, b]) => `${a}:${b}`).join(' ') : '');
  });
  $('pinned').textContent = rows.length ? 'pinned (shift-click):\n' + rows.join('\n') : '';
}
// What the selected robot senses, in the world: proximity rays, lines to the LEDs its cameras
// see, its range-and-bearing links.
let overlay = null;
function drawOverlay(segments) {
  if (overlay) { scene.remove(overlay); overlay.geometry.dispose(); overlay = null; }
  if (!segments.length) return;
  const points = [], colors = [];
  for (const s of segments) {
    const [r, g, b] = s.color.split(':').map((x) => Number(x) / 255);
    points.push(new THREE.Vector3(...s.a), new THREE.Vector3(...s.b));
    colors.push(r, g, b, r, g, b);
  }
  const g = new THREE.BufferGeometry().setFromPoints(points);
  g.setAttribute('color', new THREE.Float32BufferAttribute(colors, 3));
  overlay = new THREE.LineSegments(g, new THREE.LineBasicMaterial({ vertexColors: true, depthTest: false }));
  overlay.renderOrder = 10;
  scene.add(overlay);
  state.overlaySegments = segments.length;
}

// The FSM states: marks' colours, and the population plot with the pinned robots' states.
function applyFsm(m) {
  state.fsm.labels = m.labels;
  if (m.full) state.fsm.of.clear();
  for (let i = 0; i + 1 < m.changed.length; i += 2) state.fsm.of.set(m.changed[i], m.changed[i + 1]);
  state.population.push({ tick: state.tick, counts: m.population });
  if (state.population.length > 300) state.population.shift();
  const indexOf = (id) => state.scene.entities.findIndex((e) => e.id === id);
  state.pinnedHistory.push({ tick: state.tick, states: state.pinned.map((id) => state.fsm.of.get(indexOf(id))) });
  if (state.pinnedHistory.length > 300) state.pinnedHistory.shift();
  if (state.fsmColors) state.dirty = true;
  drawPlot();
}
function drawPlot() {
  const canvas = $('plot');
  const show = state.fsm.labels.length > 0;
  canvas.style.display = $('legend').style.display = show ? 'block' : 'none';
  if (!show) return;
  const ctx = canvas.getContext('2d'), W = canvas.width, H = canvas.height;
  ctx.clearRect(0, 0, W, H);
  const rows = state.pinned.length, rowH = rows ? Math.min(10, 40 / rows) : 0, plotH = H - rows * rowH - 4;
  const samples = state.population;
  let max = 1;
  for (const s of samples) for (const v of Object.values(s.counts)) max = Math.max(max, v);
  const x = (i) => (samples.length > 1 ? (i / (samples.length - 1)) * (W - 4) + 2 : 2);
  state.fsm.labels.forEach((label, li) => {
    ctx.strokeStyle = labelColor(li);
    ctx.beginPath();
    samples.forEach((s, i) => {
      const y = plotH - ((s.counts[label] || 0) / max) * (plotH - 4);
      if (i) ctx.lineTo(x(i), y); else ctx.moveTo(x(i), y);
    });
    ctx.stroke();
  });
  // The pinned robots' states over the same samples, a row each.
  // (Aligned on the right with the plot: they start when the robots were pinned.)
  const offset = samples.length - state.pinnedHistory.length;
  state.pinnedHistory.forEach((s, i) => {
    s.states.forEach((label, r) => {
      if (label === undefined) return;
      ctx.fillStyle = labelColor(label);
      ctx.fillRect(x(i + offset), plotH + 4 + r * rowH, Math.max(1, (W - 4) / Math.max(1, samples.length - 1)), rowH - 1);
    });
  });
  $('legend').innerHTML = state.fsm.labels.map((l, i) => `<span><i style="background:${labelColor(i)}"></i>${l.replace(/[<&]/g, '')} ${samples.length ? samples[samples.length - 1].counts[l] || 0 : ''}</span>`).join('');
}

// A controller that threw: the run is paused; the message stays until the run goes on, and its
// robot is selected.
function showError(text) {
  state.error = text;
  $('error').style.display = text ? 'block' : 'none';
  $('error').textContent = text ? `the run is paused: ${text}` : '';
  const robot = text && text.match(/robot '?([A-Za-z0-9_.\-]+)'?/);
  if (robot && state.scene && state.scene.entities.some((e) => e.id === robot[1])) state.select(robot[1]);
}

let ws;
function connect() {
  ws = new WebSocket(`ws://${location.host}/ws`);
  ws.binaryType = 'arraybuffer';
  ws.onmessage = (e) => {
    if (typeof e.data !== 'string') return applyFrame(e.data);
    const m = JSON.parse(e.data);
    if (m.type === 'hello') state.client = m.client;
    else if (m.type === 'scene') newScene(m);
    else if (m.type === 'status') showStatus(m);
    else if (m.type === 'inspect') showInspector(m);
    else if (m.type === 'fsm') applyFsm(m);
    else {
      if (m.type === 'error') showError(m.text);
      note(m.type, m.text);
    }
  };
  ws.onclose = () => { $('status').textContent = 'disconnected (is swarmanoid still running?)'; setTimeout(connect, 2000); };
}
connect();
const send = (text) => ws && ws.readyState === 1 && ws.send(text);
state.send = send;

$('play').onclick = () => send('play');
$('pause').onclick = () => send('pause');
$('step').onclick = () => send('step');
$('run').onclick = () => send(`run ${$('run-ticks').value}`);
$('speed').onchange = () => send(`speed ${$('speed').value}`);
$('reset').onclick = () => send($('seed').value ? `reset ${$('seed').value}` : 'reset');
$('top').onclick = topView;
$('trails').onclick = () => {
  state.showTrails = !state.showTrails;
  $('trails').classList.toggle('on', state.showTrails);
  state.trails.clear();
  state.dirty = true;
};
$('fsm-colors').onclick = () => {
  state.fsmColors = !state.fsmColors;
  $('fsm-colors').classList.toggle('on', state.fsmColors);
  state.dirty = true;
};
$('scrubber').oninput = () => send(`seek ${$('scrubber').value}`);

// --- picking, selecting, dragging ---
const raycaster = new THREE.Raycaster();
function entityAt(clientX, clientY) {
  const r = renderer.domElement.getBoundingClientRect();
  raycaster.setFromCamera(new THREE.Vector2(((clientX - r.left) / r.width) * 2 - 1, -((clientY - r.top) / r.height) * 2 + 1), camera);
  const all = [...meshes.values()];
  const hits = raycaster.intersectObjects(all.flatMap((m) => m.parts.slice(0, m.n ? m.parts.length : 0)), false);
  for (const h of hits) {
    const m = all.find((x) => x.parts.includes(h.object));
    if (m && h.instanceId !== undefined && h.instanceId < m.n) return m.owners[h.instanceId];
  }
  // A robot drawn as a dot: the nearest one within its dot of where the floor was clicked.
  const p = floorPoint(clientX, clientY);
  if (!p || !dots) return -1;
  const pos = dots.geometry.attributes.position.array, extent = dots.geometry.attributes.extent.array;
  const slack = 3 / pixelsPerMetre();
  let best = -1, bestD = Infinity;
  for (let i = 0; i < dots.geometry.drawRange.count; i++) {
    const dd = Math.hypot(pos[3 * i] - p.x, pos[3 * i + 1] - p.y);
    if (dd < extent[i] / 2 + slack && dd < bestD) { bestD = dd; best = dotOwners[i]; }
  }
  return best;
}
function floorPoint(clientX, clientY) {
  const r = renderer.domElement.getBoundingClientRect();
  raycaster.setFromCamera(new THREE.Vector2(((clientX - r.left) / r.width) * 2 - 1, -((clientY - r.top) / r.height) * 2 + 1), camera);
  const p = new THREE.Vector3();
  return raycaster.ray.intersectPlane(new THREE.Plane(new THREE.Vector3(0, 0, 1), -floorZ()), p) ? p : null;
}
// Where an entity is on the screen (for tests and for following).
state.screenOf = (id) => {
  const i = state.scene.entities.findIndex((e) => e.id === id);
  const pose = state.poses[i];
  if (!pose) return null;
  const v = new THREE.Vector3(pose.p[0], pose.p[1], pose.p[2] + 0.05).project(camera);
  const r = renderer.domElement.getBoundingClientRect();
  return { x: r.left + (v.x + 1) / 2 * r.width, y: r.top + (1 - v.y) / 2 * r.height };
};
// Selecting: a click selects one robot; shift-click pins more (at most 15), whose FSM states are
// shown under the plot.
const sendSelection = () => send(`select ${[state.selected, ...state.pinned].filter((x) => x).join(' ')}`);
state.select = (id) => { state.selected = id; state.pinned = state.pinned.filter((x) => x !== id); sendSelection(); };
state.pin = (id) => {
  if (id === state.selected || state.pinned.includes(id)) state.pinned = state.pinned.filter((x) => x !== id);
  else if (state.pinned.length < 15) state.pinned.push(id);
  state.pinnedHistory = [];
  sendSelection();
  renderPinned();
};
let drag = null;
renderer.domElement.addEventListener('pointerdown', (e) => {
  const index = entityAt(e.clientX, e.clientY);
  if (index < 0 || !state.scene) return;
  const entity = state.scene.entities[index];
  if (e.shiftKey) return state.pin(entity.id);
  state.select(entity.id);
  // A paused run's movable entities can be dragged; the server checks the move.
  if (state.status && !state.status.running && state.status.mode !== 'replay' && entity.movable) {
    drag = { id: entity.id, x: e.clientX, y: e.clientY };
    controls.enabled = false;
  }
});
addEventListener('pointerup', (e) => {
  if (!drag) return;
  // A click (no drag) only selects.
  const p = Math.hypot(e.clientX - drag.x, e.clientY - drag.y) > 4 ? floorPoint(e.clientX, e.clientY) : null;
  if (p) send(`move ${drag.id} ${p.x.toFixed(4)} ${p.y.toFixed(4)}`);
  drag = null;
  controls.enabled = true;
});
addEventListener('keydown', (e) => {
  if (e.target.tagName === 'INPUT') return;
  if (e.key === ' ') send(state.status && state.status.running ? 'pause' : 'play');
  if (e.key === 's') send('step');
  if (e.key === 't') topView();
  if (e.key === 'f') state.follow = state.follow ? null : state.selected;
});

// --- the loop: draw every animation frame, count frames per second ---
// (window.viewer.timing: the mean milliseconds of the last second's rebuilds and render calls,
// for the benchmark.)
let fpsWindow = performance.now(), fpsCount = 0;
const timing = { rebuild: 0, rebuilds: 0, render: 0, renders: 0 };
state.timing = { rebuild_ms: 0, render_ms: 0, rebuilds_per_s: 0 };
function animate() {
  requestAnimationFrame(animate);
  const t0 = performance.now();
  if (state.dirty) { rebuild(); timing.rebuild += performance.now() - t0; timing.rebuilds++; }
  if (state.follow && state.scene) {
    const i = state.scene.entities.findIndex((x) => x.id === state.follow);
    const pose = state.poses[i];
    if (pose) {
      const d = new THREE.Vector3().subVectors(camera.position, controls.target);
      controls.target.set(pose.p[0], pose.p[1], pose.p[2]);
      camera.position.copy(controls.target).add(d);
    }
  }
  controls.update();
  const t1 = performance.now();
  renderer.render(scene, camera);
  timing.render += performance.now() - t1; timing.renders++;
  fpsCount++;
  const now = performance.now();
  if (now - fpsWindow >= 1000) {
    state.fps = fpsCount * 1000 / (now - fpsWindow);
    state.timing = { rebuild_ms: timing.rebuild / Math.max(1, timing.rebuilds), render_ms: timing.render / Math.max(1, timing.renders),
                     rebuilds_per_s: timing.rebuilds * 1000 / (now - fpsWindow) };
    timing.rebuild = timing.rebuilds = timing.render = timing.renders = 0;
    fpsWindow = now; fpsCount = 0;
  }
}
animate();
