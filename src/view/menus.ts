/**
 * The figure's menus: the toolbar (the options, undo and redo, "?") and the Views group. A module of
 * its own, so a figure without them (the element's default: the plot and the steps) never loads
 * them (late-menus.ts). The tangent sliders' provider comes along: only the toolbar shows them.
 */
export { createToolbar } from './toolbar';
export { createViewsMenu } from './why/views-menu';
export { provideTangentSliders } from './tangent-sliders';
