import { describe, expect, it } from 'vitest';
import {
  decodeProgress,
  emptyProgress,
  encodeProgress,
  exerciseTrace,
  outcomeOf,
  recordAnswer,
  recordHint,
  scoreOf,
  type Exercise,
} from '../../../src/model/exercise/index.ts';
import { WORKED_KEYS } from '../../support/lecture.ts';

const worked: Exercise = { keys: WORKED_KEYS, t: 3, options: { interpolation: 'linear', extrapolation: 'clamp', tangents: 'uniform' } };
const FIELDS = ['segment', 'u', 'b0', 'b1', 'p'] as const;

describe('the exercise trace', () => {
  it('the worked example asks segment 1, u = 1/3, b0 = 2, b1 = −4, p = 0; outside the keys also region and rule', () => {
    const fields = exerciseTrace(worked).steps.map((s) => s.fields.map((f) => `${f.name}=${String(f.expected)}`));
    expect(fields).toEqual([['segment=1'], ['u=1/3'], ['b0=2', 'b1=-4'], ['p=0']]);
    const after = exerciseTrace({ ...worked, t: 6, options: { ...worked.options, extrapolation: 'extrapolate' } });
    expect(after.steps[0].fields.map((f) => `${f.name}=${String(f.expected)}`)).toEqual(['segment=1', 'region=after', 'rule=extrapolate']);
    expect(after.steps[3].fields[0]!.expected.toString()).toBe('-6');
  });
});

describe('progress storage', () => {
  const answered = () => {
    let progress = emptyProgress(7, 1, 2);
    for (const f of FIELDS) progress = recordAnswer(progress, 0, f, 'x', 'correct');
    return progress;
  };

  it('round-trips through its encoding', () => {
    const progress = recordHint(answered(), 1, 'u');
    expect(decodeProgress(encodeProgress(progress), 7, 1, 2)).toEqual({ progress, note: null });
  });

  it('nothing stored gives a fresh record without a note', () => {
    expect(decodeProgress(null, 7, 1, 2)).toEqual({ progress: emptyProgress(7, 1, 2), note: null });
  });

  it.each([
    ['{not json', 'it could not be read (not JSON)'],
    ['[]', 'it is not a record'],
    ['{"version":0,"seed":7}', 'it is from version 0 (this page reads version 1)'],
    ['{"seed":7}', 'it has no version'],
    ['{"version":1,"seed":7,"level":1,"count":2,"current":0,"exercises":[{}]}', 'its exercise list does not match its count'],
    ['{"version":1,"seed":7,"level":1,"count":1,"current":0,"exercises":[{"u":{"given":"1/3","verdict":"great","attempts":1,"hints":0}}]}', 'exercise 0: field u: an unknown verdict'],
    ['{"version":1,"seed":7,"level":1,"count":1,"current":0,"exercises":[{"q":{}}]}', 'exercise 0: an unknown field "q"'],
    ['{"version":1,"seed":8,"level":1,"count":1,"current":0,"exercises":[{}]}', 'it belongs to exercise 8 at level 1'],
  ])('corrupt or old data %s is set aside with a note: %s', (stored, why) => {
    expect(decodeProgress(stored, 7, 1, 1)).toEqual({ progress: emptyProgress(7, 1, 1), note: `Saved progress was set aside because ${why}; starting afresh.` });
  });

  it('another count keeps the exercises both share', () => {
    const { progress } = decodeProgress(encodeProgress(answered()), 7, 1, 3);
    expect(progress.exercises).toHaveLength(3);
    expect(progress.exercises[0]).toEqual(answered().exercises[0]);
  });

  it('outcomes and score: right first time, right after a wrong answer or hint, revealed', () => {
    const first = answered();
    expect(outcomeOf(first.exercises[0]!, FIELDS)).toBe('first-time');
    expect(outcomeOf(first.exercises[1]!, FIELDS)).toBeNull();
    const retried = recordAnswer(recordAnswer(first, 1, 'u', '2/3', 'incorrect'), 1, 'u', '1/3', 'correct');
    let both = retried;
    for (const f of FIELDS.filter((f) => f !== 'u')) both = recordAnswer(both, 1, f, 'x', 'correct');
    expect(outcomeOf(both.exercises[1]!, FIELDS)).toBe('after-hints');
    const revealed = recordHint(recordHint(recordHint(both, 1, 'p'), 1, 'p'), 1, 'p');
    expect(revealed.exercises[1]!.p!.verdict).toBe('revealed');
    expect(scoreOf(revealed, [worked, worked])).toEqual({ firstTime: 1, afterHints: 0, revealed: 1, done: 2, total: 2 });
  });
});
