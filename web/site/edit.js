// The editing view: an arm posed by two-bone IK and a leg by FABRIK inside swing–twist limit
// cones, their targets dragged in 3D (or typed), with the pole, the soft zone and the cones
// drawn; beside them, the bundled CMU walk retargeted onto two other skeletons (walk01's and a
// Mixamo rig), played side by side with the foot contacts marked. Every number comes from
// orient run in the page (orient_api.js): `orient ik two-bone --json`, `orient ik chain --json`,
// `orient bvh retarget --json` and `orient bvh positions`.
import * as THREE from 'three';
import { parsePositions } from './mocap.js';
import { View3D } from './view3d.js';

const $ = id => document.getElementById(id);
const xyz = text => text.split(',').map(Number);
const show = v => v.map(x => Number(x.toPrecision(6))).join(', ');

// The arm (two-bone): shoulder, elbow, wrist at rest; the leg (a chain): the hip's position, the
// knee, ankle and toe offsets; its limits (degrees): JOINT:SWING1,SWING2,TWISTMIN,TWISTMAX.
export const ARM = { root: '0.2,1.45,0', mid: '0.22,1.17,-0.05', end: '0.2,0.9,0' };
export const LEG = { offsets: '-0.1,0.95,0;0,-0.45,0;0,-0.42,0;0,-0.04,0.15', limits: '0:70,45,-20,20|1:80,10,-5,5' };

function line(color, dashed = false) {
  const material = dashed ? new THREE.LineDashedMaterial({ color, dashSize: 0.03, gapSize: 0.02 }) : new THREE.LineBasicMaterial({ color });
  return new THREE.Line(new THREE.BufferGeometry(), material);
}
function setLine(l, points) {
  l.geometry.setAttribute('position', new THREE.Float32BufferAttribute(points.flat(), 3));
  if (l.material.isLineDashedMaterial) l.computeLineDistances();
}
function ball(color, radius = 0.03) {
  return new THREE.Mesh(new THREE.SphereGeometry(radius, 16, 10), new THREE.MeshBasicMaterial({ color }));
}

class IkStage extends View3D {
  constructor(canvas) {
    super(canvas, { fov: 35, distance: 3.4, height: 1.3, azimuth: 0.7 });
    this.target.set(0, 0.8, 0);
    this.place();
    this.scene.add(new THREE.GridHelper(3, 12, 0x9aa7b8, 0xcfd6de));
    this.arm = line(0x20324a);
    this.leg = line(0x20324a);
    this.armTarget = ball(0xd33a2c, 0.035);
    this.legTarget = ball(0xd33a2c, 0.035);
    this.pole = ball(0x3366cc, 0.025);
    this.poleLine = line(0x3366cc, true);
    // The soft zone: from where the reach starts to soften to full extension.
    const shell = (opacity) => new THREE.Mesh(new THREE.SphereGeometry(1, 32, 16),
      new THREE.MeshBasicMaterial({ color: 0x2f9e44, wireframe: true, transparent: true, opacity }));
    this.softFrom = shell(0.12);
    this.reach = shell(0.25);
    this.cones = new THREE.Group();
    this.joints = new THREE.Points(new THREE.BufferGeometry(), new THREE.PointsMaterial({ color: 0x20324a, size: 7, sizeAttenuation: false }));
    this.scene.add(this.arm, this.leg, this.armTarget, this.legTarget, this.pole, this.poleLine, this.softFrom, this.reach, this.cones, this.joints);
  }

  draw(armResult, arm, legResult, leg) {
    const root = xyz(arm.root);
    setLine(this.arm, [root, armResult.mid, armResult.end]);
    this.armTarget.position.set(...xyz(arm.target));
    this.pole.visible = this.poleLine.visible = arm.pole !== '';
    if (arm.pole !== '') {
      this.pole.position.set(...xyz(arm.pole));
      setLine(this.poleLine, [armResult.mid, xyz(arm.pole)]);
    }
    this.softFrom.visible = arm.soften < 1;
    this.softFrom.position.set(...root);
    this.softFrom.scale.setScalar(armResult.soften_from);
    this.reach.position.set(...root);
    this.reach.scale.setScalar(armResult.reach);
    setLine(this.leg, legResult.positions);
    this.legTarget.position.set(...xyz(leg.target));
    this.cones.clear();
    for (const cone of legResult.cones) {
      const tips = cone.rays.map(r => cone.apex.map((a, k) => a + 0.22 * r[k]));
      const edges = new THREE.LineSegments(new THREE.BufferGeometry(), new THREE.LineBasicMaterial({ color: 0xf08c00 }));
      edges.geometry.setAttribute('position', new THREE.Float32BufferAttribute(tips.flatMap((t, i) => [...cone.apex, ...t, ...t, ...tips[(i + 1) % tips.length]]), 3));
      this.cones.add(edges);
    }
    this.joints.geometry.setAttribute('position', new THREE.Float32BufferAttribute([root, armResult.mid, armResult.end, ...legResult.positions].flat(), 3));
    this.render();
    // Where the targets are on the screen (client pixels), for a pointer (or a test) to grab.
    const c = this.renderer.domElement, r = c.getBoundingClientRect();
    for (const [name, ball] of [['arm', this.armTarget], ['leg', this.legTarget]]) {
      const p = ball.position.clone().project(this.camera);
      c.dataset[`${name}Target`] = `${r.left + (p.x + 1) / 2 * r.width},${r.top + (1 - p.y) / 2 * r.height}`;
    }
  }

  // The target sphere under the pointer ('arm', 'leg' or null), and where the pointer's ray
  // meets the plane through `point` facing the camera.
  pick(event) {
    const c = this.renderer.domElement, r = c.getBoundingClientRect();
    const ndc = new THREE.Vector2(((event.clientX - r.left) / r.width) * 2 - 1, -((event.clientY - r.top) / r.height) * 2 + 1);
    const ray = new THREE.Raycaster();
    ray.setFromCamera(ndc, this.camera);
    const hit = ray.intersectObjects([this.armTarget, this.legTarget]);
    return { ray, which: hit.length ? (hit[0].object === this.armTarget ? 'arm' : 'leg') : null };
  }
  onPlane(ray, point) {
    const normal = new THREE.Vector3();
    this.camera.getWorldDirection(normal);
    const plane = new THREE.Plane().setFromNormalAndCoplanarPoint(normal, point);
    const out = new THREE.Vector3();
    return ray.ray.intersectPlane(plane, out) ? out : null;
  }
}

// Two skeletons side by side, each a clip of positions, shifted apart; the contact feet red.
class RetargetStage extends View3D {
  constructor(canvas) {
    super(canvas, { fov: 35, distance: 5, height: 1.6, azimuth: 0.5 });
    this.scene.add(new THREE.GridHelper(6, 24, 0x9aa7b8, 0xcfd6de));
    this.figures = [];
  }

  load(clips) {
    for (const f of this.figures) this.scene.remove(f.bones, f.joints, f.contacts);
    this.figures = clips.map((clip, i) => {
      const bones = new THREE.LineSegments(new THREE.BufferGeometry(), new THREE.LineBasicMaterial({ color: i ? 0x7a3e9d : 0x20324a }));
      const joints = new THREE.Points(new THREE.BufferGeometry(), new THREE.PointsMaterial({ color: 0x20324a, size: 5, sizeAttenuation: false }));
      const contacts = new THREE.Points(new THREE.BufferGeometry(), new THREE.PointsMaterial({ color: 0xd33a2c, size: 12, sizeAttenuation: false }));
      this.scene.add(bones, joints, contacts);
      // 1.6 units tall on the first frame, standing on the grid, the two 1.2 apart.
      let lo = Infinity, hi = -Infinity;
      for (const j of clip.frames[0]) lo = Math.min(lo, j.at[1]), hi = Math.max(hi, j.at[1]);
      const scale = 1.6 / ((hi - lo) || 1), start = clip.frames[0][clip.root].at;
      return { ...clip, bones, joints, contacts, at: p => [(p[0] - start[0]) * scale + (i ? 0.6 : -0.6), (p[1] - lo) * scale, (p[2] - start[2]) * scale] };
    });
  }

  show(f) {
    let centre = 0;
    for (const fig of this.figures) {
      const frame = fig.frames[Math.min(f, fig.frames.length - 1)];
      const points = frame.map(j => fig.at(j.at));
      const segments = [];
      fig.parents.forEach((p, j) => { if (p >= 0) segments.push(...points[p], ...points[j]); });
      fig.bones.geometry.setAttribute('position', new THREE.Float32BufferAttribute(segments, 3));
      fig.joints.geometry.setAttribute('position', new THREE.Float32BufferAttribute(points.flat(), 3));
      const planted = fig.feet.filter(foot => foot.contacts.some(([a, b]) => f >= a && f <= b)).map(foot => points[foot.joint]);
      fig.planted = planted.length;
      fig.contacts.geometry.setAttribute('position', new THREE.Float32BufferAttribute(planted.flat(), 3));
      centre += points[fig.root][2] / this.figures.length;
    }
    this.target.set(0, 0.8, centre);
    this.place();
    this.render();
    this.renderer.domElement.dataset.planted = this.figures.map(fig => fig.planted).join(',');
  }
}

export function initEdit(orient) {
  const stage = new IkStage($('ik-scene'));
  const preview = new RetargetStage($('retarget-scene'));
  const view = $('edit-view');
  let solved = 0;

  const arm = () => ({ ...ARM, target: $('ik-arm-target').value, pole: $('ik-pole-on').checked ? $('ik-pole').value : '',
    soften: Number($('ik-soften').value), weight: 1 });
  const leg = () => ({ ...LEG, target: $('ik-leg-target').value });

  function solve() {
    const a = arm(), l = leg();
    const r = orient.ikTwoBone(a.root, a.mid, a.end, a.target, a.pole, a.soften, a.weight);
    const c = orient.ikChain('fabrik', l.offsets, l.target, l.limits, 24);
    $('ik-error').textContent = [r, c].filter(x => x.status !== 0).map(x => x.err.trim()).join('\n');
    if (r.status !== 0 || c.status !== 0) return;
    const ar = JSON.parse(r.out), lr = JSON.parse(c.out);
    view.dataset.arm = r.out;
    view.dataset.leg = c.out;
    $('ik-arm-status').textContent = `Arm: wrist at (${show(ar.end)}), ${ar.error.toExponential(1)} from the target; ` +
      (ar.reachable ? (a.soften < 1 && Math.hypot(...xyz(a.target).map((v, k) => v - xyz(a.root)[k])) > ar.soften_from
        ? 'in the soft zone: the reach slows before full extension.' : 'reached.')
        : 'out of reach: the arm points at the target, fully extended.') +
      (ar.ill_conditioned ? ' The pole is nearly on the shoulder–target line: the bend plane is ill-conditioned.' : '');
    const worst = Math.max(0, ...lr.cones.map(x => x.violation));
    $('ik-leg-status').textContent = `Leg (FABRIK, ${lr.iterations} iterations): toe ${lr.error.toExponential(1)} from the target` +
      `${lr.converged ? '' : ' (as near as the limits allow)'}; every joint inside its cone (largest violation ${worst}).`;
    stage.draw(ar, a, lr, l);
    view.dataset.solved = String(++solved);
  }
  for (const id of ['ik-arm-target', 'ik-pole', 'ik-leg-target']) $(id).addEventListener('change', solve);
  $('ik-pole-on').addEventListener('change', solve);
  $('ik-soften').addEventListener('input', () => { $('ik-soften-text').textContent = $('ik-soften').value; solve(); });

  // Dragging a target moves it on the plane facing the camera; the solve follows.
  const canvas = $('ik-scene');
  let drag = null;
  canvas.addEventListener('pointerdown', e => {
    const { which } = stage.pick(e);
    if (!which) return;
    drag = which;
    canvas.setPointerCapture(e.pointerId);
  });
  canvas.addEventListener('pointermove', e => {
    if (!drag) return;
    const { ray } = stage.pick(e);
    const input = $(drag === 'arm' ? 'ik-arm-target' : 'ik-leg-target');
    const p = stage.onPlane(ray, new THREE.Vector3(...xyz(input.value)));
    if (!p) return;
    input.value = [p.x, p.y, p.z].map(v => v.toFixed(3)).join(',');
    solve();
  });
  const release = () => { drag = null; };
  canvas.addEventListener('pointerup', release);
  canvas.addEventListener('pointercancel', release);

  // The retargeting preview.
  let clips = [], frame = 0, playing = null;
  const draw = () => {
    preview.show(frame);
    $('retarget-frame').value = String(frame);
    $('retarget-frame-text').textContent = `${frame} of ${clips.length ? clips[0].frames.length - 1 : 0}`;
  };
  $('retarget-frame').addEventListener('input', () => { frame = Number($('retarget-frame').value); draw(); });
  $('retarget-play').addEventListener('click', () => {
    if (playing) {
      cancelAnimationFrame(playing);
      playing = null;
      $('retarget-play').textContent = 'Play';
      return;
    }
    $('retarget-play').textContent = 'Pause';
    let last = performance.now(), carry = 0;
    const step = now => {
      carry += (now - last) / 1000 / clips[0].frameTime;
      last = now;
      const n = Math.floor(carry);
      carry -= n;
      frame = (frame + n) % clips[0].frames.length;
      draw();
      playing = requestAnimationFrame(step);
    };
    playing = requestAnimationFrame(step);
  });

  const loaded = Promise.all(['cmu_walk.bvh', 'walk01.bvh', 'mixamo_tpose.bvh'].map(async name => {
    const r = await fetch(`data/${name}`);
    if (!r.ok) throw new Error(`data/${name}: ${r.status}`);
    const put = orient.putFile(name, new Uint8Array(await r.arrayBuffer()));
    if (put.status !== 0) throw new Error(put.err.trim());
  })).then(() => {
    const rows = [];
    clips = ['walk01.bvh', 'mixamo_tpose.bvh'].map(onto => {
      const out = `retargeted_${onto}`;
      const r = orient.bvhRetarget('cmu_walk.bvh', onto, out);
      if (r.status !== 0) throw new Error(r.err.trim());
      const report = JSON.parse(r.out);
      const info = JSON.parse(orient.bvhInfo(out, 1).out);
      const index = new Map(info.hierarchy.map((j, i) => [j.name, i]));
      const positions = orient.bvhPositions(out);
      if (positions.status !== 0) throw new Error(positions.err.trim());
      const parents = info.hierarchy.map(j => (j.parent === null ? -1 : index.get(j.parent)));
      rows.push(`<tr><td>${onto}</td><td>${report.map.length}</td><td>${report.unmapped_target.length}</td><td>${report.scale.toPrecision(6)}</td>` +
        report.feet.map(f => `<td>${f.target_joint}: ${f.contacts.length} contacts, skate ${f.skate_before_max.toPrecision(3)} → ${f.skate_after_max.toExponential(1)}</td>`).join('') + '</tr>');
      return { name: onto, report, parents, root: parents.indexOf(-1), frames: parsePositions(positions.out), frameTime: info.frame_time,
        feet: report.feet.map(f => ({ joint: index.get(f.target_joint), contacts: f.contacts })) };
    });
    $('retarget-report').querySelector('tbody').innerHTML = rows.join('');
    preview.load(clips);
    $('retarget-frame').max = String(clips[0].frames.length - 1);
    view.dataset.retargeted = clips.map(c => c.name).join(',');
    draw();
  }).catch(e => { $('ik-error').textContent = `retargeting preview: ${e.message}`; });
  solve();
  return {
    loaded,
    resize() { stage.resize(); preview.resize(); },
  };
}
