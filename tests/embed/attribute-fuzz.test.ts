import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { PARAMS, parseState, serializeState, stateProblems } from '../../src/model/parse';
import { PRESETS } from '../../src/model/presets';
import { statesEqual } from '../../src/model/state';
import { readLayout, readState } from '../../src/embed/attributes';

/**
 * Issue 7 fuzz, the element's side: attributes go through readState, which keeps the last good
 * value of each bad attribute. Whatever the attributes hold, it never throws, always gives a
 * state the parser itself could return, reports every bad attribute by name, and a state that
 * came out clean serialises and parses back to itself.
 */
const near = fc.constantFrom('2:', ':3', '1e', '0x10', '1,2,3', '1,,2', ',0:0', '0:0,', ' 0 : 0 , 1:1 ', '0:\u22124,1:1', 'NaN', 'Infinity', '-Infinity',
  '', ' ', '0:0,0:1', '1:0,0:1', '0', '-1', '1e300', '1e-300', '1e16', '5', '1.5', 'linear', 'catmull-rom', 'CLAMP', 'extrapolate', 'arm,slope', 'zoom',
  // eslint-disable-next-line no-script-url -- a payload the parser must treat as text
  '<img src=x onerror=alert(1)>', '"><script>alert(1)</script>', 'javascript:alert(1)');
const text = fc.oneof(near, fc.string({ maxLength: 30 }), fc.string({ unit: 'grapheme', maxLength: 12 }));
const attrs = fc.dictionary(fc.constantFrom(...PARAMS, 'controls', 'height', 'editable'), text, { maxKeys: 8 });

describe('readState (element attributes) fuzz', () => {
  it('never throws and always yields a valid state, for 10,000 attribute sets after a random last good state', () => {
    fc.assert(
      fc.property(fc.constantFrom(...PRESETS.map((p) => p.state)), attrs, (lastGood, given) => {
        const get = (n: string) => (Object.hasOwn(given, n) ? given[n]! : null);
        const { state, errors } = readState(get, lastGood);
        expect(stateProblems(state)).toEqual([]);
        for (const e of errors) {
          expect((PARAMS as readonly string[]).includes(e.param)).toBe(true);
          expect(e.message.startsWith(`${e.param}: `)).toBe(true);
        }
        const layout = readLayout(get, ['steps', 'table', 'toolbar'], ['steps']);
        for (const e of layout.errors) expect(e.message.startsWith(`${e.param}: `)).toBe(true);
        if (errors.length === 0) {
          const back = parseState((n) => new URLSearchParams(serializeState(state)).get(n));
          expect(back.errors).toEqual([]);
          expect(statesEqual(back.state, state)).toBe(true);
        }
      }),
      { numRuns: 10000 },
    );
  });
});
