// Criterion bar helpers that need no page: completion candidates, the region text a drag
// on the detector makes, and how it joins the criterion. Tested in test/unit.test.mjs.

/// The word being typed before `caret` (names may hold dots and `*` patterns).
export function wordAt(text, caret) {
  const m = /[A-Za-z_][A-Za-z0-9_.*#]*$/.exec(text.slice(0, caret));
  return m ? { start: m.index, word: m[0] } : { start: caret, word: '' };
}

/// Names the scene offers, for completion: keywords, events, sources, objects and their
/// faces, media, detectors.
export function sceneNames(scene) {
  const d = scene.scene;
  const names = new Set([...(scene.keywords || []), ...(scene.events || []), 'tir', 'specular', 'diffuse', 'left', 'passed']);
  for (const s of d.sources || []) names.add(s.name);
  for (const o of d.objects || []) {
    names.add(o.name);
    for (const f of o.faces || []) names.add(`${o.name}.${f.name}`);
  }
  for (const m of d.media || []) names.add(m.name);
  for (const x of d.detectors || []) names.add(x.name);
  return [...names].sort();
}

export function completions(names, word, max = 8) {
  if (!word) return [];
  const w = word.toLowerCase();
  return names.filter((n) => n.toLowerCase().startsWith(w) && n !== word).slice(0, max);
}

const r3 = (x) => Math.round(Math.min(1, Math.max(0, x)) * 1000) / 1000;

/// The region of a drag from (u0, v0) to (u1, v1), relative coordinates: the rectangle, or
/// the ellipse inscribed in it.
export function regionText(shape, u0, v0, u1, v1) {
  const [a, b] = [Math.min(u0, u1), Math.max(u0, u1)];
  const [c, d] = [Math.min(v0, v1), Math.max(v0, v1)];
  if (shape === 'ellipse') {
    return `ellipse(${r3((a + b) / 2)}, ${r3((c + d) / 2)}, ${r3((b - a) / 2)}, ${r3((d - c) / 2)})`;
  }
  return `rect(${r3(a)}, ${r3(c)}, ${r3(b)}, ${r3(d)})`;
}

/// `criterion and detected(detector, region)` (or `or`, as `join` says), the criterion in
/// parentheses when it has one.
export function withRegion(criterion, detector, region, join = 'and') {
  const leaf = `detected(${detector}, ${region})`;
  const c = criterion.trim();
  return c ? `(${c}) ${join === 'or' ? 'or' : 'and'} ${leaf}` : leaf;
}

/** The line under the view: how many of the selected rays are drawn, and how the sample was
 * drawn; with `--skip-damaged`, how many saved rays the damaged parts left out of every answer. */
export function shownText(meta) {
  let t = `${meta.rays_shown} of ${meta.rays_selected} rays shown`;
  if (meta.rays_shown < meta.rays_selected) t += ' (a sample of whole chunks)';
  if (meta.damaged_parts > 0) {
    t += `; ${meta.rays_left_out_damaged} saved rays in ${meta.damaged_parts} damaged part${meta.damaged_parts === 1 ? '' : 's'} left out (--skip-damaged)`;
  }
  return t;
}

/// The first detector of `names` that `criterion` asks rays to reach (`detected(name ...`
/// outside quotes), or null: the detector panel and the path table follow it until the
/// user chooses one.
export function detectorNamed(criterion, names) {
  const re = /detected\s*\(\s*([A-Za-z_][A-Za-z0-9_.]*)/g;
  for (let m = re.exec(criterion); m; m = re.exec(criterion)) {
    const before = criterion.slice(0, m.index);
    if (/\bnot\s*\(?\s*$/.test(before)) continue;
    if (names.includes(m[1])) return m[1];
  }
  return null;
}
