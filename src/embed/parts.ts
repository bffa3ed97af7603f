import type { WhyMakers } from '../view/why/index.ts';
import type { LateCards, LateRows } from '../view/steps/late.ts';

type Sliders = typeof import('../view/tangent-control.ts');
type Exercise = typeof import('../view/exercise/session.ts');
type Schemes = typeof import('../spline/schemes.ts');
type KeyTable = typeof import('../view/table.ts');
type Keymap = typeof import('../view/keymap.ts');
type Handles = typeof import('../view/plot/handle-drag.ts');
type Interact = typeof import('../view/interact.ts');
type Edits = typeof import('../model/intent.ts');
type Menus = typeof import('../view/menus.ts');
type KeyFields = typeof import('../model/key-fields-load.ts');

/** A part of the figure most pages never show: the module itself, bundled, or a loader of its chunk. */
export type Part<M> = M | (() => Promise<M>);

/**
 * What the element provides beyond the first render, each loaded the first time a state needs it.
 * One list per build, so a new part is one line in each: this file (dist/spline-lookup.js and the
 * package: a chunk each, in dist/spline-lookup/ beside the entry) and parts.single.ts
 * (dist/spline-lookup.single.js: bundled, one file), which vite.embed.config.ts puts in its place.
 */
export interface EmbedParts {
  readonly views: Part<WhyMakers>;
  readonly lateRows: Part<LateRows>;
  readonly lateCards: Part<LateCards>;
  readonly tangentSliders: Part<Sliders>;
  readonly exercise: Part<Exercise>;
  readonly schemes: Part<Schemes>;
  readonly keyTable: Part<KeyTable>;
  readonly keymap: Part<Keymap>;
  readonly handles: Part<Handles>;
  readonly interact: Part<Interact>;
  readonly edits: Part<Edits>;
  readonly menus: Part<Menus>;
  readonly keyFields: Part<KeyFields>;
}

export const parts: EmbedParts = {
  views: () => import('../view/why/views.ts'),
  lateRows: () => import('../view/steps/late-rows.ts'),
  lateCards: () => import('../view/steps/late-cards.ts'),
  tangentSliders: () => import('../view/tangent-control.ts'),
  exercise: () => import('../view/exercise/session.ts'),
  schemes: () => import('../spline/schemes.ts'),
  keyTable: () => import('../view/table.ts'),
  keymap: () => import('../view/keymap.ts'),
  handles: () => import('../view/plot/handle-drag.ts'),
  interact: () => import('../view/interact.ts'),
  edits: () => import('../model/intent.ts'),
  menus: () => import('../view/menus.ts'),
  keyFields: () => import('../model/key-fields-load.ts'),
};
