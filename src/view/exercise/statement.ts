import type { Exercise } from '../../model/exercise/index.ts';
import { OPTIONS } from '../../spline/core';
import { formatDecimal } from '../format';

const splineWords = (e: Exercise) =>
  e.options.interpolation === 'linear'
    ? 'A linear spline'
    : `A ${OPTIONS.interpolation.labels[e.options.interpolation]} spline (${e.options.tangents === 'time-scaled' ? 'time-scaled tangents' : 'the lecture’s tangents'})`;

/** What an exercise asks, in words: the spline, its keys and t (the rule outside the keys is one of the questions). */
export function statementOf(e: Exercise): string {
  const keys = e.keys.map((k) => `⟨${formatDecimal(k.t)}, ${formatDecimal(k.p)}⟩`).join(', ');
  return `${splineWords(e)} through the keys ${keys}. Look up p at t = ${formatDecimal(e.t)}, step by step.`;
}
