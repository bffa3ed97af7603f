import { execFileSync } from 'node:child_process';
import { mkdtempSync, readdirSync, readFileSync, rmSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join, posix, resolve } from 'node:path';
import { afterAll, beforeAll, describe, expect, it } from 'vitest';

/**
 * The package as a course author gets it: `npm pack`, then `npm install <tgz>` into an empty
 * project with no network (the package has no dependencies), then plain Node and plain tsc.
 */
const root = resolve(import.meta.dirname, '../..');
const npm = process.platform === 'win32' ? 'npm.cmd' : 'npm';
let work: string;
let project: string;
let files: string[];

const run = (cmd: string, args: string[], cwd: string) =>
  execFileSync(cmd, args, { cwd, encoding: 'utf8', stdio: ['ignore', 'pipe', 'pipe'], env: { ...process.env, npm_config_fund: 'false' } });

beforeAll(() => {
  work = mkdtempSync(join(tmpdir(), 'spline-pack-'));
  // Only lib/ is rebuilt here; dist/ (served to the browser tests) is left alone.
  run(npm, ['run', 'build:lib', '--silent'], root);
  const packed = JSON.parse(run(npm, ['pack', '--json', '--ignore-scripts', '--pack-destination', work], root)) as {
    filename: string;
    files: { path: string }[];
  }[];
  files = packed[0]!.files.map((f) => f.path);
  project = join(work, 'course');
  execFileSync('mkdir', ['-p', project]);
  writeFileSync(join(project, 'package.json'), JSON.stringify({ name: 'course', private: true, type: 'module' }));
  run(npm, ['install', join(work, packed[0]!.filename), '--offline', '--no-audit', '--no-fund', '--ignore-scripts'], project);
}, 120_000);

afterAll(() => rmSync(work, { recursive: true, force: true }));

describe('the packed library', () => {
  it('holds the math, the element, the embed with its chunks and the one-file embed, and needs no dependencies', () => {
    expect(files).toContain('lib/spline/index.js');
    expect(files).toContain('lib/spline/index.d.ts');
    expect(files).toContain('lib/embed/spline-lookup-element.js');
    expect(files).toContain('lib/embed/define.d.ts');
    expect(files.some((f) => f.startsWith('src/') || f.startsWith('tests/'))).toBe(false);
    // Both embeds to copy: the entry with its folder of chunks, and the one file.
    expect(files).toContain('dist/spline-lookup.js');
    expect(files).toContain('dist/spline-lookup.single.js');
    // Every file the embeds and the element import is in the package (their chunks are hashed: found by reading them).
    const installed = join(project, 'node_modules/spline-lookup');
    const imports = (file: string) =>
      [...readFileSync(join(installed, file), 'utf8').matchAll(/(?:\bfrom\s*|\bimport\s*\(?\s*)["'`](\.{1,2}\/[^"'`]+\.js)["'`]/g)].map((m) => posix.join(posix.dirname(file), m[1]!));
    const reached = new Set<string>();
    const todo = ['dist/spline-lookup.js', 'dist/spline-lookup.single.js', 'lib/embed/define.js'];
    for (let file = todo.pop(); file !== undefined; file = todo.pop()) {
      if (reached.has(file)) continue;
      reached.add(file);
      todo.push(...imports(file));
    }
    // And the CSS file dist/spline-lookup.js fetches from beside itself (new URL(…, import.meta.url)).
    const css = [...readFileSync(join(installed, 'dist/spline-lookup.js'), 'utf8').matchAll(/["'`](\.\/spline-lookup\/[^"'`]+\.css)["'`]/g)].map((m) => posix.join('dist', m[1]!));
    expect(css).toEqual([expect.stringMatching(/^dist\/spline-lookup\/spline-lookup-[\w-]{8}\.css$/)]);
    for (const file of css) reached.add(file);
    for (const file of reached) expect(files, file).toContain(file);
    const chunks = (dir: string) => files.filter((f) => f.startsWith(dir));
    expect(chunks('dist/spline-lookup/').length).toBeGreaterThan(0);
    expect(chunks('lib/embed/parts/').length).toBeGreaterThan(0);
    expect([...reached].filter((f) => f.startsWith('dist/spline-lookup/')).sort()).toEqual(chunks('dist/spline-lookup/').sort());
    expect([...reached].filter((f) => f.startsWith('lib/embed/parts/')).sort()).toEqual(chunks('lib/embed/parts/').sort());
    expect(readdirSync(join(project, 'node_modules')).filter((n) => !n.startsWith('.'))).toEqual(['spline-lookup']);
  });

  it('evaluates the worked example in a plain Node ESM script', () => {
    writeFileSync(
      join(project, 'check.mjs'),
      [
        "import { createSpline, SplineError } from 'spline-lookup';",
        "const keys = [{ t: 0, p: 0 }, { t: 2, p: 2 }, { t: 5, p: -4 }];",
        "const linear = createSpline(keys, { interpolation: 'linear' });",
        "const cr = createSpline(keys, { interpolation: 'catmull-rom' });",
        "let error = null;",
        "try { createSpline([{ t: 1, p: 0 }, { t: 1, p: 1 }]); } catch (e) { error = e instanceof SplineError; }",
        "console.log(JSON.stringify({ linear: linear.evaluate(3), u: linear.lookup(3).u, cr: cr.evaluate(3), error }));",
      ].join('\n'),
    );
    const out = JSON.parse(run(process.execPath, ['check.mjs'], project)) as { linear: number; u: number; cr: number; error: boolean };
    expect(out.linear).toBeCloseTo(0, 12);
    expect(out.u).toBeCloseTo(1 / 3, 12);
    expect(out.cr).toBeCloseTo(10 / 27, 12);
    expect(out.error).toBe(true);
  });

  it('type-checks a course script against the published types, element tag map included', () => {
    writeFileSync(
      join(project, 'tsconfig.json'),
      JSON.stringify({
        compilerOptions: { target: 'ES2022', module: 'NodeNext', moduleResolution: 'NodeNext', strict: true, noEmit: true, lib: ['ES2022', 'DOM'], skipLibCheck: false, types: [] },
        files: ['course.ts', 'page.ts'],
      }),
    );
    writeFileSync(
      join(project, 'course.ts'),
      [
        "import { createSpline, type Key, type Spline } from 'spline-lookup';",
        'const keys: Key[] = [{ t: 0, p: 0 }, { t: 4, p: 8 }];',
        "const s: Spline = createSpline(keys, { interpolation: 'linear' });",
        'export const p: number = s.evaluate(1);',
      ].join('\n'),
    );
    writeFileSync(
      join(project, 'page.ts'),
      [
        "import 'spline-lookup/embed/define';",
        "import { SplineLookupElement } from 'spline-lookup/embed';",
        "const el = document.createElement('spline-lookup');",
        'const same: SplineLookupElement = el;',
        "el.addEventListener('spline-change', (e) => { const t: number = e.detail.t; void t; });",
        "el.interpolation = 'catmull-rom';",
        'export const value: number = same.spline.evaluate(el.t);',
      ].join('\n'),
    );
    const tsc = join(root, 'node_modules/typescript/bin/tsc');
    let output = '';
    try {
      run(process.execPath, [tsc, '-p', 'tsconfig.json'], project);
    } catch (error) {
      output = String((error as { stdout?: string }).stdout ?? error);
    }
    expect(output).toBe('');
  });
});
