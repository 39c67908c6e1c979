// The viewer in a real headless Chromium, against a running `raymap serve` (started by the
// Rust test cli/tests/viewer.rs, which passes RAYMAP_URL, RAYMAP_MAP and RAYMAP_BIN).
// Every count the page shows is compared with `raymap select --count`.

import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { execFileSync } from 'node:child_process';
import { mkdtempSync, rmSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { chromium } from 'playwright-core';
import { decodePng } from './png.mjs';

const URL_ = process.env.RAYMAP_URL;
const MAP = process.env.RAYMAP_MAP;
const BIN = process.env.RAYMAP_BIN;
const CHROMIUM = process.env.CHROMIUM || '/usr/bin/chromium';
if (!URL_ || !MAP || !BIN) throw new Error('run through `cargo test` (cli/tests/viewer.rs): RAYMAP_URL, RAYMAP_MAP and RAYMAP_BIN are unset');
const TOKEN = new URL(URL_).searchParams.get('token');
const ORIGIN = new URL(URL_).origin;

const cliCount = (c) => Number(execFileSync(BIN, ['select', MAP, c, '--count'], { encoding: 'utf8' }).trim());
function cliColumn(c) {
  try {
    execFileSync(BIN, ['select', MAP, c], { encoding: 'utf8', stdio: 'pipe' });
  } catch (e) {
    const m = /column (\d+)/.exec(String(e.stderr));
    if (m) return Number(m[1]);
    throw new Error(`no column in: ${e.stderr}`);
  }
  throw new Error(`\`${c}\` was accepted`);
}

let browser, page, profile;
before(async () => {
  profile = mkdtempSync(join(tmpdir(), 'raymap-chromium-'));
  browser = await chromium.launch({
    executablePath: CHROMIUM,
    headless: true,
    args: ['--no-sandbox', '--disable-gpu', '--no-first-run', '--disable-background-networking',
      '--disable-component-update', '--disable-sync', '--enable-unsafe-swiftshader', `--user-data-dir=${profile}`]
      .filter((a) => !a.startsWith('--user-data-dir')),
    timeout: 60_000,
  });
  // The page's CSP forbids eval, which Playwright's waitForFunction uses: bypassed for the
  // test's own scripts only.
  const context = await browser.newContext({ viewport: { width: 1280, height: 800 }, bypassCSP: true });
  page = await context.newPage();
  page.setDefaultTimeout(60_000);
  const errors = [];
  page.on('pageerror', (e) => errors.push(String(e)));
  page.on('console', (m) => { if (m.type() === 'error') errors.push(m.text()); });
  page.errors = errors;
});
after(async () => {
  await browser?.close();
  if (profile) rmSync(profile, { recursive: true, force: true });
});

async function open(hash = '') {
  // Through a blank page: a change of hash alone would not load the page again.
  await page.goto('about:blank');
  await page.goto(`${URL_}${hash}`);
  await page.waitForFunction(() => document.body.dataset.ready === 'true' && document.body.dataset.rays === 'done' && document.body.dataset.count === 'done');
}

async function shownCount() {
  await page.waitForFunction(() => document.body.dataset.count === 'done' || document.body.dataset.count === 'error');
  return Number(await page.getAttribute('#count', 'data-rays'));
}

/// A screenshot of the 3D view, exactly the canvas's CSS size (its box may sit at a
/// fractional offset, which an element screenshot would round up).
async function viewPixels() {
  const box = await page.locator('#view canvas').boundingBox();
  const size = await page.evaluate(() => {
    const c = document.querySelector('#view canvas');
    return [c.clientWidth, c.clientHeight];
  });
  const png = await page.screenshot({ clip: { x: box.x, y: box.y, width: size[0], height: size[1] } });
  return decodePng(png);
}

/// The drawn rays' segments in canvas pixels, projected with the page's camera matrices from
/// vertices fetched from the API (not from the page).
async function projectedSegments(criterion, limit) {
  const r = await fetch(`${ORIGIN}/api/trajectories`, {
    method: 'POST', headers: { Authorization: `Bearer ${TOKEN}`, 'Content-Type': 'application/json' },
    body: JSON.stringify({ criterion, limit }),
  });
  assert.equal(r.status, 200);
  const buf = await r.arrayBuffer();
  const dv = new DataView(buf);
  const h = dv.getUint32(4, true);
  const meta = JSON.parse(new TextDecoder().decode(new Uint8Array(buf, 8, h)));
  const arr = Object.fromEntries(meta.arrays.map((a) => [a.name, a]));
  const pos = new Float32Array(buf, 8 + h + arr.positions.offset, arr.positions.length);
  const first = new Uint32Array(buf, 8 + h + arr.first_vertex.offset, arr.first_vertex.length);
  const ids = new BigUint64Array(buf, 8 + h + arr.ray_id.offset, arr.ray_id.length);
  const cam = await page.evaluate(() => {
    const c = window.raymap.camera;
    c.updateMatrixWorld();
    const canvas = document.querySelector('#view canvas');
    return { p: c.projectionMatrix.elements, v: c.matrixWorldInverse.elements, w: canvas.clientWidth, h: canvas.clientHeight };
  });
  const mul = (m, x) => [0, 1, 2, 3].map((r) => m[r] * x[0] + m[4 + r] * x[1] + m[8 + r] * x[2] + m[12 + r] * x[3]);
  const project = (x, y, z) => {
    const c = mul(cam.p, mul(cam.v, [x, y, z, 1]));
    if (c[3] <= 0) return null;
    return [((c[0] / c[3] + 1) / 2) * cam.w, ((1 - c[1] / c[3]) / 2) * cam.h];
  };
  const segs = [];
  for (let i = 0; i < ids.length; i++) {
    for (let v = first[i]; v < first[i + 1] - 1; v++) {
      const a = project(pos[3 * v], pos[3 * v + 1], pos[3 * v + 2]);
      const b = project(pos[3 * v + 3], pos[3 * v + 4], pos[3 * v + 5]);
      if (a && b) segs.push({ a, b, ray: Number(ids[i]) });
    }
  }
  return { segs, w: cam.w, h: cam.h };
}

/// Pixels within `r` of any segment (clipped to the canvas).
function segmentMask(segs, w, h, r) {
  const mask = new Uint8Array(w * h);
  for (const { a, b } of segs) {
    const n = Math.ceil(Math.hypot(b[0] - a[0], b[1] - a[1])) + 1;
    if (n > 20000) continue;
    for (let k = 0; k <= n; k++) {
      const x = a[0] + ((b[0] - a[0]) * k) / n, y = a[1] + ((b[1] - a[1]) * k) / n;
      for (let dy = -r; dy <= r; dy++) for (let dx = -r; dx <= r; dx++) {
        const px = Math.floor(x + dx), py = Math.floor(y + dy);
        if (px >= 0 && py >= 0 && px < w && py < h) mask[py * w + px] = 1;
      }
    }
  }
  return mask;
}

test('the page loads and draws the rays where they project', async () => {
  await open('#limit=300&colour=natural');
  assert.match(await page.textContent('#shown'), /300 of \d+ rays shown/);
  const withRays = await viewPixels();
  await page.evaluate(() => window.raymap.hideRays(true));
  const without = await viewPixels();
  await page.evaluate(() => window.raymap.hideRays(false));
  const { width: w, height: h } = withRays;
  const { segs, w: cw, h: ch } = await projectedSegments('', 300);
  // The canvas may sit at a fractional offset: the screenshot snaps it to whole pixels.
  assert.ok(Math.abs(w - cw) <= 1 && Math.abs(h - ch) <= 1, `screenshot ${w}x${h}, canvas ${cw}x${ch}`);
  let changed = 0, near = 0;
  const mask = segmentMask(segs, w, h, 3);
  for (let i = 0; i < w * h; i++) {
    const d = Math.abs(withRays.rgba[4 * i] - without.rgba[4 * i]) + Math.abs(withRays.rgba[4 * i + 1] - without.rgba[4 * i + 1]) + Math.abs(withRays.rgba[4 * i + 2] - without.rgba[4 * i + 2]);
    if (d > 30) {
      changed++;
      if (mask[i]) near++;
    }
  }
  assert.ok(changed > 2000, `only ${changed} pixels change when the rays are drawn: a blank canvas?`);
  assert.ok(near / changed > 0.97, `${changed - near} of ${changed} ray pixels are away from where the rays project`);
  // And the projected rays are drawn: most segment midpoints inside the view have a changed
  // pixel next to them.
  let inside = 0, hit = 0;
  for (const { a, b } of segs) {
    const x = Math.round((a[0] + b[0]) / 2), y = Math.round((a[1] + b[1]) / 2);
    if (x < 3 || y < 3 || x >= w - 3 || y >= h - 3) continue;
    inside++;
    let found = false;
    for (let dy = -2; dy <= 2 && !found; dy++) for (let dx = -2; dx <= 2 && !found; dx++) {
      const i = (y + dy) * w + x + dx;
      const d = Math.abs(withRays.rgba[4 * i] - without.rgba[4 * i]) + Math.abs(withRays.rgba[4 * i + 1] - without.rgba[4 * i + 1]) + Math.abs(withRays.rgba[4 * i + 2] - without.rgba[4 * i + 2]);
      if (d > 10) found = true;
    }
    if (found) hit++;
  }
  assert.ok(inside > 100, `${inside} segments inside the view`);
  assert.ok(hit / inside > 0.9, `${hit} of ${inside} projected segments are drawn`);
  assert.deepEqual(page.errors, []);
});

test('typing a criterion shows the count raymap select --count gives', async () => {
  await open();
  for (const c of ['refraction(lens1) >= 2 and not tir(lens2)', 'path(emitted, any*, specular(lens*), any*, detected(sensor))']) {
    await page.fill('#criterion', '');
    await page.type('#criterion', c, { delay: 5 });
    assert.equal(await shownCount(), cliCount(c), c);
    assert.equal(await page.textContent('#error'), '');
  }
});

test('a malformed criterion shows the error at its column', async () => {
  await open();
  const bad = 'refraction(lens1) >= 2 and crossed(';
  await page.fill('#criterion', '');
  await page.type('#criterion', bad, { delay: 5 });
  await page.waitForFunction(() => document.body.dataset.count === 'error');
  const column = Number(await page.getAttribute('#error', 'data-column'));
  assert.equal(column, cliColumn(bad));
  const text = await page.textContent('#error');
  assert.ok(text.split('\n')[1].indexOf('^') === column - 1, text);
  assert.equal(await page.getAttribute('#criterion', 'aria-invalid'), 'true');
});

test('dragging a rectangle on the detector selects the rays that reach it', async () => {
  await open('#c=refraction(lens1)%20%3E%3D%202');
  const box = await page.locator('#detector-overlay').boundingBox();
  await page.mouse.move(box.x + box.width * 0.3, box.y + box.height * 0.35);
  await page.mouse.down();
  await page.mouse.move(box.x + box.width * 0.55, box.y + box.height * 0.5, { steps: 5 });
  await page.mouse.move(box.x + box.width * 0.7, box.y + box.height * 0.65, { steps: 5 });
  await page.mouse.up();
  await page.waitForFunction(() => document.getElementById('criterion').value.includes('rect('));
  const c = await page.inputValue('#criterion');
  assert.match(c, /^\(refraction\(lens1\) >= 2\) and detected\(sensor, rect\(0\.3, 0\.35, 0\.7, 0\.65\)\)$/);
  const n = await shownCount();
  assert.equal(n, cliCount(c));
  assert.ok(n > 0, 'the rectangle holds rays');
  assert.ok(decodeURIComponent(await page.evaluate(() => location.hash)).includes('rect(0.3'), 'the criterion is in the URL');
});

test('clicking a ray opens its report with its id', async () => {
  await open('#limit=60&colour=ray');
  const { segs, w, h } = await projectedSegments('', 60);
  // A point on one ray that no other ray passes within 15 pixels of.
  const dist = (p, s) => {
    const [ax, ay] = s.a, [bx, by] = s.b;
    const l2 = (bx - ax) ** 2 + (by - ay) ** 2;
    const t = l2 > 0 ? Math.max(0, Math.min(1, ((p[0] - ax) * (bx - ax) + (p[1] - ay) * (by - ay)) / l2)) : 0;
    return Math.hypot(p[0] - ax - t * (bx - ax), p[1] - ay - t * (by - ay));
  };
  let pick = null;
  for (const s of segs) {
    const p = [(s.a[0] + s.b[0]) / 2, (s.a[1] + s.b[1]) / 2];
    if (p[0] < 20 || p[1] < 20 || p[0] > w - 20 || p[1] > h - 20) continue;
    if (segs.every((o) => o.ray === s.ray || dist(p, o) > 15)) { pick = { p, ray: s.ray }; break; }
  }
  assert.ok(pick, 'some ray stands alone somewhere in the view');
  const box = await page.locator('#view canvas').boundingBox();
  await page.mouse.click(box.x + pick.p[0], box.y + pick.p[1]);
  await page.waitForSelector('#report-head');
  assert.equal(Number(await page.getAttribute('#report-head', 'data-ray')), pick.ray);
  const rows = await page.locator('#report tbody tr').count();
  const report = JSON.parse(execFileSync(BIN, ['report', MAP, String(pick.ray), '--json'], { encoding: 'utf8' }));
  assert.equal(rows, report.vertices.length);
  // The report's vertices are clickable: the view turns to the vertex.
  await page.locator('#report tbody tr').nth(1).click();
  const target = await page.evaluate(() => window.raymap.controls.target.toArray());
  report.vertices[1].position.forEach((x, i) => assert.ok(Math.abs(target[i] - x) < 1e-3));
});

test('clicking a path row selects its rays', async () => {
  await open();
  await page.waitForFunction(() => document.body.dataset.paths === 'done');
  const row = page.locator('#paths tbody tr').nth(1);
  const criterion = await row.getAttribute('data-criterion');
  const rays = Number(await row.getAttribute('data-rays'));
  await row.click();
  await page.waitForFunction((c) => document.getElementById('criterion').value === c, criterion);
  const n = await shownCount();
  assert.equal(n, rays);
  assert.equal(n, cliCount(criterion));
  await page.waitForFunction(() => document.body.dataset.rays === 'done');
  assert.match(await page.textContent('#shown'), new RegExp(`^${Math.min(rays, 2000)} of ${rays} rays shown`));
  // Sortable: by rays, ascending then descending.
  await page.click('#paths th[data-k="rays"]');
  const desc = await page.locator('#paths tbody tr').evaluateAll((t) => t.map((r) => Number(r.dataset.rays)));
  assert.deepEqual(desc, [...desc].sort((a, b) => b - a));
});

test('the state in the URL opens the same view', async () => {
  await open('#c=detected(sensor)&colour=object&limit=123');
  assert.equal(await page.inputValue('#criterion'), 'detected(sensor)');
  assert.equal(await page.inputValue('#colour'), 'object');
  assert.match(await page.textContent('#shown'), /^123 of \d+ rays shown/);
  assert.equal(await shownCount(), cliCount('detected(sensor)'));
  const legend = await page.textContent('#legend');
  assert.ok(legend.includes('lens1'), legend);
});
