/**
 * The one error type the math module throws. `key` is the index of the offending key when
 * there is one, so a caller can point at the right row of a key table.
 */
export class SplineError extends Error {
  readonly key: number | undefined;

  constructor(message: string, key?: number) {
    super(message);
    this.name = 'SplineError';
    this.key = key;
  }
}

export function requireFinite(name: string, x: number): void {
  if (!Number.isFinite(x)) {
    throw new SplineError(`${name} must be a finite number, got ${String(x)}`);
  }
}

/** A value as an error message shows it: a number as it prints (NaN too), else as JSON writes it, else as a string (a function, a symbol). */
export function shown(value: unknown): string {
  return typeof value === 'number' ? String(value) : (JSON.stringify(value) ?? String(value));
}

export function requireSegment(segment: number, segmentCount: number): void {
  if (!Number.isInteger(segment) || segment < 0 || segment >= segmentCount) {
    throw new SplineError(`segment ${String(segment)} does not exist: this spline has segments 0 to ${segmentCount - 1}`);
  }
}
