/**
 * Below this width (px) the figure is laid out for a phone: one column, shorter plots, fewer
 * labels. figure.css's container queries use the same number; CSS cannot import it.
 */
export const NARROW_WIDTH = 560;

export const isNarrow = (width: number): boolean => width < NARROW_WIDTH;
