import { describe, expect, it } from 'vitest';
import { parseState } from '../../src/model/parse';
import { embedSnippets, TEST_CASE_KEYS, testCaseText } from '../../src/demo/share';
import { DEFAULT_STATE, statesEqual } from '../../src/model/state';

const PAGE = 'https://course.example/spline/index.html?old=1#x';

describe('embedSnippets', () => {
  it('gives the page URL, the element snippet and the iframe snippet for the worked example', () => {
    const s = embedSnippets(DEFAULT_STATE, PAGE);
    expect(s.pageUrl).toBe('https://course.example/spline/index.html?keys=0:0,2:2,5:-4&interpolation=linear&extrapolation=clamp&t=3&step=1');
    expect(s.elementSnippet).toBe(
      '<script type="module" src="https://course.example/spline/spline-lookup.js"></script>\n' +
        '<spline-lookup keys="0:0,2:2,5:-4" interpolation="linear" extrapolation="clamp" t="3" step="1"></spline-lookup>',
    );
    expect(s.iframeSnippet).toBe(
      '<iframe src="https://course.example/spline/embed.html?keys=0:0,2:2,5:-4&amp;interpolation=linear&amp;extrapolation=clamp&amp;t=3&amp;step=1" ' +
        'title="Spline lookup figure" width="640" height="560" loading="lazy"></iframe>',
    );
  });

  it('round-trips: the snippet attributes parse back to the same state', () => {
    const state = { ...DEFAULT_STATE, keys: { kind: 'uniform', values: [1, 3, 2], start: 0.5, dt: 2 }, interpolation: 'catmull-rom', t: 2, step: 3 } as const;
    const s = embedSnippets(state, PAGE);
    const attrs = new Map([...s.elementSnippet.matchAll(/ (\w+)="([^"]*)"/g)].filter((m) => m[1] !== 'src').map((m) => [m[1]!, m[2]!]));
    const back = parseState((n) => attrs.get(n) ?? null);
    expect(back.errors).toEqual([]);
    expect(statesEqual(back.state, state)).toBe(true);
    const frame = new URL(/src="([^"]*)"/.exec(s.iframeSnippet)![1]!.replace(/&amp;/g, '&'));
    expect(statesEqual(parseState((n) => frame.searchParams.get(n)).state, state)).toBe(true);
  });

  it('contains no style attribute, which a strict CSP on the course page would block', () => {
    const s = embedSnippets(DEFAULT_STATE, PAGE);
    expect(s.elementSnippet + s.iframeSnippet).not.toMatch(/style=|on\w+=/);
  });
});

describe('testCaseText ("Test case" in the Share dialog)', () => {
  it('the worked example as an it() block: segment 1, u = 1/3, p₁ = 2, p₂ = −4, p(3) = 0', () => {
    const block = testCaseText(DEFAULT_STATE);
    expect(block).toMatch(/^it\("keys 0:0, 2:2, 5:-4, linear, clamp: p\(3\) = 0"/);
    for (const line of ['expect(step.segment).toBe(1);', 'expect(step.u).toBeCloseTo(1 / 3, 9);', 'expect(step.controls[0]).toBeCloseTo(2, 9);',
      'expect(step.controls[1]).toBeCloseTo(-4, 9);', 'expect(evaluate(keys, t, options)).toBeCloseTo(0, 9);']) expect(block).toContain(line);
  });

  it(`past ${TEST_CASE_KEYS} keys, a note instead of a wall of numbers`, () => {
    const values = Array.from({ length: TEST_CASE_KEYS + 1 }, (_, i) => i % 3);
    const text = testCaseText({ ...DEFAULT_STATE, keys: { kind: 'uniform', values, start: 0, dt: 1 }, t: 2 });
    expect(text).toBe(`// A test case is offered for up to ${TEST_CASE_KEYS} keys; this state has ${TEST_CASE_KEYS + 1}.`);
  });

  it('beyond the lecture’s lookup (natural, a tangent rule), a note saying what test cases cover instead of a case the math would refuse', () => {
    expect(testCaseText({ ...DEFAULT_STATE, interpolation: 'natural', tangents: 'monotone' })).toBe(
      "// No test case for this state: test cases, like the exercises, cover linear and Catmull-Rom with the lecture's or time-scaled tangents, clamped or extrapolated (interpolation natural is for exploring).",
    );
    expect(testCaseText({ ...DEFAULT_STATE, interpolation: 'catmull-rom', tangents: 'flat' })).toContain('(tangents flat is for exploring)');
  });
});
