import type { Plugin } from 'vite';

/**
 * V8's explicit compile hint (Chrome 136+; other engines read a comment): a file whose first line is
 * `//# allFunctionsCalledOnLoad` has its functions compiled on the thread that streams it in, rather
 * than one by one on the main thread the first time each is called, inside the first render's task.
 */
export const COMPILE_HINT = '//# allFunctionsCalledOnLoad';

/**
 * The hint on the files a first render runs: each entry and what it imports statically. Not on the
 * chunks loaded later, whose functions mostly wait for a click. Written once the bundle is minified,
 * which would drop it, so after the files' names are hashed: the same line in every build, it leaves
 * a name changing exactly when the code does.
 */
export function compileHint(): Plugin {
  return {
    name: 'spline-lookup-compile-hint',
    apply: 'build',
    enforce: 'post',
    generateBundle(_options, bundle) {
      const chunks = new Map(Object.values(bundle).flatMap((f) => (f.type === 'chunk' ? [[f.fileName, f] as const] : [])));
      const first = [...chunks.values()].filter((c) => c.isEntry);
      for (let k = 0; k < first.length; k++) {
        for (const name of first[k]!.imports) {
          const chunk = chunks.get(name);
          if (chunk && !first.includes(chunk)) first.push(chunk);
        }
      }
      for (const chunk of first) chunk.code = `${COMPILE_HINT}\n${chunk.code}`;
    },
  };
}
