import type { KeyAccess } from './catmull-rom.ts';

/** Linear interpolation is a degree-1 Bezier whose two control points are the keys. */
export function linearControls<T>(keys: KeyAccess<T>, i: number): [T, T] {
  return [keys.p(i), keys.p(i + 1)];
}
