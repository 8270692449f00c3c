// The motion-capture view: a BVH clip (the bundled CMU walk, or any file dropped on the page)
// played as a skeleton, one joint's Euler channels plotted in the file's order and in another,
// with or without the Euler filter, near-lock frames and jumps marked, and the clip exported as
// .glb. Every number comes from `orient bvh` run in the page (orient_api.js): the positions are
// `orient bvh positions --all`, the channels what `orient bvh convert` writes, the marks
// `orient bvh info`'s analysis, the .glb `orient bvh to-gltf`.
import * as THREE from 'three';
import { svgCanvas } from './svg.js';
import { View3D } from './view3d.js';

const $ = id => document.getElementById(id);
const AXIS_COLOR = { X: '#d33a2c', Y: '#2f9e44', Z: '#3366cc' };
// The Tait–Bryan orders a BVH file can carry (intrinsic, as its channels are).
export const ORDERS = ['XYZ', 'XZY', 'YXZ', 'YZX', 'ZXY', 'ZYX'];
export const DEFAULT_CLIP = 'data/cmu_walk.bvh';

// `orient bvh positions` text: "frame joint x y z" lines (a name with spaces in "quotes"), into
// frames of { name, text: [x, y, z] as printed, at: [x, y, z] as numbers }.
export function parsePositions(text) {
  const frames = [];
  for (const line of text.split('\n')) {
    if (line === '' || line.startsWith('#')) continue;
    const tokens = line.trim().split(/\s+/);
    const f = Number(tokens[0]), xyz = tokens.slice(-3);
    let name = line.trim().slice(tokens[0].length).trim();
    name = name.slice(0, name.length - xyz.join(' ').length).trim();
    if (name.startsWith('"')) name = name.slice(1, -1).replace(/\\(["\\])/g, '$1');
    (frames[f] ||= []).push({ name, text: xyz, at: xyz.map(Number) });
  }
  return frames;
}

class Stage extends View3D {
  constructor(canvas) {
    super(canvas, { fov: 35, distance: 4.2, height: 1.6, azimuth: 0.9 });
    this.scene.add(new THREE.AmbientLight(0xffffff, 0.9));
    this.grid = new THREE.GridHelper(4, 16, 0x9aa7b8, 0xcfd6de);
    this.scene.add(this.grid);
    this.bones = new THREE.LineSegments(new THREE.BufferGeometry(), new THREE.LineBasicMaterial({ color: 0x20324a }));
    this.joints = new THREE.Points(new THREE.BufferGeometry(), new THREE.PointsMaterial({ color: 0x20324a, size: 6, sizeAttenuation: false }));
    this.picked = new THREE.Mesh(new THREE.SphereGeometry(0.035, 16, 10), new THREE.MeshBasicMaterial({ color: 0xd33a2c }));
    this.scene.add(this.bones, this.joints, this.picked);
  }

  // The clip: parents (joint indices, −1 for a root) and frames of positions. The first frame's
  // skeleton is scaled to 1.6 units tall, standing on a grid under the whole path; the camera
  // follows the first root.
  load(parents, frames) {
    this.parents = parents;
    this.frames = frames;
    const lo = [Infinity, Infinity, Infinity], hi = [-Infinity, -Infinity, -Infinity];
    let bottom = Infinity, top = -Infinity;
    for (const j of frames[0]) bottom = Math.min(bottom, j.at[1]), top = Math.max(top, j.at[1]);
    for (const frame of frames) for (const j of frame) for (let a = 0; a < 3; ++a) {
      lo[a] = Math.min(lo[a], j.at[a]), hi[a] = Math.max(hi[a], j.at[a]);
    }
    this.scale = 1.6 / ((top - bottom) || (Math.max(hi[0] - lo[0], hi[1] - lo[1], hi[2] - lo[2]) || 1));
    this.centre = [(lo[0] + hi[0]) / 2, (lo[1] + hi[1]) / 2, (lo[2] + hi[2]) / 2];
    this.lift = 0;
    const extent = Math.max(hi[0] - lo[0], hi[2] - lo[2]) * this.scale;
    this.grid.scale.setScalar(Math.max(1, (extent + 2) / 4));
    this.grid.position.y = (lo[1] - this.centre[1]) * this.scale;
    this.root = Math.max(0, parents.indexOf(-1));
  }

  toScene(p) {
    return [(p[0] - this.centre[0]) * this.scale, (p[1] - this.centre[1]) * this.scale + this.lift, (p[2] - this.centre[2]) * this.scale];
  }

  show(f, pickedJoint) {
    const frame = this.frames[f];
    if (!frame) return;
    const points = frame.map(j => this.toScene(j.at));
    const segments = [];
    this.parents.forEach((p, j) => { if (p >= 0) segments.push(...points[p], ...points[j]); });
    this.bones.geometry.setAttribute('position', new THREE.Float32BufferAttribute(segments, 3));
    this.joints.geometry.setAttribute('position', new THREE.Float32BufferAttribute(points.flat(), 3));
    this.picked.visible = pickedJoint >= 0;
    if (pickedJoint >= 0) this.picked.position.set(...points[pickedJoint]);
    if (points[this.root]) {
      this.target.set(points[this.root][0], this.grid.position.y + 0.8, points[this.root][2]);
      this.place();
    }
    this.render();
  }
}

// One joint's three channels against the frame number: the near-lock frames shaded, the
// jumps ticked, the current frame a cursor (the function returned moves it). `under`, if
// given, is drawn faint beneath (the channels without the filter).
function channelPlot(svg, c, title, under = null) {
  const W = 560, H = 160, L = 44, R = 8, T = 18, B = 22;
  const el = svgCanvas(svg, W, H);
  const n = c.degrees.length / 3;
  let lo = Infinity, hi = -Infinity;
  for (const s of [c, under]) if (s) for (const v of s.degrees) lo = Math.min(lo, v), hi = Math.max(hi, v);
  if (!(hi > lo)) lo -= 1, hi += 1;
  const x = f => L + (W - L - R) * f / Math.max(1, n - 1), y = v => H - B - (H - B - T) * (v - lo) / (hi - lo);
  const band = Math.max(1, (W - L - R) / Math.max(1, n - 1));
  for (const f of c.near_lock) el('rect', { x: x(f) - band / 2, y: T, width: band, height: H - B - T, fill: '#ffd9a0', class: 'near-lock', 'data-frame': f });
  for (const f of c.jumps) el('line', { x1: x(f), y1: T, x2: x(f), y2: T + 6, stroke: '#b00020', 'stroke-width': 2, class: 'jump', 'data-frame': f });
  el('line', { x1: L, y1: H - B, x2: W - R, y2: H - B, stroke: '#888' });
  el('line', { x1: L, y1: T, x2: L, y2: H - B, stroke: '#888' });
  el('text', { x: 4, y: T + 8, 'font-size': 10 }, `${hi.toPrecision(4)}°`);
  el('text', { x: 4, y: H - B, 'font-size': 10 }, `${lo.toPrecision(4)}°`);
  el('text', { x: L, y: H - 6, 'font-size': 10 }, 'frame 0');
  el('text', { x: W - R - 40, y: H - 6, 'font-size': 10 }, `${n - 1}`);
  el('text', { x: L + 4, y: 12, 'font-size': 10, fill: '#444' }, title);
  const lines = (s, attrs) => s.names.forEach((name, k) => {
    const d = [];
    for (let f = 0; f < n; ++f) d.push(`${f ? 'L' : 'M'}${x(f).toFixed(1)},${y(s.degrees[3 * f + k]).toFixed(1)}`);
    el('path', { d: d.join(''), fill: 'none', stroke: AXIS_COLOR[name[0]], 'data-channel': name, ...attrs });
  });
  if (under) lines(under, { 'stroke-width': 1, 'stroke-opacity': 0.35, 'stroke-dasharray': '3 2', 'data-unfiltered': '' });
  lines(c, { 'stroke-width': 1.4 });
  const cursor = el('line', { x1: L, y1: T, x2: L, y2: H - B, stroke: '#111', 'stroke-dasharray': '2 2', class: 'cursor' });
  return f => { cursor.setAttribute('x1', x(f)), cursor.setAttribute('x2', x(f)); };
}

export function initMocap(orient) {
  const view = $('mocap-view');
  const stage = new Stage($('skeleton'));
  for (const o of ORDERS) $('mocap-order').add(new Option(o, o));
  $('mocap-order').value = 'YZX';
  let clip = null, frame = 0, playing = false, last = 0, position = 0, cursors = [], plotted = [];

  // Opens `name` (bytes already in the module's files) as the clip; on failure shows orient's
  // message and keeps the clip that was open.
  function open(name) {
    const info = orient.bvhInfo(name, Number($('mocap-lock').value) || 0);
    const fail = message => { $('mocap-error').textContent = message; view.dataset.failed = String(Number(view.dataset.failed || 0) + 1); };
    if (info.status !== 0) return fail(info.err.trim());
    const positions = orient.bvhPositions(name);
    if (positions.status !== 0) return fail(positions.err.trim());
    const doc = JSON.parse(info.out);
    const index = new Map(doc.hierarchy.map((j, i) => [j.name, i]));
    clip = { name, doc, frames: parsePositions(positions.out), parents: doc.hierarchy.map(j => (j.parent === null ? -1 : index.get(j.parent))) };
    if (!clip.frames.length) clip.frames = [[]];
    $('mocap-error').textContent = '';
    $('mocap-status').textContent = '';
    $('mocap-file').textContent = `${name}: ${doc.joints} joints, ${doc.frames} frames at ${doc.fps.toPrecision(6)} fps (${doc.duration.toPrecision(6)} s)`;
    const joints = $('mocap-joint');
    joints.replaceChildren();
    doc.hierarchy.forEach(j => { if (j.rotation_order) joints.add(new Option(`${j.name} (${j.rotation_order})`, j.name)); });
    // An arm by default: in the walk, its channels in YZX come near the lock and jump.
    const preferred = doc.hierarchy.find(j => j.rotation_order && /^(right|r_?)(up(per)?)?arm$/i.test(j.name));
    if (preferred) joints.value = preferred.name;
    $('mocap-frame').max = clip.frames.length - 1;
    stage.load(clip.parents, clip.frames);
    positionsTable();
    frame = 0;
    channels();
    show(0);
    view.dataset.loaded = String(Number(view.dataset.loaded || 0) + 1);
    view.dataset.clip = name;
  }

  function positionsTable() {
    const body = $('mocap-positions').tBodies[0];
    body.replaceChildren();
    for (const j of clip.frames[0]) {
      const tr = document.createElement('tr');
      tr.dataset.joint = j.name;
      for (let k = 0; k < 4; ++k) tr.append(document.createElement('td'));
      tr.cells[0].textContent = j.name;
      for (let k = 1; k < 4; ++k) tr.cells[k].className = 'num';
      body.append(tr);
    }
  }

  function channels() {
    const joint = $('mocap-joint').value;
    cursors = [], plotted = [];
    if (!clip || !joint) {
      $('channels-file').replaceChildren(), $('channels-other').replaceChildren();
      return;
    }
    const filter = $('mocap-filter').checked, lock = Number($('mocap-lock').value) || 0;
    const other = $('mocap-order').value;
    const a = orient.jointChannels(clip.name, joint, '', filter, lock);
    const b = orient.jointChannels(clip.name, joint, other, filter, lock);
    // With the filter, the channels without it too, drawn faint beneath.
    const raw = filter ? [orient.jointChannels(clip.name, joint, '', false, lock), orient.jointChannels(clip.name, joint, other, false, lock)] : [null, null];
    const errors = [a, b].filter(r => r.status !== 0).map(r => r.err.trim());
    $('mocap-error').textContent = errors.join('\n');
    const what = c => `${c.near_lock.length} near-lock frames, ${c.jumps.length} jumps, ${filter ? 'with the Euler filter (faint: without)' : 'without the Euler filter'}`;
    for (const [svg, c, label, under] of [[$('channels-file'), a, "the file's order", raw[0]], [$('channels-other'), b, 'another order', raw[1]]]) {
      svg.dataset.order = c.status === 0 ? c.order : '';
      if (c.status !== 0) { svg.replaceChildren(); continue; }
      cursors.push(channelPlot(svg, c, `${joint} in ${label}, ${c.order}: ${what(c)}`, under && under.status === 0 ? under : null));
      plotted.push({ id: svg.id, c });
      svg.setAttribute('aria-label', `${joint}'s channels ${c.names.join(', ')} in degrees against the frame, ${what(c)}`);
    }
    view.dataset.channels = String(Number(view.dataset.channels || 0) + 1);
  }

  function show(f) {
    if (!clip) return;
    frame = Math.max(0, Math.min(clip.frames.length - 1, Math.round(f)));
    $('mocap-frame').value = frame;
    const t = frame * clip.doc.frame_time;
    $('mocap-frame-text').textContent = `${frame} of ${clip.frames.length - 1} (t = ${t.toFixed(3)} s)`;
    const names = clip.doc.hierarchy.map(j => j.name);
    stage.show(frame, names.indexOf($('mocap-joint').value));
    const rows = $('mocap-positions').tBodies[0].rows;
    (clip.frames[frame] || []).forEach((j, i) => { for (let k = 0; k < 3; ++k) rows[i].cells[k + 1].textContent = j.text[k]; });
    // The channels at this frame, as numbers (degrees, the shortest text that reads back).
    const angles = $('mocap-angles').tBodies[0];
    angles.replaceChildren();
    for (const { id, c } of plotted) {
      const tr = angles.insertRow();
      tr.dataset.plot = id;
      tr.insertCell().textContent = c.order;
      c.names.forEach((name, k) => {
        const td = tr.insertCell();
        td.className = 'num';
        td.textContent = `${name} ${c.degrees[3 * frame + k]}`;
      });
      tr.insertCell().textContent = c.near_lock.includes(frame) ? '⚠ near lock' : '';
    }
    for (const move of cursors) move(frame);
  }

  function tick(now) {
    if (!playing) return;
    const dt = (now - last) / 1000;
    last = now;
    const step = dt * Number($('mocap-speed').value) / (clip.doc.frame_time || 1 / 30);
    position = (position + step) % clip.frames.length;
    show(Math.floor(position));
    requestAnimationFrame(tick);
  }
  function play(on) {
    playing = on && !!clip;
    $('mocap-play').textContent = playing ? 'Pause' : 'Play';
    if (playing) {
      position = frame, last = performance.now();
      requestAnimationFrame(tick);
    }
  }

  // FBX and Collada are read through assimp, which this build cannot include (docs/web.md):
  // the page says so, and how to convert the file, and keeps the clip it shows.
  const assimpOnly = /\.(fbx|dae)$/i;
  function refuse(name) {
    $('mocap-error').textContent =
      `${name}: FBX and Collada files are read through assimp, which this page's WebAssembly build does not ` +
      `include (Debian builds assimp for this machine only, and orient compiles no other project's code). ` +
      `Convert it with the command line: orient fbx to-bvh ${name} ${name.replace(/\.[^.]*$/, '')}.bvh, ` +
      `and drop the BVH file here.`;
    view.dataset.refused = String(Number(view.dataset.refused || 0) + 1);
  }

  // A file from the picker or dropped on the view: its bytes, as given, under its name.
  async function take(file) {
    if (assimpOnly.test(file.name)) return refuse(file.name);
    const bytes = new Uint8Array(await file.arrayBuffer());
    const put = orient.putFile(file.name, bytes);
    if (put.status !== 0) {
      $('mocap-error').textContent = put.err.trim();
      return;
    }
    play(false);
    open(file.name);
  }
  view.addEventListener('dragover', e => { e.preventDefault(); view.classList.add('dropping'); });
  view.addEventListener('dragleave', () => view.classList.remove('dropping'));
  view.addEventListener('drop', e => {
    e.preventDefault();
    view.classList.remove('dropping');
    const file = e.dataTransfer && e.dataTransfer.files[0];
    if (file) take(file);
  });
  $('bvh-file').addEventListener('change', e => { if (e.target.files[0]) take(e.target.files[0]); });
  $('mocap-play').addEventListener('click', () => play(!playing));
  $('mocap-frame').addEventListener('input', () => { if (playing) play(false); show(Number($('mocap-frame').value)); });
  for (const id of ['mocap-joint', 'mocap-order', 'mocap-filter']) $(id).addEventListener('change', () => { channels(); show(frame); });
  $('mocap-lock').addEventListener('change', () => { channels(); show(frame); });
  $('mocap-export').addEventListener('click', () => {
    if (!clip) return;
    const out = clip.name.replace(/\.[^.]*$/, '') + '.glb';
    const r = orient.bvhToGltf(clip.name, out);
    const bytes = orient.takeFile(out);
    if (r.status !== 0) {
      $('mocap-error').textContent = r.err.trim();
      return;
    }
    $('mocap-status').textContent = r.out.trim();
    const a = document.createElement('a');
    a.href = URL.createObjectURL(new Blob([bytes], { type: 'model/gltf-binary' }));
    a.download = out;
    document.body.append(a);
    a.click();
    a.remove();
    setTimeout(() => URL.revokeObjectURL(a.href), 10000);
  });

  const loaded = fetch(DEFAULT_CLIP).then(async r => {
    if (!r.ok) throw new Error(`${DEFAULT_CLIP}: HTTP ${r.status}`);
    const name = DEFAULT_CLIP.split('/').pop();
    const put = orient.putFile(name, new Uint8Array(await r.arrayBuffer()));
    if (put.status !== 0) throw new Error(put.err.trim());
    open(name);
  }).catch(e => { $('mocap-error').textContent = `The bundled clip could not be loaded: ${e.message}`; });
  return { loaded, resize: () => { stage.resize(); show(frame); } };
}
