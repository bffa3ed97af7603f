import { readdirSync, readFileSync, statSync } from 'node:fs';
import { dirname, join, relative, resolve, sep } from 'node:path';

/**
 * The one-way house (STYLE.md): spline ← model ← view ← {demo, embed}, and model ← cli. A file
 * may import its own layer and the layers below it; demo and embed never import each other;
 * spline imports no package at all and model none but the math, so both run without a DOM or a
 * bundler; the command line (cli) takes Node's built-ins only.
 */
export const LAYERS = ['spline', 'model', 'view', 'demo', 'embed', 'cli'] as const;
type Layer = (typeof LAYERS)[number];

const BELOW: Record<Layer, readonly Layer[]> = {
  spline: [],
  model: ['spline'],
  view: ['spline', 'model'],
  demo: ['spline', 'model', 'view'],
  embed: ['spline', 'model', 'view'],
  cli: ['spline', 'model'],
};

/** Packages a layer may import; the math and the model none. */
const PACKAGES: Record<Layer, RegExp | null> = {
  spline: null,
  model: null,
  view: /^d3-[a-z]+$/,
  demo: /^d3-[a-z]+$/,
  embed: /^d3-[a-z]+$/,
  cli: /^node:[a-z]+$/,
};

/** Browser globals that have no place where there is no DOM. */
const DOM = /\b(document|window|HTMLElement|customElements|localStorage)\b/;

function filesUnder(dir: string): string[] {
  return readdirSync(dir).flatMap((name) => {
    const path = join(dir, name);
    return statSync(path).isDirectory() ? filesUnder(path) : /\.(ts|css)$/.test(name) ? [path] : [];
  });
}

const specifiers = (source: string) =>
  // `import './x'` opens a line and `import('x')` has its parenthesis: "--import" in a string is neither.
  [...source.matchAll(/(?:\bfrom\s+|^\s*import\s+|\bimport\s*\(\s*)['"]([^'"]+)['"]/gm)].map((m) => m[1]!);

/** Every import in `src` that points the wrong way, as "file: imports X (layer a may import …)". */
export function layerProblems(src: string): string[] {
  const problems: string[] = [];
  const layerOf = (path: string): Layer | null => {
    const top = relative(src, path).split(sep)[0] as Layer;
    return LAYERS.includes(top) ? top : null;
  };
  for (const file of filesUnder(src).filter((f) => f.endsWith('.ts'))) {
    const name = relative(src, file).split(sep).join('/');
    const layer = layerOf(file);
    if (!layer) {
      problems.push(`${name}: not in a layer (${LAYERS.join(', ')})`);
      continue;
    }
    const source = readFileSync(file, 'utf8');
    for (const spec of specifiers(source)) {
      if (!spec.startsWith('.')) {
        const allowed = PACKAGES[layer];
        if (!allowed || !allowed.test(spec)) problems.push(`${name}: imports the package ${spec} (${layer} may not)`);
        continue;
      }
      const target = resolve(dirname(file), spec.replace(/\?.*$/, ''));
      const to = relative(src, target).startsWith('..') ? null : layerOf(target);
      if (to === layer) continue;
      if (to === null || !BELOW[layer].includes(to)) {
        const may = BELOW[layer].length ? BELOW[layer].join(', ') : 'nothing outside itself';
        problems.push(`${name}: imports ${spec} (${to ?? 'outside src'}); ${layer} may import ${may}`);
      }
    }
    if ((layer === 'spline' || layer === 'model') && DOM.test(source)) problems.push(`${name}: touches the DOM (${layer} has none)`);
  }
  return problems.sort();
}
