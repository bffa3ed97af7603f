import { describe, expect, it } from 'vitest';
import { Rational } from '../../../src/spline/index.ts';
import { generateExercises, LEVEL_KINDS, type GeneratedExercise, type Level } from '../../../src/model/exercise/generate.ts';
import { prng } from '../../../src/model/exercise/prng.ts';
import { exerciseTrace } from '../../../src/model/exercise/trace.ts';

const SEEDS = Array.from({ length: 200 }, (_, k) => k * 7919 - 300);
const everySet = (level: Level, count = 8) => SEEDS.flatMap((seed) => generateExercises(seed, level, count));

describe('the seeded PRNG', () => {
  it('is mulberry32: seed 0 starts 0.26642920868471265 (2^32 · that = 1144304738, the reference implementation’s first output)', () => {
    expect(prng(0)()).toBe(1144304738 / 2 ** 32);
  });
});

describe('generated exercises', () => {
  it('the same seed gives the same set; another seed or level another', () => {
    expect(generateExercises(7, 3, 5)).toEqual(generateExercises(7, 3, 5));
    expect(generateExercises(7, 3, 5)).not.toEqual(generateExercises(8, 3, 5));
    expect(generateExercises(7, 2, 5)).not.toEqual(generateExercises(7, 3, 5));
    expect(generateExercises(7, 1)).toHaveLength(5);
    expect(generateExercises(7, 1, 3)).toEqual(generateExercises(7, 1, 5).slice(0, 3));
  });

  it.each([1, 2, 3] as const)('level %i: small integer keys, t a short decimal, u with a denominator of at most 6', (level) => {
    for (const ex of everySet(level)) {
      expect(ex.keys.length).toBeGreaterThanOrEqual(3);
      expect(ex.keys.length).toBeLessThanOrEqual(5);
      for (const k of ex.keys) {
        expect(Number.isInteger(k.t) && Number.isInteger(k.p) && Math.abs(k.p) <= 6).toBe(true);
      }
      expect(100n % Rational.from(ex.t).den).toBe(0n);
      const { u } = exerciseTrace(ex).lookup;
      expect(u.den <= 6n).toBe(true);
    }
  });

  const regionOf = (ex: GeneratedExercise) => exerciseTrace(ex).lookup;

  it('level 1: linear, t strictly inside a segment', () => {
    for (const ex of everySet(1)) {
      expect(ex.options.interpolation).toBe('linear');
      const { region, u } = regionOf(ex);
      expect(region).toBe('inside');
      expect(u.sign() > 0 && u.compare(Rational.of(1n)) < 0).toBe(true);
    }
  });

  it('level 2: Catmull-Rom at uniform times, an interior segment inside, or t outside with clamp', () => {
    const kinds = new Set<string>();
    for (const ex of everySet(2)) {
      kinds.add(ex.kind);
      expect(ex.options).toEqual({ interpolation: 'catmull-rom', extrapolation: 'clamp', tangents: 'uniform' });
      const spans = new Set(ex.keys.slice(1).map((k, i) => k.t - ex.keys[i]!.t));
      expect(spans.size).toBe(1);
      const { region, segment } = regionOf(ex);
      if (ex.kind === 'interior') {
        expect(region).toBe('inside');
        expect(segment > 0 && segment < ex.keys.length - 2).toBe(true);
      } else expect(region).not.toBe('inside');
    }
    expect([...kinds].sort()).toEqual(['clamp', 'interior']);
  });

  it('level 3: Catmull-Rom end segments, extrapolation, t on a key, uneven times with time-scaled tangents', () => {
    for (const ex of everySet(3)) {
      expect(ex.options.interpolation).toBe('catmull-rom');
      const { region, segment } = regionOf(ex);
      const last = ex.keys.length - 2;
      const spans = new Set(ex.keys.slice(1).map((k, i) => k.t - ex.keys[i]!.t));
      switch (ex.kind) {
        case 'end-segment':
          expect(region === 'inside' && (segment === 0 || segment === last)).toBe(true);
          break;
        case 'extrapolate':
          expect(region !== 'inside' && ex.options.extrapolation === 'extrapolate').toBe(true);
          break;
        case 'on-key':
          expect(ex.keys.slice(1).some((k) => k.t === ex.t)).toBe(true);
          break;
        case 'time-scaled':
          expect(ex.options.tangents).toBe('time-scaled');
          expect(spans.size).toBeGreaterThan(1);
          break;
        default:
          throw new Error(`level 3 made a ${ex.kind} exercise`);
      }
    }
  });

  it.each([2, 3] as const)('level %i: any run of as many exercises as the level has kinds practises every kind', (level) => {
    for (const seed of SEEDS.slice(0, 50)) {
      const kinds = generateExercises(seed, level, LEVEL_KINDS[level].length).map((e) => e.kind);
      expect(new Set(kinds)).toEqual(new Set(LEVEL_KINDS[level]));
    }
  });

  it('refuses a seed, level or count it cannot use', () => {
    expect(() => generateExercises(1.5, 1)).toThrow('exercise: the seed 1.5 is not a whole number');
    expect(() => generateExercises(1, 4 as Level)).toThrow('level: 4 is not 1, 2 or 3');
    expect(() => generateExercises(1, 1, 0)).toThrow('count: 0 is not a whole number from 1 to 1000');
  });
});
