import { select } from 'd3-selection';
import { COMPARE_LABELS } from '../../model/compare';
import { compareRow, type CompareRow } from '../../model/compare-measures';
import { el } from '../kit/dom';
import { formatDecimal } from '../format';
import type { PlotModel } from '../model';
import { SVG_NS } from '../plot/layer';
import { r2, type WhyView } from './common';

/*
 * compare=: each entry's curve on the main plot, told apart by colour (Okabe-Ito, safe for the
 * common colour-vision deficiencies) and by dash pattern, so it also reads in grey; a legend; and
 * at the current t a table of each scheme's value, derivatives and properties. Each entry's
 * largest overshoot is marked on the plot with its amount.
 */

const COLOURS = ['#d55e00', '#009e73', '#cc79a7', '#e69f00', '#56b4e9', 'var(--sl-fg)'];
const DASHES = ['', '10 6', '3 5', '14 4 3 4', '6 3 1 3', '1 4'];

/** 3 significant digits, as a table cell reads at a glance. */
const cellNumber = (x: number): string => (Number.isFinite(x) ? formatDecimal(Number(x.toPrecision(3))) : '—');

function swatch(k: number): SVGSVGElement {
  const svg = document.createElementNS(SVG_NS, 'svg');
  svg.setAttribute('width', '40');
  svg.setAttribute('height', '12');
  svg.setAttribute('aria-hidden', 'true');
  const line = document.createElementNS(SVG_NS, 'line');
  for (const [a, v] of [['x1', '2'], ['x2', '38'], ['y1', '6'], ['y2', '6'], ['stroke-width', '3']] as const) line.setAttribute(a, v);
  line.style.stroke = COLOURS[k]!;
  if (DASHES[k]) line.setAttribute('stroke-dasharray', DASHES[k]!);
  svg.append(line);
  return svg;
}

/**
 * `arrange` places the main plot's labels again (plot.arrange): the overshoot marks' labels are
 * low-priority optional items of that arrangement (plot/labels.ts), so a t move, which arranges
 * the plot's labels anyway, places them without a layout read of its own.
 */
export function createCompareView(mainPlot: SVGSVGElement, arrange?: (model: PlotModel) => void): WhyView<PlotModel> {
  const overlay = select(mainPlot).append('g').attr('class', 'sl-compare-overlay').attr('data-layer', 'compare');
  const root = el('section', 'sl-why sl-compare-view');
  root.append(el('h3', 'sl-why-title', 'Compare: the same keys, several schemes'));
  const legend = el('ul', 'sl-compare-legend');
  legend.setAttribute('aria-label', 'Legend of the compared curves');
  const table = el('table', 'sl-compare-table');
  table.dataset.trace = 'compare';
  const caption = el('caption');
  const head = el('thead');
  const headRow = el('tr');
  for (const name of ['scheme', 'p', 'dp/dt', 'd²p/dt²', 'continuity', 'interpolates the keys?', 'local? (segments one key moves)', 'overshoot']) {
    const th = el('th', '', name);
    th.scope = 'col';
    headRow.append(th);
  }
  head.append(headRow);
  const body = el('tbody');
  table.append(caption, head, body);
  // A narrow screen scrolls the table sideways: a focusable, named region, so a keyboard can too.
  const scroller = el('div', 'sl-compare-scroll');
  scroller.tabIndex = 0;
  scroller.setAttribute('role', 'region');
  scroller.setAttribute('aria-label', 'Comparison table');
  scroller.append(table);
  root.append(legend, scroller);
  let drawnFor = '';

  function rowsOf(model: PlotModel): CompareRow[] {
    return model.compare.schemes.map(({ entry, spline }) => compareRow(entry, spline, model.lookup.t));
  }

  function drawOverlay(model: PlotModel, rows: readonly CompareRow[]): void {
    const { frame } = model;
    const [lo, hi] = frame.x.domain() as [number, number];
    const count = Math.max(2, Math.min(2000, Math.ceil((frame.x(hi) - frame.x(lo)) / 2)));
    const paths = rows.map((row) => {
      const values = row.spline.sampleRange(lo, hi, count);
      let d = '';
      for (let s = 0; s < count; s++) d += `${s ? 'L' : 'M'}${r2(frame.x(lo + ((hi - lo) * s) / (count - 1)))},${r2(frame.y(values[s]!))}`;
      return d;
    });
    overlay.selectAll('path').data(paths).join('path').attr('class', 'sl-compare-curve')
      .attr('data-entry', (_, k) => rows[k]!.entry).style('stroke', (_, k) => COLOURS[k]!).attr('stroke-dasharray', (_, k) => DASHES[k] || null).attr('d', (d) => d);
    const marked = rows.map((row, k) => ({ row, k })).filter(({ row }) => (row.measures?.overshoot.amount ?? 0) > 1e-9);
    const marks = overlay.selectAll<SVGGElement, (typeof marked)[number]>('g.sl-overshoot').data(marked).join((e) => {
      const g = e.append('g').attr('class', 'sl-overshoot');
      g.append('circle').attr('r', 7);
      // Below the mark: a key's ⟨t, p⟩ label sits above its point, and overshoot is near keys.
      g.append('text').attr('x', 10).attr('y', 26);
      return g;
    });
    const at = (d: (typeof marked)[number]) => [r2(frame.x(d.row.measures!.overshoot.t)), r2(frame.y(d.row.measures!.overshoot.p))] as const;
    marks.attr('data-entry', (d) => d.row.entry).attr('data-overshoot', (d) => String(d.row.measures!.overshoot.amount))
      .attr('data-x', (d) => at(d)[0]).attr('data-y', (d) => at(d)[1])
      .attr('transform', (d) => `translate(${at(d)[0]},${at(d)[1]})`);
    marks.select('circle').style('stroke', (d) => COLOURS[d.k]!);
    marks.select('text').text((d) => `${COMPARE_LABELS[d.row.entry]}: overshoot ${cellNumber(d.row.measures!.overshoot.amount)}`);
    arrange?.(model);
  }

  function drawLegend(rows: readonly CompareRow[]): void {
    legend.replaceChildren(...rows.map((row, k) => {
      const item = el('li', 'sl-compare-item');
      item.dataset.entry = row.entry;
      item.append(swatch(k), ` ${COMPARE_LABELS[row.entry]}`);
      return item;
    }));
  }

  function drawTable(model: PlotModel, rows: readonly CompareRow[]): void {
    caption.textContent = `At t = ${formatDecimal(model.lookup.t)}`;
    body.replaceChildren(...rows.map((row) => {
      const tr = el('tr');
      tr.dataset.entry = row.entry;
      const m = row.measures;
      const cells: [string, string, string][] = [
        ['p', cellNumber(row.p), String(row.p)],
        ['dp', cellNumber(row.dp), String(row.dp)],
        ['d2p', cellNumber(row.d2p), String(row.d2p)],
        ['order', m ? m.order : '—', m ? m.order : ''],
        ['interpolates', m ? (m.interpolates ? 'yes' : 'no') : '—', m ? String(m.interpolates) : ''],
        ['local', m ? `${m.local.moved} of ${m.local.of}` : '—', m ? String(m.local.moved) : ''],
        ['overshoot', m ? cellNumber(m.overshoot.amount) : '—', m ? String(m.overshoot.amount) : ''],
      ];
      const name = el('th', '', COMPARE_LABELS[row.entry]);
      name.scope = 'row';
      tr.append(name, ...cells.map(([field, text, value]) => {
        const td = el('td', '', text);
        td.dataset.field = field;
        td.dataset.value = value;
        return td;
      }));
      return tr;
    }));
  }

  function render(model: PlotModel): void {
    const rows = rowsOf(model);
    drawnFor = (model.state.compare ?? []).join();
    drawOverlay(model, rows);
    drawLegend(rows);
    drawTable(model, rows);
  }

  function renderLookup(model: PlotModel): void {
    const on = (model.state.compare ?? []).length > 0;
    if (!on) {
      overlay.selectAll('*').remove();
      drawnFor = '';
      return;
    }
    if (drawnFor !== (model.state.compare ?? []).join()) return render(model);
    // The plot arranged its labels, the marks' among them, before this (plot/labels.ts).
    drawTable(model, rowsOf(model));
  }

  return { root, render, renderLookup };
}
