// The curves view: keys in any representation the command line reads, every interpolation
// method of `orient interpolate` drawn as the paths of the body's axes on the unit sphere, with
// angular speed and acceleration against time, and a body played along one curve. The samples,
// their matrices and the rates all come from orient (orient_api.js).
import * as THREE from 'three';
import { svgCanvas } from './svg.js';
import { View3D } from './view3d.js';

export const METHODS = [
  { name: 'slerp', color: '#d33a2c', label: 'slerp (piecewise, shortest arc)' },
  { name: 'nlerp', color: '#e38a00', label: 'nlerp (normalised linear)' },
  { name: 'squad', color: '#2f9e44', label: 'squad (Shoemake)' },
  { name: 'bezier', color: '#3366cc', label: 'Bézier spline through the keys (Shoemake; de Casteljau)' },
  { name: 'bezier-curve', color: '#5c940d', label: 'Bézier curve with the keys as its control points' },
  { name: 'bspline', color: '#9c36b5', label: 'cumulative B-spline (approximating)' },
  { name: 'spline', color: '#0c8599', label: 'C² spline (end conditions below)' },
  { name: 'hermite', color: '#495057', label: 'Hermite (key angular velocities)' },
];

export const DEFAULT_KEYS = ['0 1 0 0 0', '1 0.8660254037844387 0.5 0 0', '2 0.7071067811865476 0.5 0.5 0',
  '3 0.5 0 0.5 0.7071067811865476', '4 0.25881904510252074 0.9659258262890683 0 0'].join('\n');
export const DEFAULT_VELOCITIES = ['0 0 1', '1 0.5 0', '0 1 0.5', '0.5 0 1', '1 0 0'].join('\n');
export const PLOT_SAMPLES = 200, TABLE_SAMPLES = 50;

const $ = id => document.getElementById(id);
const lines = text => text.split('\n').map(l => l.trim()).filter(l => l !== '' && !l.startsWith('#'));

// The key lines for a method: hermite's carry each key's angular velocity after its rotation.
export function keysFor(method, keys, velocities) {
  const k = lines(keys);
  if (method !== 'hermite') return k;
  const v = lines(velocities);
  return k.map((line, i) => `${line} ${v[i] ?? ''}`.trim());
}

function svgPlot(svg, series, keyTimes, label) {
  const W = 560, H = 150, L = 44, R = 8, T = 10, B = 24;
  const all = series.flatMap(s => s.points);
  const el = svgCanvas(svg, W, H);
  if (!all.length) return;
  const t0 = Math.min(...all.map(p => p[0])), t1 = Math.max(...all.map(p => p[0]));
  const y1 = Math.max(1e-9, ...all.map(p => p[1]));
  const x = t => L + (W - L - R) * (t - t0) / (t1 - t0 || 1), y = v => H - B - (H - B - T) * v / y1;
  el('line', { x1: L, y1: H - B, x2: W - R, y2: H - B, stroke: '#888' });
  el('line', { x1: L, y1: T, x2: L, y2: H - B, stroke: '#888' });
  for (const kt of keyTimes) el('line', { x1: x(kt), y1: T, x2: x(kt), y2: H - B, stroke: '#bbb', 'stroke-dasharray': '3 3', class: 'key-time' });
  el('text', { x: 4, y: T + 8, 'font-size': 10 }, y1.toPrecision(3));
  el('text', { x: L, y: H - 6, 'font-size': 10 }, `t = ${t0}`);
  el('text', { x: W - R - 40, y: H - 6, 'font-size': 10 }, `${t1}`);
  el('text', { x: L + 6, y: T + 8, 'font-size': 10, fill: '#444' }, label);
  for (const s of series) {
    const d = s.points.map((p, i) => `${i ? 'L' : 'M'}${x(p[0]).toFixed(1)},${y(p[1]).toFixed(1)}`).join('');
    el('path', { d, fill: 'none', stroke: s.color, 'stroke-width': 1.6, 'data-method': s.name });
  }
}

const CONSTRUCTION = 0xe64980;  // pink: no method's colour

class Sphere extends View3D {
  constructor(canvas) {
    super(canvas, { fov: 35, distance: 3.6, height: 1.8, azimuth: 0.8 });
    this.globe = new THREE.Mesh(new THREE.SphereGeometry(1, 48, 24),
      new THREE.MeshBasicMaterial({ color: 0x9aa7b8, wireframe: true, transparent: true, opacity: 0.18 }));
    this.scene.add(this.globe);
    this.curves = new THREE.Group();
    this.construction = new THREE.Group();
    this.scene.add(this.curves, this.construction);
    this.keyDots = [];
    this.raycaster = new THREE.Raycaster();
    this.body = new THREE.Group();
    const colors = [0xdd3333, 0x22aa22, 0x3366cc];
    [[1, 0, 0], [0, 1, 0], [0, 0, 1]].forEach((a, i) =>
      this.body.add(new THREE.ArrowHelper(new THREE.Vector3(...a), new THREE.Vector3(), 1.0, colors[i], 0.12, 0.07)));
    this.scene.add(this.body);
  }
  // paths: [{ color, axes: [xs, ys, zs] }], each a list of points on the sphere; keys: the
  // body's x axis at each key.
  show(paths, keys) {
    this.curves.clear();
    for (const p of paths) {
      p.axes.forEach((pts, a) => {
        const m = new THREE.LineBasicMaterial({ color: p.color, transparent: a > 0, opacity: a > 0 ? 0.45 : 1 });
        this.curves.add(new THREE.Line(new THREE.BufferGeometry().setFromPoints(pts.map(v => new THREE.Vector3(...v))), m));
      });
    }
    const dot = new THREE.SphereGeometry(0.045, 12, 8);
    this.keyDots = keys.map((k, i) => {
      const m = new THREE.Mesh(dot, new THREE.MeshBasicMaterial({ color: 0x111111 }));
      m.position.set(...k);
      m.userData.key = i;
      this.curves.add(m);
      return m;
    });
    this.render();
  }

  // De Casteljau's construction: arcs (lists of points on the sphere), and the points of each
  // level (level 0 the controls, the last the curve's point).
  showConstruction(arcs, levels) {
    this.construction.clear();
    const line = new THREE.LineBasicMaterial({ color: CONSTRUCTION });
    for (const arc of arcs) this.construction.add(new THREE.Line(new THREE.BufferGeometry().setFromPoints(arc.map(v => new THREE.Vector3(...v))), line));
    const solid = new THREE.MeshBasicMaterial({ color: CONSTRUCTION });
    levels.forEach((level, l) => level.forEach(p => {
      const last = l === levels.length - 1;
      const g = l === 0 ? new THREE.BoxGeometry(0.05, 0.05, 0.05) : new THREE.SphereGeometry(last ? 0.05 : 0.028, 12, 8);
      const m = new THREE.Mesh(g, solid);
      m.position.set(...p);
      this.construction.add(m);
    }));
    this.render();
  }

  // The pointer's ray (client coordinates): the key dot it hits (an index, or -1), and where it
  // meets the unit sphere (a unit vector; off the sphere, the point of its rim nearest the ray).
  pick(clientX, clientY) {
    const r = this.renderer.domElement.getBoundingClientRect();
    this.raycaster.setFromCamera(new THREE.Vector2(((clientX - r.left) / r.width) * 2 - 1, -((clientY - r.top) / r.height) * 2 + 1), this.camera);
    const hit = this.raycaster.intersectObjects(this.keyDots)[0];
    const onGlobe = this.raycaster.intersectObject(this.globe)[0];
    const near = onGlobe ? onGlobe.point : this.raycaster.ray.closestPointToPoint(new THREE.Vector3(), new THREE.Vector3());
    return { key: hit ? hit.object.userData.key : -1, point: near.lengthSq() > 0 ? near.clone().normalize().toArray() : null };
  }

  // Where each key's dot is drawn, in CSS pixels from the canvas's top left corner, for
  // automation (data-keys).
  render() {
    super.render();
    const c = this.renderer.domElement;
    c.dataset.keys = JSON.stringify(this.keyDots.map(d => {
      const p = d.position.clone().project(this.camera);
      return [(p.x + 1) / 2 * c.clientWidth, (1 - p.y) / 2 * c.clientHeight];
    }));
  }
  pose(xyzw) {
    this.body.quaternion.set(...xyzw);
    this.render();
  }
}

export function initCurves(orient) {
  const view = $('curves-view');
  $('keys').value = DEFAULT_KEYS;
  $('velocities').value = DEFAULT_VELOCITIES;
  const box = $('methods');
  for (const m of METHODS) {
    const id = `method-${m.name}`;
    const label = document.createElement('label');
    label.className = 'method';
    label.innerHTML = `<input type="checkbox" id="${id}" value="${m.name}"> <span style="color:${m.color}">■</span> ${m.label}`;
    box.append(label);
  }
  for (const m of ['slerp', 'squad', 'spline']) $(`method-${m}`).checked = true;
  const sphere = new Sphere($('sphere'));
  let played = null, timer = null, keyAxes = [];

  function sample(method, from, degrees, samples, json, extra = {}) {
    const keys = keysFor(method, $('keys').value, $('velocities').value);
    const ends = method === 'spline' ? { startVelocity: $('spline-start').value.trim(), endVelocity: $('spline-end').value.trim() } : {};
    return orient.interpolate(method, from, keys.join('\n') + '\n', samples, degrees, json, { ...ends, ...extra });
  }

  // The x axes (first matrix columns) of rotations given as rows in `from`, from orient's matrices.
  const xAxes = (rows, from = 'wxyz', degrees = false) => orient.matrices(from, rows, { degrees }).map(a => [a[0], a[3], a[6]]);

  // De Casteljau's construction at the chosen time, of the Bézier spline's segment there or of
  // the Bézier curve: drawn from the JSON of `orient interpolate --method bezier|bezier-curve
  // --show-construction T`, listed as its text.
  function construction(from, degrees, keyTimes) {
    const slider = $('construction-t');
    if (keyTimes.length >= 2 && keyTimes.every(Number.isFinite)) {
      slider.min = keyTimes[0], slider.max = keyTimes[keyTimes.length - 1];
      slider.step = (keyTimes[keyTimes.length - 1] - keyTimes[0]) / 200 || 0.01;
    }
    const t = Number(slider.value);
    $('construction-time').textContent = String(t);
    if (!$('construction-on').checked) {
      sphere.showConstruction([], []);
      $('construction-text').textContent = '';
      return null;
    }
    const of = $('construction-of').value;
    const r = sample(of, from, degrees, 1, true, { construction: t });
    const text = sample(of, from, degrees, 1, false, { construction: t });
    $('construction-text').textContent = text.status === 0 ? text.out.split('\n').filter(l => l.startsWith('#')).join('\n') : text.err;
    if (r.status !== 0) return `construction: ${r.err.trim()}`;
    const c = JSON.parse(r.out.trim().split('\n').pop()).construction;
    sphere.showConstruction(c.arcs.map(arc => xAxes(arc)), c.levels.map(level => xAxes(level)));
    return null;
  }

  function update() {
    const from = $('keys-from').value, degrees = $('keys-degrees').checked;
    const chosen = METHODS.filter(m => $(`method-${m.name}`).checked);
    const errors = [], paths = [], speed = [], accel = [], tables = $('samples');
    tables.replaceChildren();
    played = null;
    const playing = $('play-method').value, drawn = [];
    for (const m of chosen) {
      const r = sample(m.name, from, degrees, PLOT_SAMPLES, true);
      const text = sample(m.name, from, degrees, TABLE_SAMPLES, false);
      const pre = document.createElement('pre');
      pre.dataset.method = m.name;
      pre.textContent = text.status === 0 ? text.out : text.err;
      const h = document.createElement('h4');
      h.textContent = `${m.name} — orient interpolate --method ${m.name} --samples ${TABLE_SAMPLES}`;
      tables.append(h, pre);
      if (r.status !== 0) {
        errors.push(`${m.name}: ${r.err.trim()}`);
        continue;
      }
      const rows = r.out.trim().split('\n').map(l => JSON.parse(l));
      // The body's axes: the columns of orient's matrices of the sampled rotations.
      const ms = orient.matrices('wxyz', rows.map(s => s.wxyz));
      paths.push({ color: m.color, axes: [0, 1, 2].map(c => ms.map(a => [a[c], a[3 + c], a[6 + c]])) });
      speed.push({ name: m.name, color: m.color, points: rows.map(s => [s.t, Math.hypot(...s.angular_velocity)]) });
      accel.push({ name: m.name, color: m.color, points: rows.map(s => [s.t, Math.hypot(...s.angular_acceleration)]) });
      drawn.push(m.name);
      if (m.name === playing || !played) played = { method: m.name, rows, xyzw: orient.quaternions('wxyz', rows.map(s => s.wxyz)) };
    }
    // The curve the body plays along: one of those drawn (the one chosen, while it is drawn).
    const select = $('play-method');
    select.replaceChildren(...drawn.map(name => new Option(name, name)));
    if (played) select.value = played.method;
    // The keys themselves: their times, and the body's x axis at each.
    const keyLines = lines($('keys').value);
    const keyTimes = keyLines.map(l => Number(l.split(/[\s,]+/)[0]));
    keyAxes = [];
    try {
      keyAxes = xAxes(keyLines.map(l => l.split(/[\s,]+/).slice(1)), from, degrees);
    } catch (e) {
      errors.push(`keys: ${e.message}`);
    }
    const built = construction(from, degrees, keyTimes);
    if (built) errors.push(built);
    $('curves-error').textContent = errors.join('\n');
    sphere.show(paths, keyAxes);
    svgPlot($('speed-plot'), speed, keyTimes, '|ω| (rad/s, or °/s with degrees)');
    svgPlot($('accel-plot'), accel, keyTimes, '|α| (rad/s², or °/s²)');
    $('scrub').max = played ? played.rows.length - 1 : 0;
    scrub(Number($('scrub').value));
    view.dataset.updated = String(Number(view.dataset.updated || 0) + 1);
  }

  function scrub(i) {
    if (!played) return;
    const k = Math.min(i, played.rows.length - 1);
    sphere.pose(played.xyzw[k]);
    $('play-time').textContent = `t = ${played.rows[k].t}`;
  }

  $('curves-update').addEventListener('click', update);
  for (const id of ['keys-from', 'keys-degrees', 'spline-start', 'spline-end', 'construction-on', 'construction-of', 'play-method']) $(id).addEventListener('change', update);
  $('construction-t').addEventListener('input', () => {
    const error = construction($('keys-from').value, $('keys-degrees').checked, []);
    if (error) $('curves-error').textContent = error;
  });

  // Dragging a key's dot turns that key: orient turns its rotation as it was when the drag began
  // by the shortest arc from its x axis then to the point under the pointer, and the key's line
  // is rewritten with the result (so where the drag ends alone decides it, with no twist
  // gathered on the way).
  let drag = null, pending = null;
  const canvas = $('sphere');
  canvas.addEventListener('pointerdown', e => {
    const { key } = sphere.pick(e.clientX, e.clientY);
    if (key < 0 || !keyAxes[key]) return;
    const line = keyLine(key);
    drag = { key, tokens: line.tokens, axis: keyAxes[key] };
    canvas.setPointerCapture(e.pointerId);
    e.preventDefault();
  });
  canvas.addEventListener('pointermove', e => {
    if (!drag) return;
    pending = [e.clientX, e.clientY];
    if (drag.frame) return;
    drag.frame = requestAnimationFrame(() => {
      drag.frame = 0;
      const { point } = sphere.pick(...pending);
      if (point && drag) turnKey(drag, point);
    });
  });
  const release = () => { drag = null; };
  canvas.addEventListener('pointerup', release);
  canvas.addEventListener('pointercancel', release);

  // Key `index`'s line of the keys text: its number among all lines, and its tokens.
  function keyLine(index) {
    const all = $('keys').value.split('\n');
    const at = all.map((l, i) => [l.trim(), i]).filter(([l]) => l !== '' && !l.startsWith('#')).map(([, i]) => i)[index];
    return { all, at, tokens: all[at].trim().split(/[\s,]+/) };
  }

  function turnKey({ key, tokens, axis }, point) {
    const from = $('keys-from').value, degrees = $('keys-degrees').checked;
    const r = orient.turnKey(from, tokens.slice(1).join(' '), axis, point, { degrees });
    if (r.status !== 0) {
      $('curves-error').textContent = r.err.trim();
      return;
    }
    const { all, at } = keyLine(key);
    all[at] = `${tokens[0]} ${r.out}`;
    $('keys').value = all.join('\n');
    update();
    const a = keyAxes[key] || [];
    $('drag-status').textContent = `Key ${key} (t = ${tokens[0]}) turned: its x axis now points at (${a.map(v => v.toFixed(4)).join(', ')}).`;
  }
  box.addEventListener('change', update);
  $('scrub').addEventListener('input', () => scrub(Number($('scrub').value)));
  $('play').addEventListener('click', () => {
    if (timer) {
      clearInterval(timer), timer = null, $('play').textContent = 'Play';
      return;
    }
    $('play').textContent = 'Pause';
    timer = setInterval(() => {
      const s = $('scrub');
      s.value = (Number(s.value) + 1) % (Number(s.max) + 1);
      scrub(Number(s.value));
    }, 30);
  });
  sphere.resize();
  update();
  return { update, resize: () => sphere.resize() };
}
