import { readFileSync } from 'node:fs';
import { createRequire } from 'node:module';
import { afterAll, describe, expect, it } from 'vitest';
import { PRESETS } from '../../src/model/presets';
import { serializeState } from '../../src/model/parse';
import { closeBrowser, openPage } from '../support/browser';

afterAll(closeBrowser);

const axeSource = readFileSync(createRequire(import.meta.url).resolve('axe-core/axe.min.js'), 'utf8');

interface Violation {
  id: string;
  impact: string | null;
  nodes: { target: string[] }[];
}

describe('accessibility of the demo (axe-core)', () => {
  for (const colorScheme of ['light', 'dark'] as const) {
    for (const preset of PRESETS) {
      it(`${preset.id}, ${colorScheme}: no serious or critical violations`, async () => {
        const s = await openPage(`index.html?${serializeState(preset.state)}`, { colorScheme });
        try {
          await s.page.waitForSelector('svg[data-plot="main"] path.sl-curve');
          // Evaluated through the devtools protocol, so the page's CSP does not apply to axe itself.
          await s.page.evaluate(axeSource);
          const violations = await s.page.evaluate(async () => {
            const axe = (window as unknown as { axe: { run(o: object): Promise<{ violations: Violation[] }> } }).axe;
            const r = await axe.run({ resultTypes: ['violations'] });
            return r.violations.map((v) => ({ id: v.id, impact: v.impact, nodes: v.nodes.slice(0, 3).map((n) => ({ target: n.target })) }));
          });
          const bad = violations.filter((v) => v.impact === 'serious' || v.impact === 'critical');
          expect(bad, JSON.stringify(bad, null, 1)).toEqual([]);
          expect(s.problems).toEqual([]);
        } finally {
          await s.close();
        }
      });
    }
  }
});
