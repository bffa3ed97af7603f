import * as views from '../view/why/views.ts';
import * as lateRows from '../view/steps/late-rows.ts';
import * as lateCards from '../view/steps/late-cards.ts';
import * as tangentSliders from '../view/tangent-control.ts';
import * as exercise from '../view/exercise/session.ts';
import * as schemes from '../spline/schemes.ts';
import * as keyTable from '../view/table.ts';
import * as keymap from '../view/keymap.ts';
import * as handles from '../view/plot/handle-drag.ts';
import * as interact from '../view/interact.ts';
import * as edits from '../model/intent.ts';
import * as menus from '../view/menus.ts';
import * as keyFields from '../model/key-fields-load.ts';
import type { EmbedParts } from './parts.ts';

/**
 * parts.ts for the one-file build (dist/spline-lookup.single.js): every part bundled, for a course
 * page that can hold only one file. A dynamic import here would not split that file but wrap each
 * part in a lazy initialiser.
 */
export const parts: EmbedParts = { views, lateRows, lateCards, tangentSliders, exercise, schemes, keyTable, keymap, handles, interact, edits, menus, keyFields };
