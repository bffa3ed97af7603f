/**
 * The why views' makers, loaded on first use (why/index.ts): a chunk of their own in the demo, so
 * a first visit does not download six figures that most pages never show.
 */
export { createArmView } from './arm';
export { createCasteljauView } from './casteljau';
export { createContinuityGallery } from './continuity';
export { createDerivativePlot } from './derivative';
export { createSlopeView } from './slope';
export { createMatrixView } from './matrix';
export { createCompareView } from './compare';
export { createWhyFrame } from './frame';
