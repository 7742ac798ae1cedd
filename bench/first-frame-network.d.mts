/** Types of bench/first-frame-network.mjs for the tests that use it. */
/** In a page, before its scripts: sets window.__firstDraw, __firstFrameShown and __ready (see the module). */
export function hookFirstDraw(): void;
