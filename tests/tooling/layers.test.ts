import { resolve } from 'node:path';
import { describe, expect, it } from 'vitest';
import { layerProblems } from '../support/layers';

const root = resolve(import.meta.dirname, '../..');

describe('the one-way house: spline ← model ← view ← {demo, embed}', () => {
  it('every file in src/ imports only its own layer and the layers below it', () => {
    expect(layerProblems(resolve(root, 'src'))).toEqual([]);
  });

  it('names each wrong-way import in a deliberately wrong tree', () => {
    expect(layerProblems(resolve(root, 'tests/fixtures/layers/wrong-way/src'))).toEqual([
      'demo/page.ts: imports ../embed/element (embed); demo may import spline, model, view',
      'model/label.ts: touches the DOM (model has none)',
      'spline/key.ts: imports ../model/label (model); spline may import nothing outside itself',
    ]);
  });
});
