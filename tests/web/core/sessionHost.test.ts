// The worker's session host on the real module, request by request: what each flag of a
// request (create, skipChanges, delaunay, full, close) adds to the reply, and that every
// array of the reply is in its transfer list.
import { beforeAll, describe, expect, it } from 'vitest';
import type { Engine } from '../../../web/src/core/engine';
import { unpackReconstruction } from '../../../web/src/core/pack';
import type { SessionRequest } from '../../../web/src/core/protocol';
import { diffSortedPairs, SessionHost } from '../../../web/src/core/sessionHost';
import { loadEngine } from '../helpers/wasmModule';

let engine: Engine;
beforeAll(async () => {
  engine = await loadEngine();
});

const square = Float64Array.of(0, 0, 1, 0, 1, 1, 0, 1);
let nextId = 1;
const request = (fields: Partial<SessionRequest>): SessionRequest => ({
  kind: 'session',
  id: nextId++,
  session: 1,
  edits: [],
  ...fields,
});

function pairs(flat: Uint32Array | null): string[] {
  const out: string[] = [];
  for (let k = 0; flat && k < flat.length; k += 2) out.push(`${flat[k]}-${flat[k + 1]}`);
  return out;
}

describe('SessionHost', () => {
  it('gives the ids of every insert of a request, in order, and the changes they make', () => {
    const host = new SessionHost(engine);
    const { reply, transfer } = host.handle(
      request({
        create: { algorithm: 'cncur' },
        edits: [
          { op: 'insert', xy: square.subarray(0, 4) },
          { op: 'insert', xy: square.subarray(4) },
        ],
      }),
    );
    expect([...reply.inserted]).toEqual([0, 1, 2, 3]);
    expect(pairs(reply.added)).toEqual(['0-1', '0-3', '1-2', '2-3']);
    expect(reply).toMatchObject({ error: null, points: 4, incremental: true, result: null });
    expect(reply.delaunayAdded).toBeNull();
    expect(reply.milliseconds).toBeGreaterThanOrEqual(0);
    for (const a of [reply.inserted, reply.added, reply.removed]) {
      expect(transfer).toContain(a.buffer);
    }
    host.closeAll();
  });

  it('moves one point or many, removes, and switches options, in request order', () => {
    const host = new SessionHost(engine);
    host.handle(request({ create: { algorithm: 'cncur' }, edits: [{ op: 'insert', xy: square }] }));
    // Point 3 moves far off: its edges go; moving it back with another brings them back.
    const away = host.handle(
      request({ edits: [{ op: 'move', ids: Uint32Array.of(3), xy: Float64Array.of(50, 50) }] }),
    ).reply;
    expect(pairs(away.removed)).toContain('0-3');
    const back = host.handle(
      request({
        edits: [{ op: 'move', ids: Uint32Array.of(3, 2), xy: Float64Array.of(0, 1, 1, 1) }],
      }),
    ).reply;
    expect(pairs(back.added)).toContain('0-3');
    const removed = host.handle(
      request({
        edits: [
          { op: 'remove', ids: Uint32Array.of(0) },
          { op: 'options', options: { algorithm: 'crust' } },
        ],
      }),
    ).reply;
    expect(removed).toMatchObject({ points: 3, incremental: false, error: null });
    host.closeAll();
  });

  it('skips the changes when asked, and the next reply with changes covers them', () => {
    const host = new SessionHost(engine);
    const first = host.handle(
      request({
        create: { algorithm: 'cncur' },
        edits: [{ op: 'insert', xy: square }],
        skipChanges: true,
      }),
    ).reply;
    expect(first.added).toHaveLength(0);
    expect(first.removed).toHaveLength(0);
    expect(pairs(host.handle(request({})).reply.added)).toEqual(['0-1', '0-3', '1-2', '2-3']);
    host.closeAll();
  });

  it('sends all the Delaunay edges first, then only their changes, and all again after a pause', () => {
    const host = new SessionHost(engine);
    const all = host.handle(
      request({
        create: { algorithm: 'cncur' },
        edits: [{ op: 'insert', xy: square }],
        delaunay: true,
      }),
    );
    const triangulation = pairs(all.reply.delaunayAdded);
    expect(triangulation).toHaveLength(5);
    expect(all.reply.delaunayRemoved).toHaveLength(0);
    expect(all.transfer).toContain(all.reply.delaunayAdded!.buffer);
    expect(all.transfer).toContain(all.reply.delaunayRemoved!.buffer);
    // Nothing moved: nothing to send.
    const same = host.handle(request({ delaunay: true })).reply;
    expect(same.delaunayAdded).toHaveLength(0);
    expect(same.delaunayRemoved).toHaveLength(0);
    // A request that does not ask forgets what was sent; the next one that asks gets all.
    expect(host.handle(request({})).reply.delaunayAdded).toBeNull();
    expect(pairs(host.handle(request({ delaunay: true })).reply.delaunayAdded)).toEqual(
      triangulation,
    );
    // Creating the session again starts from nothing too.
    const fresh = host.handle(
      request({
        create: { algorithm: 'cncur' },
        edits: [{ op: 'insert', xy: square }],
        delaunay: true,
      }),
    ).reply;
    expect(pairs(fresh.delaunayAdded)).toEqual(triangulation);
    host.closeAll();
  });

  it('sends the whole result when asked, its arrays transferred', () => {
    const host = new SessionHost(engine);
    const { reply, transfer } = host.handle(
      request({
        create: { algorithm: 'cncur' },
        edits: [{ op: 'insert', xy: square }],
        full: true,
      }),
    );
    const result = unpackReconstruction(reply.result!);
    expect(pairs(result.edges)).toEqual(['0-1', '0-3', '1-2', '2-3']);
    expect(result.polylines).toHaveLength(1);
    expect(transfer).toContain(reply.result!.edges.buffer);
    host.closeAll();
  });

  it('replaces a session created again, and closes one after its request when asked', () => {
    const host = new SessionHost(engine);
    host.handle(
      request({
        session: 1,
        create: { algorithm: 'cncur' },
        edits: [{ op: 'insert', xy: square }],
      }),
    );
    host.handle(request({ session: 2, create: { algorithm: 'cncur' } }));
    expect(host.openSessions).toBe(2);
    const again = host.handle(request({ session: 1, create: { algorithm: 'crust' } })).reply;
    expect(again).toMatchObject({ points: 0, incremental: false });
    expect(host.openSessions).toBe(2);
    const last = host.handle(
      request({ session: 2, edits: [{ op: 'insert', xy: square }], close: true }),
    ).reply;
    expect(last.points).toBe(4);
    expect(host.openSessions).toBe(1);
    expect(() => host.handle(request({ session: 2 }))).toThrow(
      'no session 2 in the worker (closed, or the worker restarted): create it again',
    );
    host.close(1);
    expect(host.openSessions).toBe(0);
  });

  it('stops at a failing edit, leaving the later ones undone', () => {
    const host = new SessionHost(engine);
    const { reply } = host.handle(
      request({
        create: { algorithm: 'cncur' },
        edits: [
          { op: 'insert', xy: square },
          { op: 'move', ids: Uint32Array.of(9, 1), xy: Float64Array.of(0, 0, 2, 2) },
          { op: 'remove', ids: Uint32Array.of(0) },
        ],
      }),
    );
    expect(reply.error).toMatchObject({ edit: 1 });
    expect(reply.points).toBe(4);
    host.closeAll();
  });
});

describe('diffSortedPairs', () => {
  it('compares by the second index when the first is equal, and handles either side ending', () => {
    const d = diffSortedPairs(
      Uint32Array.of(0, 1, 0, 3, 2, 5),
      Uint32Array.of(0, 2, 0, 3, 4, 4, 6, 7),
    );
    expect(pairs(d.added)).toEqual(['0-2', '4-4', '6-7']);
    expect(pairs(d.removed)).toEqual(['0-1', '2-5']);
    expect(pairs(diffSortedPairs(new Uint32Array(0), Uint32Array.of(1, 2)).added)).toEqual(['1-2']);
    expect(pairs(diffSortedPairs(Uint32Array.of(1, 2), new Uint32Array(0)).removed)).toEqual([
      '1-2',
    ]);
  });
});
