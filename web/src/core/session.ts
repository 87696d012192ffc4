// An incremental reconstruction session in the wasm core: a point set edited one
// insert, move or remove at a time, with its reconstruction kept up to date.
//
// Points are named by ids the session assigns (insert() returns them in order); an id is
// stable across moves and never reused. result() and changes() speak ids: result() equals
// reconstruct() of the live points in ascending id order with each index replaced by its
// id, so a group of coincident points is named by its smallest live id. changes() gives
// the edges added and removed since its previous call, which is all a renderer needs to
// patch its buffers.
//
// For the local algorithms (cncur, nn-crust) an edit costs about its Delaunay
// neighbourhood, and `incremental` is true. For the others an edit only updates the
// points and triangulation and result() / changes() recompute from scratch, so the
// caller should throttle those calls (e.g. once per animation frame or after a pause).
//
// The core session lives in wasm memory behind a numeric handle; no embind object is
// involved. dispose() frees it (a finalizer does too, as a safety net, if a wrapper is
// dropped without it). Every method after dispose() throws.
import { checkCoordinates, checkId, checkIds, checkNumber, checkOptions } from './checks';
import { RecurveError, throwIfError } from './errors';
import { unpackReconstruction } from './pack';
import type { RawSessionInfo, Reconstruction, ReconstructOptions, SessionModule } from './types';

export interface EdgeChanges {
  /** Flat id pairs [a0, b0, a1, b1, ...], a < b, sorted. */
  added: Uint32Array;
  /** Flat id pairs, sorted; disjoint from `added`. */
  removed: Uint32Array;
}

export interface EditInfo {
  /** The edit updated a local algorithm's result in place. */
  incremental: boolean;
  /** Distinct locations whose choice the edit re-decided (0 for global algorithms). */
  recomputedVertices: number;
  milliseconds: number;
}

export interface SessionInfo {
  incremental: boolean;
  /** Live points, duplicates included. */
  points: number;
  /** One more than the largest id ever assigned. */
  idBound: number;
  lastEdit: EditInfo;
}

interface Held {
  module: SessionModule;
  handle: number;
}

// Frees core sessions whose wrapper was garbage-collected without dispose().
const finalizer =
  typeof FinalizationRegistry === 'function'
    ? new FinalizationRegistry<Held>(({ module, handle }) => module.sessionDelete(handle))
    : null;

export class Session {
  private readonly module: SessionModule;
  private handle: number;
  private currentOptions: ReconstructOptions;
  private cachedIncremental: boolean;

  private constructor(module: SessionModule, handle: number, options: ReconstructOptions) {
    this.module = module;
    this.handle = handle;
    this.currentOptions = options;
    this.cachedIncremental = false;
    finalizer?.register(this, { module, handle }, this);
    this.cachedIncremental = this.info().incremental;
  }

  /** A new, empty session. Throws RecurveError for an unknown algorithm or a parameter
   * out of range. */
  static create(module: SessionModule, options: ReconstructOptions): Session {
    const copy = copyOptions(options);
    const handle = throwIfError(module.sessionCreate(copy.algorithm, copy.params ?? {}));
    return new Session(module, handle, copy);
  }

  get disposed(): boolean {
    return this.handle === 0;
  }

  /** Whether edits update the result in place (a local algorithm). */
  get incremental(): boolean {
    return this.cachedIncremental;
  }

  get options(): ReconstructOptions {
    return copyOptions(this.currentOptions);
  }

  /** Adds the points [x0, y0, x1, y1, ...] and returns their ids, consecutive and in
   * order. All or nothing: a bad coordinate throws RecurveError naming its point. */
  insert(xy: Float64Array): Uint32Array {
    return throwIfError(
      this.module.sessionInsert(this.live(), checkCoordinates(xy, 'session.insert: xy')),
    );
  }

  /** Throws RecurveError for an id that is not live or a bad coordinate. */
  move(id: number, x: number, y: number): void {
    checkId(id, 'session.move: id');
    checkNumber(x, 'session.move: x');
    checkNumber(y, 'session.move: y');
    throwIfError(this.module.sessionMove(this.live(), id, x, y));
  }

  /** Moves ids[k] to (xy[2k], xy[2k+1]), in order. On an error the points before the
   * failing one have moved. */
  moveMany(ids: Uint32Array | readonly number[], xy: Float64Array): void {
    const list = checkIds(ids, 'session.moveMany: ids');
    const to = checkCoordinates(xy, 'session.moveMany: xy');
    if (to.length !== 2 * list.length) {
      throw new RecurveError(
        `session.moveMany: ${list.length} ids but ${to.length / 2} points in xy`,
      );
    }
    throwIfError(this.module.sessionMoveMany(this.live(), list, to));
  }

  /** All or nothing: an id that is not live, or listed twice, throws RecurveError. */
  remove(ids: Uint32Array | readonly number[]): void {
    const list = checkIds(ids, 'session.remove: ids');
    throwIfError(this.module.sessionRemove(this.live(), list));
  }

  /** Switches algorithm or parameters, in the form { algorithm, params: { name: value } };
   * bad options (a parameter beside the algorithm instead of in params among them) throw
   * and keep the old ones. */
  setOptions(options: ReconstructOptions): void {
    const copy = copyOptions(options);
    throwIfError(this.module.sessionSetOptions(this.live(), copy.algorithm, copy.params ?? {}));
    this.currentOptions = copy;
    this.cachedIncremental = this.info().incremental;
  }

  /** The whole reconstruction over ids (edges, polylines, stats with points = live
   * points). O(n) for a local algorithm; a full recompute for a global one. */
  result(): Reconstruction {
    return unpackReconstruction(throwIfError(this.module.sessionResult(this.live())));
  }

  /** The edges added and removed since the previous call (or since the session began). */
  changes(): EdgeChanges {
    const raw = throwIfError(this.module.sessionChanges(this.live()));
    return { added: raw.added, removed: raw.removed };
  }

  /** The Delaunay triangulation's edges as flat id pairs, sorted. */
  delaunayEdges(): Uint32Array {
    return throwIfError(this.module.sessionDelaunayEdges(this.live()));
  }

  info(): SessionInfo {
    const raw: RawSessionInfo = throwIfError(this.module.sessionInfo(this.live()));
    return {
      incremental: raw.incremental,
      points: raw.points,
      idBound: raw.idBound,
      lastEdit: {
        incremental: raw.lastEditIncremental,
        recomputedVertices: raw.lastEditRecomputed,
        milliseconds: raw.lastEditMilliseconds,
      },
    };
  }

  /** Frees the core session. Safe to call twice. */
  dispose(): void {
    if (this.handle === 0) return;
    finalizer?.unregister(this);
    this.module.sessionDelete(this.handle);
    this.handle = 0;
  }

  private live(): number {
    if (this.handle === 0) throw new RecurveError('this session has been disposed');
    return this.handle;
  }
}

function copyOptions(options: ReconstructOptions): ReconstructOptions {
  return checkOptions(options);
}
