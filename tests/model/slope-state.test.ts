import { describe, expect, it } from 'vitest';
import { parseState, serializeState, stateProblems } from '../../src/model/parse';
import { setSlope, slopeOf, statesEqual } from '../../src/model/state';
import { removeKey } from '../../src/model/state-changes';
import { readState } from '../../src/embed/attributes';
import { WORKED_PARAMS } from '../support/lecture';

const get = (query: string) => {
  const search = new URLSearchParams(query);
  return (name: string) => search.get(name);
};
const KEYS = `keys=${WORKED_PARAMS.keys}&interpolation=catmull-rom&views=slope`;

describe('the slope view’s key and line live in the state (and the URL)', () => {
  it('slope-key=2&slope-line=3: key 2, its first 3 lines; written back the same', () => {
    const { state, errors } = parseState(get(`${KEYS}&slope-key=2&slope-line=3`));
    expect(errors).toEqual([]);
    expect(slopeOf(state)).toEqual({ key: 2, line: 3 });
    expect(serializeState(state)).toContain('slope-key=2&slope-line=3');
    expect(statesEqual(parseState(get(serializeState(state))).state, state)).toBe(true);
    expect(stateProblems(state)).toEqual([]);
  });

  it('absent: key 1 and all 7 lines, and nothing written; the default is stored as absent', () => {
    const { state } = parseState(get(KEYS));
    expect(slopeOf(state)).toEqual({ key: 1, line: 7 });
    expect(serializeState(state)).not.toMatch(/slope-(key|line)/);
    expect(setSlope(state, 1, 7)).not.toHaveProperty('slope');
    // One given, the other its default.
    expect(slopeOf(parseState(get(`${KEYS}&slope-line=2`)).state)).toEqual({ key: 1, line: 2 });
  });

  it('a key that is not one, or a line outside 1 to 7, is named and the default kept', () => {
    const { state, errors } = parseState(get(`${KEYS}&slope-key=3&slope-line=0`));
    expect(errors.map((e) => e.message)).toEqual([
      'slope-key: 3 is not allowed; expected a whole number from 0 to 2 (the keys are 0 to 2)',
      'slope-line: 0 is not allowed; expected a whole number from 1 to 7 (the lines of the derivation)',
    ]);
    expect(slopeOf(state)).toEqual({ key: 1, line: 7 });
    expect(parseState(get(`${KEYS}&slope-key=1.5`)).errors[0]!.message).toMatch(/^slope-key: 1\.5 is not allowed/);
  });

  it('removing keys keeps the chosen key a key: key 2 of three becomes key 1 of two', () => {
    const { state } = parseState(get(`${KEYS}&slope-key=2&slope-line=5`));
    const fewer = removeKey(state, 0);
    expect(slopeOf(fewer)).toEqual({ key: 1, line: 5 });
    expect(stateProblems(fewer)).toEqual([]);
  });

  it('an element keeps the last good key when its slope-key attribute goes bad', () => {
    const good = parseState(get(`${KEYS}&slope-key=2&slope-line=4`)).state;
    const { state, errors } = readState(get(`${KEYS}&slope-key=9&slope-line=4`), good);
    expect(errors[0]!.param).toBe('slope-key');
    expect(slopeOf(state)).toEqual({ key: 2, line: 4 });
  });
});
