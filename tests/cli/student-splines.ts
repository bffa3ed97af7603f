/**
 * A student's spline module as they would write it from the lecture, in plain JavaScript and
 * independently of src/: the four steps in floats. The two slips replace one line each.
 */
export const CORRECT_SPLINE = `export function lookup(keys, t, options) {
  const n = keys.length - 1;
  const linear = options.interpolation === 'linear';
  const region = t < keys[0].t ? 'before' : t > keys[n].t ? 'after' : 'inside';
  let i = 0;
  if (region === 'after') i = n - 1;
  else if (region === 'inside') while (i < n - 1 && keys[i + 1].t <= t) i++;
  const t0 = keys[i].t;
  const t1 = keys[i + 1].t;
  const u = region === 'before' ? 0 : region === 'after' ? 1 : (t - t0) / (t1 - t0); // STEP 2
  const P = (j) => keys[Math.min(Math.max(j, 0), n)].p;
  const T = (j) => (j < 0 ? 2 * keys[0].t - keys[1].t : j > n ? 2 * keys[n].t - keys[n - 1].t : keys[j].t);
  let controls;
  if (linear) controls = [P(i), P(i + 1)];
  else if (options.tangents === 'time-scaled') {
    const slope = (j) => (P(j + 1) - P(j - 1)) / (T(j + 1) - T(j - 1));
    const third = (t1 - t0) / 3;
    controls = [P(i), P(i) + third * slope(i), P(i + 1) - third * slope(i + 1), P(i + 1)];
  } else controls = [P(i), P(i) + (P(i + 1) - P(i - 1)) / 6, P(i + 1) - (P(i + 2) - P(i)) / 6, P(i + 1)];
  // END RULE
  const [a, b, c, d] = controls;
  let p = linear ? a * (1 - u) + b * u : (1 - u) ** 3 * a + 3 * u * (1 - u) ** 2 * b + 3 * u ** 2 * (1 - u) * c + u ** 3 * d;
  if (region !== 'inside' && options.extrapolation === 'extrapolate') {
    const m = controls.length - 1;
    const slope = region === 'before' ? (m * (controls[1] - controls[0])) / (t1 - t0) : (m * (controls[m] - controls[m - 1])) / (t1 - t0);
    p += slope * (t - (region === 'before' ? t0 : t1));
  }
  return { region, segment: i, u, controls, p };
}

export function evaluate(keys, t, options) {
  return lookup(keys, t, options).p;
}
`;

/** The reflected end rule, b1 = p0 + (p1 − p0)/3 (and b2 at the last segment), as three.js has it. */
export const THIRD_END_RULE_SPLINE = CORRECT_SPLINE.replace(
  '  // END RULE',
  `  if (!linear && i === 0) controls[1] = P(0) + (P(1) - P(0)) / 3;
  if (!linear && i === n - 1) controls[2] = P(n) - (P(n) - P(n - 1)) / 3;`,
);

/** u over the whole range of keys instead of the segment. */
export const WHOLE_RANGE_U_SPLINE = CORRECT_SPLINE.replace(
  '(t - t0) / (t1 - t0); // STEP 2',
  '(t - keys[0].t) / (keys[n].t - keys[0].t);',
);
