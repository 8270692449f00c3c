// The page in a real browser: Debian's chromium, headless, driven by playwright-core (npm, no
// browser download). Run by `bash scripts/web.sh --test` (and so by the README's test command):
//
//     node web/tests/browser.test.mjs --site build/web/site --orient build/release/bin/orient --out build/web/artefacts
//
// Every value the page shows is compared with what the native `orient convert` prints for the
// same input, as text. Screenshots go to --out. Exits 1 if any check fails.
import { execFileSync } from 'node:child_process';
import { createServer } from 'node:http';
import { mkdirSync, readFileSync, statSync, writeFileSync } from 'node:fs';
import { extname, join, normalize } from 'node:path';
import { chromium } from 'playwright-core';

const args = Object.fromEntries(process.argv.slice(2).reduce((a, v, i, all) => (v.startsWith('--') ? [...a, [v.slice(2), all[i + 1]]] : a), []));
for (const k of ['site', 'orient', 'out']) if (!args[k]) { console.error(`browser.test: --${k} is required`); process.exit(2); }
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
function native(conv, angles, conventions) {
  const to = [...REPS, ...conventions.map(c => `euler:${c}`)].join(',');
  const out = execFileSync(args.orient, ['convert', '--from', `euler:${conv}`, '--to', to, '--degrees', '--quiet-lock', '--', ...angles], { encoding: 'utf8' });
  return out.trim().split(/\s+/);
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
    const lock = document.getElementById('lock');
    return { tokens: [...rows.flat(), ...all.flatMap(r => r.values)], all, lock: lock.dataset.state, lockText: lock.textContent, error: document.getElementById('error').textContent };
  }, [conv, angles]);
}

// 200 random rotations, each in a random convention: the page's text equals orient convert's.
let seed = 20261217;
const random = () => ((seed = (seed * 1103515245 + 12345) % 2147483648) / 2147483648);
const angle = (lo, hi) => (lo + (hi - lo) * random()).toFixed(Math.floor(random() * 7));
let compared = 0;
for (let i = 0; i < 200; ++i) {
  const conv = conventions[Math.floor(random() * 24)];
  const proper = conv[0].toLowerCase() === conv[2].toLowerCase();
  const angles = [angle(-180, 180), proper ? angle(0, 180) : angle(-90, 90), angle(-180, 180)];
  const shown = await setAndRead(conv, angles);
  const expected = native(conv, angles, conventions);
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
  check(near.lock === 'near', `ZYX at 86° is near the lock (state ${near.lock})`);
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

// The 3D view is drawn: the canvas holds many colours, not a blank or uniform image.
async function canvasColours() {
  return page.evaluate(() => {
    const src = document.getElementById('rig');
    const c = document.createElement('canvas');
    c.width = 64, c.height = 48;
    const g = c.getContext('2d');
    g.drawImage(src, 0, 0, 64, 48);
    const d = g.getImageData(0, 0, 64, 48).data;
    const colours = new Set();
    for (let i = 0; i < d.length; i += 4) colours.add(`${d[i] >> 3},${d[i + 1] >> 3},${d[i + 2] >> 3}`);
    return colours.size;
  });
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
  check(methods.length === 7, `7 methods offered (${methods.join(', ')})`);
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
  check(paths.length === 7 && paths.every(n => n > 1000), `the speed plot has a curve per method (${paths.length})`);
  check(await page.$$eval('#speed-plot .key-time', ls => ls.length) === 5, 'the key times are marked on the speed plot');
  check(await page.$eval('#curves-error', e => e.textContent) === '', 'no error for the default keys');
  const colours = await page.evaluate(() => {
    const c = document.createElement('canvas');
    c.width = 64, c.height = 40;
    const g = c.getContext('2d');
    g.drawImage(document.getElementById('sphere'), 0, 0, 64, 40);
    const d = g.getImageData(0, 0, 64, 40).data, set = new Set();
    for (let i = 0; i < d.length; i += 4) set.add(`${d[i] >> 3},${d[i + 1] >> 3},${d[i + 2] >> 3}`);
    return set.size;
  });
  check(colours >= 20, `the sphere is drawn (${colours} colours)`);
  await page.click('#play');
  await page.waitForTimeout(300);
  await page.click('#play');
  check(Number(await page.$eval('#scrub', s => s.value)) > 0, 'Play moves the body along the curve');
  await page.screenshot({ path: join(args.out, 'curves_1280x720.png') });
  await page.$eval('#keys', t => { t.value = '0 1 0 0 0\n1 x 0 0 0\n2 0 0 0 1'; });
  await page.click('#curves-update');
  const error = await page.$eval('#curves-error', e => e.textContent);
  check(/<stdin>:2:3/.test(error), `bad keys show the reader's error with line and column: ${error.split('\n')[0]}`);
  await page.$eval('#keys', (t, k) => { t.value = k; }, keys);
  await page.click('#curves-update');
  await page.click('#tab-euler');
}

// A phone-sized viewport: nothing wider than the screen, the view still drawn.
{
  await page.setViewportSize({ width: 390, height: 844 });
  await page.waitForTimeout(200);
  const overflow = await page.evaluate(() => document.documentElement.scrollWidth - window.innerWidth);
  check(overflow <= 1, `no horizontal scrolling at 390 px (overflow ${overflow} px)`);
  check((await canvasColours()) >= 20, 'the 3D view is drawn at 390 px');
  await page.screenshot({ path: join(args.out, 'euler_390x844.png'), fullPage: true });
}

check(problems.length === 0, `no console error, page error or failed request${problems.length ? ':\n  ' + problems.join('\n  ') : ''}`);
if (warnings.length) console.log(`console warnings (not errors): ${[...new Set(warnings)].join(' | ')}`);
const wasm = statSync(join(args.site, 'orient.wasm')).size, js = statSync(join(args.site, 'orient.mjs')).size;
console.log(`orient.wasm ${(wasm / 1024).toFixed(0)} KiB, orient.mjs ${(js / 1024).toFixed(0)} KiB, page ready in ${loadMs} ms`);
await browser.close();
server.close();
console.log(`${checks - failures.length}/${checks} browser checks passed`);
process.exit(failures.length ? 1 : 0);
