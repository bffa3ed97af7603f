/**
 * A small seeded PRNG (mulberry32): 32-bit integer steps only (Math.imul, shifts), so a seed
 * gives the same sequence in Node and in every browser. Returns numbers in [0, 1).
 */
export function prng(seed: number): () => number {
  let a = seed >>> 0;
  return () => {
    a = (a + 0x6d2b79f5) >>> 0;
    let t = a;
    t = Math.imul(t ^ (t >>> 15), t | 1);
    t ^= t + Math.imul(t ^ (t >>> 7), t | 61);
    return ((t ^ (t >>> 14)) >>> 0) / 4294967296;
  };
}

/** A whole number from min to max inclusive. */
export function randomInt(next: () => number, min: number, max: number): number {
  return min + Math.floor(next() * (max - min + 1));
}

/** One item of a non-empty list. */
export function pick<T>(next: () => number, items: readonly T[]): T {
  return items[randomInt(next, 0, items.length - 1)]!;
}
