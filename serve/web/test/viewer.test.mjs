// The viewer in a real headless Chromium, against a running `raymap serve` on the lens
// example (started by the Rust test cli/tests/viewer.rs, which passes RAYMAP_URL, RAYMAP_MAP
// and RAYMAP_BIN). Every count the page shows is compared with `raymap select --count`.

import { test } from 'node:test';
import assert from 'node:assert/strict';
import { execFileSync } from 'node:child_process';
import { writeFileSync } from 'node:fs';
import { join } from 'node:path';
import { BIN, MAP, session, open, shownCount, cliCount, withAndWithoutRays, projectedSegments, raysWhereTheyProject, segmentMask, change } from './page.mjs';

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

test('the page loads and draws the rays where they project', async () => {
  const { page } = session;
  await open('#limit=300&colour=natural');
  assert.match(await page.textContent('#shown'), /300 of \d+ rays shown/);
  if (process.env.RAYMAP_SCREENSHOTS) {
    writeFileSync(join(process.env.RAYMAP_SCREENSHOTS, 'lens.png'), await page.screenshot());
  }
  const shots = await withAndWithoutRays();
  const { changed, near, inside, hit } = raysWhereTheyProject(shots, await projectedSegments({ criterion: '', limit: 300 }), 30);
  assert.ok(changed > 2000, `only ${changed} pixels change when the rays are drawn: a blank canvas?`);
  assert.ok(near / changed > 0.97, `${changed - near} of ${changed} ray pixels are away from where the rays project`);
  // And the projected rays are drawn: most segment midpoints inside the view have a changed
  // pixel next to them.
  assert.ok(inside > 100, `${inside} segments inside the view`);
  assert.ok(hit / inside > 0.9, `${hit} of ${inside} projected segments are drawn`);
  assert.deepEqual(page.errors, []);
});

test('typing a criterion shows the count raymap select --count gives', async () => {
  const { page } = session;
  await open();
  for (const c of ['refraction(lens1) >= 2 and not tir(lens2)', 'path(emitted, any*, specular(lens*), any*, detected(sensor))']) {
    await page.fill('#criterion', '');
    await page.type('#criterion', c, { delay: 5 });
    assert.equal(await shownCount(), cliCount(c), c);
    assert.equal(await page.textContent('#error'), '');
  }
});

test('a malformed criterion shows the error at its column', async () => {
  const { page } = session;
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
  const { page } = session;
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

/// Distance in pixels from point `p` to the projected segment `s`.
function distance(p, s) {
  const [ax, ay] = s.a, [bx, by] = s.b;
  const l2 = (bx - ax) ** 2 + (by - ay) ** 2;
  const t = l2 > 0 ? Math.max(0, Math.min(1, ((p[0] - ax) * (bx - ax) + (p[1] - ay) * (by - ay)) / l2)) : 0;
  return Math.hypot(p[0] - ax - t * (bx - ax), p[1] - ay - t * (by - ay));
}

/// Click a point of one ray that no other ray passes within 15 pixels of; the ray clicked.
async function clickLoneRay(limit) {
  const { page } = session;
  const { segs, w, h } = await projectedSegments({ criterion: '', limit });
  // Points along every segment, not only its middle: which rays the sample holds decides
  // where one stands alone.
  let pick = null;
  for (const s of segs) {
    for (const t of [0.5, 0.3, 0.7, 0.1, 0.9]) {
      const p = [s.a[0] + t * (s.b[0] - s.a[0]), s.a[1] + t * (s.b[1] - s.a[1])];
      if (p[0] < 20 || p[1] < 20 || p[0] > w - 20 || p[1] > h - 20) continue;
      if (segs.every((o) => o.ray === s.ray || distance(p, o) > 15)) { pick = { p, ray: s.ray }; break; }
    }
    if (pick) break;
  }
  assert.ok(pick, 'some ray stands alone somewhere in the view');
  const box = await page.locator('#view canvas').boundingBox();
  await page.mouse.click(box.x + pick.p[0], box.y + pick.p[1]);
  return pick.ray;
}

test('clicking a ray opens its report with its id', async () => {
  const { page } = session;
  await open('#limit=60&colour=ray');
  const pick = { ray: await clickLoneRay(60) };
  await page.waitForSelector('#report-head');
  assert.equal(Number(await page.getAttribute('#report-head', 'data-ray')), pick.ray);
  const rows = await page.locator('#report tbody tr').count();
  // The server was started with the map's scene (--scene): the panel shows the state after
  // each vertex that `raymap report --scene` prints.
  const scene = process.env.RAYMAP_SCENE;
  assert.ok(scene, 'RAYMAP_SCENE: the scene the server was started with (cli/tests/viewer.rs passes it)');
  const report = JSON.parse(execFileSync(BIN, ['report', MAP, String(pick.ray), '--json', '--scene', scene], { encoding: 'utf8' }));
  assert.equal(rows, report.vertices.length);
  const heads = await page.locator('#report thead th').allTextContents();
  const [az, el] = [heads.indexOf('azimuth°'), heads.indexOf('ellipticity°')];
  assert.ok(az > 0 && el > 0, `the panel's columns: ${heads.join(' | ')}`);
  assert.equal(report.polarization.length, report.vertices.length);
  for (let k = 0; k < rows; k++) {
    const cells = await page.locator('#report tbody tr').nth(k).locator('td').allTextContents();
    assert.equal(cells[az], report.polarization[k].azimuth_deg.toFixed(2), `azimuth after vertex ${k}`);
    assert.equal(cells[el], report.polarization[k].ellipticity_deg.toFixed(2), `ellipticity after vertex ${k}`);
  }
  // The report's vertices are clickable: the view turns to the vertex.
  await page.locator('#report tbody tr').nth(1).click();
  const target = await page.evaluate(() => window.raymap.controls.target.toArray());
  report.vertices[1].position.forEach((x, i) => assert.ok(Math.abs(target[i] - x) < 1e-3));
});

test('clicking a path row selects its rays', async () => {
  const { page } = session;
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
  const { page } = session;
  await open('#c=detected(sensor)&colour=object&limit=123');
  assert.equal(await page.inputValue('#criterion'), 'detected(sensor)');
  assert.equal(await page.inputValue('#colour'), 'object');
  assert.match(await page.textContent('#shown'), /^123 of \d+ rays shown/);
  assert.equal(await shownCount(), cliCount('detected(sensor)'));
  const legend = await page.textContent('#legend');
  assert.ok(legend.includes('lens1'), legend);
});

test('with context, every ray is drawn dim behind the selection', async (t) => {
  const { page } = session;
  const errorsBefore = page.errors.length;
  const ghost = 'path(emitted, any*, specular(lens*), any*, specular(lens*), any*, detected(sensor))';
  const hash = `#c=${encodeURIComponent(ghost)}&limit=300&colour=natural&cam=`;
  // The same camera for both views: the one the first opens with.
  await open(`#c=${encodeURIComponent(ghost)}&limit=300&colour=natural`);
  const cam = await page.evaluate(() => { const c = window.raymap.camera.position, t = window.raymap.controls.target; return [c.x, c.y, c.z, t.x, t.y, t.z].join(','); });
  await open(hash + cam);
  const plain = await withAndWithoutRays();
  await open(hash + cam + '&ctx=1');
  assert.equal(await page.isChecked('#context'), true);
  const shots = await withAndWithoutRays();
  const selection = await projectedSegments({ criterion: ghost, limit: 300 });
  const every = await projectedSegments({ criterion: '', limit: 300 });
  const { w, h } = selection;
  const nearSelection = segmentMask(selection.segs, w, h, 4);
  const nearEvery = segmentMask(every.segs, w, h, 1);
  // Pixels on the other rays, away from the selection: drawn with context, not without.
  let away = 0, drawnWith = 0, drawnWithout = 0, dim = 0, bright = 0, onSelection = 0;
  for (let i = 0; i < w * h; i++) {
    if (nearSelection[i]) {
      const d = change(shots.withRays, shots.without, i);
      if (d > 30) { bright += d; onSelection++; }
      continue;
    }
    if (!nearEvery[i]) continue;
    away++;
    const d = change(shots.withRays, shots.without, i);
    if (d > 20) { drawnWith++; dim += d; }
    if (change(plain.withRays, plain.without, i) > 20) drawnWithout++;
  }
  t.diagnostic(`${away} pixels on the other rays: ${drawnWith} drawn with context (mean change ${(dim / drawnWith).toFixed(0)}), ${drawnWithout} without; selection mean change ${(bright / onSelection).toFixed(0)}`);
  assert.ok(away > 1000, `${away} pixels on the other rays`);
  assert.ok(drawnWith / away > 0.5, `${drawnWith} of ${away} pixels on the other rays are drawn with context`);
  assert.ok(drawnWithout / away < 0.05, `${drawnWithout} of ${away} are drawn without it`);
  // Dim behind bright: the other rays change their pixels less than the selection does.
  assert.ok(dim / drawnWith < 0.5 * (bright / onSelection), `other rays ${dim / drawnWith}, selection ${bright / onSelection}`);
  assert.deepEqual(page.errors.slice(errorsBefore), []);
});

test('density shows where the rays crowd: the more segments a pixel holds, the hotter it is', async (t) => {
  const { page } = session;
  const errorsBefore = page.errors.length;
  await open('#limit=2000&colour=density');
  assert.equal(await page.inputValue('#colour'), 'density');
  const legend = await page.textContent('#legend');
  assert.match(legend, /segments a pixel and more/);
  if (process.env.RAYMAP_SCREENSHOTS) {
    writeFileSync(join(process.env.RAYMAP_SCREENSHOTS, 'lens-density.png'), await page.screenshot());
  }
  const shots = await withAndWithoutRays();
  // Segments of the API's rays through each pixel, counted from their projection.
  const { segs, w, h } = await projectedSegments({ criterion: '', limit: 2000 });
  const count = new Uint32Array(w * h);
  for (const { a, b } of segs) {
    const n = Math.ceil(Math.hypot(b[0] - a[0], b[1] - a[1])) + 1;
    if (n > 20000) continue;
    let last = -1;
    for (let k = 0; k <= n; k++) {
      const x = Math.floor(a[0] + ((b[0] - a[0]) * k) / n), y = Math.floor(a[1] + ((b[1] - a[1]) * k) / n);
      const i = y * w + x;
      if (x >= 0 && y >= 0 && x < w && y < h && i !== last) { count[i]++; last = i; }
    }
  }
  // Inferno's luminance grows along the scale: mean luminance by projected count.
  const { rgba } = shots.withRays;
  const lum = (i) => 0.2126 * rgba[4 * i] + 0.7152 * rgba[4 * i + 1] + 0.0722 * rgba[4 * i + 2];
  const bands = [[1, 1], [2, 4], [5, 19], [20, 1e9]].map(([lo, hi]) => {
    let n = 0, sum = 0;
    for (let i = 0; i < w * h; i++) if (count[i] >= lo && count[i] <= hi) { n++; sum += lum(i); }
    return { lo, hi, n, mean: n ? sum / n : NaN };
  });
  t.diagnostic(bands.map((b) => `${b.lo}-${b.hi}: ${b.n} px, luminance ${b.mean.toFixed(1)}`).join('; ') + `; scale ${await page.evaluate(() => window.raymap.densityScale())}`);
  for (const b of bands) assert.ok(b.n > 200, `${b.n} pixels hold ${b.lo}-${b.hi} segments`);
  for (let k = 1; k < bands.length; k++) {
    assert.ok(bands[k].mean > bands[k - 1].mean, `pixels of ${bands[k].lo}-${bands[k].hi} segments (${bands[k].mean}) are not hotter than of ${bands[k - 1].lo}-${bands[k - 1].hi} (${bands[k - 1].mean})`);
  }
  assert.deepEqual(page.errors.slice(errorsBefore), []);
});

test('wide lines: the rays drawn as many pixels across as asked, where they project, and still picked by a click', async (t) => {
  const { page } = session;
  const errorsBefore = page.errors.length;
  await open('#limit=60&colour=natural');
  const cam = await page.evaluate(() => { const c = window.raymap.camera.position, t = window.raymap.controls.target; return [c.x, c.y, c.z, t.x, t.y, t.z].join(','); });
  await open(`#limit=60&colour=natural&cam=${cam}`);
  assert.deepEqual(await page.evaluate(() => window.raymap.lines()), { wide: false, width: 1 });
  const thin = await withAndWithoutRays();
  await open(`#limit=60&colour=natural&w=4&cam=${cam}`);
  assert.equal(await page.inputValue('#width'), '4');
  assert.deepEqual(await page.evaluate(() => window.raymap.lines()), { wide: true, width: 4 });
  const [drawnSegments, segments] = await page.evaluate(() => { const d = window.raymap.drawn(); return [window.raymap.segmentsDrawn(), d.first[d.first.length - 1] - d.ids.length]; });
  assert.ok(segments > 60);
  assert.equal(drawnSegments, segments);
  const shots = await withAndWithoutRays();
  const projected = await projectedSegments({ criterion: '', limit: 60 });
  // How wide a line is drawn: at points of segments that stand alone there (no other segment
  // within 8 pixels), the changed pixels in the column (a mostly horizontal segment) or row
  // through the point, times the cosine of the segment's angle to that axis: the line's
  // width across itself.
  const { segs, w, h } = projected;
  const points = [];
  for (const sg of segs) {
    const [dx, dy] = [sg.b[0] - sg.a[0], sg.b[1] - sg.a[1]];
    if (Math.hypot(dx, dy) < 30) continue;
    for (let f = 0.15; f < 0.9; f += 0.1) {
      const p = [sg.a[0] + f * dx, sg.a[1] + f * dy];
      if (p[0] < 12 || p[1] < 12 || p[0] > w - 12 || p[1] > h - 12) continue;
      if (segs.every((o) => o === sg || distance(p, o) > 8)) points.push({ p, dx, dy });
    }
  }
  const across = (shot, { p, dx, dy }) => {
    const horizontal = Math.abs(dx) >= Math.abs(dy);
    let n = 0;
    for (let k = -7; k <= 7; k++) {
      const x = Math.floor(p[0]) + (horizontal ? 0 : k);
      const y = Math.floor(p[1]) + (horizontal ? k : 0);
      if (change(shot.withRays, shot.without, y * shot.withRays.width + x) > 30) n++;
    }
    return (n * Math.max(Math.abs(dx), Math.abs(dy))) / Math.hypot(dx, dy);
  };
  const median = (v) => { const a = [...v].sort((x, y) => x - y); return a[Math.floor(a.length / 2)]; };
  const [w1, w4] = [median(points.map((q) => across(thin, q))), median(points.map((q) => across(shots, q)))];
  t.diagnostic(`${points.length} points where a segment stands alone; width drawn across it (median): ${w1.toFixed(2)} px asked 1, ${w4.toFixed(2)} px asked 4`);
  assert.ok(points.length >= 15, `${points.length} points where a segment stands alone`);
  // Antialiasing adds about a pixel to either; the difference is what was asked, 3 pixels.
  assert.ok(w1 <= 2.5, `a 1-pixel line is ${w1} pixels across`);
  assert.ok(w4 >= 3.5 && w4 <= 5.5, `a 4-pixel line is ${w4} pixels across`);
  assert.ok(Math.abs(w4 - w1 - 3) <= 1, `4-pixel lines are ${w4 - w1} pixels wider than 1-pixel lines`);
  // And only where the rays project: within 3 pixels of a projected segment (a 4-pixel
  // line reaches 2 pixels off its centre).
  const { changed: c4, near, inside, hit } = raysWhereTheyProject(shots, projected, 30);
  assert.ok(near / c4 > 0.97, `${c4 - near} of ${c4} wide-line pixels are away from where the rays project`);
  assert.ok(hit / inside > 0.9, `${hit} of ${inside} projected segments are drawn`);
  // A click on a wide line opens its ray.
  const ray = await clickLoneRay(60);
  await page.waitForSelector('#report-head');
  assert.equal(Number(await page.getAttribute('#report-head', 'data-ray')), ray);
  // Back to 1 pixel from the menu: drawn again from the answer already held, no new request.
  const asked = await page.evaluate(() => performance.getEntriesByType('resource').filter((e) => e.name.includes('/api/trajectories')).length);
  await page.fill('#width', '1');
  await page.dispatchEvent('#width', 'change');
  assert.deepEqual(await page.evaluate(() => window.raymap.lines()), { wide: false, width: 1 });
  assert.equal(await page.evaluate(() => performance.getEntriesByType('resource').filter((e) => e.name.includes('/api/trajectories')).length), asked);
  assert.ok(!(await page.evaluate(() => location.hash)).includes('w='));
  assert.deepEqual(page.errors.slice(errorsBefore), []);
});
