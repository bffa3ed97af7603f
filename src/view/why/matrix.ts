import { rationals, type Rational } from '../../spline/core';
// The matrix forms come with this view's chunk: the library's entry has them, the figure's core does not.
import { applyMatrix, basisFunctions, bezierConversionIn, characteristicMatrixIn, segmentMatrix, type MatrixScheme, type SegmentMatrix } from '../../spline/matrix';
import { el } from '../kit/dom';
import { formatText, toNumber, type Num } from '../format';
import { lookupNumbers, type PlotModel } from '../model';
import { subscript } from '../plot/step-layers';
import { linearScale } from '../plot/scale';
import { makeSvg, r2, type WhyView } from './common';

/*
 * Every scheme is one matrix: segment i is p(u) = [1 u u² u³]·M·g, M the scheme's characteristic
 * matrix, g the four numbers it reads (matrix.ts). M = M_Bezier·C, where C turns g into the Bezier
 * points step 3 shows (b = C·g; for Catmull-Rom C holds the 1/6 rule). The columns of [1 u u² u³]·M
 * are the basis functions: their values at u weigh g, as step 4's Bernstein weights weigh b.
 */

const SCHEME_NAMES: Record<MatrixScheme, string> = {
  linear: 'linear (2 × 2)',
  bezier: 'Bezier',
  'catmull-rom': 'Catmull-Rom',
  cardinal: 'cardinal',
  'b-spline': 'uniform B-spline',
  hermite: 'Hermite (the segment’s own slopes: natural, time-scaled or a tangent rule)',
};

/** What each entry of g is, in the lecture's symbols. */
function geometryNames(model: PlotModel, m: SegmentMatrix): string[] {
  const i = model.lookup.segment;
  switch (m.scheme) {
    case 'linear':
      return [subscript('p', i), subscript('p', i + 1)];
    case 'bezier':
      return ['b₀', 'b₁', 'b₂', 'b₃'];
    case 'b-spline':
      return (model.lookup.deBoor ?? [i - 2, i - 1, i, i + 1]).map((k) => subscript('p', k));
    case 'hermite':
      return [subscript('p', i), subscript('p', i + 1), `h·${subscript('m', i)}`, `h·${subscript('m', i + 1)}`];
    default:
      return [subscript('p', i - 1), subscript('p', i), subscript('p', i + 1), subscript('p', i + 2)];
  }
}

const short = (x: number): string => formatText(Number(x.toPrecision(6)));

/** A matrix (row-major) as a small table, named, its entries as fractions. */
function matrixTable(name: string, entries: readonly Num[], hook?: string): HTMLTableElement {
  const n = Math.round(Math.sqrt(entries.length));
  const table = el('table', 'sl-matrix');
  if (hook) table.dataset[hook] = JSON.stringify(entries.map(toNumber));
  const caption = el('caption', '', name);
  table.append(caption);
  const body = el('tbody');
  for (let r = 0; r < n; r++) {
    const row = el('tr');
    for (let c = 0; c < n; c++) row.append(el('td', '', formatText(entries[r * n + c]!)));
    body.append(row);
  }
  table.append(body);
  return table;
}

function vectorTable(name: string, names: readonly string[], values: readonly number[], hook: string): HTMLTableElement {
  const table = el('table', 'sl-matrix sl-vector');
  table.dataset[hook] = JSON.stringify(values);
  table.append(el('caption', '', name));
  const body = el('tbody');
  names.forEach((n, k) => {
    const row = el('tr');
    row.append(el('th', '', n), el('td', '', short(values[k]!)));
    body.append(row);
  });
  table.append(body);
  return table;
}

export function createMatrixView(): WhyView<PlotModel> {
  const root = el('section', 'sl-why sl-matrix-view');
  root.append(el('h3', 'sl-why-title', 'The matrix behind the segment: p(u) = [1 u u² u³] · M · g'));
  const scheme = el('p', 'sl-why-words');
  const tables = el('div', 'sl-matrix-row');
  const power = el('p', 'sl-why-numbers');
  const conversion = el('div', 'sl-matrix-row');
  const conversionWords = el('p', 'sl-why-words');
  const figure = el('figure', 'sl-basis-figure');
  const { svg, desc } = makeSvg(figure, 'matrix-basis', 'The basis functions, the columns of [1 u u² u³]·M, on u from 0 to 1, with u marked');
  const values = el('p', 'sl-why-numbers');
  figure.append(values);
  root.append(scheme, tables, power, conversion, conversionWords, figure);

  const W = 420;
  const H = 250;
  const m = { top: 20, right: 20, bottom: 40, left: 52 };
  const x = linearScale([0, 1], [m.left, W - m.right]);
  svg.attr('viewBox', `0 0 ${W} ${H}`).attr('width', W).attr('height', H);
  const frame = svg.append('path').attr('class', 'sl-basis-frame');
  const ticks = svg.append('g');
  const curves = svg.append('g');
  const marks = svg.append('g');

  function render(model: PlotModel): void {
    const { lookup } = model;
    let sm: SegmentMatrix;
    try {
      sm = segmentMatrix(model.spline, lookup.segment);
    } catch {
      root.dataset.scheme = 'none';
      scheme.textContent = 'This segment has no matrix form.';
      return;
    }
    const exactM: Rational[] = characteristicMatrixIn(rationals, sm.scheme);
    const exactC: Rational[] = bezierConversionIn(rationals, sm.scheme);
    const names = geometryNames(model, sm);
    const coefficients = applyMatrix(sm.matrix, sm.geometry);
    const n = sm.geometry.length;
    root.dataset.scheme = sm.scheme;
    root.dataset.basisMatrix = JSON.stringify(sm.matrix);
    root.dataset.geometry = JSON.stringify(sm.geometry);
    scheme.textContent = `Segment ${lookup.segment} as a ${SCHEME_NAMES[sm.scheme]} segment: M is the scheme’s characteristic matrix (row k holds the coefficients of uᵏ), g the ${n} numbers it reads.`;
    tables.replaceChildren(
      matrixTable('M', exactM),
      vectorTable('g', names, sm.geometry, 'geometryValues'),
      vectorTable('M · g', Array.from({ length: n }, (_, k) => `c${'₀₁₂₃'[k]}`), coefficients, 'power'),
    );
    const terms = coefficients.map((c, k) => (k === 0 ? short(c) : `${short(c)}·u${k > 1 ? '²³'[k - 2] : ''}`));
    power.textContent = `p(u) = ${terms.join(' + ').replace(/\+ −/g, '− ')}`;
    if (sm.scheme === 'linear' || sm.scheme === 'bezier') {
      conversion.replaceChildren();
      conversionWords.textContent = sm.scheme === 'linear' ? 'Linear is its own Bezier form: the control points are the two keys.' : 'g already is the Bezier points: C is the identity.';
    } else {
      conversion.replaceChildren(matrixTable('M', exactM), el('span', 'sl-matrix-op', '='), matrixTable('M_Bezier', characteristicMatrixIn(rationals, 'bezier')), el('span', 'sl-matrix-op', '·'), matrixTable('C', exactC, 'conversion'));
      const rule = sm.scheme === 'catmull-rom'
        ? 'C turns the neighbours into control points: its ±1/6 entries are the lecture’s rule b₁ = pᵢ + (pᵢ₊₁ − pᵢ₋₁)/6, b₂ = pᵢ₊₁ − (pᵢ₊₂ − pᵢ)/6.'
        : sm.scheme === 'b-spline'
          ? 'C is the de Boor → Bezier rule: (1, 4, 1)/6, (2, 1)/3, (1, 2)/3, (1, 4, 1)/6.'
          : 'C moves a third of each end slope in from the ends: b₁ = pᵢ + h·mᵢ/3, b₂ = pᵢ₊₁ − h·mᵢ₊₁/3.';
      conversionWords.textContent = `M = M_Bezier · C, so b = C · g = ${applyMatrix(sm.conversion, sm.geometry).map(short).join(', ')}: step 3’s control points. ${rule}`;
    }
    drawBasis(sm);
    renderLookup(model);
  }

  let drawnMatrix = '';
  let yOf = linearScale([0, 1], [H - m.bottom, m.top]);
  function drawBasis(sm: SegmentMatrix): void {
    const id = JSON.stringify(sm.matrix);
    if (id === drawnMatrix) return;
    drawnMatrix = id;
    const samples = Array.from({ length: 41 }, (_, s) => s / 40);
    const columns = samples.map((u) => basisFunctions(sm.matrix, u));
    const all = columns.flat();
    const lo = Math.min(0, ...all);
    const hi = Math.max(1, ...all);
    yOf = linearScale([lo, hi], [H - m.bottom, m.top]);
    frame.attr('d', `M${x(0)},${yOf(hi)}V${yOf(lo)}H${x(1)}`);
    // 0 and the ends, unless two would print on top of each other (a basis that dips just below 0).
    const tickValues = [...new Set([lo, 0, hi].map((v) => Number(v.toPrecision(2))))].filter((v, k, all) => k === 0 || Math.abs(yOf(v) - yOf(all[k - 1]!)) > 18);
    ticks.selectAll('text').data(tickValues).join('text').attr('class', 'sl-basis-tick').attr('x', x(0) - 10).attr('y', (v) => yOf(v) + 6).attr('text-anchor', 'end').text((v) => formatText(v));
    const count = sm.geometry.length;
    const paths = Array.from({ length: count }, (_, k) => 'M' + samples.map((u, s) => `${r2(x(u))},${r2(yOf(columns[s]![k]!))}`).join('L'));
    curves.selectAll('path').data(paths).join('path').attr('class', (_, k) => `sl-basis-curve is-b${k}`).attr('d', (d) => d);
  }

  function renderLookup(model: PlotModel): void {
    const raw = root.dataset.basisMatrix;
    if (!raw) return;
    const matrix = JSON.parse(raw) as number[];
    const geometry = JSON.parse(root.dataset.geometry!) as number[];
    const nums = lookupNumbers(model);
    const u = toNumber(nums.u);
    const basis = basisFunctions(matrix, u);
    root.dataset.basisValues = JSON.stringify(basis);
    marks.selectAll('line').data([u]).join('line').attr('class', 'sl-tline').attr('x1', x(u)).attr('x2', x(u)).attr('y1', yOf.range()[0]!).attr('y2', yOf.range()[1]!);
    marks.selectAll('circle').data(basis).join('circle').attr('class', (_, k) => `sl-basis-mark is-b${k}`).attr('cx', x(u)).attr('cy', (w) => yOf(w)).attr('r', 6);
    const sum = basis.reduce((s, w, k) => s + w * geometry[k]!, 0);
    values.textContent = `At u = ${formatText(nums.u)} the basis functions are ${basis.map(short).join(', ')}; Σ Nₖ(u)·gₖ = ${short(sum)}. `
      + `Step 4 weighs the control points b = C·g with the Bernstein weights ${nums.weights.map((w) => formatText(w)).join(', ')} instead: the same p, since [1 u u² u³]·M = [1 u u² u³]·M_Bezier·C.`;
    desc.text(values.textContent);
  }

  return { root, render, renderLookup };
}
