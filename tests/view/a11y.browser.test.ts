import { afterAll, describe, expect, it } from 'vitest';
import { PRESETS } from '../../src/model/presets';
import { serializeState } from '../../src/model/parse';
import { seriousViolations } from '../support/axe';
import { closeBrowser, openDemo } from '../support/page';

afterAll(closeBrowser);

describe('accessibility of the demo (axe-core)', () => {
  for (const colorScheme of ['light', 'dark'] as const) {
    for (const preset of PRESETS) {
      it(`${preset.id}, ${colorScheme}: no serious or critical violations`, async () => {
        const s = await openDemo(`?${serializeState(preset.state)}`, { colorScheme });
        try {
          const bad = await seriousViolations(s.page);
          expect(bad, JSON.stringify(bad, null, 1)).toEqual([]);
          expect(s.problems).toEqual([]);
        } finally {
          await s.close();
        }
      });
    }
  }
});
