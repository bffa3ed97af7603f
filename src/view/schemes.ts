import { registerSchemes, SchemesNotLoaded, schemesLoaded, type Schemes } from '../spline/parts';
import { latePart } from './kit/part';

/** The module that holds the math's schemes beyond the lecture's (spline/schemes.ts). */
export interface SchemesModule {
  readonly SCHEMES: Schemes;
}

const part = latePart<SchemesModule>('schemes', 'provideSchemes');

/**
 * Where the schemes come from, as the page says (see provideLateRows): a chunk loaded when a state
 * first needs one (the demo: `() => import(…spline/schemes)`), or the module itself, bundled (the
 * one-file element), which registers them at once.
 */
export function provideSchemes(from: SchemesModule | (() => Promise<SchemesModule>)): void {
  if (typeof from === 'function') part.provide(from);
  else registerSchemes(from.SCHEMES);
}

/** Load and register the schemes (once; a failed load is tried again on the next call). */
export function loadSchemes(): Promise<void> {
  if (schemesLoaded()) return Promise.resolve();
  return part.load().then((m) => registerSchemes(m.SCHEMES));
}

/** run(), and when the math asks for its schemes first, run() again once they are in. */
export async function withSchemes<T>(run: () => T): Promise<T> {
  try {
    return run();
  } catch (e) {
    if (!(e instanceof SchemesNotLoaded)) throw e;
    await loadSchemes();
    return run();
  }
}
