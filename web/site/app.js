// The page's entry: the Euler-angle view (here), the curves view (curves.js), the
// motion-capture view (mocap.js) and the IK and retargeting view (edit.js). The Euler view: a convention, three angles, the body in its
// gimbal rig, and the same rotation in every other representation and convention. Every number comes from orient
// (orient_api.js); this file only lays them out and draws them.
import * as THREE from 'three';
import { loadOrient, READOUTS } from './orient_api.js';
import { initCurves } from './curves.js';
import { initMocap } from './mocap.js';
import { initEdit } from './edit.js';
import { View3D } from './view3d.js';

const AXIS_COLOR = { x: 0xdd3333, y: 0x22aa22, z: 0x3366cc };
const AXIS_VECTOR = { x: new THREE.Vector3(1, 0, 0), y: new THREE.Vector3(0, 1, 0), z: new THREE.Vector3(0, 0, 1) };
const ORDINAL = ['first', 'second', 'third'];

const $ = id => document.getElementById(id);

// What a convention means, in words: upper case intrinsic, lower case extrinsic (as scipy and
// orient's string form, docs/conventions.md).
function describe(conv) {
  const intrinsic = conv === conv.toUpperCase();
  const [a, b, c] = conv.toLowerCase().split('');
  const proper = a === c;
  const kind = proper ? 'proper Euler angles (first and third axis the same)' : 'Tait–Bryan angles (three different axes)';
  const product = `R = R${a}(α)·R${b}(β)·R${c}(γ)`;
  const reversed = `R = R${c}(γ)·R${b}(β)·R${a}(α)`;
  return intrinsic
    ? `Intrinsic ${conv}: turn by α about ${a}, then by β about the body's new ${b}, then by γ about its newest ${c}: ${product}. ${kind}.`
    : `Extrinsic ${conv}: turn by α about the fixed ${a}, then by β about the fixed ${b}, then by γ about the fixed ${c}: ${reversed} (the same matrix as intrinsic ${(c + b + a).toUpperCase()} with the angles reversed). ${kind}.`;
}

class Rig extends View3D {
  constructor(canvas) {
    super(canvas, { fov: 40, distance: 7.5, height: 4.2, azimuth: 0.6 });
    this.scene.add(new THREE.AmbientLight(0xffffff, 0.7));
    const sun = new THREE.DirectionalLight(0xffffff, 1.6);
    sun.position.set(3, 5, 4);
    this.scene.add(sun);
    this.scene.add(this.worldAxes());
    this.rings = [0, 1, 2].map(i => this.ring(2.3 - 0.32 * i));
    this.rings.forEach(r => this.scene.add(r.group));
    this.body = this.makeBody();
    this.scene.add(this.body);
    const lostMaterial = new THREE.LineDashedMaterial({ color: 0x111111, dashSize: 0.12, gapSize: 0.08 });
    this.lost = new THREE.Line(new THREE.BufferGeometry().setFromPoints([new THREE.Vector3(), new THREE.Vector3()]), lostMaterial);
    this.lost.visible = false;
    this.scene.add(this.lost);
  }

  worldAxes() {
    const g = new THREE.Group();
    for (const a of ['x', 'y', 'z']) {
      const m = new THREE.LineBasicMaterial({ color: AXIS_COLOR[a], transparent: true, opacity: 0.35 });
      g.add(new THREE.Line(new THREE.BufferGeometry().setFromPoints([new THREE.Vector3(), AXIS_VECTOR[a].clone().multiplyScalar(3)]), m));
    }
    return g;
  }

  // A ring turning about `axis` (set later): a torus whose normal is the axis.
  ring(radius) {
    const group = new THREE.Group();
    const material = new THREE.MeshStandardMaterial({ color: 0x888888, metalness: 0.2, roughness: 0.5 });
    const torus = new THREE.Mesh(new THREE.TorusGeometry(radius, 0.045, 12, 96), material);
    const pin = new THREE.Mesh(new THREE.CylinderGeometry(0.02, 0.02, 2 * radius + 0.5, 8), material);
    group.add(torus, pin);
    return { group, torus, pin, material, axis: 'z' };
  }

  setRingAxis(ring, axis) {
    ring.axis = axis;
    ring.material.color.setHex(AXIS_COLOR[axis]);
    // The torus lies in its xy plane (normal z), the pin along its y: turn both onto `axis`.
    ring.torus.quaternion.setFromUnitVectors(new THREE.Vector3(0, 0, 1), AXIS_VECTOR[axis]);
    ring.pin.quaternion.setFromUnitVectors(new THREE.Vector3(0, 1, 0), AXIS_VECTOR[axis]);
  }

  makeBody() {
    const g = new THREE.Group();
    const hull = new THREE.MeshStandardMaterial({ color: 0xf2f2f2, roughness: 0.6 });
    g.add(new THREE.Mesh(new THREE.BoxGeometry(1.7, 0.22, 0.3), hull));  // along the body's x
    g.add(new THREE.Mesh(new THREE.BoxGeometry(0.45, 0.05, 1.5), hull));  // wings along z
    g.add(new THREE.Mesh(new THREE.BoxGeometry(0.25, 0.45, 0.05), hull).translateX(-0.7).translateY(0.2));
    for (const a of ['x', 'y', 'z']) {
      g.add(new THREE.ArrowHelper(AXIS_VECTOR[a], new THREE.Vector3(), 1.3, AXIS_COLOR[a], 0.18, 0.1));
    }
    return g;
  }

  // frames: the [x, y, z, w] orientations of the outer, middle and inner rings (the inner one
  // is the body's); axes: their axis letters; locked: whether orient flags the lock.
  show(frames, axes, locked) {
    this.rings.forEach((r, i) => {
      this.setRingAxis(r, axes[i]);
      r.group.quaternion.set(...frames[i]);
      r.material.emissive.setHex(locked && i !== 1 ? 0x886600 : 0x000000);
    });
    this.body.quaternion.set(...frames[2]);
    if (locked) {
      // Outer and inner axes coincide: the rig can turn about it and about the middle axis,
      // not about the direction perpendicular to both, which is drawn.
      const outer = AXIS_VECTOR[axes[0]].clone().applyQuaternion(this.rings[0].group.quaternion);
      const middle = AXIS_VECTOR[axes[1]].clone().applyQuaternion(this.rings[1].group.quaternion);
      const lost = new THREE.Vector3().crossVectors(outer, middle).normalize().multiplyScalar(3);
      this.lost.geometry.setFromPoints([lost.clone().negate(), lost]);
      this.lost.computeLineDistances();
    }
    this.lost.visible = locked;
    this.render();
  }
}

function buildAngleControls(onChange) {
  const box = $('angles');
  const inputs = [];
  for (let i = 0; i < 3; ++i) {
    const row = document.createElement('div');
    row.className = 'angle';
    const label = document.createElement('label');
    label.htmlFor = `angle-${i}`;
    const slider = document.createElement('input');
    slider.type = 'range', slider.min = -180, slider.max = 180, slider.step = 0.1, slider.value = 0;
    slider.id = `slider-${i}`;
    const number = document.createElement('input');
    number.type = 'number', number.step = 'any', number.value = '0', number.id = `angle-${i}`;
    slider.addEventListener('input', () => { number.value = slider.value; onChange(); });
    number.addEventListener('input', () => { slider.value = number.value; onChange(); });
    row.append(label, slider, number);
    box.append(row);
    inputs.push({ label, slider, number });
  }
  return inputs;
}

function cell(row, text, cls) {
  const td = document.createElement('td');
  td.textContent = text;
  if (cls) td.className = cls;
  td.title = text;
  row.append(td);
  return td;
}

async function main() {
  const orient = await loadOrient();
  const select = $('convention');
  for (const c of orient.conventions) {
    const o = document.createElement('option');
    o.value = c;
    o.textContent = `${c} — ${c === c.toUpperCase() ? 'intrinsic' : 'extrinsic'}`;
    select.append(o);
  }
  select.value = 'ZYX';
  const rig = new Rig($('rig'));
  const outputs = [...READOUTS, ...orient.conventions.map(c => ({ name: `euler:${c}`, count: 3 })),
    ...orient.tools.map(t => ({ name: t.name, count: 3 }))];
  const angles = buildAngleControls(() => update());

  function update() {
    const conv = select.value;
    $('convention-help').textContent = describe(conv);
    conv.split('').forEach((a, i) => { angles[i].label.textContent = `${ORDINAL[i]} (${a})`; });
    const values = angles.map(a => a.number.value.trim() || '0');
    let r, frames;
    try {
      r = orient.readouts(`euler:${conv}`, values, outputs, { degrees: true });
      const [a1, a2, a3] = values;
      const intrinsic = conv === conv.toUpperCase();
      const partial = intrinsic ? [[a1, 0, 0], [a1, a2, 0], [a1, a2, a3]] : [[0, 0, a3], [0, a2, a3], [a1, a2, a3]];
      frames = orient.quaternions(`euler:${conv}`, partial, { degrees: true });
      $('error').textContent = '';
    } catch (e) {
      $('error').textContent = e.message;
      return;
    }
    showReadouts(r, conv);
    const letters = conv.toLowerCase().split('');
    const nesting = conv === conv.toUpperCase() ? letters : [...letters].reverse();
    const locked = r.locked.includes(`euler:${conv}`);
    rig.show(frames, nesting, locked);
    showLock(conv, r, locked);
  }

  function showReadouts(r, conv) {
    const rep = $('representations').tBodies[0];
    rep.replaceChildren();
    const line = (name, tokens) => {
      const tr = document.createElement('tr');
      tr.dataset.representation = name;
      cell(tr, name);
      tokens.forEach(t => cell(tr, t, 'num'));
      rep.append(tr);
    };
    line('wxyz', r.text['wxyz']);
    line('xyzw', r.text['xyzw']);
    for (let i = 0; i < 3; ++i) line(i === 0 ? 'matrix' : '', r.text['matrix'].slice(3 * i, 3 * i + 3));
    line('axis-angle', r.text['axis-angle']);
    line('rotvec', r.text['rotvec']);
    const all = $('all-conventions').tBodies[0];
    all.replaceChildren();
    for (const c of orient.conventions) {
      const tr = document.createElement('tr');
      tr.dataset.convention = c;
      if (c === conv) tr.className = 'current';
      cell(tr, c);
      r.text[`euler:${c}`].forEach(t => cell(tr, t, 'num'));
      cell(tr, r.locked.includes(`euler:${c}`) ? '⚠ lock' : '');
      all.append(tr);
    }
    const tools = $('other-tools').tBodies[0];
    tools.replaceChildren();
    for (const t of orient.tools) {
      const tr = document.createElement('tr');
      tr.dataset.tool = t.name;
      cell(tr, t.name);
      r.text[t.name].forEach((v, k) => cell(tr, `${t.numbers[k]} ${v}`, 'num'));
      cell(tr, r.locked.includes(t.name) ? '⚠ lock' : '');
      tools.append(tr);
    }
  }

  function showLock(conv, r, locked) {
    const box = $('lock');
    const name = `euler:${conv}`, d = r.distance[name];
    const answer = r.text[`euler:${conv}`].join(', ');
    if (locked) {
      box.className = 'locked';
      box.dataset.state = 'locked';
      box.textContent = `Gimbal lock in ${conv}: the middle angle is at its singularity, so the outer and inner rings turn about ` +
        `one axis (highlighted) and the dashed direction cannot be reached. Only the sum or difference of the first and third ` +
        `angles is defined; orient's answer sets the third to 0: (${answer}).`;
    } else if (r.near.includes(name)) {
      box.className = 'near';
      box.dataset.state = 'near';
      box.textContent = `Near gimbal lock: the middle angle is ${d.toFixed(2)}° from its singularity; small changes of the ` +
        `rotation move the first and third angles a lot.`;
    } else {
      box.className = '';
      box.dataset.state = 'free';
      box.textContent = 'No gimbal lock: the three angles are determined by the rotation.';
    }
  }

  select.addEventListener('change', update);
  $('classic').addEventListener('click', () => {
    select.value = 'ZYX';
    const start = Number(angles[1].number.value) || 0;
    if (!angles[0].number.value || Number(angles[0].number.value) === 0) angles[0].number.value = angles[0].slider.value = '30';
    if (!angles[2].number.value || Number(angles[2].number.value) === 0) angles[2].number.value = angles[2].slider.value = '20';
    const steps = 40;
    let k = 0;
    const step = () => {
      ++k;
      const v = k === steps ? '90' : (start + (90 - start) * k / steps).toFixed(1);
      angles[1].number.value = angles[1].slider.value = v;
      update();
      if (k < steps) requestAnimationFrame(step);
    };
    requestAnimationFrame(step);
  });
  update();
  rig.resize();
  $('euler-view').setAttribute('aria-busy', 'false');
  const curves = initCurves(orient);
  const mocap = initMocap(orient);
  const edit = initEdit(orient);
  // Tabs: click, or the arrow keys on the tab list.
  const tabs = [$('tab-euler'), $('tab-curves'), $('tab-mocap'), $('tab-edit')];
  const show = tab => {
    for (const t of tabs) {
      const on = t === tab;
      t.setAttribute('aria-selected', String(on));
      t.tabIndex = on ? 0 : -1;
      $(t.getAttribute('aria-controls')).hidden = !on;
    }
    tab.focus();
    rig.resize();
    curves.resize();
    mocap.resize();
    edit.resize();
  };
  tabs.forEach((t, i) => {
    t.addEventListener('click', () => show(t));
    t.addEventListener('keydown', e => {
      if (e.key === 'ArrowRight' || e.key === 'ArrowLeft') show(tabs[(i + (e.key === 'ArrowRight' ? 1 : tabs.length - 1)) % tabs.length]);
    });
  });
  await mocap.loaded;
  await edit.loaded;
  document.body.dataset.ready = '1';
}

main().catch(e => {
  $('error').textContent = `orient could not start: ${e.message}`;
  throw e;
});
