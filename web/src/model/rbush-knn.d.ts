// rbush-knn ships no types: the one function the point index calls.
declare module 'rbush-knn' {
  import type RBush from 'rbush';

  /** Up to `n` items of `tree` (all if `n` is 0 or left out) that `predicate` accepts,
   * nearest to (x, y) first, within `maxDistance` if given. */
  export default function knn<T>(
    tree: RBush<T>,
    x: number,
    y: number,
    n?: number,
    predicate?: (item: T) => boolean,
    maxDistance?: number,
  ): T[];
}
