import { resolve } from 'node:path';
import { ESLint } from 'eslint';
import { describe, expect, it, vi } from 'vitest';

// The type-aware rules load the whole TypeScript project on the first lint: under a loaded
// machine that alone has taken ~60 s.
vi.setConfig({ testTimeout: 180_000 });

/**
 * Issue 7: no user-supplied string reaches innerHTML, outerHTML, insertAdjacentHTML, eval,
 * Function or an inline event handler, and the lint rule says so. These tests prove the rules
 * in eslint.config.js fire on each sink, and that src/ passes them.
 */
const root = resolve(import.meta.dirname, '../..');
const eslint = new ESLint({ cwd: root });

async function errorsFor(code: string): Promise<string[]> {
  const [result] = await eslint.lintText(code, { filePath: resolve(root, 'src/view/lint-probe.ts') });
  return result!.messages.filter((m) => m.severity === 2).map((m) => `${m.ruleId}: ${m.message}`);
}

const SINKS: [string, string, RegExp][] = [
  ['innerHTML', 'export function f(el: HTMLElement, x: string) { el.innerHTML = x; }', /no-restricted-syntax.*innerHTML/],
  ['innerHTML +=', 'export function f(el: HTMLElement, x: string) { el.innerHTML += x; }', /no-restricted-syntax.*innerHTML/],
  ['computed innerHTML', "export function f(el: HTMLElement, x: string) { el['innerHTML'] = x; }", /no-restricted-syntax.*innerHTML/],
  ['outerHTML', 'export function f(el: HTMLElement, x: string) { el.outerHTML = x; }', /no-restricted-syntax.*outerHTML/],
  ['insertAdjacentHTML', "export function f(el: HTMLElement, x: string) { el.insertAdjacentHTML('beforeend', x); }", /insertAdjacentHTML/],
  ['createContextualFragment', 'export function f(r: Range, x: string) { return r.createContextualFragment(x); }', /parse HTML/],
  ['DOMParser', "export function f(x: string) { return new DOMParser().parseFromString(x, 'text/html'); }", /parse HTML/],
  ['document.write', 'export function f(x: string) { document.write(x); }', /document\.write/],
  ['eval', 'export function f(x: string) { return eval(x); }', /no-eval/],
  ['new Function', "export function f(x: string) { return new Function('a', x); }", /no-new-func/],
  ['Function()', "export function f(x: string) { return Function('a', x); }", /no-new-func/],
  ['setTimeout(string)', "export function f(x: string) { setTimeout('run(' + x + ')', 1); }", /implied-eval/],
  ['inline handler attribute', "export function f(el: Element, x: string) { el.setAttribute('onclick', x); }", /inline event handlers/],
  ['inline handler attribute, upper case', "export function f(el: Element, x: string) { el.setAttribute('ONLOAD', x); }", /inline event handlers/],
  ['style attribute', "export function f(el: Element, x: string) { el.setAttribute('style', x); }", /style attributes/],
  // eslint-disable-next-line no-script-url -- the snippet the rule must report
  ['javascript: URL', "export const href = 'javascript:alert(1)';", /no-script-url/],
];

/** Item 5 of "In front of a hall": a D3 selection (or any object) in a template reads "[object Object]". */
const OBJECT_TEXT: [string, string, RegExp][] = [
  [
    'a selection in a template',
    "import { select } from 'd3-selection';\nexport function f(e: Element) { const name = select(e); return `${name}: 0 degrees`; }",
    /restrict-template-expressions/,
  ],
  ['an object in String()', 'export function f(o: { a: number }) { return String(o); }', /no-base-to-string/],
  ['an object joined into text', "export function f(o: { a: number }) { return 'At ' + o; }", /no-base-to-string|restrict-plus-operands/],
];

describe('the lint rules against HTML and code sinks (eslint.config.js)', () => {
  for (const [name, code, expected] of OBJECT_TEXT) {
    it(`reports ${name}`, async () => {
      const errors = await errorsFor(code);
      expect(errors.some((e) => expected.test(e)), errors.join('\n')).toBe(true);
    });
  }

  it('allows numbers and strings in templates', async () => {
    expect(await errorsFor('export function f(t: number, s: string) { return `At t = ${t}: ${s}`; }')).toEqual([]);
  });

  for (const [name, code, expected] of SINKS) {
    it(`reports ${name}`, async () => {
      const errors = await errorsFor(code);
      expect(errors.some((e) => expected.test(e)), errors.join('\n')).toBe(true);
    });
  }

  it('allows the safe ways: createElement, textContent, addEventListener, style.setProperty', async () => {
    const code = [
      'export function f(parent: HTMLElement, x: string) {',
      "  const p = document.createElement('p');",
      '  p.textContent = x;',
      "  p.setAttribute('aria-label', x);",
      "  p.addEventListener('click', () => undefined);",
      "  p.style.setProperty('max-height', '10px');",
      '  parent.append(p);',
      '}',
    ].join('\n');
    expect(await errorsFor(code)).toEqual([]);
  });

  it('src/ passes them', async () => {
    const results = await eslint.lintFiles(['src']);
    const errors = results.flatMap((r) => r.messages.filter((m) => m.severity === 2).map((m) => `${r.filePath}:${m.line} ${m.ruleId}: ${m.message}`));
    expect(results.length).toBeGreaterThan(20);
    expect(errors).toEqual([]);
  });
});
