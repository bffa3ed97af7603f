import { latePart } from './kit/part';
import type { Panel } from './figure';

type Menus = typeof import('./menus');

const menus = latePart<Menus>('toolbar and Views group', 'provideMenus');

/** Where the menus' code comes from (see provideLateRows): the module itself (the demo, which always shows them) or a chunk (the element). */
export const provideMenus = (from: Menus | (() => Promise<Menus>)) => menus.provide(from);

/** Load the menus (once; a failed load is tried again by the next call). */
export const loadMenus = (): Promise<Menus> => menus.load();

/**
 * The menus, if their code is here. A figure is mounted with them only then: the toolbar sits
 * above the plot, and one that came a moment after the plot would push it down. A page that shows
 * them loads them first (the element waits for them); a figure mounted before that has none.
 */
export const loadedMenus = (): Menus | null => menus.module;

/** The panels that are the menus. */
export const isMenu = (panel: Panel): boolean => panel === 'toolbar' || panel === 'views';
