// Replay page of one grasp-runner recording: the hand's links and fingertips, the
// object, the contacts (points, measured forces, friction cones, planned forces and
// the pyramid (17) of the proposed law), a time slider with play/pause and speed,
// and the β and error curves with a cursor synced to the 3D view.
//
// The Rust runner (`grasp-runner replay`, runner/replay/src/page_data.rs) computes every
// position in the palm frame P and embeds it as JSON in
// <script id="replay-data" type="application/json">; this file only draws it (no
// kinematics here). Missing values are JSON null: the element is hidden in that
// frame and the gap is marked on the time bar and in the notes.
//
// Test hooks: `#t=1.0` in the URL starts paused at that time; the page keeps a
// JSON status (ready, errors, current time, the screen boxes of hand and object) in
// <pre id="replay-status">, so a headless browser's --dump-dom can read it.

import * as THREE from 'three';
import { OrbitControls } from 'three/addons/controls/OrbitControls.js';

const status = { ready: false, errors: [], warnings: [], t: null, frame: null, boxes: {} };
const statusEl = document.createElement('pre');
statusEl.id = 'replay-status';
statusEl.style.display = 'none';
document.body.appendChild(statusEl);
function writeStatus() {
  statusEl.textContent = JSON.stringify(status);
}
function recordError(msg) {
  status.errors.push(String(msg));
  writeStatus();
  const box = document.getElementById('replay-fatal');
  if (box) {
    box.style.display = 'block';
    box.textContent += String(msg) + '\n';
  }
}
window.addEventListener('error', (e) => recordError('error: ' + (e.message || e)));
window.addEventListener('unhandledrejection', (e) => recordError('unhandled rejection: ' + e.reason));
const origConsoleError = console.error.bind(console);
console.error = (...args) => {
  recordError('console.error: ' + args.map(String).join(' '));
  origConsoleError(...args);
};
writeStatus();

const CSS = `
html, body { margin: 0; height: 100%; font: 13px/1.35 system-ui, sans-serif; background: #f4f5f7; color: #1d2330; }
#replay { display: grid; grid-template-columns: minmax(0, 1fr) 430px; grid-template-rows: auto minmax(0, 1fr) auto; height: 100vh; }
#replay header { grid-column: 1 / 3; padding: 6px 12px; background: #1d2330; color: #f4f5f7; display: flex; gap: 18px; align-items: baseline; flex-wrap: wrap; }
#replay header h1 { font-size: 15px; margin: 0; font-weight: 600; }
#replay header span { opacity: 0.85; }
#view { position: relative; min-height: 0; overflow: hidden; }
#view canvas { display: block; }
#side { overflow-y: auto; border-left: 1px solid #cfd4dc; background: #fff; padding: 6px 8px; }
#side canvas { width: 410px; display: block; margin-bottom: 4px; cursor: crosshair; }
#controls { grid-column: 1 / 3; display: flex; gap: 10px; align-items: center; padding: 6px 12px; background: #e6e9ee; border-top: 1px solid #cfd4dc; }
#controls button { min-width: 64px; }
#slider-wrap { position: relative; flex: 1; }
#slider { width: 100%; margin: 0; }
#gaps { position: absolute; left: 0; right: 0; bottom: -3px; height: 4px; pointer-events: none; }
#tlabel { font-variant-numeric: tabular-nums; min-width: 190px; }
.label { position: absolute; transform: translate(-50%, -130%); font-size: 12px; padding: 1px 4px; border-radius: 3px; background: rgba(255,255,255,0.85); border: 1px solid #9aa3b2; white-space: nowrap; pointer-events: none; }
.label.tension { background: #c2185b; color: #fff; border-color: #7a0f39; font-weight: 600; }
.label.invalid { color: #666; }
#legend { position: absolute; right: 8px; top: 8px; background: rgba(255,255,255,0.88); border: 1px solid #cfd4dc; border-radius: 4px; padding: 4px 8px; font-size: 12px; }
#legend i { display: inline-block; width: 12px; height: 8px; margin-right: 4px; vertical-align: middle; }
#notes { position: absolute; left: 8px; bottom: 8px; max-width: 70%; background: #fff3cd; border: 1px solid #e0b84c; border-radius: 4px; padding: 4px 8px; font-size: 12px; display: none; white-space: pre-wrap; }
#gapnow { color: #b00020; font-weight: 600; }
#replay-fatal { display: none; position: absolute; left: 8px; top: 8px; max-width: 50%; background: #fde7e9; border: 1px solid #b00020; color: #b00020; padding: 6px 8px; white-space: pre-wrap; font-size: 12px; }
`;

// Colours: the test looks for these hues in the screenshots.
const COL = {
  hand: 0x3f6fb5,
  joint: 0x27446e,
  tip: 0x5b8fd6,
  object: 0xe8891a,
  force: 0x111111,
  planned: 0x1565c0,
  cone: 0x2e7d32,
  pyramid: 0x6a1b9a,
  tension: 0xc2185b,
  invalid: 0x9e9e9e,
};
const CURVE_COLORS = ['#d62728', '#1f77b4', '#2ca02c', '#9467bd', '#ff7f0e', '#8c564b'];

function el(tag, attrs = {}, parent = null, text = null) {
  const e = document.createElement(tag);
  for (const [k, v] of Object.entries(attrs)) e.setAttribute(k, v);
  if (text !== null) e.textContent = text;
  if (parent) parent.appendChild(e);
  return e;
}

function fmt(x, d = 3) {
  if (x === null || x === undefined) return 'n/a';
  if (!Number.isFinite(x)) return x > 0 ? '+inf' : x < 0 ? '-inf' : 'NaN';
  return x.toFixed(d);
}

// β/μ in [0, 1] → green → yellow → red; above 1 stays red.
function betaColor(ratio) {
  const r = Math.max(0, Math.min(1, ratio));
  const c = new THREE.Color();
  c.setHSL((1 - r) * 0.33, 0.85, 0.45);
  return c;
}

// The recorded value of field `name`, frame k, component i of `width` (null = gap).
function getv(arr, k, width, i) {
  if (!arr) return null;
  const v = arr[k * width + i];
  return v === undefined ? null : v;
}
function getVec(arr, k, width, i) {
  const x = getv(arr, k, width, 3 * i);
  const y = getv(arr, k, width, 3 * i + 1);
  const z = getv(arr, k, width, 3 * i + 2);
  if (x === null || y === null || z === null) return null;
  return new THREE.Vector3(x, y, z);
}

function decodeInf(v) {
  // β is JSON-encoded with "inf" for +∞ (a contact that pulls: f_n ≤ 0 < ‖f_t‖).
  if (v === 'inf') return Infinity;
  if (v === '-inf') return -Infinity;
  return v;
}

function main() {
  const dataEl = document.getElementById('replay-data');
  if (!dataEl) throw new Error('no embedded replay data (script#replay-data missing)');
  const D = JSON.parse(dataEl.textContent);
  const M = D.meta;
  const F = D.frames;
  const C = D.curves;
  const nF = F.t.length;
  if (nF === 0) throw new Error('the recording has no frame to show');
  const nFing = M.n_fingers;
  const nC = M.n_contacts;
  const LINKW = 3 * (M.points_per_finger);

  const style = el('style');
  style.textContent = CSS;
  document.head.appendChild(style);
  const loading = document.getElementById('replay-loading');
  if (loading) loading.remove();

  const root = el('div', { id: 'replay' }, document.body);
  const header = el('header', {}, root);
  el('h1', {}, header, M.title);
  for (const s of M.subtitle) el('span', {}, header, s);
  const view = el('div', { id: 'view' }, root);
  const side = el('div', { id: 'side' }, root);
  const controls = el('div', { id: 'controls' }, root);
  const fatal = el('div', { id: 'replay-fatal' }, view);
  if (status.errors.length) {
    fatal.style.display = 'block';
    fatal.textContent = status.errors.join('\n');
  }

  // --- 3D scene ---------------------------------------------------------------
  let renderer;
  try {
    renderer = new THREE.WebGLRenderer({ antialias: true, preserveDrawingBuffer: true });
  } catch (e) {
    const msg = el('div', { style: 'padding:20px;color:#b00020' }, view,
      'WebGL is not available in this browser, so the 3D view cannot be drawn; the curves on the right still work. (' + e.message + ')');
    status.warnings.push('no WebGL: ' + e.message);
    renderer = null;
    void msg;
  }
  const scene = new THREE.Scene();
  scene.background = new THREE.Color(0xf4f5f7);
  const up = new THREE.Vector3(...M.up).normalize();
  const camera = new THREE.PerspectiveCamera(40, 1, 0.001, 1000);
  camera.up.copy(up);
  scene.add(new THREE.HemisphereLight(0xffffff, 0x8a8f99, 2.2));
  const sun = new THREE.DirectionalLight(0xffffff, 1.6);
  scene.add(sun);

  const unitCyl = new THREE.CylinderGeometry(1, 1, 1, 16);
  const unitSphere = new THREE.SphereGeometry(1, 24, 16);
  const matHand = new THREE.MeshLambertMaterial({ color: COL.hand });
  const matJoint = new THREE.MeshLambertMaterial({ color: COL.joint });
  const matTip = new THREE.MeshLambertMaterial({ color: COL.tip });
  const lenRef = M.length_ref;
  const linkR = 0.006 * lenRef;
  const Y = new THREE.Vector3(0, 1, 0);

  function placeCyl(mesh, a, b, r) {
    const d = new THREE.Vector3().subVectors(b, a);
    const L = d.length();
    if (!(L > 0)) { mesh.visible = false; return; }
    mesh.visible = true;
    mesh.position.copy(a).addScaledVector(d, 0.5);
    mesh.quaternion.setFromUnitVectors(Y, d.multiplyScalar(1 / L));
    mesh.scale.set(r, L, r);
  }

  // Palm: a sphere at the P origin, cylinders to each finger base.
  const palm = new THREE.Mesh(unitSphere, matJoint);
  palm.scale.setScalar(2 * linkR);
  scene.add(palm);
  const fingers = [];
  for (let f = 0; f < nFing; f++) {
    const g = { links: [], joints: [], tip: null };
    for (let s = 0; s < M.points_per_finger; s++) {
      const link = new THREE.Mesh(unitCyl, matHand);
      scene.add(link);
      g.links.push(link);
      if (s < M.points_per_finger - 1) {
        const j = new THREE.Mesh(unitSphere, matJoint);
        j.scale.setScalar(1.35 * linkR);
        scene.add(j);
        g.joints.push(j);
      }
    }
    g.tip = new THREE.Mesh(unitSphere, matTip);
    g.tip.scale.setScalar(M.fingertip_radius);
    scene.add(g.tip);
    fingers.push(g);
  }

  // Object.
  let object = null;
  if (M.object) {
    let geo;
    if (M.object.shape === 'box') geo = new THREE.BoxGeometry(...M.object.size);
    else geo = new THREE.SphereGeometry(M.object.radius, 40, 24);
    object = new THREE.Group();
    const mat = new THREE.MeshLambertMaterial({ color: COL.object, transparent: true, opacity: 0.62, depthWrite: false });
    object.add(new THREE.Mesh(geo, mat));
    object.add(new THREE.LineSegments(new THREE.EdgesGeometry(geo),
      new THREE.LineBasicMaterial({ color: 0x7a4300 })));
    const axes = new THREE.AxesHelper(M.object.shape === 'box' ? 0.3 * Math.max(...M.object.size) : 1.2 * M.object.radius);
    object.add(axes);
    scene.add(object);
  }

  // Contacts.
  const forceScale = M.force_scale_m_per_N;
  const coneH = M.cone_height_N * forceScale;
  const coneGeo = new THREE.ConeGeometry(M.mu * coneH, coneH, 32, 1, true);
  coneGeo.translate(0, -coneH / 2, 0); // apex at the origin, opening along -y
  const coneMat = new THREE.MeshBasicMaterial({ color: COL.cone, transparent: true, opacity: 0.13, side: THREE.DoubleSide, depthWrite: false });
  const coneEdgeMat = new THREE.LineBasicMaterial({ color: COL.cone, transparent: true, opacity: 0.6 });
  const NEG_Y = new THREE.Vector3(0, -1, 0);
  const contacts = [];
  // Forces, cones and pyramids are drawn through the object (they start on its surface
  // and point into it).
  function onTop(obj) {
    obj.traverse((o) => {
      if (o.material) { o.material.depthTest = false; o.material.depthWrite = false; }
      o.renderOrder = 10;
    });
  }
  const labelLayer = el('div', { style: 'position:absolute;inset:0;pointer-events:none' }, view);
  for (let i = 0; i < nC; i++) {
    const c = {};
    c.dot = new THREE.Mesh(unitSphere, new THREE.MeshBasicMaterial({ color: 0x00aa00 }));
    c.dot.scale.setScalar(0.3 * M.fingertip_radius);
    onTop(c.dot);
    scene.add(c.dot);
    c.ring = new THREE.Mesh(new THREE.TorusGeometry(1.6 * M.fingertip_radius, 0.18 * M.fingertip_radius, 8, 32),
      new THREE.MeshBasicMaterial({ color: COL.tension }));
    onTop(c.ring);
    scene.add(c.ring);
    c.cone = new THREE.Group();
    c.cone.add(new THREE.Mesh(coneGeo, coneMat));
    c.cone.add(new THREE.LineSegments(new THREE.EdgesGeometry(coneGeo, 30), coneEdgeMat));
    onTop(c.cone);
    scene.add(c.cone);
    c.force = makeArrow(COL.force);
    c.planned = makeArrow(COL.planned);
    const pg = new THREE.BufferGeometry();
    pg.setAttribute('position', new THREE.BufferAttribute(new Float32Array(16 * 3), 3));
    c.pyramid = new THREE.LineSegments(pg, new THREE.LineBasicMaterial({ color: COL.pyramid }));
    c.pyramid.frustumCulled = false;
    onTop(c.pyramid);
    scene.add(c.pyramid);
    c.label = el('div', { class: 'label' }, labelLayer, '');
    contacts.push(c);
  }

  // A solid arrow (shaft and head), unit length along +y, scaled per frame.
  function makeArrow(color) {
    const g = new THREE.Group();
    const mat = new THREE.MeshBasicMaterial({ color });
    g.shaft = new THREE.Mesh(unitCyl, mat);
    g.head = new THREE.Mesh(new THREE.ConeGeometry(1, 1, 16), mat);
    g.add(g.shaft, g.head);
    onTop(g);
    scene.add(g);
    return g;
  }
  function setArrow(arrow, origin, vecN) {
    if (!origin || !vecN) { arrow.visible = false; return; }
    const L = vecN.length() * forceScale;
    if (!(L > 1e-9)) { arrow.visible = false; return; }
    arrow.visible = true;
    arrow.position.copy(origin);
    arrow.quaternion.setFromUnitVectors(Y, vecN.clone().normalize());
    const r = 0.07 * M.fingertip_radius;
    const head = Math.min(0.4 * L, 0.5 * M.fingertip_radius);
    arrow.shaft.scale.set(r, L - head, r);
    arrow.shaft.position.set(0, (L - head) / 2, 0);
    arrow.head.scale.set(2.6 * r, head, 2.6 * r);
    arrow.head.position.set(0, L - head / 2, 0);
  }

  function setPyramid(c, pc, n, tx) {
    if (!M.pyramid || !pc || !n || !tx) { c.pyramid.visible = false; return; }
    const mp = M.pyramid.mu_prime;
    const eps = M.pyramid.epsilon;
    const ty = new THREE.Vector3().crossVectors(n, tx);
    // (17): μ' f_n ± f_x ≥ ε and μ' f_n ± f_y ≥ ε; apex at f_n = ε/μ', f_t = 0.
    const apexN = eps / mp;
    const H = Math.max(M.cone_height_N, 1.5 * apexN);
    const pos = c.pyramid.geometry.attributes.position;
    const apex = pc.clone().addScaledVector(n, apexN * forceScale);
    const corner = (sx, sy) => pc.clone()
      .addScaledVector(n, H * forceScale)
      .addScaledVector(tx, sx * (mp * H - eps) * forceScale)
      .addScaledVector(ty, sy * (mp * H - eps) * forceScale);
    const cs = [corner(1, 1), corner(-1, 1), corner(-1, -1), corner(1, -1)];
    let k = 0;
    const put = (v) => { pos.setXYZ(k++, v.x, v.y, v.z); };
    for (let j = 0; j < 4; j++) { put(apex); put(cs[j]); }
    for (let j = 0; j < 4; j++) { put(cs[j]); put(cs[(j + 1) % 4]); }
    pos.needsUpdate = true;
    c.pyramid.visible = true;
  }

  // --- legend and notes --------------------------------------------------------
  const legend = el('div', { id: 'legend' }, view);
  const legendItems = [
    ['#3f6fb5', 'hand links and fingertips (forward kinematics of the recorded q)'],
    ['#e8891a', 'object (recorded pose)'],
    ['#111111', 'measured contact force on the object'],
    ['#2e7d32', 'friction cone, true \u03bc = ' + fmt(M.mu, 2)],
  ];
  if (M.pyramid) {
    legendItems.push(['#1565c0', 'planned contact force (controller)']);
    legendItems.push(['#6a1b9a', 'pyramid (17): \u03bc\u2032 = ' + fmt(M.pyramid.mu_prime, 3) + ', \u03b5 = ' + fmt(M.pyramid.epsilon, 2) + ' N']);
  } else if (M.has_planned) {
    legendItems.push(['#1565c0', 'planned contact force (controller)']);
  }
  legendItems.push(['linear-gradient(90deg,#1db31d,#e0c21a,#d21f1f)', 'contact point: \u03b2/\u03bc 0 \u2192 \u2265 1']);
  legendItems.push(['#c2185b', 'ring: contact in tension (f_n < 0)']);
  for (const [c, t] of legendItems) {
    const row = el('div', {}, legend);
    const sw = el('i', {}, row);
    sw.style.background = c;
    row.appendChild(document.createTextNode(t));
  }
  el('div', { style: 'margin-top:3px;opacity:0.75' }, legend,
    'forces and cones drawn at ' + fmt(forceScale * 1000 / lenRef, 2) + ' mm/N (\u00d7 length scale ' + fmt(lenRef, 0) + ')');
  const notes = el('div', { id: 'notes' }, view);
  const noteLines = D.notes.slice();
  if (noteLines.length) {
    notes.style.display = 'block';
    notes.textContent = noteLines.join('\n');
  }

  // --- camera framing ------------------------------------------------------------
  const box = new THREE.Box3();
  const grow = (v) => { if (v) box.expandByPoint(v); };
  grow(new THREE.Vector3(0, 0, 0));
  for (let f = 0; f < nFing; f++) for (let s = 0; s < M.points_per_finger; s++) grow(getVec(F.links, 0, LINKW * nFing, f * M.points_per_finger + s));
  if (object) {
    const p = getVec(F.obj_pos, 0, 3, 0);
    if (p) {
      const r = M.object.shape === 'box' ? 0.5 * Math.hypot(...M.object.size) : M.object.radius;
      box.expandByPoint(p.clone().addScalar(r));
      box.expandByPoint(p.clone().addScalar(-r));
    }
  }
  if (box.isEmpty()) box.setFromCenterAndSize(new THREE.Vector3(), new THREE.Vector3(1, 1, 1));
  const centre = box.getCenter(new THREE.Vector3());
  const radius = 0.5 * box.getSize(new THREE.Vector3()).length();
  let side1 = new THREE.Vector3(...M.view_dir);
  side1.addScaledVector(up, -side1.dot(up));
  if (side1.lengthSq() < 1e-9) side1 = new THREE.Vector3(1, 0, 0).addScaledVector(up, -up.x);
  side1.normalize();
  const viewDir = side1.clone().addScaledVector(up, 0.55).normalize();
  const dist = radius / Math.sin(THREE.MathUtils.degToRad(20)) * 0.62;
  camera.position.copy(centre).addScaledVector(viewDir, dist);
  camera.near = dist / 100;
  camera.far = dist * 100;
  camera.lookAt(centre);
  sun.position.copy(camera.position).addScaledVector(up, dist);
  let orbit = null;
  if (renderer) {
    view.insertBefore(renderer.domElement, view.firstChild);
    orbit = new OrbitControls(camera, renderer.domElement);
    orbit.target.copy(centre);
    orbit.update();
    orbit.addEventListener('change', () => render());
  }

  // --- curves --------------------------------------------------------------------
  const beta = C.beta.map((b) => b.map(decodeInf));
  const panels = [];
  function addPanel(title, ylabel, series, yrange, hline) {
    const cv = el('canvas', { width: 820, height: 300 }, side);
    panels.push({ cv, title, ylabel, series, yrange, hline, base: null });
  }
  if (beta.length) {
    let ymax = M.mu;
    for (const b of beta) for (const x of b) if (Number.isFinite(x) && x > ymax) ymax = x;
    ymax = Math.min(ymax, 4 * M.mu) * 1.08;
    addPanel('required friction \u03b2 = |f_t| / f_n per contact', '\u03b2',
      beta.map((b, i) => ({ name: 'contact ' + (i + 1), y: b, color: CURVE_COLORS[i % 6] })),
      [0, ymax], { y: M.mu, name: '\u03bc = ' + M.mu });
  }
  if (C.err && C.err.length >= 6) {
    const pn = ['e_x', 'e_y', 'e_z'];
    const on = ['e_\u03c6', 'e_\u03b8', 'e_\u03c8'];
    addPanel('task-frame position error [m]', 'm', [0, 1, 2].map((i) => ({ name: pn[i], y: C.err[i], color: CURVE_COLORS[i] })), null, null);
    addPanel('task-frame orientation error [rad]', 'rad', [3, 4, 5].map((i) => ({ name: on[i - 3], y: C.err[i], color: CURVE_COLORS[i - 3] })), null, null);
  }
  if (!panels.length) el('p', {}, side, 'No \u03b2 or error columns in this recording.');
  const tc = C.t;
  const t0 = tc.length ? tc[0] : F.t[0];
  const t1 = tc.length ? tc[tc.length - 1] : F.t[nF - 1];
  const PAD = { l: 70, r: 14, t: 30, b: 40 };
  function xOf(cv, t) { return PAD.l + (cv.width - PAD.l - PAD.r) * (t - t0) / Math.max(t1 - t0, 1e-12); }
  function drawPanelBase(p) {
    const cv = p.cv;
    const g = cv.getContext('2d');
    const W = cv.width, H = cv.height;
    g.fillStyle = '#fff'; g.fillRect(0, 0, W, H);
    let [lo, hi] = p.yrange || [Infinity, -Infinity];
    if (!p.yrange) {
      for (const s of p.series) for (const v of s.y) if (v !== null && Number.isFinite(v)) { lo = Math.min(lo, v); hi = Math.max(hi, v); }
      if (!(hi > lo)) { lo -= 1; hi += 1; }
      const m = 0.06 * (hi - lo); lo -= m; hi += m;
    }
    p.lo = lo; p.hi = hi;
    const yOf = (v) => PAD.t + (H - PAD.t - PAD.b) * (1 - (v - lo) / (hi - lo));
    g.strokeStyle = '#999'; g.lineWidth = 1;
    g.strokeRect(PAD.l, PAD.t, W - PAD.l - PAD.r, H - PAD.t - PAD.b);
    g.fillStyle = '#222'; g.font = '24px system-ui, sans-serif';
    g.fillText(p.title, PAD.l, 22);
    g.font = '20px system-ui, sans-serif';
    for (let k = 0; k <= 4; k++) {
      const v = lo + (hi - lo) * k / 4;
      g.fillText(v.toPrecision(3), 4, yOf(v) + 6);
      const t = t0 + (t1 - t0) * k / 4;
      g.fillText(t.toFixed(2) + (k === 4 ? ' s' : ''), xOf(cv, t) - 16, H - 12);
    }
    g.save();
    g.beginPath(); g.rect(PAD.l, PAD.t, W - PAD.l - PAD.r, H - PAD.t - PAD.b); g.clip();
    if (p.hline) {
      g.setLineDash([8, 6]); g.strokeStyle = '#000'; g.lineWidth = 1.5;
      g.beginPath(); g.moveTo(PAD.l, yOf(p.hline.y)); g.lineTo(W - PAD.r, yOf(p.hline.y)); g.stroke();
      g.setLineDash([]);
    }
    for (const s of p.series) {
      g.strokeStyle = s.color; g.lineWidth = 2; g.beginPath();
      let pen = false;
      for (let k = 0; k < tc.length; k++) {
        const v = s.y[k];
        if (v === null || Number.isNaN(v)) { pen = false; continue; }
        const yy = Number.isFinite(v) ? Math.min(Math.max(yOf(v), PAD.t - 4), H - PAD.b + 4) : (v > 0 ? PAD.t - 2 : H - PAD.b + 2);
        const xx = xOf(cv, tc[k]);
        if (pen) g.lineTo(xx, yy); else g.moveTo(xx, yy);
        pen = true;
      }
      g.stroke();
      // +inf (tension) marked with triangles at the top edge
      g.fillStyle = s.color;
      let lastX = -1e9;
      for (let k = 0; k < tc.length; k++) {
        const v = s.y[k];
        if (v === Infinity) {
          const xx = xOf(cv, tc[k]);
          if (xx - lastX < 6) continue;
          lastX = xx;
          g.beginPath(); g.moveTo(xx, PAD.t + 12); g.lineTo(xx - 5, PAD.t + 2); g.lineTo(xx + 5, PAD.t + 2); g.fill();
        }
      }
    }
    g.restore();
    // gaps (null) shaded
    g.fillStyle = 'rgba(176,0,32,0.18)';
    for (const s of p.series) for (let k = 0; k < tc.length; k++) if (s.y[k] === null) {
      const xx = xOf(cv, tc[k]);
      g.fillRect(xx - 1, PAD.t, 2, H - PAD.t - PAD.b);
    }
    // legend
    let lx = PAD.l + 8;
    g.font = '19px system-ui, sans-serif';
    const items = p.series.map((s) => [s.name, s.color]);
    if (p.hline) items.push([p.hline.name + ' (dashed)', '#000']);
    for (const [name, color] of items) {
      g.fillStyle = color; g.fillRect(lx, PAD.t + 8, 14, 4);
      g.fillStyle = '#222'; g.fillText(name, lx + 18, PAD.t + 16);
      lx += 26 + g.measureText(name).width;
    }
    p.base = g.getImageData(0, 0, W, H);
  }
  for (const p of panels) {
    drawPanelBase(p);
    p.cv.addEventListener('click', (ev) => {
      const r = p.cv.getBoundingClientRect();
      const x = (ev.clientX - r.left) * p.cv.width / r.width;
      const t = t0 + (x - PAD.l) / (p.cv.width - PAD.l - PAD.r) * (t1 - t0);
      pause();
      seekTime(t);
    });
  }
  function drawCursors(t) {
    for (const p of panels) {
      const g = p.cv.getContext('2d');
      g.putImageData(p.base, 0, 0);
      const x = xOf(p.cv, t);
      g.strokeStyle = '#000'; g.lineWidth = 2;
      g.beginPath(); g.moveTo(x, PAD.t); g.lineTo(x, p.cv.height - PAD.b); g.stroke();
    }
  }

  // --- controls ------------------------------------------------------------------
  const playBtn = el('button', { id: 'play' }, controls, 'Play');
  const speedSel = el('select', { id: 'speed', title: 'playback speed' }, controls);
  for (const s of [0.05, 0.1, 0.25, 0.5, 1, 2, 4]) {
    const o = el('option', { value: String(s) }, speedSel, s + '\u00d7');
    if (s === 0.25) o.selected = true;
  }
  const sliderWrap = el('div', { id: 'slider-wrap' }, controls);
  const slider = el('input', { id: 'slider', type: 'range', min: '0', max: String(nF - 1), step: '1', value: '0' }, sliderWrap);
  const gapCanvas = el('canvas', { id: 'gaps', width: '1000', height: '4' }, sliderWrap);
  const tlabel = el('span', { id: 'tlabel' }, controls, '');
  const gapNow = el('span', { id: 'gapnow' }, controls, '');
  {
    const g = gapCanvas.getContext('2d');
    g.fillStyle = '#b00020';
    for (let k = 0; k < nF; k++) if (F.gap[k]) g.fillRect(Math.floor(1000 * k / Math.max(nF - 1, 1)) - 1, 0, 3, 4);
  }

  let frame = 0;
  let playing = false;
  let simT = F.t[0];
  let lastWall = null;
  function frameAt(t) {
    let lo = 0, hi = nF - 1;
    if (t <= F.t[0]) return 0;
    if (t >= F.t[hi]) return hi;
    while (hi - lo > 1) { const mid = (lo + hi) >> 1; if (F.t[mid] <= t) lo = mid; else hi = mid; }
    return (t - F.t[lo] <= F.t[hi] - t) ? lo : hi;
  }
  function seekTime(t) { simT = t; show(frameAt(t)); }
  function pause() { playing = false; playBtn.textContent = 'Play'; }
  playBtn.addEventListener('click', () => {
    playing = !playing;
    playBtn.textContent = playing ? 'Pause' : 'Play';
    if (playing && frame >= nF - 1) seekTime(F.t[0]);
    lastWall = null;
    if (playing) requestAnimationFrame(tick);
  });
  slider.addEventListener('input', () => { pause(); simT = F.t[+slider.value]; show(+slider.value); });
  function tick(now) {
    if (!playing) return;
    if (lastWall !== null) simT += (now - lastWall) / 1000 * (+speedSel.value);
    lastWall = now;
    if (simT >= F.t[nF - 1]) { simT = F.t[nF - 1]; show(nF - 1); pause(); return; }
    show(frameAt(simT));
    requestAnimationFrame(tick);
  }

  function screenBox(points) {
    const rect = view.getBoundingClientRect();
    let x0 = Infinity, y0 = Infinity, x1 = -Infinity, y1 = -Infinity;
    for (const p of points) {
      const v = p.clone().project(camera);
      const x = (v.x + 1) / 2 * rect.width + rect.left;
      const y = (1 - v.y) / 2 * rect.height + rect.top;
      x0 = Math.min(x0, x); y0 = Math.min(y0, y); x1 = Math.max(x1, x); y1 = Math.max(y1, y);
    }
    return Number.isFinite(x0) ? [x0, y0, x1, y1].map((z) => Math.round(z)) : null;
  }

  function show(k) {
    frame = k;
    slider.value = String(k);
    const t = F.t[k];
    const handPts = [];
    for (let f = 0; f < nFing; f++) {
      const g = fingers[f];
      const pts = [];
      let ok = true;
      for (let s = 0; s < M.points_per_finger; s++) {
        const v = getVec(F.links, k, LINKW * nFing, f * M.points_per_finger + s);
        if (!v) ok = false;
        pts.push(v);
      }
      if (!ok) {
        g.links.forEach((m) => { m.visible = false; });
        g.joints.forEach((m) => { m.visible = false; });
        g.tip.visible = false;
        continue;
      }
      let prev = new THREE.Vector3(0, 0, 0);
      for (let s = 0; s < M.points_per_finger; s++) {
        placeCyl(g.links[s], prev, pts[s], s === 0 ? 0.7 * linkR : linkR);
        if (s < M.points_per_finger - 1) { g.joints[s].visible = true; g.joints[s].position.copy(pts[s]); }
        prev = pts[s];
      }
      g.tip.visible = true;
      g.tip.position.copy(pts[M.points_per_finger - 1]);
      handPts.push(...pts);
    }
    let objPts = [];
    if (object) {
      const p = getVec(F.obj_pos, k, 3, 0);
      const q = [0, 1, 2, 3].map((i) => getv(F.obj_quat, k, 4, i));
      if (p && q.every((x) => x !== null)) {
        object.visible = true;
        object.position.copy(p);
        object.quaternion.set(q[1], q[2], q[3], q[0]).normalize();
        object.updateMatrixWorld(true);
        const bb = new THREE.Box3().setFromObject(object.children[0]);
        objPts = [0, 1].flatMap((a) => [0, 1].flatMap((b) => [0, 1].map((c) => new THREE.Vector3(
          a ? bb.max.x : bb.min.x, b ? bb.max.y : bb.min.y, c ? bb.max.z : bb.min.z))));
      } else {
        object.visible = false;
      }
    }
    const labelsOut = [];
    for (let i = 0; i < nC; i++) {
      const c = contacts[i];
      const pc = getVec(F.pc, k, 3 * nC, i);
      const n = getVec(F.normal, k, 3 * nC, i);
      const valid = F.valid ? getv(F.valid, k, nC, i) : 1;
      const fP = getVec(F.force, k, 3 * nC, i);
      const fn = getv(F.fn, k, nC, i);
      const b = decodeInf(getv(F.beta, k, nC, i));
      const tension = fn !== null && fn < 0;
      if (!pc || !n) {
        c.dot.visible = c.ring.visible = c.cone.visible = c.pyramid.visible = c.force.visible = c.planned.visible = false;
        c.label.style.display = 'none';
        continue;
      }
      c.dot.visible = true;
      c.dot.position.copy(pc);
      const ratio = b === null ? null : b / M.mu;
      c.dot.material.color.copy(valid === 0 ? new THREE.Color(COL.invalid) : ratio === null ? new THREE.Color(COL.invalid) : betaColor(Number.isFinite(ratio) ? ratio : 1));
      c.ring.visible = tension;
      if (tension) {
        c.ring.position.copy(pc);
        c.ring.quaternion.setFromUnitVectors(new THREE.Vector3(0, 0, 1), n);
      }
      // A contact that does not touch (valid = 0): its point only, greyed.
      const touching = valid !== 0;
      c.cone.visible = touching;
      c.cone.position.copy(pc);
      c.cone.quaternion.setFromUnitVectors(NEG_Y, n);
      setArrow(c.force, pc, touching ? fP : null);
      const pl = getVec(F.planned, k, 3 * nC, i);
      setArrow(c.planned, pc, touching ? pl : null);
      setPyramid(c, pc, n, touching ? getVec(F.tx, k, 3 * nC, i) : null);
      // label
      if (renderer) {
        const v = pc.clone().project(camera);
        const rect = view.getBoundingClientRect();
        c.label.style.display = 'block';
        c.label.style.left = ((v.x + 1) / 2 * rect.width) + 'px';
        c.label.style.top = ((1 - v.y) / 2 * rect.height) + 'px';
      }
      let txt = 'c' + (i + 1) + ' \u03b2 ' + fmt(b, 2);
      if (tension) txt += ' TENSION f_n ' + fmt(fn, 2) + ' N';
      else if (fn !== null) txt += ', f_n ' + fmt(fn, 2) + ' N';
      if (valid === 0) txt += ' (no contact)';
      c.label.textContent = txt;
      c.label.className = 'label' + (tension ? ' tension' : valid === 0 ? ' invalid' : '');
      labelsOut.push({ contact: i + 1, beta: Number.isFinite(b) ? b : String(b), fn, tension });
    }
    tlabel.textContent = 't = ' + t.toFixed(3) + ' s / ' + F.t[nF - 1].toFixed(3) + ' s (frame ' + (k + 1) + '/' + nF + ')';
    gapNow.textContent = F.gap[k] ? ('gap: ' + D.gap_reasons[F.gap[k] - 1]) : '';
    drawCursors(t);
    render();
    status.t = t;
    status.frame = k;
    status.contacts = labelsOut;
    status.boxes = { hand: handPts.length ? screenBox(handPts) : null, object: objPts.length ? screenBox(objPts) : null };
    writeStatus();
  }

  function resize() {
    const r = view.getBoundingClientRect();
    camera.aspect = Math.max(r.width, 1) / Math.max(r.height, 1);
    camera.updateProjectionMatrix();
    if (renderer) renderer.setSize(r.width, r.height, true);
  }
  function render() { if (renderer) renderer.render(scene, camera); }
  window.addEventListener('resize', () => { resize(); show(frame); });
  resize();

  const hash = new URLSearchParams(location.hash.replace(/^#/, ''));
  const tStart = hash.has('t') ? Number(hash.get('t')) : F.t[0];
  if (!Number.isFinite(tStart)) recordError('bad #t= in the URL: ' + hash.get('t'));
  seekTime(Number.isFinite(tStart) ? tStart : F.t[0]);
  status.ready = true;
  writeStatus();
  window.__replay = { status, seekTime, show };
}

try {
  main();
} catch (e) {
  recordError('the replay could not be shown: ' + (e && e.message ? e.message : e));
  const box = document.getElementById('replay-loading');
  if (box) box.textContent = 'The replay could not be shown: ' + (e && e.message ? e.message : e);
}
