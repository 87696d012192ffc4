// The one seeded pseudo-random generator (mulberry32) of the app, its tests and its
// scripts. The gallery's examples, and so the links that name them, depend on its exact
// sequence: changing it changes their points. Plain JavaScript, with types beside it in
// random.d.ts, so that the Node scripts under tests/bench can import it as it is.

/** A generator of uniform numbers in [0, 1); the same seed gives the same sequence. */
export function seededRandom(seed) {
  let a = seed >>> 0;
  return () => {
    a = (a + 0x6d2b79f5) >>> 0;
    let t = Math.imul(a ^ (a >>> 15), a | 1);
    t ^= t + Math.imul(t ^ (t >>> 7), t | 61);
    return ((t ^ (t >>> 14)) >>> 0) / 4294967296;
  };
}
