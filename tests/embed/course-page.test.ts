import { readFileSync } from 'node:fs';
import { resolve } from 'node:path';
import { describe, expect, it } from 'vitest';

const page = readFileSync(resolve(import.meta.dirname, '../../public/example-course-page.html'), 'utf8');
const text = page.replace(/<[^>]+>/g, '').replace(/\s+/g, ' ');

describe('the example course page says what the tool shows', () => {
  it('does not claim a continuous velocity for its uneven keys 0, 2, 5', () => {
    expect(text).not.toMatch(/so the velocity is continuous/);
    // Worked by hand: b3 − b2 = b1 − b0 = (p2 − p0)/6 = −2/3 at key 1; dp/dt = 3·(−2/3)/2 = −1 on the
    // left (h = 2), 3·(−2/3)/3 = −2/3 on the right (h = 3).
    expect(text).toMatch(/jumps at t = 2, from −1 to −2\/3/);
  });

  it('gives both answers of exercise 7.3: p = 1 at t = 1 and at t = 2.5', () => {
    const answer = page.match(/<p class="exercise-answer"[^>]*>([^<]*)<\/p>/)?.[1] ?? '';
    // Linear, keys <0,0>, <2,2>, <5,−4>: 0 + 2u = 1 gives u = 1/2, t = 1; 2 − 6u = 1 gives u = 1/6, t = 2.5.
    expect(answer).toMatch(/t = 1 \(segment 0, u = 1\/2\)/);
    expect(answer).toMatch(/t = 2\.5 \(segment 1, u = 1\/6\)/);
  });
});
