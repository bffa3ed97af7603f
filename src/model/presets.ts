import { DEFAULT_STATE, type AppState } from './state';

export interface Preset {
  readonly id: string;
  readonly label: string;
  readonly state: AppState;
}

const keys = (pairs: [number, number][]): AppState['keys'] => ({ kind: 'explicit', keys: pairs.map(([t, p]) => ({ t, p })) });

/** Named starting points, in menu order; the first is the lecture's worked example and the default. */
export const PRESETS: readonly Preset[] = [
  { id: 'worked-example', label: 'Worked example: t = 3', state: DEFAULT_STATE },
  {
    id: 'catmull-rom-uniform',
    label: 'Catmull-Rom, uniform times',
    state: { ...DEFAULT_STATE, keys: { kind: 'uniform', values: [1, 3, 2, 4, 3], start: 0, dt: 1 }, interpolation: 'catmull-rom', t: 1.5, step: 3 },
  },
  {
    id: 'angle',
    label: 'Angle over time',
    // A rotation channel in degrees, the notes' first example; the arm view turns by p.
    state: { ...DEFAULT_STATE, keys: keys([[0, 0], [1, 45], [2, 90], [3, 180], [4, 200]]), interpolation: 'catmull-rom', t: 2.5, views: ['arm'] },
  },
  {
    id: 'clamp-vs-extrapolate',
    label: 'Clamp vs extrapolate: t before the first key',
    state: {
      ...DEFAULT_STATE,
      keys: keys([[1, 1], [2, 3], [3, 2], [4, 4]]),
      interpolation: 'catmull-rom',
      extrapolation: 'extrapolate',
      t: 0,
      step: 4,
      views: ['slope'],
    },
  },
  {
    id: 'uneven-times',
    label: 'Uneven key times',
    // Lecture tangents on purpose: the derivative view shows dp/dt jumping at keys 1 and 2.
    state: { ...DEFAULT_STATE, keys: keys([[0, 0], [1, 2], [4, 3], [5, 0]]), interpolation: 'catmull-rom', t: 2.5, views: ['derivative'] },
  },
  {
    id: 'summary-slide',
    label: 'Summary: five schemes on the same keys',
    // The splines unit's summary slide (issue 15): C0 to C2, through the keys or not, local or global.
    state: {
      ...DEFAULT_STATE,
      keys: keys([[0, 0], [1, 2], [2, 1], [3, 3], [4, 0], [5, 1]]),
      interpolation: 'catmull-rom',
      t: 2.5,
      compare: ['linear', 'catmull-rom', 'natural', 'b-spline', 'monotone'],
    },
  },
  {
    id: 'overshoot-lab',
    label: 'Overshoot lab: Catmull-Rom, monotone, auto-clamped',
    // Issue 14's lab: a flat run, a step, a flat run. The lecture's tangents swing below 0 and above 10.
    state: {
      ...DEFAULT_STATE,
      keys: keys([[0, 0], [1, 0], [2, 10], [3, 10]]),
      interpolation: 'catmull-rom',
      t: 0.75,
      compare: ['catmull-rom', 'monotone', 'auto-clamped'],
    },
  },
];

export function presetById(id: string): Preset | undefined {
  return PRESETS.find((p) => p.id === id);
}
