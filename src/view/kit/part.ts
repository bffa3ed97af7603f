/**
 * A part of the figure that is not in the first load (the key table, the keymap, the b1/b2 controls):
 * where its module comes from, as the page says (see provideLateRows): a chunk loaded when first
 * needed (the demo: `() => import(…)`), or the module itself, bundled (the one-file embed).
 */
export interface LatePart<M> {
  provide(from: M | (() => Promise<M>)): void;
  /** The module if it is here; null until the first load() has finished. */
  readonly module: M | null;
  /** Why the last load failed (a lost network without the offline cache), until one succeeds. */
  readonly failure: string | null;
  /** Load the module (once; a failed load is tried again by the next call). */
  load(): Promise<M>;
}

/** `what` names the part in the message of a page that provided none. */
export function latePart<M>(what: string, provider: string): LatePart<M> {
  let module: M | null = null;
  let source: (() => Promise<M>) | null = null;
  let loading: Promise<M> | null = null;
  let failure: string | null = null;
  return {
    provide(from) {
      if (typeof from === 'function') source = from as () => Promise<M>;
      else module = from;
    },
    get module() {
      return module;
    },
    get failure() {
      return failure;
    },
    load() {
      if (module) return Promise.resolve(module);
      if (!source) return Promise.reject(new Error(`the page gave no ${what} (${provider})`));
      loading ??= source().then(
        (m) => {
          failure = null;
          return (module = m);
        },
        (e: unknown) => {
          loading = null;
          failure = loadFailure(e);
          throw e;
        },
      );
      return loading;
    },
  };
}

/** The message of a failed load, for the place the part would be. */
export const loadFailure = (e: unknown) => (e instanceof Error ? e.message : String(e));

/** The next task: what awaits it runs in a task of its own, not in the long one before it. */
export const nextTask = (win: Window): Promise<void> => new Promise((done) => win.setTimeout(done));

/** fn in a task of its own after the next frame is painted: what a first view can show a moment later. */
export function afterPaint(win: Window, fn: () => void): void {
  win.requestAnimationFrame(() => win.setTimeout(fn));
}

/**
 * Load `part` at once (its download starts now) and `use` it in a task after the next paint, `place`
 * aria-busy until then; a load that did not come leaves `place` not busy and `failed` told why.
 */
export function useAfterPaint<M>(part: Pick<LatePart<M>, 'load'>, place: Element, use: (m: M) => void, failed: (why: string) => void): void {
  place.setAttribute('aria-busy', 'true');
  const loading = part.load();
  // Handled after the paint: not an unhandled rejection meanwhile.
  loading.catch(() => undefined);
  afterPaint(place.ownerDocument.defaultView ?? window, () => {
    loading.then(
      (m) => {
        place.removeAttribute('aria-busy');
        use(m);
      },
      (e: unknown) => {
        place.removeAttribute('aria-busy');
        failed(loadFailure(e));
      },
    );
  });
}
