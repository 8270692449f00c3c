// The page in a real browser: Debian's chromium, headless, driven by playwright-core (npm, no
// browser download). Run by `bash scripts/web.sh --test` (and so by the README's test command):
//
//     node web/tests/browser.test.mjs --site build/web/site --orient build/release/bin/orient --out build/web/artefacts \
//       --data data/bvh --validator tools/orient/validate_gltf.cjs --validator-modules build/release/gltf-validator
//
// Every value the page shows is compared with what the native `orient convert` prints for the
// same input, as text. Screenshots go to --out. Exits 1 if any check fails.
import { execFileSync } from 'node:child_process';
import { createServer } from 'node:http';
import { mkdirSync, readFileSync, statSync, writeFileSync } from 'node:fs';
import { dirname, extname, join, normalize } from 'node:path';
import { chromium } from 'playwright-core';
import * as THREE from 'three';

const args = Object.fromEntries(process.argv.slice(2).reduce((a, v, i, all) => (v.startsWith('--') ? [...a, [v.slice(2), all[i + 1]]] : a), []));
for (const k of ['site', 'orient', 'out', 'data', 'validator', 'validator-modules']) if (!args[k]) { console.error(`browser.test: --${k} is required`); process.exit(2); }
mkdirSync(args.out, { recursive: true });

const TYPES = { '.html': 'text/html', '.js': 'text/javascript', '.mjs': 'text/javascript', '.css': 'text/css',
  '.wasm': 'application/wasm', '.bvh': 'text/plain', '.png': 'image/png' };
const server = createServer((req, res) => {
  const path = normalize(decodeURIComponent(new URL(req.url, 'http://x').pathname)).replace(/^\/+/, '');
  const file = join(args.site, path === '' ? 'index.html' : path);
  try {
    if (!statSync(file).isFile()) throw new Error('not a file');
    res.writeHead(200, { 'Content-Type': TYPES[extname(file)] || 'application/octet-stream' });
    res.end(readFileSync(file));
  } catch {
    res.writeHead(404).end('not found');
  }
});
await new Promise(r => server.listen(0, '127.0.0.1', r));
const url = `http://127.0.0.1:${server.address().port}/`;

const failures = [];
let checks = 0;
const check = (ok, what) => { ++checks; if (!ok) { failures.push(what); console.log(`FAIL ${what}`); } };

// The native command line: the reference for every value on the page.
const REPS = ['wxyz', 'xyzw', 'matrix', 'axis-angle', 'rotvec'];
function native(conv, angles, conventions, tools = []) {
  const to = [...REPS, ...conventions.map(c => `euler:${c}`), ...tools].join(',');
  const out = execFileSync(args.orient, ['convert', '--from', `euler:${conv}`, '--to', to, '--degrees', '--quiet-lock', '--', ...angles], { encoding: 'utf8' });
  return out.trim().split(/\s+/);
}

// three.js's own Euler angles against `orient convert --from threejs:ORDER` (docs/conventions.md):
// for each of its six orders, 20 random rotations each way, with three.js computing in node.
{
  let worst = 0, worstBack = 0;
  let s3 = 7;
  const rnd = (lo, hi) => lo + (hi - lo) * ((s3 = (s3 * 16807) % 2147483647) / 2147483647);
  for (const order of ['XYZ', 'XZY', 'YXZ', 'YZX', 'ZXY', 'ZYX']) {
    const rows = [];
    for (let i = 0; i < 20; ++i) {
      const a = { X: rnd(-3, 3), Y: rnd(-3, 3), Z: rnd(-3, 3) };
      a[order[1]] = rnd(-1.3, 1.3);  // the middle rotation within ±75°, away from the lock
      rows.push([a.X, a.Y, a.Z]);
    }
    const out = execFileSync(args.orient, ['convert', '--from', `threejs:${order}`, '--to', `xyzw,threejs:${order}`],
      { input: rows.map(r => r.join(' ')).join('\n') + '\n', encoding: 'utf8' }).trim().split('\n').map(l => l.split(' ').map(Number));
    rows.forEach((r, i) => {
      const q = new THREE.Quaternion().setFromEuler(new THREE.Euler(r[0], r[1], r[2], order));
      const mine = out[i].slice(0, 4), sign = Math.sign(mine[3] * q.w) || 1;
      worst = Math.max(worst, ...[q.x, q.y, q.z, q.w].map((v, k) => Math.abs(sign * v - mine[k])));
      const back = new THREE.Euler().setFromQuaternion(q, order);
      worstBack = Math.max(worstBack, ...[back.x, back.y, back.z].map((v, k) => Math.abs(v - out[i][4 + k])));
    });
  }
  console.log(`three.js: quaternions within ${worst.toExponential(1)}, Euler angles back within ${worstBack.toExponential(1)}`);
  check(worst <= 1e-15 && worstBack <= 1e-9, `threejs:ORDER is three.js's Euler: quaternions to ${worst.toExponential(1)}, angles back to ${worstBack.toExponential(1)} (6 orders × 20)`);
}

const browser = await chromium.launch({
  executablePath: process.env.ORIENT_CHROMIUM || '/usr/bin/chromium',
  args: ['--headless=new', '--no-sandbox', '--disable-gpu', '--disable-quic', '--no-first-run', '--disable-background-networking',
    '--disable-component-update', '--disable-sync', '--enable-unsafe-swiftshader', '--use-angle=swiftshader'],
});
const context = await browser.newContext({ viewport: { width: 1280, height: 720 } });
const page = await context.newPage();
const problems = [], warnings = [];
page.on('console', m => {
  if (m.type() === 'error') problems.push(`console error: ${m.text()}`);
  else if (m.type() === 'warning') warnings.push(m.text());  // e.g. the GL driver's note when the test reads the canvas back
});
page.on('pageerror', e => problems.push(`page error: ${e.message}`));
page.on('requestfailed', r => problems.push(`request failed: ${r.url()} ${r.failure()?.errorText}`));
page.on('response', r => { if (r.status() >= 400) problems.push(`HTTP ${r.status()}: ${r.url()}`); });

const started = Date.now();
await page.goto(url);
await page.waitForSelector('body[data-ready="1"]', { timeout: 30000 });
const loadMs = Date.now() - started;
console.log(`page ready in ${loadMs} ms`);

const conventions = await page.$$eval('#convention option', os => os.map(o => o.value));
check(conventions.length === 24, `24 conventions offered (got ${conventions.length})`);

// Sets the convention and the three angles (as typed text) and returns every value shown.
async function setAndRead(conv, angles) {
  return page.evaluate(([conv, angles]) => {
    const select = document.getElementById('convention');
    select.value = conv;
    select.dispatchEvent(new Event('change'));
    angles.forEach((a, i) => {
      const n = document.getElementById(`angle-${i}`);
      n.value = a;
      n.dispatchEvent(new Event('input'));
    });
    const rows = [...document.querySelectorAll('#representations tbody tr')].map(tr => [...tr.querySelectorAll('td.num')].map(td => td.textContent));
    const all = [...document.querySelectorAll('#all-conventions tbody tr')].map(tr => ({
      convention: tr.dataset.convention,
      values: [...tr.querySelectorAll('td.num')].map(td => td.textContent),
      locked: tr.lastChild.textContent.includes('lock'),
    }));
    // Other tools' rows: "pitch 12.5" per cell, the value after the number's name.
    const tools = [...document.querySelectorAll('#other-tools tbody tr')].map(tr => ({
      tool: tr.dataset.tool,
      values: [...tr.querySelectorAll('td.num')].map(td => td.textContent.split(' ').pop()),
    }));
    const lock = document.getElementById('lock');
    return { tokens: [...rows.flat(), ...all.flatMap(r => r.values), ...tools.flatMap(t => t.values)], all, tools, lock: lock.dataset.state, lockText: lock.textContent, error: document.getElementById('error').textContent };
  }, [conv, angles]);
}

// 200 random rotations, each in a random convention: the page's text equals orient convert's.
let seed = 20261217;
const random = () => ((seed = (seed * 1103515245 + 12345) % 2147483648) / 2147483648);
const angle = (lo, hi) => (lo + (hi - lo) * random()).toFixed(Math.floor(random() * 7));
let compared = 0;
const tools = (await setAndRead('ZYX', ['0', '0', '0'])).tools.map(t => t.tool);
check(['ros:rpy', 'aerospace', 'threejs:XYZ', 'blender:XYZ', 'maya:xyz', 'unity', 'unreal'].every(t => tools.includes(t)),
  `the page shows the other tools' conventions (got ${tools.join(' ')})`);
for (let i = 0; i < 200; ++i) {
  const conv = conventions[Math.floor(random() * 24)];
  const proper = conv[0].toLowerCase() === conv[2].toLowerCase();
  const angles = [angle(-180, 180), proper ? angle(0, 180) : angle(-90, 90), angle(-180, 180)];
  const shown = await setAndRead(conv, angles);
  const expected = native(conv, angles, conventions, tools);
  const same = shown.error === '' && shown.tokens.length === expected.length && shown.tokens.every((t, k) => t === expected[k]);
  compared += shown.tokens.length;
  check(same, `rotation ${i}: ${conv} ${angles.join(' ')} shows orient convert's text` +
    (same ? '' : `\n  page:   ${shown.tokens.join(' ')}\n  native: ${expected.join(' ')}\n  ${shown.error}`));
}
console.log(`compared ${compared} values with orient convert`);

// ZYX with the middle angle at 90°: the lock is shown, with orient's answer.
{
  const shown = await setAndRead('ZYX', ['30', '90', '20']);
  const expected = native('ZYX', ['30', '90', '20'], ['ZYX']).slice(-3);
  check(shown.lock === 'locked', `ZYX at 90° shows the lock (state ${shown.lock})`);
  check(shown.lockText.includes(`(${expected.join(', ')})`), `the lock shows orient's answer (${expected.join(', ')}): ${shown.lockText}`);
  check(shown.all.find(r => r.convention === 'ZYX').locked, 'the ZYX row is marked locked');
  await page.screenshot({ path: join(args.out, 'euler_lock_1280x720.png') });
  const near = await setAndRead('ZYX', ['30', '86', '20']);
  const nativeNear = JSON.parse(execFileSync(args.orient, ['convert', '--from', 'euler:ZYX', '--to', 'euler:ZYX', '--degrees', '--json',
    '--lock-degrees', '10', '30', '86', '20'], { encoding: 'utf8' }));
  const distance = nativeNear.lock_distance_degrees['euler:ZYX'];
  check(near.lock === 'near' && nativeNear.near_gimbal_lock && near.lockText.includes(`${distance.toFixed(2)}°`),
    `ZYX at 86° is near the lock, ${distance.toFixed(2)}° away as orient convert --lock-degrees 10 says (state ${near.lock})`);
  const free = await setAndRead('ZYX', ['30', '40', '20']);
  check(free.lock === 'free', `ZYX at 40° is free (state ${free.lock})`);
}

// The classic case, from the button, with the keyboard.
{
  await page.focus('#classic');
  await page.keyboard.press('Enter');
  await page.waitForFunction(() => document.getElementById('lock').dataset.state === 'locked', null, { timeout: 10000 });
  const middle = await page.$eval('#angle-1', n => n.value);
  check(middle === '90', `the classic case ends at 90° (${middle})`);
  check(await page.$eval('#convention', s => s.value) === 'ZYX', 'the classic case is ZYX');
}

// A 3D view is drawn: its canvas (scaled down to 64×40) holds many colours, not a blank or
// uniform image.
async function canvasColours(id = 'rig') {
  return page.evaluate(id => {
    const c = document.createElement('canvas');
    c.width = 64, c.height = 40;
    const g = c.getContext('2d');
    g.drawImage(document.getElementById(id), 0, 0, 64, 40);
    const d = g.getImageData(0, 0, 64, 40).data;
    const colours = new Set();
    for (let i = 0; i < d.length; i += 4) colours.add(`${d[i] >> 3},${d[i + 1] >> 3},${d[i + 2] >> 3}`);
    return colours.size;
  }, id);
}
check((await canvasColours()) >= 20, 'the 3D view is drawn (at least 20 colours in the canvas)');
await page.screenshot({ path: join(args.out, 'euler_1280x720.png') });

// Keyboard: Tab reaches the convention, the three angles and the button.
{
  await page.evaluate(() => document.activeElement && document.activeElement.blur());
  const seen = new Set();
  for (let i = 0; i < 20; ++i) {
    await page.keyboard.press('Tab');
    seen.add(await page.evaluate(() => document.activeElement && document.activeElement.id));
  }
  for (const id of ['tab-euler', 'convention', 'angle-0', 'angle-1', 'angle-2', 'classic', 'rig']) check(seen.has(id), `Tab reaches #${id}`);
}

// Curves on the sphere: every method's samples are the text `orient interpolate` prints for
// the same keys, at 50 times; the paths and plots are drawn; bad keys show the reader's error.
{
  await page.click('#tab-curves');
  await page.evaluate(() => {
    for (const b of document.querySelectorAll('#methods input')) b.checked = true;
    document.getElementById('methods').dispatchEvent(new Event('change'));
  });
  const methods = await page.$$eval('#methods input', bs => bs.map(b => b.value));
  let curveWorst = 0;
  check(methods.length === 8, `8 methods offered (${methods.join(', ')})`);
  const keys = await page.$eval('#keys', t => t.value), velocities = await page.$eval('#velocities', t => t.value);
  const keyLines = t => t.split('\n').map(l => l.trim()).filter(l => l && !l.startsWith('#'));
  for (const m of methods) {
    const lines = m === 'hermite' ? keyLines(keys).map((l, i) => `${l} ${keyLines(velocities)[i]}`) : keyLines(keys);
    const file = join(args.out, `keys_${m}.txt`);
    writeFileSync(file, lines.join('\n') + '\n');
    const expected = execFileSync(args.orient, ['interpolate', '--method', m, '--keys', file, '--from', 'wxyz', '--samples', '50'], { encoding: 'utf8' });
    const shown = await page.$eval(`pre[data-method="${m}"]`, p => p.textContent);
    // The same numbers to within 1e-12 (relative to max(1, |value|)): the C library's sine,
    // arccosine and the like are musl's in the browser and glibc's natively, which differ in the
    // last bit of some results (docs/web.md).
    const a = shown.trim().split(/\s+/).map(Number), b = expected.trim().split(/\s+/).map(Number);
    let worst = a.length === b.length ? 0 : Infinity;
    if (a.length === b.length) a.forEach((v, k) => { worst = Math.max(worst, Math.abs(v - b[k]) / Math.max(1, Math.abs(b[k]))); });
    curveWorst = Math.max(curveWorst, worst);
    check(worst <= 1e-12 && expected.split('\n').length === 51 && shown.split('\n').length === 51,
      `${m}: the page's 50 samples agree with orient interpolate's (largest difference ${worst.toExponential(2)})`);
  }
  console.log(`curves: largest difference from orient interpolate ${curveWorst.toExponential(2)} (relative to max(1, |value|))`);
  const paths = await page.$$eval('#speed-plot path[data-method]', ps => ps.map(p => p.getAttribute('d').length));
  check(paths.length === 8 && paths.every(n => n > 1000), `the speed plot has a curve per method (${paths.length})`);
  check(await page.$$eval('#speed-plot .key-time', ls => ls.length) === 5, 'the key times are marked on the speed plot');
  check(await page.$eval('#curves-error', e => e.textContent) === '', 'no error for the default keys');
  const colours = await canvasColours('sphere');
  check(colours >= 20, `the sphere is drawn (${colours} colours)`);
  await page.$eval('#play-method', s => { s.value = 'squad'; s.dispatchEvent(new Event('change')); });
  await page.click('#play');
  await page.waitForTimeout(300);
  await page.click('#play');
  check(Number(await page.$eval('#scrub', s => s.value)) > 0, 'Play moves the body along the curve');
  const along = await page.$$eval('#play-method option', os => os.map(o => o.value));
  check(await page.$eval('#play-method', s => s.value) === 'squad' && along.length === 8, `the body plays along the curve chosen (squad, of ${along.length})`);
  await page.screenshot({ path: join(args.out, 'curves_1280x720.png') });
  // The C² spline's end conditions: the samples with given end velocities are orient
  // interpolate's with --start-velocity/--end-velocity.
  {
    const ends = ['0.5,-1,2', '0,0,1'];
    await page.$eval('#spline-start', (i, v) => { i.value = v; i.dispatchEvent(new Event('change')); }, ends[0]);
    await page.$eval('#spline-end', (i, v) => { i.value = v; i.dispatchEvent(new Event('change')); }, ends[1]);
    const file = join(args.out, 'keys_spline.txt');
    const expected = execFileSync(args.orient, ['interpolate', '--method', 'spline', '--keys', file, '--from', 'wxyz', '--samples', '50',
      '--start-velocity', ends[0], '--end-velocity', ends[1]], { encoding: 'utf8' });
    const shown = await page.$eval('pre[data-method="spline"]', p => p.textContent);
    const a = shown.trim().split(/\s+/).map(Number), b = expected.trim().split(/\s+/).map(Number);
    let worst = a.length === b.length ? 0 : Infinity;
    if (a.length === b.length) a.forEach((v, k) => { worst = Math.max(worst, Math.abs(v - b[k]) / Math.max(1, Math.abs(b[k]))); });
    const first = b.slice(5, 8), last = b.slice(-6, -3);
    check(worst <= 1e-12, `spline with end velocities ${ends.join(' / ')}: the samples agree with orient interpolate's (${worst.toExponential(2)})`);
    check(Math.hypot(first[0] - 0.5, first[1] + 1, first[2] - 2) < 1e-9 && Math.hypot(last[0], last[1], last[2] - 1) < 1e-9,
      `the spline starts and ends with the given angular velocities (${first.join(' ')} / ${last.join(' ')})`);
    for (const id of ['spline-start', 'spline-end']) await page.$eval(`#${id}`, i => { i.value = 'natural'; i.dispatchEvent(new Event('change')); });
  }

  // De Casteljau's construction at a chosen t: the text is orient interpolate
  // --show-construction's (for the spline's segment and for the curve of all five keys), and
  // the construction is drawn on the sphere.
  for (const [of, head, count] of [['bezier', '# de Casteljau at t = 2.3: segment 2, u = ', 4 * 10], ['bezier-curve', '# de Casteljau at t = 2.3: segment 0, u = 0.575', 4 * 15]]) {
    await page.$eval('#construction-of', (s, v) => { s.value = v; s.dispatchEvent(new Event('change')); }, of);
    await page.$eval('#construction-t', s => { s.value = '2.3'; s.dispatchEvent(new Event('input')); });
    const shown = await page.$eval('#construction-text', p => p.textContent);
    const file = join(args.out, `keys_${of}.txt`);
    const expected = execFileSync(args.orient, ['interpolate', '--method', of, '--keys', file, '--from', 'wxyz', '--samples', '1',
      '--show-construction', '2.3'], { encoding: 'utf8' }).split('\n').filter(l => l.startsWith('#'));
    const nums = t => t.split(/[\s|:,;=]+/).filter(x => x !== '' && !Number.isNaN(Number(x))).map(Number);
    const a = nums(shown), b = nums(expected.join('\n'));
    let worst = a.length === b.length && a.length > count ? 0 : Infinity;
    if (worst === 0) a.forEach((v, k) => { worst = Math.max(worst, Math.abs(v - b[k])); });
    check(shown.startsWith(head) && worst <= 1e-12,
      `${of}: the construction at t = 2.3 is orient interpolate --show-construction's (${a.length} numbers, largest difference ${worst.toExponential(2)})`);
  }
  {
    // Drawn: the sphere's pixels change when the construction is switched off and on.
    const pixels = () => page.evaluate(() => {
      const c = document.createElement('canvas');
      c.width = 200, c.height = 125;
      const g = c.getContext('2d');
      g.drawImage(document.getElementById('sphere'), 0, 0, 200, 125);
      return [...g.getImageData(0, 0, 200, 125).data];
    });
    const toggle = on => page.$eval('#construction-on', (b, on) => { b.checked = on; b.dispatchEvent(new Event('change')); }, on);
    const withIt = await pixels();
    await toggle(false);
    const without = await pixels();
    await toggle(true);
    let changed = 0;
    for (let i = 0; i < withIt.length; i += 4) if (Math.abs(withIt[i] - without[i]) + Math.abs(withIt[i + 1] - without[i + 1]) + Math.abs(withIt[i + 2] - without[i + 2]) > 60) ++changed;
    check(changed >= 30, `the construction is drawn on the sphere (${changed} pixels change with it)`);
  }

  // Dragging key 2's dot turns key 2 by the shortest arc from its x axis to the pointer: the
  // new key (checked here with plain quaternion arithmetic) is the old one turned about an
  // axis perpendicular to the old x axis, onto the new x axis; the other keys are untouched.
  {
    const before = keyLines(await page.$eval('#keys', t => t.value));
    const updated = Number(await page.$eval('#curves-view', v => v.dataset.updated));
    await page.$eval('#sphere', c => c.scrollIntoView({ block: 'center' }));
    // From the dot a sixth of the way towards the canvas's centre.
    const [x0, y0, dx, dy] = await page.$eval('#sphere', c => {
      const r = c.getBoundingClientRect(), [x, y] = JSON.parse(c.dataset.keys)[2];
      return [r.left + x, r.top + y, (r.width / 2 - x) / 6, (r.height / 2 - y) / 6];
    });
    await page.mouse.move(x0, y0);
    await page.mouse.down();
    for (let k = 1; k <= 6; ++k) { await page.mouse.move(x0 + dx * k / 6, y0 + dy * k / 6); await page.waitForTimeout(40); }
    await page.mouse.up();
    await page.waitForTimeout(100);
    const after = keyLines(await page.$eval('#keys', t => t.value));
    const q = l => l.split(/\s+/).slice(1).map(Number);  // w x y z
    const mul = (a, b) => [a[0] * b[0] - a[1] * b[1] - a[2] * b[2] - a[3] * b[3], a[0] * b[1] + a[1] * b[0] + a[2] * b[3] - a[3] * b[2],
      a[0] * b[2] - a[1] * b[3] + a[2] * b[0] + a[3] * b[1], a[0] * b[3] + a[1] * b[2] - a[2] * b[1] + a[3] * b[0]];
    const unit = v => { const n = Math.hypot(...v); return v.map(x => x / n); };
    const xAxis = ([w, x, y, z]) => [1 - 2 * (y * y + z * z), 2 * (x * y + w * z), 2 * (x * z - w * y)];
    const [o, n] = [unit(q(before[2])), unit(q(after[2]))];
    const r = mul(n, [o[0], -o[1], -o[2], -o[3]]);  // new · old⁻¹
    const axis = unit(r.slice(1)), a0 = xAxis(o), a1 = xAxis(n);
    const rotated = xAxis(mul(r, o));
    const perpendicular = Math.abs(axis[0] * a0[0] + axis[1] * a0[1] + axis[2] * a0[2]);
    check(after.length === before.length && after.every((l, i) => i === 2 || l === before[i]) && after[2] !== before[2]
      && after[2].split(/\s+/)[0] === before[2].split(/\s+/)[0], `dragging key 2 rewrites its line only, keeping its time (${after[2]})`);
    check(perpendicular < 1e-9 && Math.hypot(rotated[0] - a1[0], rotated[1] - a1[1], rotated[2] - a1[2]) < 1e-12 && Math.hypot(a1[0] - a0[0], a1[1] - a0[1], a1[2] - a0[2]) > 0.05,
      `the dragged key is turned by the shortest arc from its old x axis to its new one (axis·x₀ = ${perpendicular.toExponential(1)})`);
    check(Number(await page.$eval('#curves-view', v => v.dataset.updated)) > updated, 'the curves are redrawn through the dragged key');
    check(/^Key 2 \(t = 2\) turned/.test(await page.$eval('#drag-status', e => e.textContent)), 'the drag is reported');
    await page.$eval('#keys', (t, k) => { t.value = k; }, keys);
    await page.click('#curves-update');
  }

  await page.$eval('#keys', t => { t.value = '0 1 0 0 0\n1 x 0 0 0\n2 0 0 0 1'; });
  await page.click('#curves-update');
  const error = await page.$eval('#curves-error', e => e.textContent);
  check(/<stdin>:2:3/.test(error), `bad keys show the reader's error with line and column: ${error.split('\n')[0]}`);
  await page.$eval('#keys', (t, k) => { t.value = k; }, keys);
  await page.click('#curves-update');
  await page.click('#tab-euler');
}

// Motion capture: the walk's joint positions are `orient bvh positions`'s, a joint's channels
// what `orient bvh convert` writes with its marks from `orient bvh info`, the .glb passes the
// glTF-Validator, and a malformed file dropped in shows the reader's line:column error.
{
  const walk = join(args.site, 'data', 'cmu_walk.bvh');
  await page.click('#tab-mocap');
  check(await page.$eval('#mocap-view', v => v.dataset.clip) === 'cmu_walk.bvh', 'the bundled CMU walk is loaded');
  const frames = Number(await page.$eval('#mocap-frame', s => s.max)) + 1;
  check(frames === 344, `the walk has 344 frames (${frames})`);
  const setFrame = f => page.$eval('#mocap-frame', (s, f) => { s.value = f; s.dispatchEvent(new Event('input')); }, f);
  // Numbers equal to 1e-12 (relative to max(1, |value|)): musl's and glibc's sine and cosine
  // may differ in the last bit (docs/web.md). Exact text is counted too.
  const close = (a, b) => Math.abs(Number(a) - Number(b)) <= 1e-12 * Math.max(1, Math.abs(Number(b)));
  let same = 0, all = 0;
  for (const f of [0, 171, 343]) {
    await setFrame(f);
    const shown = await page.$$eval('#mocap-positions tbody tr', rows => rows.map(r => [...r.cells].map(c => c.textContent)));
    const native = execFileSync(args.orient, ['bvh', 'positions', walk, '--frame', String(f)], { encoding: 'utf8' })
      .trim().split('\n').filter(l => !l.startsWith('#')).map(l => l.split(/\s+/).slice(1));
    const ok = shown.length === native.length && shown.every((r, j) => r[0] === native[j][0] && r.slice(1).every((v, k) => close(v, native[j][k + 1])));
    shown.forEach((r, j) => r.slice(1).forEach((v, k) => { ++all; same += native[j] && v === native[j][k + 1] ? 1 : 0; }));
    check(ok, `frame ${f}: the ${shown.length} joint positions shown are orient bvh positions's`);
  }
  console.log(`mocap: ${same} of ${all} position values identical as text, the rest within 1e-12`);

  // The joint's channels: in the file's order and in YZX, without and with the Euler filter,
  // against the files `orient bvh convert` writes (and the file itself), at three frames.
  const joint = await page.$eval('#mocap-joint', s => s.value);
  check(joint === 'RightArm', `the arm is the default joint (${joint})`);
  const bvhChannels = (file, name) => {
    const info = JSON.parse(execFileSync(args.orient, ['bvh', 'info', '--json', '--lock-degrees', '10', file], { encoding: 'utf8' }));
    let first = 0;
    for (const j of info.hierarchy) { if (j.name === name) break; first += j.channels.length; }
    const me = info.hierarchy.find(j => j.name === name);
    const cols = me.channels.map((c, i) => [c, first + i]).filter(([c]) => c.endsWith('rotation')).map(([, i]) => i);
    const text = readFileSync(file, 'utf8');
    const motion = text.slice(text.indexOf('Frame Time:')).split('\n').slice(1).filter(l => l.trim());
    return { info: me, rows: motion.map(l => { const v = l.trim().split(/\s+/); return cols.map(i => v[i]); }) };
  };
  for (const filter of [false, true]) {
    await page.$eval('#mocap-filter', (b, on) => { b.checked = on; b.dispatchEvent(new Event('change')); }, filter);
    const expected = {};
    for (const order of ['', 'YZX']) {
      let file = walk;
      if (order || filter) {
        file = join(args.out, `walk_${order || 'file'}_${filter ? 'filtered' : 'raw'}.bvh`);
        execFileSync(args.orient, ['bvh', 'convert', '--force', walk, file, ...(order ? ['--order', `${joint}=${order}`] : []), ...(filter ? ['--filter-euler'] : [])]);
      }
      expected[order] = bvhChannels(file, joint);
    }
    const marks = await page.evaluate(() => ['channels-file', 'channels-other'].map(id => ({
      order: document.getElementById(id).dataset.order,
      near: [...document.querySelectorAll(`#${id} .near-lock`)].map(r => Number(r.dataset.frame)),
      jumps: [...document.querySelectorAll(`#${id} .jump`)].map(r => Number(r.dataset.frame)),
    })));
    const what = filter ? 'with the filter' : 'without the filter';
    check(marks[0].order === 'ZYX' && marks[1].order === 'YZX', `${what}: plotted in ZYX (the file's) and YZX (${marks.map(m => m.order)})`);
    [expected[''], expected.YZX].forEach((e, k) => {
      check(JSON.stringify(marks[k].near) === JSON.stringify(e.info.near_gimbal_lock_at),
        `${what}, ${marks[k].order}: the ${marks[k].near.length} near-lock frames marked are orient bvh info's (${e.info.near_gimbal_lock_frames})`);
      check(JSON.stringify(marks[k].jumps) === JSON.stringify(e.info.euler_discontinuities_at),
        `${what}, ${marks[k].order}: the ${marks[k].jumps.length} jumps marked are orient bvh info's (${e.info.euler_discontinuities})`);
    });
    if (!filter) check(marks[1].near.length > 0 && marks[1].jumps.length > 0, `the arm in YZX comes near the lock and jumps (${marks[1].near.length}, ${marks[1].jumps.length})`);
    else check(marks[1].jumps.length === 0, `the filter removes the jumps in YZX (${marks[1].jumps.length} left)`);
    const faint = await page.evaluate(() => ['channels-file', 'channels-other'].map(id => document.querySelectorAll(`#${id} path[data-unfiltered]`).length));
    check(faint.every(n => n === (filter ? 3 : 0)), `${what}: the unfiltered channels are drawn faint beneath ${filter ? 'both plots' : 'neither'} (${faint})`);
    for (const f of [0, 100, 343]) {
      await setFrame(f);
      const rows = await page.$$eval('#mocap-angles tbody tr', rs => rs.map(r => [...r.querySelectorAll('td.num')].map(td => td.textContent.split(' ')[1])));
      const ok = rows.length === 2 && [expected[''], expected.YZX].every((e, k) => rows[k].length === 3 && rows[k].every((v, c) => close(v, e.rows[f][c])));
      check(ok, `${what}, frame ${f}: the channels shown (${rows.map(r => r.join(' ')).join(' | ')}) are orient bvh convert's (${expected[''].rows[f].join(' ')} | ${expected.YZX.rows[f].join(' ')})`);
    }
  }
  await page.$eval('#mocap-filter', b => { b.checked = false; b.dispatchEvent(new Event('change')); });

  // Playback, the drawn skeleton, the screenshot.
  await setFrame(0);
  await page.focus('#mocap-play');
  await page.keyboard.press('Enter');
  await page.waitForTimeout(400);
  await page.keyboard.press('Enter');
  const played = Number(await page.$eval('#mocap-frame', s => s.value));
  check(played > 0, `Play moves the clip on (frame ${played} after 0.4 s)`);
  await page.$eval('#mocap-speed', s => { s.value = '2'; });
  const colours = await canvasColours('skeleton');
  check(colours >= 8, `the skeleton is drawn (${colours} colours)`);
  await page.screenshot({ path: join(args.out, 'mocap_1280x720.png') });

  // Export: the download is a .glb the Khronos validator accepts.
  const [download] = await Promise.all([page.waitForEvent('download', { timeout: 20000 }), page.click('#mocap-export')]);
  const glb = join(args.out, 'cmu_walk.glb');
  await download.saveAs(glb);
  check(download.suggestedFilename() === 'cmu_walk.glb', `the download is cmu_walk.glb (${download.suggestedFilename()})`);
  let report = '';
  let valid = false;
  try {
    report = execFileSync('node', [args.validator, args['validator-modules'], glb], { encoding: 'utf8' });
    valid = / 0 errors/.test(report);
  } catch (e) {
    report = String(e.stdout || e.message);
  }
  check(valid && statSync(glb).size > 10000, `the exported .glb passes the glTF-Validator: ${report.trim().split('\n')[0]}`);
  console.log(`mocap: exported ${statSync(glb).size} bytes; ${report.trim().split('\n')[0]}`);
  const status = await page.$eval('#mocap-status', e => e.textContent);
  check(/^wrote cmu_walk\.glb: 31 joints/.test(status), `the export says what it wrote: ${status}`);

  // A malformed file dropped on the view: the reader's error, file:line:column, as the command
  // line prints it for a file of that name; the walk stays on screen.
  const drop = async (name, text) => page.evaluate(([name, text]) => {
    const dt = new DataTransfer();
    dt.items.add(new File([text], name));
    const view = document.getElementById('mocap-view');
    view.dispatchEvent(new DragEvent('dragover', { dataTransfer: dt, bubbles: true, cancelable: true }));
    view.dispatchEvent(new DragEvent('drop', { dataTransfer: dt, bubbles: true, cancelable: true }));
  }, [name, text]);
  const bad = join(args.data, 'bad_number.bvh');
  const failedBefore = Number(await page.$eval('#mocap-view', v => v.dataset.failed || 0));
  await drop('bad_number.bvh', readFileSync(bad, 'utf8'));
  await page.waitForFunction(n => Number(document.getElementById('mocap-view').dataset.failed || 0) > n, failedBefore, { timeout: 10000 });
  const error = await page.$eval('#mocap-error', e => e.textContent);
  let nativeError = '';
  try { execFileSync(args.orient, ['bvh', 'info', 'bad_number.bvh'], { cwd: dirname(bad), encoding: 'utf8', stdio: 'pipe' }); } catch (e) { nativeError = String(e.stderr).trim(); }
  check(/^bad_number\.bvh:\d+:\d+: error: /.test(error) && error === nativeError, `a malformed file shows the reader's error: ${error} (native: ${nativeError})`);
  check(await page.$eval('#mocap-view', v => v.dataset.clip) === 'cmu_walk.bvh', 'the walk stays loaded after a bad file');
  await page.screenshot({ path: join(args.out, 'mocap_error_1280x720.png') });
  // An FBX or Collada file: the page says why it cannot read one and how to convert it, and
  // keeps the walk.
  for (const name of ['walk01.fbx', 'walk01.dae']) {
    const refused = Number(await page.$eval('#mocap-view', v => v.dataset.refused || 0));
    await drop(name, readFileSync(join(args.data, '..', 'fbx', name), 'latin1'));
    await page.waitForFunction(n => Number(document.getElementById('mocap-view').dataset.refused || 0) > n, refused, { timeout: 10000 });
    const why = await page.$eval('#mocap-error', e => e.textContent);
    check(why.startsWith(`${name}: FBX and Collada files are read through assimp`) && why.includes(`orient fbx to-bvh ${name} walk01.bvh`),
          `a dropped ${name} says why the page cannot read it and how to convert it: ${why}`);
    check(await page.$eval('#mocap-view', v => v.dataset.clip) === 'cmu_walk.bvh', `the walk stays loaded after ${name}`);
  }
  // Another file dropped in replaces the clip.
  await drop('walk01.bvh', readFileSync(join(dirname(bad), 'walk01.bvh'), 'utf8'));
  await page.waitForFunction(() => document.getElementById('mocap-view').dataset.clip === 'walk01.bvh', null, { timeout: 10000 });
  check(await page.$eval('#mocap-error', e => e.textContent) === '', 'a good file clears the error');
  check(await page.$eval('#mocap-file', e => e.textContent.startsWith('walk01.bvh: 19 joints, 101 frames')), 'the dropped walk01.bvh is described');

  // Keyboard: Tab reaches every control of the view.
  await page.focus('#tab-mocap');
  const seen = new Set();
  for (let i = 0; i < 16; ++i) {
    await page.keyboard.press('Tab');
    seen.add(await page.evaluate(() => document.activeElement && document.activeElement.id));
  }
  for (const id of ['bvh-file', 'mocap-play', 'mocap-speed', 'mocap-frame', 'mocap-joint', 'mocap-order', 'mocap-filter', 'mocap-lock', 'mocap-export', 'skeleton'])
    check(seen.has(id), `Tab reaches #${id}`);
  await page.click('#tab-euler');
}

// The IK and retargeting view: the arm's and the leg's solves are `orient ik`'s, number for
// number, as the targets are typed or dragged; the preview's skeletons and contacts are `orient bvh
// retarget --json`'s and `orient bvh positions`'.
{
  await page.click('#tab-edit');
  await page.waitForFunction(() => document.getElementById('edit-view').dataset.retargeted === 'walk01.bvh,mixamo_tpose.bvh', null, { timeout: 30000 });
  const ARM = ['--root', '0.2,1.45,0', '--mid', '0.22,1.17,-0.05', '--end', '0.2,0.9,0'];
  const LEG = ['--offsets', '-0.1,0.95,0;0,-0.45,0;0,-0.42,0;0,-0.04,0.15', '--limit', '0:70,45,-20,20', '--limit', '1:80,10,-5,5', '--degrees', '--cones', '24', '--json', '--solver', 'fabrik'];
  const nativeArm = (target, pole, soften) => JSON.parse(execFileSync(args.orient, ['ik', 'two-bone', ...ARM, '--target', target,
    ...(pole ? ['--pole', pole] : []), '--soften', String(soften), '--json'], { encoding: 'utf8' }));
  const shown = async () => [JSON.parse(await page.$eval('#edit-view', v => v.dataset.arm)), JSON.parse(await page.$eval('#edit-view', v => v.dataset.leg))];
  const setInput = (id, value) => page.$eval(`#${id}`, (e, v) => { e.value = v; e.dispatchEvent(new Event('change')); }, value);
  const same = (a, b) => JSON.stringify(a) === JSON.stringify(b);
  // The same structure, the numbers equal to 1e-12 (WebAssembly's libm may round the last digit
  // of an atan2 or a square root differently, as in the motion-capture view's positions).
  const near = (a, b) => typeof a === 'number' ? Math.abs(a - b) <= 1e-12 * Math.max(1, Math.abs(a), Math.abs(b))
    : (Array.isArray(a) ? Array.isArray(b) && a.length === b.length && a.every((x, i) => near(x, b[i]))
      : (a && typeof a === 'object' ? Object.keys(a).length === Object.keys(b).length && Object.keys(a).every(k => near(a[k], b[k])) : a === b));
  let [arm, leg] = await shown();
  check(near(arm, nativeArm('0.45,1.15,0.3', '0.3,1.1,-0.6', 0.9)), 'the arm is orient ik two-bone\'s answer');
  check(near(leg, JSON.parse(execFileSync(args.orient, ['ik', 'chain', ...LEG, '--target', '-0.1,0.15,0.35'], { encoding: 'utf8' }))), 'the leg is orient ik chain\'s answer');
  check(leg.cones.length === 2 && leg.cones.every(c => c.violation === 0 && c.rays.length === 24), 'two limit cones, both held');
  for (const [target, pole, soften, status] of [['2,1.45,0', '0.3,1.1,-0.6', 0.9, 'out of reach'], ['0.2,1.45,0.5', '0.2,1.45,-0.6', 1, 'ill-conditioned'],
                                                  ['0.2,0.95,0.2', '0.3,1.1,-0.6', 1, 'reached']]) {
    await page.$eval('#ik-soften', (e, v) => { e.value = v; e.dispatchEvent(new Event('input')); }, String(soften));
    await setInput('ik-pole', pole);
    await setInput('ik-arm-target', target);
    [arm] = await shown();
    check(near(arm, nativeArm(target, pole, soften)), `arm target ${target}: orient ik two-bone's answer`);
    check((await page.$eval('#ik-arm-status', e => e.textContent)).includes(status), `arm target ${target}: the status says ${status}`);
  }
  // Dragging the leg's target moves it, and the solve follows.
  const before = await page.$eval('#ik-leg-target', e => e.value);
  const [gx, gy] = (await page.$eval('#ik-scene', c => c.dataset.legTarget)).split(',').map(Number);
  await page.mouse.move(gx, gy);
  await page.mouse.down();
  await page.mouse.move(gx + 40, gy - 30, { steps: 5 });
  await page.mouse.up();
  const after = await page.$eval('#ik-leg-target', e => e.value);
  check(after !== before, `dragging the leg's target moves it (${before} → ${after})`);
  [, leg] = await shown();
  check(near(leg, JSON.parse(execFileSync(args.orient, ['ik', 'chain', ...LEG, '--target', after], { encoding: 'utf8' }))), 'after the drag the leg is still orient ik chain\'s answer');
  check((await canvasColours('ik-scene')) >= 8, 'the IK view is drawn');
  // The preview: both retargetings as the native tool reports them; contacts marked per frame.
  const reports = ['walk01.bvh', 'mixamo_tpose.bvh'].map(onto => JSON.parse(execFileSync(args.orient, ['bvh', 'retarget', join(args.data, 'cmu_walk.bvh'),
    '--onto', join(args.data, onto), join(args.out, `retargeted_${onto}`), '--json', '--force'], { encoding: 'utf8' })));
  const rows = await page.$$eval('#retarget-report tbody tr', rs => rs.map(r => [...r.cells].map(c => c.textContent)));
  check(rows.length === 2 && rows.every((r, i) => Number(r[1]) === reports[i].map.length && r[3] === reports[i].scale.toPrecision(6)),
    `the report table is orient bvh retarget's (${rows.map(r => r.slice(0, 4).join(' ')).join('; ')})`);
  for (const f of [20, 100, 170]) {
    await page.$eval('#retarget-frame', (s, v) => { s.value = v; s.dispatchEvent(new Event('input')); }, f);
    const planted = (await page.$eval('#retarget-scene', c => c.dataset.planted)).split(',').map(Number);
    const expect = reports.map(r => r.feet.filter(foot => foot.contacts.some(([a, b]) => f >= a && f <= b)).length);
    check(same(planted, expect), `frame ${f}: the feet marked in contact are the report's (${planted} against ${expect})`);
  }
  check((await canvasColours('retarget-scene')) >= 8, 'the retargeting preview is drawn');
  await page.screenshot({ path: join(args.out, 'edit_1280x720.png') });
  await page.focus('#tab-edit');
  const seen = new Set();
  for (let i = 0; i < 14; ++i) {
    await page.keyboard.press('Tab');
    seen.add(await page.evaluate(() => document.activeElement && document.activeElement.id));
  }
  for (const id of ['ik-arm-target', 'ik-pole-on', 'ik-pole', 'ik-soften', 'ik-leg-target', 'ik-scene', 'retarget-play', 'retarget-frame', 'retarget-scene'])
    check(seen.has(id), `Tab reaches #${id}`);
  await page.click('#tab-euler');
}

// A phone-sized viewport: in every view nothing is wider than the screen, and its 3D view is
// still drawn.
{
  await page.setViewportSize({ width: 390, height: 844 });
  for (const [tab, canvas, shot] of [['tab-curves', 'sphere', 'curves'], ['tab-mocap', 'skeleton', 'mocap'], ['tab-edit', 'ik-scene', 'edit'], ['tab-euler', 'rig', 'euler']]) {
    await page.click(`#${tab}`);
    await page.waitForTimeout(200);
    const [overflow, wide] = await page.evaluate(() => [document.documentElement.scrollWidth - window.innerWidth,
      [...document.querySelectorAll('main:not([hidden]) *')].filter(e => e.getBoundingClientRect().right > window.innerWidth + 1)
        .map(e => `${e.tagName.toLowerCase()}${e.id ? '#' + e.id : ''}`).slice(0, 6).join(' ')]);
    check(overflow <= 1, `${shot}: no horizontal scrolling at 390 px (overflow ${overflow} px${overflow > 1 ? ': ' + wide : ''})`);
    check((await canvasColours(canvas)) >= 8, `${shot}: the 3D view is drawn at 390 px`);
    await page.screenshot({ path: join(args.out, `${shot}_390x844.png`), fullPage: true });
  }
}

check(problems.length === 0, `no console error, page error or failed request${problems.length ? ':\n  ' + problems.join('\n  ') : ''}`);
if (warnings.length) console.log(`console warnings (not errors): ${[...new Set(warnings)].join(' | ')}`);
const wasm = statSync(join(args.site, 'orient.wasm')).size, js = statSync(join(args.site, 'orient.mjs')).size;
console.log(`orient.wasm ${(wasm / 1024).toFixed(0)} KiB, orient.mjs ${(js / 1024).toFixed(0)} KiB, page ready in ${loadMs} ms`);
await browser.close();
server.close();
console.log(`${checks - failures.length}/${checks} browser checks passed`);
process.exit(failures.length ? 1 : 0);
