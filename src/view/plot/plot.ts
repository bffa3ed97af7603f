import { select, type Selection } from 'd3-selection';
import { OPTIONS } from '../../spline/core';
import { formatDecimal } from '../format';
import { drawnStep, stepAnswered, type PlotModel } from '../model';
import { axes } from './axes';
import { curve, outside, updateCurve } from './curve';
import { keys, updateKeys } from './keys';
import type { Spline } from '../../spline/core';
import { arrangeLabels } from './labels';
import { sizeSvg } from './frame';
import { SVG_NS, type Group, type Layer } from './layer';
import { currentHandlesShown, HANDLE_LEGEND, handlesShown, hasHandles } from './tangents';
import { intervalLayer, timeLayer } from './step-layers';
import { lateCards, loadLateCards } from '../steps/late';
import { loadedInteraction } from '../late-interact';

export interface Plot {
  readonly svg: SVGSVGElement;
  /** Everything: axes, curve, keys, handles, and the lookup layers. */
  render(model: PlotModel): void;
  /** Only what depends on t and the step: O(1) per call. */
  renderLookup(model: PlotModel): void;
  /**
   * After the keys at `indices` changed in place (same count, options and frame: a drag): the
   * curve path (one string), the outside lines, those keys and the handles of the segments that
   * depend on them, and the lookup layers. Axes and every other key and handle stay as they are.
   */
  renderKeys(model: PlotModel, indices: readonly number[]): void;
  /** The selected key changed from or to one of `indices`: only those keys are redrawn. */
  renderSelection(model: PlotModel, indices: readonly number[]): void;
  /** Place every label again (labels.ts): after an overlay drawn over the plot added labels of its own. */
  arrange(model: PlotModel): void;
}

/**
 * Exercise mode's marks of a diagnosed mistake (src/view/plot/mistake-layer.ts), drawn under the
 * curve and over everything; handed in by the exercise, so the explore figure does not load them.
 */
export interface MistakeLayers {
  readonly under: Layer;
  readonly over: Layer;
}

/** The plot's layers that come with steps 2–4's cards (steps/late-cards.ts). */
type LateLayer = 'rulerLayer' | 'controlsLayer' | 'resultLayer' | 'tangents' | 'currentTangent' | 'deBoorLayer';

/** What the plot's description says about a B-spline (its control polygon, de-boor.ts, is drawn on it). */
const B_SPLINE_NOTE = 'B-spline: the keys are its control polygon (dashed); the curve does not pass through the inner keys.';

function describe(model: PlotModel): string {
  const { spline, lookup, state } = model;
  if (model.answered !== undefined) return describeExercise(model);
  const scheme = state.interpolation === 'b-spline'
    ? `${B_SPLINE_NOTE} Keys ${keysText(model)}, ${state.extrapolation} outside them. `
    : `${OPTIONS.interpolation.labels[state.interpolation]} spline through the keys ${keysText(model)}, ${state.extrapolation} outside them. `;
  return scheme +
    `The current point is t = ${formatDecimal(lookup.t)}, p = ${formatDecimal(lookup.p)}, in segment ${lookup.segment}.` +
    (hasHandles(spline) ? ` Faint squares: ${HANDLE_LEGEND}.` : '');
}

function keysText(model: PlotModel): string {
  const { spline } = model;
  return spline.keys.length <= 12
    ? spline.keys.map((k) => `(${formatDecimal(k.t)}, ${formatDecimal(k.p)})`).join(', ')
    : `${spline.keys.length} keys from t = ${formatDecimal(spline.start)} to ${formatDecimal(spline.end)}`;
}

/** In exercise mode the description says what is asked and only the answers already given. */
function describeExercise(model: PlotModel): string {
  const { lookup, state } = model;
  const parts = [`${OPTIONS.interpolation.labels[state.interpolation]} spline through the keys ${keysText(model)}. The time asked about is t = ${formatDecimal(lookup.t)}.`];
  if (stepAnswered(model, 1)) parts.push(`It lies in segment ${lookup.segment}${lookup.region === 'inside' ? '' : `, ${lookup.region} the keys (${state.extrapolation})`}.`);
  if (stepAnswered(model, 4)) parts.push(`The value there is p = ${formatDecimal(lookup.p)}.`);
  return parts.join(' ');
}

export function createPlot(container: HTMLElement, uid: string, marks?: MistakeLayers): Plot {
  const svgEl = document.createElementNS(SVG_NS, 'svg');
  container.append(svgEl);
  const svg = select(svgEl)
    .attr('class', 'sl-plot')
    .attr('data-plot', 'main')
    .attr('role', 'img')
    .attr('xmlns', SVG_NS)
    .attr('aria-labelledby', `${uid}-plot-title ${uid}-plot-desc`);
  svg.append('title').attr('id', `${uid}-plot-title`).text('Value p over time t');
  const desc = svg.append('desc').attr('id', `${uid}-plot-desc`);
  const bg = svg.append('rect').attr('class', 'sl-bg');
  const layer = (cls: string): Group => svg.append('g').attr('class', cls) as unknown as Group;
  const gOutside = layer('sl-layer-outside');
  const gStep1 = layer('sl-layer sl-step-layer').attr('data-layer-step', '1');
  const gMistake = layer('sl-layer-mistake');
  const gAxes = layer('sl-layer-axes');
  const gChanged = layer('sl-layer-changed');
  const gTangents = layer('sl-layer-tangents');
  const gDeBoor = layer('sl-layer-de-boor');
  const gCurve = layer('sl-layer-curve');
  const gLeaders = layer('sl-layer-leaders');
  const gCurrent = layer('sl-layer-current');
  const gStep3 = layer('sl-layer sl-step-layer').attr('data-layer-step', '3');
  const gKeys = layer('sl-layer-keys');
  const gStep2 = layer('sl-layer sl-step-layer').attr('data-layer-step', '2');
  const gTime = layer('sl-layer-time');
  const gStep4 = layer('sl-layer sl-step-layer').attr('data-layer-step', '4');
  const gMistakeMarks = layer('sl-layer-mistake-marks');
  const stepGroups = [gStep1, gStep2, gStep3, gStep4];

  /**
   * A layer whose code comes with steps 2–4's cards: drawn when that is in. A model that would show
   * it before then has the plot aria-busy and asks for it, and the last model is drawn again when it
   * comes (the worked example's first view, linear at step 1, never asks). A failed load leaves the
   * plot as it is, not busy: the cards say why, and the next change that shows the layer asks again.
   */
  let lastModel: PlotModel | null = null;
  let asking = false;
  function lateLayer(name: LateLayer, shown: (model: PlotModel) => boolean = () => true): Layer {
    return (g, model) => {
      const layer = lateCards()?.[name];
      if (layer) layer(g, model);
      else if (shown(model) && !asking) {
        asking = true;
        svg.attr('aria-busy', 'true');
        const done = () => {
          asking = false;
          svg.attr('aria-busy', null);
        };
        loadLateCards().then(
          () => {
            done();
            if (lastModel) render(lastModel);
          },
          done,
        );
      }
    };
  }
  /** Step layers in drawing order; layer k belongs to step k. */
  const stepLayers: readonly Layer[] = [intervalLayer, lateLayer('rulerLayer'), lateLayer('controlsLayer'), lateLayer('resultLayer')];
  const tangents = lateLayer('tangents', handlesShown);
  const currentTangent = lateLayer('currentTangent', currentHandlesShown);
  const deBoorLayer = lateLayer('deBoorLayer', (model) => model.state.interpolation === 'b-spline');

  let shownStep = 0;
  // Drag shading (natural splines): what the keys' moves since the last other change did to each segment.
  let lastDrawn: Spline | null = null;
  let dragBase: Spline | null = null;
  let lastMoved: readonly number[] = [];
  let settled = true;
  const shades = (model: PlotModel) => model.state.interpolation === 'natural';
  /** Its code comes with the keys' handles (late-interact.ts): before they are there, nothing has moved. */
  function shade(model: PlotModel): void {
    const code = loadedInteraction();
    if (!code) return;
    const change = dragBase && shades(model) ? code.segmentChange(dragBase, model.spline, lastMoved) : null;
    code.changedLayer(gChanged, model, change, lastMoved);
  }
  function renderLookup(model: PlotModel): void {
    lastModel = model;
    const step = drawnStep(model);
    stepGroups.forEach((g, k) => {
      // Steps up to the current one are shown (the story so far); the current one is emphasised.
      const n = k + 1;
      if (step !== shownStep) g.classed('is-shown', n <= step).classed('is-current', n === step);
      if (n <= step) stepLayers[k]!(g, model);
      // An exercise's unanswered step keeps nothing, not even hidden: its text would be the answer.
      else if (model.answered !== undefined) g.selectChildren().remove();
    });
    shownStep = step;
    marks?.under(gMistake, model);
    marks?.over(gMistakeMarks, model);
    currentTangent(gCurrent, model);
    timeLayer(gTime, model);
    desc.text(describe(model));
    arrangeLabels(svgEl, model, gLeaders);
  }

  function render(model: PlotModel): void {
    const { width, height } = model.frame;
    sizeSvg(svg.node()!, model.frame);
    bg.attr('width', width).attr('height', height);
    svg.classed('is-cubic', model.state.interpolation !== 'linear');
    axes(gAxes, model);
    outside(gOutside, model);
    tangents(gTangents, model);
    deBoorLayer(gDeBoor, model);
    curve(gCurve, model);
    keys(gKeys, model);
    // The full redraw after a drag (same spline) keeps its shading; anything else clears it.
    if (model.spline !== lastDrawn) dragBase = null;
    settled = true;
    shade(model);
    lastDrawn = model.spline;
    renderLookup(model);
  }

  function renderKeys(model: PlotModel, indices: readonly number[]): void {
    outside(gOutside, model);
    // After keys moved in place (a drag): the two paths again, O(segments) ≤ HANDLE_LIMIT.
    tangents(gTangents, model);
    deBoorLayer(gDeBoor, model);
    updateCurve(gCurve, model, indices);
    updateKeys(gKeys, model, indices);
    if (settled || !dragBase) {
      dragBase = lastDrawn;
      lastMoved = [];
      settled = false;
    }
    lastMoved = [...new Set([...lastMoved, ...indices])].sort((a, b) => a - b);
    shade(model);
    lastDrawn = model.spline;
    renderLookup(model);
  }

  return { svg: svgEl, render, renderLookup, renderKeys, renderSelection: (model, indices) => {
    updateKeys(gKeys, model, indices);
    arrangeLabels(svgEl, model, gLeaders);
  }, arrange: (model) => arrangeLabels(svgEl, model, gLeaders) };
}

export type SvgSelection = Selection<SVGSVGElement, unknown, null, undefined>;
