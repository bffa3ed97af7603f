/**
 * A generated set's levels and counts, apart from the generator: the address parser checks them on
 * every page, and the generator loads with the exercise pages alone (issue 12).
 */
export type Level = 1 | 2 | 3;
export const LEVELS: readonly Level[] = [1, 2, 3];
export const DEFAULT_COUNT = 5;
/** At most this many exercises in one set (the CLI's fixtures and a worksheet alike). */
export const MAX_COUNT = 1000;
