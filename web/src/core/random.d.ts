/** A generator of uniform numbers in [0, 1) (mulberry32); the same seed gives the same
 * sequence. */
export function seededRandom(seed: number): () => number;
