import { createHash } from 'node:crypto';
import { rmSync } from 'node:fs';
import { resolve } from 'node:path';
import { defineConfig, type Plugin } from 'vite';
import { compileHint } from './scripts/compile-hint';

/**
 * The embeddable figure, built after the site (vite.config.ts):
 * - default mode: dist/spline-lookup.js, the ES module that registers <spline-lookup> (d3 inside),
 *   with its CSS (cssBeside) and the parts most figures never show (src/embed/parts.ts) as files in
 *   dist/spline-lookup/ beside it. They are imported by relative URLs, so the pair works from any
 *   folder of any site, under `script-src 'self'`, with no service worker.
 * - `--mode single`: dist/spline-lookup.single.js, ONE file with every part and the CSS inside
 *   (parts.single.ts in place of parts.ts), for a course page that can hold only one file.
 * - `--mode package`: lib/embed/spline-lookup-element.js (the class) and lib/embed/define.js
 *   (registers it, importing the class file), for package.json "exports" "./embed" and
 *   "./embed/define", their parts as chunks in lib/embed/parts/. d3 and the CSS are bundled here too,
 *   so the package has no runtime dependencies and a bundler needs no CSS handling.
 */
const src = (path: string) => resolve(import.meta.dirname, 'src', path);

/** Whoever imports `from` gets `to` (one build's own version of a module). */
function swap(name: string, from: string, to: string): Plugin {
  return {
    name,
    enforce: 'pre',
    async resolveId(source, importer, options) {
      const resolved = await this.resolve(source, importer, { ...options, skipSelf: true });
      return resolved?.id === from ? to : null;
    },
  };
}

/** The one-file build: whoever imports parts.ts gets parts.single.ts. */
const bundledParts = () => swap('spline-lookup-bundled-parts', src('embed/parts.ts'), src('embed/parts.single.ts'));

/** Where element-css.file.ts fetches the CSS from: replaced by the file's path relative to the entry. */
const CSS_PLACEHOLDER = '__SPLINE_LOOKUP_CSS__';

/**
 * dist/spline-lookup.js: the element's CSS as a file in the chunk folder (element-css.file.ts in place
 * of element-css.ts, whose CSS imports Vite's library mode writes to one .css file), named by its
 * content's hash as the chunks are, so a new version never meets a cached old one. The entry's own
 * name has no hash: its text can take the file's name after the bundle is made.
 */
function cssBeside(folder: string): Plugin[] {
  return [
    swap('spline-lookup-css-file', src('embed/element-css.ts'), src('embed/element-css.file.ts')),
    {
      name: 'spline-lookup-css-beside',
      apply: 'build',
      // After Vite's own, which writes the CSS file.
      enforce: 'post',
      generateBundle(_options, bundle) {
        const css = Object.values(bundle).filter((f) => f.type === 'asset' && f.fileName.endsWith('.css'));
        const entry = Object.values(bundle).find((f) => f.type === 'chunk' && f.isEntry);
        if (css.length !== 1 || entry?.type !== 'chunk' || !entry.code.includes(CSS_PLACEHOLDER)) {
          this.error(`cssBeside: expected one .css file and an entry that fetches it, found ${css.length} and ${entry ? entry.fileName : 'none'}`);
        }
        const [asset] = css as [(typeof css)[number] & { type: 'asset' }];
        const hash = createHash('sha256').update(asset.source).digest('base64url').slice(0, 8);
        const fileName = `${folder}/spline-lookup-${hash}.css`;
        delete bundle[asset.fileName];
        this.emitFile({ type: 'asset', fileName, source: asset.source });
        entry.code = entry.code.replaceAll(CSS_PLACEHOLDER, `./${fileName}`);
      },
    },
  ];
}

/** The chunk folder holds this build's chunks alone: no file of an earlier build is shipped beside them. */
function freshFolder(dir: string): Plugin {
  return {
    name: 'spline-lookup-fresh-chunk-folder',
    apply: 'build',
    buildStart() {
      rmSync(resolve(import.meta.dirname, dir), { recursive: true, force: true });
    },
  };
}

export default defineConfig(({ mode }) => {
  const pkg = mode === 'package';
  const single = mode === 'single';
  return {
    publicDir: false,
    plugins: single ? [bundledParts(), compileHint()] : pkg ? [freshFolder('lib/embed/parts')] : [freshFolder('dist/spline-lookup'), ...cssBeside('spline-lookup'), compileHint()],
    build: {
      target: 'es2022',
      outDir: pkg ? 'lib/embed' : 'dist',
      // dist/ holds the site built just before; lib/embed holds the .d.ts files tsc wrote.
      emptyOutDir: false,
      copyPublicDir: false,
      minify: true,
      sourcemap: false,
      lib: {
        entry: pkg
          ? { 'spline-lookup-element': 'src/embed/spline-lookup-element.ts', define: 'src/embed/define.ts' }
          : { [single ? 'spline-lookup.single' : 'spline-lookup']: 'src/embed/define.ts' },
        formats: ['es'],
        fileName: (_format, name) => `${name}.js`,
      },
      rollupOptions: {
        // Library mode keeps an entry's exports exactly its module's, which forbids the bundler to move
        // code the chunks share with the entry into it: every shared module became a chunk of its own,
        // loaded before the first render. The entry may export more (the chunks import from it).
        preserveEntrySignatures: 'allow-extension',
        // As in vite.config.ts: d3-array's unused bisectors out, which these two keep (property reads here have no side effects).
        treeshake: { manualPureFunctions: ['bisector'], propertyReadSideEffects: false },
        output: {
          chunkFileNames: pkg ? 'parts/[name]-[hash].js' : 'spline-lookup/[name]-[hash].js',
          // Library mode minifies ES output without whitespace removal, to keep the pure annotations a
          // bundler tree-shakes by. The dist/ files go to browsers as they are: minify them fully.
          ...(pkg ? {} : { minify: true, comments: false }),
        },
      },
    },
  };
});
