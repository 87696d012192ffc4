// The package's public surface, shared by both entry points.
export {
  algorithms,
  createSession,
  createWorker,
  evaluate,
  generateDataset,
  init,
  reconstruct,
} from './api';
export { RecurveError } from '../core/errors';
export {
  polylinePoints,
  polylinesAsPoints,
  toEdgeArray,
  toFlatPairs,
  toFlatPoints,
  toPointArray,
} from './convert';
export type { EdgeList, PointList, RecurveOptions } from './convert';
export type { InitOptions } from './platform';
export type { RecurveWorker, WorkerSession } from './workerClient';
export type { EdgeChanges, EditInfo, Session, SessionInfo } from '../core/session';
export type {
  AlgorithmInfo,
  DatasetCase,
  ParamInfo,
  Polyline,
  Reconstruction,
  ReconstructOptions,
  Score,
  Stats,
} from '../core/types';
