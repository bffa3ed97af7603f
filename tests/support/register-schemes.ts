// The Node tests run the math as the library's users and the one-file element have it: every
// scheme and rule registered (src/spline/index.ts does that on import). Files that import only the
// figure's core entry (src/spline/core.ts, through the model) would otherwise meet SchemesNotLoaded,
// which only the demo page, loading the schemes as a chunk, is built to wait for.
import '../../src/spline/index.ts';
