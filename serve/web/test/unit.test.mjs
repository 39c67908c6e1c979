// The criterion bar's helpers, without a browser.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { wordAt, completions, regionText, withRegion, sceneNames, shownText, detectorNamed } from '../src/criterion.js';

test('the word at the caret', () => {
  assert.deepEqual(wordAt('refraction(len', 14), { start: 11, word: 'len' });
  assert.deepEqual(wordAt('crossed(lens1.fr', 16), { start: 8, word: 'lens1.fr' });
  assert.deepEqual(wordAt('a and ', 6), { start: 6, word: '' });
});

test('completion offers the scene names that start with the word', () => {
  const names = sceneNames({
    keywords: ['and', 'crossed'], events: ['refraction'],
    scene: { sources: [{ name: 'beam' }], objects: [{ name: 'lens1', faces: [{ name: 'front' }, { name: 'back' }] }], media: [{ name: 'air' }], detectors: [{ name: 'sensor' }] },
  });
  assert.deepEqual(completions(names, 'lens1.'), ['lens1.back', 'lens1.front']);
  assert.deepEqual(completions(names, 'Se'), ['sensor']);
  assert.deepEqual(completions(names, 'cr'), ['crossed']);
  assert.deepEqual(completions(names, ''), []);
});

test('a drag becomes a region in relative coordinates, whichever way it went', () => {
  assert.equal(regionText('rect', 0.7, 0.65, 0.3, 0.35), 'rect(0.3, 0.35, 0.7, 0.65)');
  assert.equal(regionText('ellipse', 0.2, 0.2, 0.6, 0.4), 'ellipse(0.4, 0.3, 0.2, 0.1)');
  assert.equal(regionText('rect', -0.2, 0.5, 1.4, 0.6), 'rect(0, 0.5, 1, 0.6)');
});

test('the region joins the criterion', () => {
  assert.equal(withRegion('', 'sensor', 'rect(0, 0, 1, 1)'), 'detected(sensor, rect(0, 0, 1, 1))');
  assert.equal(withRegion('a or b', 'sensor', 'rect(0, 0, 1, 1)'), '(a or b) and detected(sensor, rect(0, 0, 1, 1))');
  assert.equal(withRegion('a and b', 'k2', 'rect(0, 0, 1, 1)', 'or'), '(a and b) or detected(k2, rect(0, 0, 1, 1))');
  assert.equal(withRegion(' ', 'k2', 'rect(0, 0, 1, 1)', 'or'), 'detected(k2, rect(0, 0, 1, 1))');
});

test('the shown line says how the sample was drawn and what damaged parts left out', () => {
  assert.equal(shownText({ rays_shown: 10, rays_selected: 10, damaged_parts: 0, rays_left_out_damaged: 0 }), '10 of 10 rays shown');
  assert.equal(shownText({ rays_shown: 5, rays_selected: 10, damaged_parts: 0, rays_left_out_damaged: 0 }), '5 of 10 rays shown (a sample of whole chunks)');
  assert.equal(
    shownText({ rays_shown: 5, rays_selected: 5, damaged_parts: 1, rays_left_out_damaged: 7232 }),
    '5 of 5 rays shown; 7232 saved rays in 1 damaged part left out (--skip-damaged)',
  );
});

test('the detector a criterion names, not one it excludes', () => {
  const names = ['over_key1', 'over_key2', 'sensor'];
  assert.equal(detectorNamed('detected(over_key2)', names), 'over_key2');
  assert.equal(detectorNamed('tir and detected( over_key1, rect(0, 0, 1, 1))', names), 'over_key1');
  assert.equal(detectorNamed('not detected(over_key1) and detected(over_key2)', names), 'over_key2');
  assert.equal(detectorNamed('not (detected(over_key1))', names), null);
  assert.equal(detectorNamed('detected(nothing) or crossed(sensor)', names), null);
  assert.equal(detectorNamed('', names), null);
});
