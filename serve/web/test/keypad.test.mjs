// The seed's first example in the viewer: the keypad (white LEDs at the edge of a light
// guide, a detector over each key), against a running `raymap serve` on its map (started by
// cli/tests/viewer.rs). The path table's shares are compared with `raymap paths --detector`,
// and the default view of the light that reaches key 1 with where the API's vertices project.

import { test } from 'node:test';
import assert from 'node:assert/strict';
import { writeFileSync } from 'node:fs';
import { join } from 'node:path';
import { MAP, cli, session, open, cliCount, shownCount, withAndWithoutRays, projectedSegments, raysWhereTheyProject, change } from './page.mjs';

/// The path table as the page holds it.
const pageRows = () => session.page.locator('#paths tbody tr').evaluateAll((t) => t.map((r) => ({
  criterion: r.dataset.criterion, rays: Number(r.dataset.rays), share: Number(r.dataset.share),
})));

/// The same rows from `raymap paths --json` (ranked by the page's default, rank order).
function cliRows(where, detector) {
  const args = ['paths', MAP, '--top', '50', '--json', '--detector', detector];
  if (where) args.push('--where', where);
  return JSON.parse(cli(...args)).paths.map((p) => ({ criterion: p.criterion, rays: p.rays, share: p.detector_share }));
}

async function pathsFor(detector) {
  const { page } = session;
  await page.waitForFunction((d) => document.body.dataset.paths === 'done' && document.getElementById('paths-info').dataset.detector === d, detector);
  return pageRows();
}

test('the path table shares the flux of the detector the panel shows', async () => {
  const { page } = session;
  // The criterion names a detector: the panel and the table follow it.
  await open('#c=detected(over_key1)');
  assert.equal(await page.inputValue('#detector'), 'over_key1');
  const key1 = await pathsFor('over_key1');
  assert.deepEqual(key1, cliRows('detected(over_key1)', 'over_key1'));
  assert.ok(key1[0].share > 0.01, `the top path carries ${key1[0].share} of key 1's flux`);
  // Every ray, switching detectors: the shares are the chosen detector's.
  await open('');
  const first = await page.inputValue('#detector');
  const a = await pathsFor(first);
  assert.deepEqual(a, cliRows('', first));
  await page.selectOption('#detector', 'over_key4');
  const b = await pathsFor('over_key4');
  assert.deepEqual(b, cliRows('', 'over_key4'));
  assert.notDeepEqual(a.map((r) => r.share), b.map((r) => r.share), 'switching detectors changes the shares');
  assert.match(await page.textContent('#paths-info'), /flux share onto over_key4/);
  assert.deepEqual(page.errors, []);
});

test('the default view of detected(over_key1) shows the light from the LED edge to key 1', async (t) => {
  const { page } = session;
  const c = 'detected(over_key1)';
  await open(`#c=${encodeURIComponent(c)}`);
  assert.equal(await shownCount(), cliCount(c));
  // The README's picture of the keypad (`RAYMAP_SCREENSHOTS=docs/images`).
  if (process.env.RAYMAP_SCREENSHOTS) {
    await page.waitForFunction(() => document.body.dataset.paths === 'done' && document.body.dataset.detector === 'done');
    writeFileSync(join(process.env.RAYMAP_SCREENSHOTS, 'keypad.png'), await page.screenshot());
  }
  // Every keypad ray is white: until the user chooses, the page colours them by event.
  assert.equal(await page.inputValue('#colour'), 'event');
  assert.ok(await page.locator('#legend div').count() >= 3, await page.textContent('#legend'));
  const shots = await withAndWithoutRays();
  const proj = await projectedSegments({ criterion: c, limit: 2000, colour_by: 'event' });
  const { changed, near, inside, hit } = raysWhereTheyProject(shots, proj, 30);
  assert.ok(changed > 5000, `only ${changed} pixels change when the rays are drawn`);
  assert.ok(near / changed > 0.97, `${changed - near} of ${changed} ray pixels are away from where the rays project`);
  assert.ok(inside > 1000 && hit / inside > 0.9, `${hit} of ${inside} projected segments are drawn`);
  // The view frames the selection: the LEDs at the plate's left edge and key 1's top are in
  // view, and rays are drawn near both.
  const { w, h } = proj;
  for (const [what, p] of [['the front LED', [-20.2, -7.5, 0.5]], ['key 1', [-10, -7.5, 3.5]]]) {
    const [x, y] = proj.project(...p);
    assert.ok(x > 10 && y > 10 && x < w - 10 && y < h - 10, `${what} projects to (${x}, ${y}), outside the ${w}x${h} view`);
    let drawn = 0;
    for (let dy = -15; dy <= 15; dy++) for (let dx = -15; dx <= 15; dx++) {
      const px = Math.round(x) + dx, py = Math.round(y) + dy;
      if (px >= 0 && py >= 0 && px < w && py < h && change(shots.withRays, shots.without, py * w + px) > 30) drawn++;
    }
    assert.ok(drawn > 20, `${drawn} ray pixels near ${what}`);
  }
  // Not a white slab: the lines fade with their number, so few ray pixels are blown out to
  // white, and the events' colours stay apart.
  let white = 0, ray = 0;
  const hues = new Set();
  const { rgba } = shots.withRays;
  for (let i = 0; i < w * h; i++) {
    if (change(shots.withRays, shots.without, i) <= 30) continue;
    ray++;
    const [r, g, b] = [rgba[4 * i], rgba[4 * i + 1], rgba[4 * i + 2]];
    if (Math.min(r, g, b) > 220) white++;
    const max = Math.max(r, g, b), min = Math.min(r, g, b);
    if (max - min > 40) hues.add(Math.round((6 * Math.atan2(Math.sqrt(3) * (g - b), 2 * r - g - b)) / (2 * Math.PI) + 6) % 6);
  }
  t.diagnostic(`${changed} ray pixels, ${near} near a projected segment; ${hit} of ${inside} segments drawn; ${white} white; hues ${[...hues].sort()}`);
  assert.ok(white / ray < 0.05, `${white} of ${ray} ray pixels are white`);
  assert.ok(hues.size >= 3, `the rays show ${hues.size} hues`);
  assert.deepEqual(page.errors, []);
});

/// Wait until every load of the page is done and `locator`'s box has stayed where it is for
/// a quarter of a second (at most 10 s).
async function steady(locator) {
  const { page } = session;
  const done = () => page.evaluate(() => ['detector', 'count', 'rays', 'paths']
    .every((k) => document.body.dataset[k] === 'done'));
  let last = null;
  for (let i = 0; i < 40; i++) {
    const box = JSON.stringify(await locator.boundingBox());
    if (box === last && await done()) return;
    last = box;
    await new Promise((r) => setTimeout(r, 250));
  }
  assert.fail(`${locator} did not settle: ${last}`);
}

/// Drag from (x0, y0) to (x1, y1), relative to `locator`'s box.
async function drag(locator, x0, y0, x1, y1) {
  const { page } = session;
  const box = await locator.boundingBox();
  await page.mouse.move(box.x + box.width * x0, box.y + box.height * y0);
  await page.mouse.down();
  await page.mouse.move(box.x + box.width * (x0 + x1) / 2, box.y + box.height * (y0 + y1) / 2, { steps: 4 });
  await page.mouse.move(box.x + box.width * x1, box.y + box.height * y1, { steps: 4 });
  await page.mouse.up();
}

test('two detector panels side by side: regions on both join the criterion with or', async () => {
  const { page } = session;
  const errorsBefore = page.errors.length;
  await open('');
  await page.click('#add-panel');
  const second = page.locator('#more-panels .panel').first();
  await page.waitForFunction(() => document.body.dataset.detector === 'done');
  assert.equal(await second.locator('select').inputValue(), 'over_key2', 'the new panel shows the next detector');
  // Its image is drawn: the detector's cells in inferno, not a blank canvas.
  const drawn = await second.locator('canvas').first().evaluate((c) => {
    const d = c.getContext('2d').getImageData(0, 0, c.width, c.height).data;
    let lit = 0;
    for (let i = 0; i < d.length; i += 4) if (d[i] + d[i + 1] + d[i + 2] > 60) lit++;
    return { lit, w: c.width, h: c.height };
  });
  assert.ok(drawn.lit > drawn.w * drawn.h * 0.1, `${drawn.lit} of ${drawn.w * drawn.h} pixels lit`);
  await page.selectOption('#join', 'or');
  await drag(page.locator('#detector-overlay'), 0.2, 0.2, 0.6, 0.7);
  await page.waitForFunction(() => document.getElementById('criterion').value.startsWith('detected(over_key1, rect('));
  // The new criterion reloads the count, the rays, the path table and the panels, and each
  // can move the second panel (a line of text more above it): drag on it once it is still.
  await steady(second.locator('canvas.overlay'));
  await drag(second.locator('canvas.overlay'), 0.3, 0.3, 0.8, 0.9);
  await page.waitForFunction(() => document.getElementById('criterion').value.includes('over_key2'));
  const c = await page.inputValue('#criterion');
  assert.match(c, /^\(detected\(over_key1, rect\(0\.2, 0\.3, 0\.6, 0\.8\)\)\) or detected\(over_key2, rect\(0\.3, 0\.1, 0\.8, 0\.7\)\)$/);
  const n = await shownCount();
  assert.equal(n, cliCount(c));
  assert.ok(n > cliCount(c.split(' or ')[0].slice(1, -1)), 'the OR adds the rays of the second region');
  // The panels are in the URL.
  assert.ok((await page.evaluate(() => location.hash)).includes('more=over_key2'));
  assert.deepEqual(page.errors.slice(errorsBefore), []);
});
