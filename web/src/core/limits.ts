// The core's input limits (README "Input rules"), for the parts of the app that must refuse
// input before it replaces anything: links, files, the autosave.

/** Largest |x| or |y| the core accepts: beyond it squared distances overflow. */
export const coordinateLimit = 1e150;

/** Most points the core takes in one call (and the CLI reads from one file). */
export const pointLimit = 4_000_000;

/** Index of the first point that is not finite or lies beyond ±coordinateLimit, or -1. */
export function firstOutOfRange(xy: ArrayLike<number>): number {
  for (let i = 0; i < xy.length; ++i) {
    // Written so that NaN fails too.
    if (!(Math.abs(xy[i]) <= coordinateLimit)) return i >> 1;
  }
  return -1;
}
