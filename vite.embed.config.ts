import { rmSync } from 'node:fs';
import { resolve } from 'node:path';
import { defineConfig, type Plugin } from 'vite';

/**
 * The embeddable figure, built after the site (vite.config.ts):
 * - default mode: dist/spline-lookup.js, the ES module that registers <spline-lookup> (d3 and CSS
 *   inside), with the parts most figures never show (src/embed/parts.ts) as chunks in
 *   dist/spline-lookup/ beside it. They are imported by relative URLs, so the pair works from any
 *   folder of any site, under `script-src 'self'`, with no service worker.
 * - `--mode single`: dist/spline-lookup.single.js, ONE file with every part inside (parts.single.ts
 *   in place of parts.ts), for a course page that can hold only one file.
 * - `--mode package`: lib/embed/spline-lookup-element.js (the class) and lib/embed/define.js
 *   (registers it, importing the class file), for package.json "exports" "./embed" and
 *   "./embed/define", their parts as chunks in lib/embed/parts/. d3 is bundled here too, so the
 *   package has no runtime dependencies.
 */
const PARTS = resolve(import.meta.dirname, 'src/embed/parts.ts');
const SINGLE_PARTS = resolve(import.meta.dirname, 'src/embed/parts.single.ts');

/** The one-file build: whoever imports parts.ts gets parts.single.ts. */
function bundledParts(): Plugin {
  return {
    name: 'spline-lookup-bundled-parts',
    enforce: 'pre',
    async resolveId(source, importer, options) {
      const resolved = await this.resolve(source, importer, { ...options, skipSelf: true });
      return resolved?.id === PARTS ? SINGLE_PARTS : null;
    },
  };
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
    plugins: single ? [bundledParts()] : [freshFolder(pkg ? 'lib/embed/parts' : 'dist/spline-lookup')],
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
