import type { Selection } from 'd3-selection';
import type { PlotModel } from '../model';

export type Group = Selection<SVGGElement, unknown, null, undefined>;
/** One view layer: draws into its own group from the model, replacing what it drew before. */
export type Layer = (g: Group, model: PlotModel) => void;

export const SVG_NS = 'http://www.w3.org/2000/svg';
