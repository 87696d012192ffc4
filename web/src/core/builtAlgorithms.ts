// The algorithm list of the core this page was built with (written by
// .ci/algorithm-list.mjs from the wasm module), so that the page can be built while its
// worker is still loading the core. RecurveClient.open checks it against the core's own.
import list from './generated/algorithms.json';
import type { AlgorithmInfo } from './types';

export const builtAlgorithms: AlgorithmInfo[] = list;
