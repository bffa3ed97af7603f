import { resolve } from 'node:path';
import { defineConfig, type Plugin } from 'vite';
import { VitePWA } from 'vite-plugin-pwa';
import { compileHint } from './scripts/compile-hint';

/**
 * In `npm start`, serve /spline-lookup.js from the source, so public/example-course-page.html
 * works in development as it does from dist/ (where the embed build writes the real file).
 */
function embedInDev(): Plugin {
  return {
    name: 'spline-lookup-embed-in-dev',
    apply: 'serve',
    configureServer(server) {
      server.middlewares.use((req, _res, next) => {
        if (req.url?.split('?')[0] === '/spline-lookup.js') req.url = '/src/embed/define.ts';
        next();
      });
    },
  };
}

/**
 * The demo as an installable web app that works offline (issue 12). The service worker's scope is
 * the demo page alone (index.html, with any query): embed.html and the course page sit in the same
 * folder and must not be controlled by a worker they did not ask for. It precaches only the demo's
 * own files, revisioned, and a new version waits until the reader reloads (src/demo/offline.ts), so
 * no page ever runs old and new files mixed.
 */
const DEMO = './index.html';

/** vite-plugin-pwa links the manifest from every page it builds; embed.html is no app: only the demo links it. */
function manifestOnlyInDemo(): Plugin {
  return {
    name: 'spline-lookup-manifest-only-in-demo',
    apply: 'build',
    enforce: 'post',
    transformIndexHtml: {
      order: 'post',
      handler: (html, ctx) => (ctx.filename.endsWith('/index.html') ? html : html.replace(/<link rel="manifest"[^>]*>/, '')),
    },
  };
}

const offline = VitePWA({
  // Workbox's production build (no console logging) also when Vitest's NODE_ENV=test runs the build.
  mode: 'production',
  registerType: 'prompt',
  // src/demo/offline.ts registers it: an external module, as the strict CSP requires, and only the demo.
  injectRegister: false,
  scope: DEMO,
  // The icons are in the precache by the glob below, the apple-touch icon with them.
  includeManifestIcons: false,
  manifest: {
    id: DEMO,
    name: 'Spline lookup, step by step',
    short_name: 'Spline lookup',
    description: 'The four-step keyframe spline lookup, number by number: linear and Catmull-Rom, clamp and extrapolate.',
    start_url: DEMO,
    scope: DEMO,
    display: 'standalone',
    background_color: '#ffffff',
    theme_color: '#0072b2',
    icons: [
      { src: 'icons/icon.svg', sizes: 'any', type: 'image/svg+xml' },
      { src: 'icons/icon-192.png', sizes: '192x192', type: 'image/png' },
      { src: 'icons/icon-512.png', sizes: '512x512', type: 'image/png' },
      { src: 'icons/icon-maskable-512.png', sizes: '512x512', type: 'image/png', purpose: 'maskable' },
    ],
  },
  workbox: {
    globPatterns: ['index.html', 'assets/*.{js,css}', 'icons/*.{svg,png}'],
    // embed.html's own entry: a plain page that needs no worker.
    globIgnores: ['assets/embed-*'],
    navigateFallback: 'index.html',
    navigateFallbackAllowlist: [/\/index\.html(\?.*)?$/],
    // The first install controls the page at once, so it works offline without a reload; an update
    // still waits for the reader (skipWaiting off).
    clientsClaim: true,
    skipWaiting: false,
    cleanupOutdatedCaches: true,
  },
});

/**
 * The demo's first load as one chunk (issue 12): every module main.ts imports statically, but the
 * demo's own (they stay in its entry, which embed.html does not load). Left to itself the bundler
 * cuts that set wherever a lazily loaded chunk (the why views, the step rows, the exercise) shares
 * a module with it, into ten chunks that each compress on their own: 2 KB more gzip than one.
 * The lazy chunks keep only what they alone import.
 */
const DEMO_ENTRY = resolve(import.meta.dirname, 'src/demo/main.ts');
const DEMO_OWN = resolve(import.meta.dirname, 'src/demo') + '/';
function firstLoadChunk(): (id: string, ctx: { getModuleInfo(id: string): { importedIds: readonly string[] } | null }) => string | null {
  let first: Set<string> | null = null;
  return (id, ctx) => {
    if (!first) {
      first = new Set();
      const todo = [DEMO_ENTRY];
      for (let next = todo.pop(); next !== undefined; next = todo.pop()) {
        if (first.has(next)) continue;
        first.add(next);
        todo.push(...(ctx.getModuleInfo(next)?.importedIds ?? []));
      }
    }
    return first.has(id) && !id.startsWith(DEMO_OWN) && !/\.css(\?|$)/.test(id) ? 'app' : null;
  };
}

/**
 * Vite wraps each dynamic import of a client build in its preload helper, which fetches the chunk's
 * own imports and CSS beside it. modulePreload: false empties those lists but keeps the helper and
 * its call (vitejs/vite#13952): 1.4 KB of the first load for nothing, the lazy chunks being small
 * and flat (their imports are the first-load chunk, here already) and their CSS none (share.css is
 * in the demo's). In its place, the import itself.
 */
const PRELOAD_HELPER = '\0vite/preload-helper.js';
function importWithoutPreload(): Plugin {
  return {
    name: 'spline-lookup-import-without-preload',
    apply: 'build',
    enforce: 'pre',
    load: { filter: { id: new RegExp(`^${PRELOAD_HELPER}$`) }, handler: () => 'export const __vitePreload = (load) => load();' },
  };
}

/** The demo and the iframe page. public/ (the example course page, the icons) is copied as it is. */
export default defineConfig({
  base: './',
  plugins: [embedInDev(), importWithoutPreload(), offline, manifestOnlyInDemo(), compileHint()],
  build: {
    target: 'es2022',
    // Every browser the figure targets (es2022) but Safari < 17 knows <link rel="modulepreload">; the rest
    // fetch the shared chunk when the entry imports it. The polyfill would cost every visitor 0.4 KB.
    // The pages keep their modulepreload links (the first-load chunk fetched beside the entry); a dynamic
    // import, whose helper is gone (importWithoutPreload above), needs no list.
    modulePreload: { polyfill: false, resolveDependencies: (_file, deps, { hostType }) => (hostType === 'html' ? deps : []) },
    rollupOptions: {
      input: {
        index: 'index.html',
        embed: 'embed.html',
      },
      // d3-array is one module: its top-level `bisector(ascending)` and the `.left`/`.right` read off it are not known to
      // be pure, so they stayed in the first load although the plot uses ticks and tickIncrement alone. Property reads
      // here have no side effects (no getter is read for its effect, e.g. to force a layout).
      treeshake: { manualPureFunctions: ['bisector'], propertyReadSideEffects: false },
      output: { codeSplitting: { groups: [{ name: firstLoadChunk(), debugName: 'first load' }] } },
    },
  },
  server: { port: 5173 },
  preview: { port: 4173 },
});
