import { describe, expect, it } from 'vitest';
import { parseState, serializeState } from '../../../src/model/parse.ts';
import { serializeExerciseParams } from '../../../src/model/exercise/params.ts';
import { parseExerciseParams } from '../../../src/model/exercise/from-state.ts';
import { answeredSteps, emptyProgress, exerciseOf, exerciseTrace, recordAnswer, recordHint, stateOfExercise, type Exercise } from '../../../src/model/exercise/index.ts';
import { DEFAULT_STATE } from '../../../src/model/state.ts';
import { WORKED_KEYS } from '../../support/lecture.ts';

const params = (query: string) => {
  const p = new URLSearchParams(query);
  return parseExerciseParams((name) => p.get(name));
};

describe('mode and exercise set in the URL (the one parser)', () => {
  it('explore without anything; exercise with the state’s own exercise; a set with its defaults', () => {
    expect(params('')).toEqual({ mode: 'explore', set: null, errors: [] });
    expect(params('mode=exercise')).toEqual({ mode: 'exercise', set: null, errors: [] });
    expect(params('mode=Exercise&exercise=7')).toEqual({ mode: 'exercise', set: { seed: 7, level: 1, count: 5 }, errors: [] });
    expect(params('mode=exercise&exercise=-3&level=3&count=12').set).toEqual({ seed: -3, level: 3, count: 12 });
  });

  it('bad values take their default and say what is wrong, in the state parser’s words', () => {
    expect(params('mode=quiz').errors).toEqual([{ param: 'mode', message: 'mode: "quiz" is not one of explore, exercise, worksheet' }]);
    expect(params('mode=exercise&exercise=1.5').errors[0]!.message).toBe('exercise: 1.5 is not allowed; expected a whole number like 7 (the seed of an exercise set)');
    expect(params('exercise=7&level=4')).toMatchObject({ set: { seed: 7, level: 1 }, errors: [{ param: 'level', message: 'level: 4 is not allowed; expected a whole number from 1 to 3 (the exercise level)' }] });
    expect(params('exercise=7&count=0').errors[0]!.message).toBe('count: 0 is not allowed; expected a whole number from 1 to 1000 (how many exercises)');
    expect(params('level=2').errors).toEqual([{ param: 'level', message: 'level: ignored, because there is no exercise=<seed> to generate a set from' }]);
  });

  it('an exercise of the figure’s own state is one the exercises teach; the other schemes, rules and cycles stay explore, with why', () => {
    const withState = (query: string) => {
      const p = new URLSearchParams(query);
      return parseExerciseParams((name) => p.get(name), parseState((name) => p.get(name)).state);
    };
    expect(withState('mode=exercise&interpolation=catmull-rom&tangents=time-scaled&extrapolation=extrapolate')).toEqual({ mode: 'exercise', set: null, errors: [] });
    const natural = withState('mode=exercise&interpolation=natural');
    expect(natural.mode).toBe('explore');
    expect(natural.errors).toEqual([{
      param: 'mode',
      message: "mode: exercises cover linear and Catmull-Rom with the lecture's or time-scaled tangents, clamped or extrapolated; interpolation natural is for exploring: showing the figure",
    }]);
    expect(withState('mode=worksheet&interpolation=catmull-rom&tangents=monotone&extrapolation=loop').errors[0]!.message).toContain('extrapolation loop, tangents monotone is for exploring');
    expect(withState('mode=exercise&keys=0:0,2:2~constant,5:-4').errors[0]!.message).toContain('a key’s own mode is for exploring');
    // A generated set does not use the figure's state.
    expect(withState('mode=exercise&exercise=7&interpolation=natural')).toMatchObject({ mode: 'exercise', errors: [] });
  });

  it('writes back what it reads', () => {
    const query = serializeExerciseParams('exercise', { seed: 7, level: 3, count: 4 });
    expect(query).toBe('mode=exercise&exercise=7&level=3&count=4');
    expect(params(query)).toEqual({ mode: 'exercise', set: { seed: 7, level: 3, count: 4 }, errors: [] });
    expect(serializeExerciseParams('explore', null)).toBe('');
  });

  it('leaves the state’s own parameters alone: the figure’s state reads the same with or without them', () => {
    const q = 'keys=0:0,2:2,5:-4&t=3';
    const p = new URLSearchParams(q);
    const withMode = new URLSearchParams(`${q}&mode=exercise&exercise=7`);
    expect(serializeState(parseState((n) => withMode.get(n)).state)).toBe(serializeState(parseState((n) => p.get(n)).state));
  });
});

describe('the exercise as the figure’s state, and back', () => {
  const worked: Exercise = { keys: WORKED_KEYS, t: 3, options: { interpolation: 'linear', extrapolation: 'clamp', tangents: 'uniform' } };
  it('stateOfExercise is explicit keys, the options, t, step 1 and no views; exerciseOf gives the exercise back', () => {
    const state = stateOfExercise(worked);
    expect(state).toEqual({ ...DEFAULT_STATE, keys: { kind: 'explicit', keys: WORKED_KEYS }, t: 3, step: 1, views: [] });
    expect(exerciseOf(state)).toEqual(worked);
  });
});

describe('answeredSteps: how far the plot may draw', () => {
  // The worked example: step 1 segment, 2 u, 3 b0 b1, 4 p.
  const trace = exerciseTrace({ keys: WORKED_KEYS, t: 3, options: { interpolation: 'linear', extrapolation: 'clamp', tangents: 'uniform' } });
  it('counts the steps from 1 whose every field is right or revealed; a wrong answer keeps a step open', () => {
    let p = emptyProgress(1, 1, 1);
    const at = () => answeredSteps(trace, p.exercises[0]!);
    expect(at()).toBe(0);
    p = recordAnswer(p, 0, 'u', '1/3', 'correct');
    expect(at()).toBe(0); // step 2 right, step 1 not yet: nothing drawn
    p = recordAnswer(p, 0, 'segment', '0', 'incorrect');
    expect(at()).toBe(0);
    p = recordAnswer(p, 0, 'segment', '1', 'correct');
    expect(at()).toBe(2);
    p = recordAnswer(p, 0, 'b0', '2', 'correct');
    p = recordAnswer(p, 0, 'b1', '-3', 'incorrect');
    expect(at()).toBe(2); // b1 still wrong
    for (let k = 0; k < 3; k++) p = recordHint(p, 0, 'b1');
    expect(at()).toBe(3); // b1 revealed
    p = recordAnswer(p, 0, 'p', '0', 'correct');
    expect(at()).toBe(4);
  });
});
