// What the browser tests share: the server they run against (passed by cli/tests/viewer.rs),
// a headless Chromium page, and the page's pixels against where the API's vertices project.

import { before, after } from 'node:test';
import assert from 'node:assert/strict';
import { execFileSync } from 'node:child_process';
import { mkdtempSync, rmSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { chromium } from 'playwright-core';
import { decodePng } from './png.mjs';

export const URL_ = process.env.RAYMAP_URL;
export const MAP = process.env.RAYMAP_MAP;
export const BIN = process.env.RAYMAP_BIN;
const CHROMIUM = process.env.CHROMIUM || '/usr/bin/chromium';
if (!URL_ || !MAP || !BIN) throw new Error('run through `cargo test` (cli/tests/viewer.rs): RAYMAP_URL, RAYMAP_MAP and RAYMAP_BIN are unset');
const TOKEN = new URL(URL_).searchParams.get('token');
const ORIGIN = new URL(URL_).origin;

export const cli = (...args) => execFileSync(BIN, args, { encoding: 'utf8' });
export const cliCount = (c) => Number(cli('select', MAP, c, '--count').trim());

/// One page for the file's tests, opened before them and closed after; `page.errors` holds
/// what the page logged as errors.
export const session = {};
before(async () => {
  session.profile = mkdtempSync(join(tmpdir(), 'raymap-chromium-'));
  session.browser = await chromium.launch({
    executablePath: CHROMIUM,
    headless: true,
    args: ['--no-sandbox', '--disable-gpu', '--no-first-run', '--disable-background-networking',
      '--disable-component-update', '--disable-sync', '--enable-unsafe-swiftshader', `--user-data-dir=${session.profile}`]
      .filter((a) => !a.startsWith('--user-data-dir')),
    timeout: 60_000,
  });
  // The page's CSP forbids eval, which Playwright's waitForFunction uses: bypassed for the
  // test's own scripts only.
  const context = await session.browser.newContext({ viewport: { width: 1280, height: 800 }, bypassCSP: true });
  const page = await context.newPage();
  page.setDefaultTimeout(120_000);
  const errors = [];
  page.on('pageerror', (e) => errors.push(String(e)));
  page.on('console', (m) => { if (m.type() === 'error') errors.push(m.text()); });
  page.errors = errors;
  session.page = page;
});
after(async () => {
  await session.browser?.close();
  if (session.profile) rmSync(session.profile, { recursive: true, force: true });
});

export async function open(hash = '') {
  const { page } = session;
  // Through a blank page: a change of hash alone would not load the page again.
  await page.goto('about:blank');
  await page.goto(`${URL_}${hash}`);
  await page.waitForFunction(() => document.body.dataset.ready === 'true' && document.body.dataset.rays === 'done' && document.body.dataset.count === 'done');
}

export async function shownCount() {
  const { page } = session;
  await page.waitForFunction(() => document.body.dataset.count === 'done' || document.body.dataset.count === 'error');
  return Number(await page.getAttribute('#count', 'data-rays'));
}

/// A screenshot of the 3D view, exactly the canvas's CSS size (its box may sit at a
/// fractional offset, which an element screenshot would round up).
export async function viewPixels() {
  const { page } = session;
  const box = await page.locator('#view canvas').boundingBox();
  const size = await page.evaluate(() => {
    const c = document.querySelector('#view canvas');
    return [c.clientWidth, c.clientHeight];
  });
  const png = await page.screenshot({ clip: { x: box.x, y: box.y, width: size[0], height: size[1] } });
  return decodePng(png);
}

/// The 3D view with and without the rays drawn.
export async function withAndWithoutRays() {
  const { page } = session;
  const withRays = await viewPixels();
  await page.evaluate(() => window.raymap.hideRays(true));
  const without = await viewPixels();
  await page.evaluate(() => window.raymap.hideRays(false));
  return { withRays, without };
}

/// How much pixel `i` changes between two screenshots (sum over R, G, B).
export function change(a, b, i) {
  return Math.abs(a.rgba[4 * i] - b.rgba[4 * i]) + Math.abs(a.rgba[4 * i + 1] - b.rgba[4 * i + 1]) + Math.abs(a.rgba[4 * i + 2] - b.rgba[4 * i + 2]);
}

/// The drawn rays' segments in canvas pixels, projected with the page's camera matrices from
/// vertices fetched from the API (not from the page); `body` is the trajectories request.
export async function projectedSegments(body) {
  const { page } = session;
  const r = await fetch(`${ORIGIN}/api/trajectories`, {
    method: 'POST', headers: { Authorization: `Bearer ${TOKEN}`, 'Content-Type': 'application/json' },
    body: JSON.stringify(body),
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
      if (a && b) segs.push({ a, b, ray: Number(ids[i]), from: [pos[3 * v], pos[3 * v + 1], pos[3 * v + 2]] });
    }
  }
  return { segs, w: cam.w, h: cam.h, project, meta };
}

/// Pixels within `r` of any segment (clipped to the canvas).
export function segmentMask(segs, w, h, r) {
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

/// Whether the pixels change where the rays project and only there: the share of changed
/// pixels (change over `threshold`) within 3 pixels of a projected segment, and the share
/// of projected segment midpoints inside the view with a changed pixel (over
/// `threshold / 3`) within 2 pixels.
export function raysWhereTheyProject({ withRays, without }, { segs, w: cw, h: ch }, threshold) {
  const { width: w, height: h } = withRays;
  // The canvas may sit at a fractional offset: the screenshot snaps it to whole pixels.
  assert.ok(Math.abs(w - cw) <= 1 && Math.abs(h - ch) <= 1, `screenshot ${w}x${h}, canvas ${cw}x${ch}`);
  let changed = 0, near = 0;
  const mask = segmentMask(segs, w, h, 3);
  for (let i = 0; i < w * h; i++) {
    if (change(withRays, without, i) > threshold) {
      changed++;
      if (mask[i]) near++;
    }
  }
  let inside = 0, hit = 0;
  for (const { a, b } of segs) {
    const x = Math.round((a[0] + b[0]) / 2), y = Math.round((a[1] + b[1]) / 2);
    if (x < 3 || y < 3 || x >= w - 3 || y >= h - 3) continue;
    inside++;
    let found = false;
    for (let dy = -2; dy <= 2 && !found; dy++) for (let dx = -2; dx <= 2 && !found; dx++) {
      if (change(withRays, without, (y + dy) * w + x + dx) > threshold / 3) found = true;
    }
    if (found) hit++;
  }
  return { changed, near, inside, hit };
}
