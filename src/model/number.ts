/** A parse result: the value, or a short message a person can act on. */
export type Parsed<T> = { ok: true; value: T } | { ok: false; message: string };

const DECIMAL = /^[+-]?(?:\d+\.?\d*|\.\d+)(?:[eE][+-]?\d+)?$/;
const EXPECTED = '(expected a decimal like 2.5 or -4)';

/** Quote a piece of input for a message, cut short so a huge input gives a short message. */
export function quote(text: string, max = 30): string {
  return JSON.stringify(text.length > max ? text.slice(0, max) + '…' : text);
}

function why(s: string): string {
  if (/^[+-]?(?:nan|[+-]?inf(?:inity)?)$/i.test(s)) return 'only finite numbers are allowed';
  if (/^[+-]?0[xob]/i.test(s)) return 'only decimal notation is allowed, not hex, octal or binary';
  if (/^[+-]?[\d.]+[eE][+-]?$/.test(s)) return 'the exponent after "e" is missing';
  if (/\d_\d/.test(s)) return 'write it without "_" separators';
  if (/^[+-]{2}/.test(s)) return 'use at most one sign';
  if ((s.match(/\./g) ?? []).length > 1) return 'use at most one decimal point';
  return '';
}

/**
 * Read a decimal number: 3, -4, +2, 0.5, .5, 5., 1e3, 1.5E-7.
 * The Unicode minus "−" (U+2212, what typeset notes use) counts as "-", and surrounding spaces are ignored.
 * -0 is read as 0 so that parsed states never hold a negative zero.
 */
export function parseNumber(text: string): Parsed<number> {
  const s = text.trim().replace(/\u2212/g, '-');
  if (s === '') return { ok: false, message: 'a number is missing ' + EXPECTED };
  if (!DECIMAL.test(s)) {
    const reason = why(s);
    return { ok: false, message: `${quote(text.trim())} is not a number (${reason || EXPECTED.slice(1, -1)})` };
  }
  const value = Number(s);
  if (!Number.isFinite(value)) {
    return { ok: false, message: `${quote(text.trim())} is too large (the limit is about ±1.8e308)` };
  }
  return { ok: true, value: value + 0 };
}

/** The shortest text that reads back as the same double; -0 is written as 0. */
export function formatNumber(x: number): string {
  return Object.is(x, -0) ? '0' : String(x);
}
