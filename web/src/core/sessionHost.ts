// The worker's side of the session protocol (protocol.ts: SessionRequest / SessionReply):
// it owns the Session objects, applies a request's edits in order and answers with the
// edge changes as transferable typed arrays. Kept apart from worker.ts so that tests can
// drive it in Node against the real wasm module.
import type { Engine } from './engine';
import { RecurveError } from './errors';
import { packReconstruction } from './pack';
import type { SessionEdit, SessionReply, SessionRequest } from './protocol';
import type { Session } from './session';

export class SessionHost {
  private readonly engine: Engine;
  private readonly sessions = new Map<number, Session>();
  /** The Delaunay edges each session last sent, for sessions whose requests ask. */
  private readonly sentDelaunay = new Map<number, Uint32Array>();

  constructor(engine: Engine) {
    this.engine = engine;
  }

  get openSessions(): number {
    return this.sessions.size;
  }

  /** Applies the request. Throws RecurveError when the session does not exist (never
   * created, closed, or lost with a restarted worker: create it again) or when `create`
   * has bad options; an edit that fails is reported in the reply instead. */
  handle(request: SessionRequest): { reply: SessionReply; transfer: ArrayBuffer[] } {
    const started = performance.now();
    if (request.create) {
      const created = this.engine.createSession(request.create);
      this.sessions.get(request.session)?.dispose();
      this.sessions.set(request.session, created);
      this.sentDelaunay.delete(request.session);
    }
    const session = this.sessions.get(request.session);
    if (!session) {
      throw new RecurveError(
        `no session ${request.session} in the worker (closed, or the worker restarted): create it again`,
      );
    }
    const inserted: Uint32Array[] = [];
    let error: SessionReply['error'] = null;
    for (let k = 0; k < request.edits.length && !error; ++k) {
      try {
        const ids = apply(session, request.edits[k]);
        if (ids) inserted.push(ids);
      } catch (e) {
        if (!(e instanceof RecurveError)) throw e;
        error = { edit: k, message: e.message, index: e.index };
      }
    }
    const changes = request.skipChanges
      ? { added: new Uint32Array(0), removed: new Uint32Array(0) }
      : session.changes();
    const transfer: ArrayBuffer[] = [];
    let delaunayAdded: Uint32Array | null = null;
    let delaunayRemoved: Uint32Array | null = null;
    if (request.delaunay) {
      const now = session.delaunayEdges();
      ({ added: delaunayAdded, removed: delaunayRemoved } = diffSortedPairs(
        this.sentDelaunay.get(request.session) ?? new Uint32Array(0),
        now,
      ));
      this.sentDelaunay.set(request.session, now);
      transfer.push(delaunayAdded.buffer as ArrayBuffer, delaunayRemoved.buffer as ArrayBuffer);
    } else this.sentDelaunay.delete(request.session);
    let result: SessionReply['result'] = null;
    if (request.full) {
      const packed = packReconstruction(session.result());
      result = packed.packed;
      transfer.push(...packed.transfer);
    }
    const info = session.info();
    const ids = concat(inserted);
    const reply: SessionReply = {
      kind: 'session',
      id: request.id,
      session: request.session,
      inserted: ids,
      added: changes.added,
      removed: changes.removed,
      delaunayAdded,
      delaunayRemoved,
      result,
      incremental: info.incremental,
      points: info.points,
      milliseconds: performance.now() - started,
      error,
    };
    if (request.close) this.close(request.session);
    transfer.push(ids.buffer as ArrayBuffer, changes.added.buffer as ArrayBuffer);
    transfer.push(changes.removed.buffer as ArrayBuffer);
    return { reply, transfer };
  }

  close(session: number): void {
    this.sessions.get(session)?.dispose();
    this.sessions.delete(session);
    this.sentDelaunay.delete(session);
  }

  /** Frees every session (before the module they live in is dropped). */
  closeAll(): void {
    for (const session of this.sessions.values()) session.dispose();
    this.sessions.clear();
    this.sentDelaunay.clear();
  }
}

function apply(session: Session, edit: SessionEdit): Uint32Array | null {
  switch (edit.op) {
    case 'insert':
      return session.insert(edit.xy);
    case 'move':
      if (edit.ids.length === 1) session.move(edit.ids[0], edit.xy[0], edit.xy[1]);
      else session.moveMany(edit.ids, edit.xy);
      return null;
    case 'remove':
      session.remove(edit.ids);
      return null;
    case 'options':
      session.setOptions(edit.options);
      return null;
  }
}

/** The pairs in `after` but not `before`, and in `before` but not `after`; both inputs
 * are flat pairs sorted by (a, b), and so are the outputs. */
export function diffSortedPairs(
  before: Uint32Array,
  after: Uint32Array,
): { added: Uint32Array; removed: Uint32Array } {
  const added: number[] = [];
  const removed: number[] = [];
  let i = 0;
  let j = 0;
  while (i < before.length || j < after.length) {
    const order =
      i >= before.length
        ? 1
        : j >= after.length
          ? -1
          : before[i] - after[j] || before[i + 1] - after[j + 1];
    if (order < 0) {
      removed.push(before[i], before[i + 1]);
      i += 2;
    } else if (order > 0) {
      added.push(after[j], after[j + 1]);
      j += 2;
    } else {
      i += 2;
      j += 2;
    }
  }
  return { added: Uint32Array.from(added), removed: Uint32Array.from(removed) };
}

function concat(parts: Uint32Array[]): Uint32Array {
  if (parts.length === 1) return parts[0];
  const out = new Uint32Array(parts.reduce((sum, p) => sum + p.length, 0));
  let at = 0;
  for (const p of parts) {
    out.set(p, at);
    at += p.length;
  }
  return out;
}
