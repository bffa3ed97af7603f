import type { Level } from '../model/exercise/generate.ts';
import { LEVELS, MAX_COUNT } from '../model/exercise/generate.ts';

/** What the command line asks for: a fixtures file, a Vitest file, or the usage text. */
export type Command =
  | { readonly command: 'fixtures'; readonly seed: number; readonly count: number; readonly level: Level | null }
  | {
      readonly command: 'test-file';
      readonly seed: number;
      readonly count: number;
      readonly level: Level | null;
      readonly importPath: string;
      readonly out: string | null;
    }
  | { readonly command: 'help' };

export const DEFAULT_SEED = 1;
/** Ten cases of each level by default: every kind of exercise, a few times over. */
export const DEFAULT_CASES = 30;

export const USAGE = `spline-lookup: exact test cases for your own spline code (the lecture's four-step lookup)

Usage:
  spline-lookup fixtures [--seed N] [--count N] [--level 1|2|3]
      Writes the cases as JSON to standard output: keys, options, t and the exact expected
      region, segment, u, controls and p (fractions as strings: "1/3", "-4", "10/27").
  spline-lookup test-file --import ./my-spline.js [--seed N] [--count N] [--level 1|2|3] [--out FILE]
      Writes a Vitest file that checks your evaluate(keys, t, options) (and lookup, if your
      module exports it) against every case; --import is written as given, relative to the
      test file. Without --out it goes to standard output.

Defaults: --seed ${DEFAULT_SEED}, --count ${DEFAULT_CASES}, all three levels in turn.
`;

export type Parsed = { ok: true; command: Command } | { ok: false; message: string };

function whole(name: string, text: string | undefined, min: number, max: number): number | string {
  if (text === undefined || !/^-?\d+$/.test(text)) return `--${name} needs a whole number, got ${text === undefined ? 'nothing' : JSON.stringify(text)}`;
  const n = Number(text);
  return Number.isSafeInteger(n) && n >= min && n <= max ? n : `--${name} must be from ${min} to ${max}, got ${text}`;
}

/** Read `argv` (without node and the script). Never throws; a problem comes back as a message. */
export function parseArgs(argv: readonly string[]): Parsed {
  const [command, ...rest] = argv;
  if (command === undefined || command === '--help' || command === '-h' || command === 'help') return { ok: true, command: { command: 'help' } };
  if (command !== 'fixtures' && command !== 'test-file') return { ok: false, message: `unknown command ${JSON.stringify(command)} (expected fixtures or test-file)` };
  const flags = new Map<string, string>();
  for (let k = 0; k < rest.length; k += 2) {
    const flag = rest[k]!;
    const allowed = command === 'fixtures' ? ['--seed', '--count', '--level'] : ['--seed', '--count', '--level', '--import', '--out'];
    if (!allowed.includes(flag)) return { ok: false, message: `${command} does not take ${JSON.stringify(flag)} (it takes ${allowed.join(', ')})` };
    const value = rest[k + 1];
    if (value === undefined) return { ok: false, message: `${flag} needs a value` };
    flags.set(flag.slice(2), value);
  }
  const seed = whole('seed', flags.get('seed') ?? String(DEFAULT_SEED), -(2 ** 31), 2 ** 32 - 1);
  const count = whole('count', flags.get('count') ?? String(DEFAULT_CASES), 1, MAX_COUNT);
  const level = flags.has('level') ? whole('level', flags.get('level'), 1, LEVELS.length) : null;
  for (const value of [seed, count, level]) if (typeof value === 'string') return { ok: false, message: value };
  const common = { seed: seed as number, count: count as number, level: level as Level | null };
  if (command === 'fixtures') return { ok: true, command: { command, ...common } };
  const importPath = flags.get('import');
  if (!importPath) return { ok: false, message: 'test-file needs --import with the path of your module, e.g. --import ./my-spline.js' };
  return { ok: true, command: { command, ...common, importPath, out: flags.get('out') ?? null } };
}
