// applyIntent's key edits (a key's own mode, handles, T, C, B) are registered by the modules that
// emit them (the key table, the b1/b2 controls, the tangent sliders), which load after a figure's
// first view; the Node tests apply those intents directly, so they register them as those modules do.
import '../../src/model/key-intents.ts';
