// Mirrors the drawing into an incremental session in the session worker, so
// that a drag or a stroke updates the curves from the edge changes of each edit instead
// of a reconstruction from scratch. The drawing names points by index, the session by
// id; this keeps the two maps and patches LiveEdges from every reply.
//
// Only local algorithms (the registry's `incremental`) are mirrored. For the others no
// session is open and the app's batch reconstruction, which can be cancelled, does the
// work, as it does for everything else (polylines, score, Delaunay layer).
import type { RecurveError } from '../core/errors';
import type { SessionReply } from '../core/protocol';
import type { RemoteSession, SessionClient } from '../core/sessionClient';
import type { AlgorithmInfo, ReconstructOptions } from '../core/types';
import type { Drawing, DrawingChange } from './drawing';
import { edgeColour, LiveEdges, unknownColour } from '../model/liveEdges';

export class LiveSession {
  readonly edges = new LiveEdges();
  /** The triangulation's edges, kept while the Delaunay layer is on (setDelaunay). */
  readonly delaunay = new LiveEdges();
  /** Called after each reply changed the edges (or the session went off). */
  onUpdate: (() => void) | null = null;

  private readonly client: SessionClient;
  private readonly drawing: Drawing;
  /** The ids of the local algorithms, which edit in place. */
  private readonly local: ReadonlySet<string>;
  private options: ReconstructOptions;
  /** Whether a session mirrors the drawing. */
  private mirroring = false;
  private remote: RemoteSession | null = null;
  /** Session id of each drawing index, valid up to `size`. */
  private idOfIndex: Uint32Array = new Uint32Array(0);
  private size = 0;
  private indexOfId = new Int32Array(0);
  private idBound = 0;
  /** Drawing version of the last edit sent and of the last one answered. */
  private sentVersion = -1;
  private answeredVersion = -1;
  /** The edges have been filled from the session at least once. */
  private filled = false;
  private wantDelaunay = false;
  private delaunayFilled = false;
  private colourOfIndex: Uint8Array = new Uint8Array(0);
  private failed = false;

  constructor(
    client: SessionClient,
    drawing: Drawing,
    options: ReconstructOptions,
    algorithms: readonly AlgorithmInfo[],
  ) {
    this.client = client;
    this.drawing = drawing;
    this.local = new Set(algorithms.filter((a) => a.incremental).map((a) => a.id));
    this.options = copy(options);
    this.open();
  }

  /** The session mirrors the drawing with a local algorithm and its edges are filled. */
  get active(): boolean {
    return this.mirroring && this.filled;
  }

  /** The edges are those of the drawing as it is now. */
  get current(): boolean {
    return this.active && this.answeredVersion === this.drawing.version;
  }

  /** The Delaunay edges, when asked for and received, else null. */
  get delaunayEdges(): LiveEdges | null {
    return this.active && this.wantDelaunay && this.delaunayFilled ? this.delaunay : null;
  }

  /** Whether replies carry the triangulation's changes too (the Delaunay layer is on). */
  setDelaunay(on: boolean): void {
    if (on === this.wantDelaunay) return;
    this.wantDelaunay = on;
    this.delaunay.clear();
    this.delaunayFilled = false;
    if (this.mirroring) this.remote?.setDelaunay(on);
  }

  /** Whether the algorithm is local, so that edits go through the session. */
  isLocal(algorithm: string): boolean {
    return this.local.has(algorithm);
  }

  setOptions(options: ReconstructOptions): void {
    const next = copy(options);
    if (JSON.stringify(next) === JSON.stringify(this.options)) return;
    this.options = next;
    if (this.mirroring && this.local.has(next.algorithm)) {
      this.remote!.setOptions(next);
      this.sentVersion = this.drawing.version;
    } else this.open();
  }

  /** Colours for the live edges from the settled result: a palette class per index. */
  setColours(colourOfIndex: Uint8Array): void {
    this.colourOfIndex = colourOfIndex;
    this.edges.recolour(colourOfIndex);
  }

  /** Forwards one drawing change to the session. */
  apply(change: DrawingChange): void {
    if (!this.mirroring) {
      if (change.kind === 'replace') this.open();
      return;
    }
    const remote = this.remote!;
    const points = this.drawing.points;
    switch (change.kind) {
      case 'append': {
        const xy = points.view().slice(2 * change.start, 2 * (change.start + change.count));
        const ids = remote.insert(xy);
        this.reserve(change.start + change.count);
        for (let k = 0; k < ids.length; ++k) this.link(change.start + k, ids[k]);
        this.size = change.start + change.count;
        break;
      }
      case 'move': {
        remote.move(this.idOfIndex[change.index], points.x(change.index), points.y(change.index));
        break;
      }
      case 'moveMany': {
        const ids = new Uint32Array(change.indices.length);
        const xy = new Float64Array(2 * ids.length);
        change.indices.forEach((i, k) => {
          ids[k] = this.idOfIndex[i];
          xy[2 * k] = points.x(i);
          xy[2 * k + 1] = points.y(i);
        });
        remote.moveMany(ids, xy);
        break;
      }
      case 'truncate': {
        this.removeIds(this.idOfIndex.slice(change.count, this.size));
        this.size = change.count;
        this.edges.remap(this.indexOfId);
        this.delaunay.remap(this.indexOfId);
        break;
      }
      case 'remove': {
        const gone = new Uint32Array(change.indices.length);
        change.indices.forEach((i, k) => (gone[k] = this.idOfIndex[i]));
        this.removeIds(gone);
        const kept = new Uint32Array(this.size - gone.length);
        let w = 0;
        let k = 0;
        for (let i = 0; i < this.size; ++i) {
          if (k < change.indices.length && change.indices[k] === i) ++k;
          else kept[w++] = this.idOfIndex[i];
        }
        this.renumber(kept);
        break;
      }
      case 'insert': {
        const xy = new Float64Array(2 * change.indices.length);
        change.indices.forEach((i, k) => {
          xy[2 * k] = points.x(i);
          xy[2 * k + 1] = points.y(i);
        });
        const ids = remote.insert(xy);
        const merged = new Uint32Array(this.size + ids.length);
        let read = 0;
        let k = 0;
        for (let i = 0; i < merged.length; ++i) {
          merged[i] = k < ids.length && change.indices[k] === i ? ids[k++] : this.idOfIndex[read++];
        }
        this.renumber(merged);
        break;
      }
      case 'replace':
        this.open();
        return;
    }
    this.sentVersion = this.drawing.version;
    // Ids are never reused; start over once most of them are dead.
    if (this.idBound > 2 * points.count + 65_536) this.open();
  }

  /** Resolves when the session has answered every edit sent so far. */
  async settled(): Promise<void> {
    for (let remote = this.remote; remote; remote = this.remote === remote ? null : this.remote) {
      await remote.settled();
    }
  }

  dispose(): void {
    this.close();
  }

  private close(): void {
    this.remote?.close();
    this.remote = null;
    this.mirroring = false;
    this.edges.clear();
    this.filled = false;
    this.delaunay.clear();
    this.delaunayFilled = false;
    this.onUpdate?.();
  }

  /** A fresh session for the current options, sent the whole drawing; none for a global
   * algorithm. */
  private open(): void {
    this.remote?.close();
    this.remote = null;
    this.edges.clear();
    this.filled = false;
    this.delaunay.clear();
    this.delaunayFilled = false;
    this.idOfIndex = new Uint32Array(0);
    this.size = 0;
    this.indexOfId = new Int32Array(0);
    this.idBound = 0;
    if (this.failed || !this.local.has(this.options.algorithm)) {
      this.mirroring = false;
      this.onUpdate?.();
      return;
    }
    const remote = this.client.open(this.options);
    this.remote = remote;
    remote.onReply = (reply) => this.receive(remote, reply);
    remote.onError = (error) => this.fail(remote, error);
    this.sendAll();
  }

  private sendAll(): void {
    const points = this.drawing.points;
    this.mirroring = true;
    this.remote!.setDelaunay(this.wantDelaunay);
    const ids = points.count > 0 ? this.remote!.insert(points.view()) : new Uint32Array(0);
    this.idOfIndex = new Uint32Array(0);
    this.size = 0;
    this.renumber(ids);
    this.sentVersion = this.drawing.version;
  }

  private receive(remote: RemoteSession, reply: SessionReply): void {
    if (remote !== this.remote) return;
    // With edits still queued (perhaps new options), the reply speaks of an older state.
    const coversAll = remote.pendingEdits === 0;
    if (reply.error) {
      // The session and the drawing disagree from here on (e.g. more points than the core
      // takes). Stop mirroring until the drawing is replaced or the options change; the
      // full reconstruction reports the problem to the person.
      console.warn(`live session: ${reply.error.message}; live editing is off for now`);
      this.close();
      return;
    }
    const e = this.edges;
    for (let k = 0; k + 1 < reply.removed.length; k += 2)
      e.remove(reply.removed[k], reply.removed[k + 1]);
    for (let k = 0; k + 1 < reply.added.length; k += 2) {
      const a = reply.added[k];
      const b = reply.added[k + 1];
      const ia = a < this.indexOfId.length ? this.indexOfId[a] : -1;
      const ib = b < this.indexOfId.length ? this.indexOfId[b] : -1;
      e.add(a, b, ia, ib, edgeColour(this.colourOfIndex, ia, ib));
    }
    if (reply.delaunayAdded && reply.delaunayRemoved && this.wantDelaunay) {
      const d = this.delaunay;
      const r = reply.delaunayRemoved;
      for (let k = 0; k + 1 < r.length; k += 2) d.remove(r[k], r[k + 1]);
      const a = reply.delaunayAdded;
      for (let k = 0; k + 1 < a.length; k += 2) {
        const ia = a[k] < this.indexOfId.length ? this.indexOfId[a[k]] : -1;
        const ib = a[k + 1] < this.indexOfId.length ? this.indexOfId[a[k + 1]] : -1;
        d.add(a[k], a[k + 1], ia, ib, unknownColour);
      }
      this.delaunayFilled = true;
    }
    if (coversAll) {
      this.answeredVersion = this.sentVersion;
      this.filled = true;
    }
    this.onUpdate?.();
  }

  private fail(remote: RemoteSession, error: Error | RecurveError): void {
    if (remote !== this.remote) return;
    console.warn(`live session failed: ${error.message}`);
    this.failed = true;
    this.open();
  }

  private removeIds(ids: Uint32Array): void {
    if (ids.length === 0) return;
    this.remote!.remove(ids);
    for (const id of ids) this.indexOfId[id] = -1;
  }

  private link(index: number, id: number): void {
    this.idOfIndex[index] = id;
    if (id >= this.indexOfId.length) {
      const grown = new Int32Array(Math.max(2 * this.indexOfId.length, id + 1, 1024)).fill(-1);
      grown.set(this.indexOfId);
      this.indexOfId = grown;
    }
    this.indexOfId[id] = index;
    this.idBound = Math.max(this.idBound, id + 1);
  }

  /** Makes room for `count` indices in idOfIndex, keeping its contents. */
  private reserve(count: number): void {
    if (this.idOfIndex.length >= count) return;
    const grown = new Uint32Array(Math.max(count, 2 * this.idOfIndex.length));
    grown.set(this.idOfIndex.subarray(0, this.size));
    this.idOfIndex = grown;
  }

  /** Takes a new index → id map (after a removal or an insertion) and remaps the edges. */
  private renumber(idOfIndex: Uint32Array): void {
    this.idOfIndex = idOfIndex;
    this.size = idOfIndex.length;
    this.indexOfId.fill(-1);
    for (let i = 0; i < idOfIndex.length; ++i) this.link(i, idOfIndex[i]);
    this.edges.remap(this.indexOfId);
    this.delaunay.remap(this.indexOfId);
  }
}

function copy(options: ReconstructOptions): ReconstructOptions {
  return { algorithm: options.algorithm, params: { ...(options.params ?? {}) } };
}
