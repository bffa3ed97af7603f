import { readFileSync } from 'node:fs';
import { dirname, join, resolve } from 'node:path';
import { gzipSync } from 'node:zlib';
import { describe, expect, it } from 'vitest';

/**
 * Page weight (issues 6 and 12): the demo's JavaScript and the one-file embed in gzip (level 9),
 * math typesetting included, and the embed shipped fully minified. Runs in the browser project,
 * whose global setup has just built dist/ (the site, then dist/spline-lookup.js).
 */
const DIST = resolve(import.meta.dirname, '../../dist');
// Issue 12 asks for 45 KB each, not met yet: these hold today's size against growth. 52.1 and
// 53.4 KB with Present mode, the other out-of-range rule and the Share dialog's test case; then
// 55.4 and 56.7 KB with issue 15's math (natural and B-spline schemes, cycles: +3.3 KB), which
// createSpline reaches, so the figure carries it before its menus offer it.
const DEMO_BUDGET = 56 * 1024;
const EMBED_BUDGET = 57 * 1024;

const gzip = (file: string) => gzipSync(readFileSync(file), { level: 9 }).length;
const kb = (bytes: number) => `${(bytes / 1024).toFixed(1)} KB`;

/** Every .js file a page loads: its module scripts and modulepreloads, then their static and dynamic imports. */
function scriptsOf(html: string): string[] {
  const page = readFileSync(html, 'utf8');
  const found = new Set<string>();
  const queue: string[] = [];
  const add = (from: string, ref: string) => {
    if (!ref.endsWith('.js') || /^[a-z]+:/i.test(ref)) return;
    const file = resolve(dirname(from), ref);
    if (!found.has(file)) {
      found.add(file);
      queue.push(file);
    }
  };
  for (const m of page.matchAll(/<script\b[^>]*\bsrc="([^"]+)"/g)) add(html, m[1]!);
  for (const m of page.matchAll(/<link\b[^>]*\brel="modulepreload"[^>]*\bhref="([^"]+)"/g)) add(html, m[1]!);
  while (queue.length > 0) {
    const file = queue.shift()!;
    const code = readFileSync(file, 'utf8');
    for (const m of code.matchAll(/(?:\bfrom\s*|\bimport\s*\(?\s*)["'](\.{1,2}\/[^"']+\.js)["']/g)) add(file, m[1]!);
  }
  return [...found];
}

describe('size budgets (gzip -9)', () => {
  it(`the demo's JavaScript (index.html and every chunk it loads) is at most ${kb(DEMO_BUDGET)}`, () => {
    const files = scriptsOf(join(DIST, 'index.html'));
    expect(files.length).toBeGreaterThan(0);
    const sizes = files.map((f) => ({ file: f.slice(DIST.length + 1), gzip: gzip(f) }));
    const total = sizes.reduce((s, f) => s + f.gzip, 0);
    console.log(`demo JS: ${sizes.map((s) => `${s.file} ${kb(s.gzip)}`).join(', ')}; total ${kb(total)} gzip (budget ${kb(DEMO_BUDGET)})`);
    expect(total).toBeLessThanOrEqual(DEMO_BUDGET);
  });

  it(`dist/spline-lookup.js is at most ${kb(EMBED_BUDGET)}`, () => {
    const size = gzip(join(DIST, 'spline-lookup.js'));
    console.log(`dist/spline-lookup.js: ${kb(size)} gzip (budget ${kb(EMBED_BUDGET)})`);
    expect(size).toBeLessThanOrEqual(EMBED_BUDGET);
  });

  it('dist/spline-lookup.js is fully minified: no source comments, no indented lines, a handful of lines', () => {
    const code = readFileSync(join(DIST, 'spline-lookup.js'), 'utf8');
    // Vite's library mode keeps whitespace and `// src/...` region comments in ES output unless told otherwise.
    expect(code).not.toMatch(/^\s*\/\/\s*(src|node_modules)\//m);
    expect(code).not.toMatch(/\/\*\*/);
    expect(code.match(/^[ \t]+\S/gm) ?? []).toEqual([]);
    // What newlines remain are inside template literals (joined messages): a few, not one per statement.
    expect(code.split('\n').length).toBeLessThan(20);
  });
});
