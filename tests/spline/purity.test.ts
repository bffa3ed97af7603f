import { readFileSync, readdirSync } from 'node:fs';
import { join, resolve } from 'node:path';
import { describe, expect, it } from 'vitest';

const dir = resolve(import.meta.dirname, '../../src/spline');

describe('src/spline is pure', () => {
  it('imports nothing outside src/spline and touches no DOM', () => {
    for (const file of readdirSync(dir).filter((f) => f.endsWith('.ts'))) {
      const source = readFileSync(join(dir, file), 'utf8');
      const imports = [...source.matchAll(/from\s+'([^']+)'/g)].map((m) => m[1]);
      for (const path of imports) expect(path, `${file} imports ${path}`).toMatch(/^\.\/[\w-]+\.ts$/);
      expect(source, file).not.toMatch(/\b(document|window|HTMLElement)\b/);
    }
  });
});
