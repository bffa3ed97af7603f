import { SplineError } from './errors.ts';
import type { SplineOptions } from './types.ts';

const CHOICES = {
  interpolation: ['catmull-rom', 'linear'],
  extrapolation: ['clamp', 'extrapolate'],
  tangents: ['uniform', 'time-scaled'],
} as const;

/** The options with their defaults filled in (the first choice of each), or a SplineError. */
export function resolveOptions(options: SplineOptions | undefined): Readonly<Required<SplineOptions>> {
  if (options !== undefined && (options === null || typeof options !== 'object')) {
    throw new SplineError(`options must be an object, got ${String(options)}`);
  }
  const resolved: Record<string, string> = {};
  for (const [name, allowed] of Object.entries(CHOICES)) {
    const value: unknown = options?.[name as keyof SplineOptions];
    if (value === undefined) {
      resolved[name] = allowed[0];
    } else if ((allowed as readonly unknown[]).includes(value)) {
      resolved[name] = value as string;
    } else {
      throw new SplineError(`${name} must be ${allowed.map((a) => `'${a}'`).join(' or ')}, got ${JSON.stringify(value) ?? String(value)}`);
    }
  }
  return Object.freeze(resolved) as Readonly<Required<SplineOptions>>;
}
