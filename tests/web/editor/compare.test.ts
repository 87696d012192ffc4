// Compare mode, the results table and slow runs, through the Editor in Node: a fake
// client answered by the real engine (or held, to see what is on show meanwhile), a host
// that records what the page would show and answers the slow-run dialog, manual timers
// (tests/web/helpers/editorFixture.ts).
import { beforeAll, describe, expect, it, vi } from 'vitest';
import type { Outcome, ReconstructionClient } from '../../../web/src/core/client';
import type { Engine } from '../../../web/src/core/engine';
import type {
  AlgorithmInfo,
  Reconstruction,
  ReconstructOptions,
  Score,
} from '../../../web/src/core/types';
import {
  compareChannel,
  Comparison,
  type CompareEditor,
  type SideOptions,
} from '../../../web/src/editor/compare';
import { CostModel } from '../../../web/src/editor/costModel';
import { Drawing } from '../../../web/src/editor/drawing';
import { Editor } from '../../../web/src/editor/editor';
import { enabledParams, type ParamValue } from '../../../web/src/editor/parameters';
import { ResultsTableModel, tableChannel } from '../../../web/src/editor/resultsTable';
import type { Runs } from '../../../web/src/editor/runs';
import { decodeHash, encodeHash } from '../../../web/src/io/url';
import type { EdgeErrors } from '../../../web/src/model/edgeErrors';
import type { Layers, Scene } from '../../../web/src/model/scene';
import { FakeClient, flush, ManualTimers, SlowRunAskingHost } from '../helpers/editorFixture';
import { loadEngine } from '../helpers/wasmModule';

let engine: Engine;
beforeAll(async () => {
  engine = await loadEngine();
});

function circle(n: number, r = 1): Float64Array {
  const xy = new Float64Array(2 * n);
  for (let i = 0; i < n; ++i) {
    xy[2 * i] = r * Math.cos((2 * Math.PI * i) / n);
    xy[2 * i + 1] = r * Math.sin((2 * Math.PI * i) / n);
  }
  return xy;
}

async function setUp(clock = { now: 0 }) {
  const client = new FakeClient(engine, { supersede: true });
  const host = new SlowRunAskingHost();
  const editor = new Editor({
    client,
    algorithms: client.algorithms,
    host,
    timers: new ManualTimers(),
    now: () => clock.now,
  });
  editor.viewport.resize(800, 600);
  await editor.loader.start('');
  await flush();
  return { client, host, editor, clock };
}

describe('compare mode', () => {
  it('reconstructs the other side on its own channel after each edit', async () => {
    const { client, editor } = await setUp();
    const c = editor.compare.open('split', {
      algorithm: 'alpha',
      params: editor.choice.paramsFor('alpha'),
    });
    await flush();
    expect(c.summary(0).algorithm?.id).toBe('auto');
    expect(c.summary(1).algorithm?.id).toBe('alpha');
    expect(c.summary(1).stale).toBe(false);
    const n = editor.drawing.points.count;
    expect(c.summary(1).result?.stats.points).toBe(n);
    // The truth of the example scores both sides.
    expect(c.summary(0).score?.exact).toBe(true);
    expect(c.summary(1).score?.exact).toBe(false);
    editor.drawing.add([5, 5]);
    expect(c.summary(1).stale).toBe(true);
    await flush();
    const last = client.on(compareChannel).at(-1)!;
    expect(last.xy.length / 2).toBe(n + 1);
    expect(last.options.algorithm).toBe('alpha');
    expect(c.summary(1).result?.stats.points).toBe(n + 1);
    expect(c.scene().result).toBe(c.summary(1).result);
    // Off: no more requests on the compare channel.
    editor.compare.close();
    const count = client.on(compareChannel).length;
    editor.drawing.add([6, 6]);
    await flush();
    expect(client.on(compareChannel)).toHaveLength(count);
    expect(editor.compare.comparison).toBeNull();
  });

  it('draws each side with its own errors against the truth, whichever side is edited', async () => {
    const { editor } = await setUp();
    const c = editor.compare.open('split', {
      algorithm: 'alpha',
      params: editor.choice.paramsFor('alpha'),
    });
    await flush();
    const wrong = (e: EdgeErrors | null) => (e ? e.extra.length + e.missing.length : -1);
    // Auto is exact on the default example, alpha is not.
    expect(wrong(editor.frames.scene().errors)).toBe(0);
    expect(wrong(c.scene().errors)).toBeGreaterThan(0);
    c.select(1);
    await flush();
    // The editor has alpha now; the other side (auto, on the left) keeps its own errors.
    expect(wrong(editor.frames.scene().errors)).toBeGreaterThan(0);
    expect(wrong(c.scene().errors)).toBe(0);
  });

  it('selecting the other side swaps it with the editor, which edits it from then on', async () => {
    const { editor, host } = await setUp();
    editor.choice.select('cncur');
    editor.choice.setParam('delta', { value: 1.2, enabled: true });
    await flush();
    // One algorithm with two parameter sets.
    const c = editor.compare.open('overlay', {
      algorithm: 'cncur',
      params: { delta: { value: 2.5, enabled: true } },
    });
    await flush();
    const leftResult = editor.shown.current()!.result;
    c.select(1);
    expect(c.active).toBe(1);
    expect(host.algorithm).toBe('cncur');
    expect(editor.choice.options().params).toEqual({ delta: 2.5 });
    // The editor's result became the left side's without a new run.
    expect(c.summary(0).result).toBe(leftResult);
    expect(enabledParams(c.side(0).params)).toEqual({ delta: 1.2 });
    editor.choice.setParam('delta', { value: 3, enabled: true });
    expect(enabledParams(c.side(1).params)).toEqual({ delta: 3 });
    expect(enabledParams(c.side(0).params)).toEqual({ delta: 1.2 });
    // The link holds the left side as its own algorithm and the right in cmp.
    const state = editor.snapshotState();
    expect(state.params).toEqual({ delta: 1.2 });
    expect(state.compare).toEqual({
      mode: 'overlay',
      algorithm: 'cncur',
      params: { delta: 3 },
      active: 1,
    });
  });

  it('stops the other side’s run in the worker, leaving that side empty', async () => {
    const { client, editor } = await setUp();
    client.held.add(compareChannel);
    const c = editor.compare.open('split', { algorithm: 'crust', params: {} });
    await flush();
    expect(c.busy).toBe(true);
    c.stop();
    expect(client.cancelled).toEqual([compareChannel]);
    expect(c.busy).toBe(false);
    expect(c.summary(1)).toMatchObject({ result: null, note: 'stopped' });
    // The edited side is not touched, and the next edit runs the other side again.
    expect(c.summary(0).result).not.toBeNull();
    client.held.clear();
    editor.drawing.add([7, 7]);
    await flush();
    expect(c.summary(1).result?.stats.points).toBe(editor.drawing.points.count);
  });

  it('opens a link with compare mode, and refuses one comparing with an unknown algorithm', async () => {
    const { editor, host } = await setUp();
    const hash = await encodeHash({
      example: 'blob',
      algorithm: 'auto',
      params: {},
      compare: { mode: 'split', algorithm: 'crust', params: {}, active: 1 },
    });
    expect(await editor.loader.openHash(hash, true)).toBe(true);
    await flush();
    const c = editor.compare.comparison!;
    expect(c.mode).toBe('split');
    expect(c.active).toBe(1);
    expect(host.algorithm).toBe('crust');
    expect(c.side(0).algorithm).toBe('auto');
    expect(c.summary(0).result?.stats.points).toBe(editor.drawing.points.count);
    const back = await decodeHash(await encodeHash(editor.snapshotState()));
    expect(back?.compare).toEqual({ mode: 'split', algorithm: 'crust', params: {}, active: 1 });
    expect(back?.algorithm).toBe('auto');

    const bad = '#ex=blob&alg=auto&cmp=split&cmp.alg=nope';
    expect(await editor.loader.openHash(bad, true)).toBe(false);
    expect(host.messages.at(-1)?.text).toMatch(/compares with an unknown algorithm/);
    expect(editor.compare.comparison).toBe(c);
    // A link without compare mode turns it off.
    expect(await editor.loader.openHash('#ex=blob&alg=cncur', true)).toBe(true);
    expect(editor.compare.comparison).toBeNull();
  });
});

describe('slow runs', () => {
  it('asks before a run expected to take seconds; no goes back to the last algorithm', async () => {
    const { client, editor, host } = await setUp();
    editor.loader.importPoints(circle(20_000), 'big circle');
    await flush();
    expect(host.questions).toEqual([]);
    host.answer = false;
    const before = client.on('main').length;
    editor.choice.select('otr');
    await flush();
    expect(host.questions).toHaveLength(1);
    expect(host.questions[0]).toMatchObject({ algorithm: 'otr', name: 'OTR', points: 20_000 });
    expect(host.questions[0].estimateMs).toBeGreaterThan(4_000);
    // OTR never reached the worker; auto is back and its result stands.
    expect(
      client
        .on('main')
        .slice(before)
        .map((r) => r.options.algorithm),
    ).toEqual(['auto']);
    expect(host.algorithm).toBe('auto');
    expect(host.messages.at(-1)?.text).toMatch(
      /OTR was not run: about .* on 20,000 points; back to Auto/,
    );
    expect(editor.shown.fresh()?.stats.points).toBe(20_000);
  });

  it('shows a run in progress over a stale result, and Cancel stops it in the worker', async () => {
    const clock = { now: 0 };
    const { client, editor, host } = await setUp(clock);
    editor.loader.importPoints(circle(20_000), 'big circle');
    await flush();
    client.held.add('main');
    editor.choice.select('otr');
    await flush();
    const running = host.runs.at(-1)!;
    expect(running).toMatchObject({
      phase: 'running',
      algorithm: 'otr',
      points: 20_000,
      stale: true,
    });
    // What is on show is auto's result, no longer the current one.
    expect(editor.shown.current()).toBeNull();
    clock.now = 7_000;
    editor.runs.cancel();
    expect(client.cancelled).toEqual(['main']);
    expect(host.runs.at(-1)).toMatchObject({
      phase: 'cancelled',
      ranMs: 7_000,
      revertedTo: 'Auto',
    });
    expect(host.messages.at(-1)?.text).toMatch(/Cancelled OTR after 7 s; back to Auto/);
    expect(host.algorithm).toBe('auto');
    await flush();
    const auto = client.on('main').at(-1)!;
    expect(auto.options.algorithm).toBe('auto');
    client.reply(auto);
    await flush();
    expect(host.runs.at(-1)).toMatchObject({ phase: 'idle', stale: false });
    expect(editor.shown.current()?.result.stats.points).toBe(20_000);
    // The cancelled algorithm is asked about again next time.
    host.answer = false;
    editor.choice.select('otr');
    await flush();
    expect(host.questions.map((q) => q.algorithm)).toEqual(['otr', 'otr']);
  });

  it('asks before a slow run on the compared side too; no leaves that side empty', async () => {
    const { client, editor, host } = await setUp();
    editor.loader.importPoints(circle(20_000), 'big circle');
    await flush();
    host.answer = false;
    const c = editor.compare.open('split', {
      algorithm: 'otr',
      params: editor.choice.paramsFor('otr'),
    });
    await flush();
    expect(host.questions.map((q) => q.algorithm)).toEqual(['otr']);
    expect(client.on(compareChannel)).toHaveLength(0);
    expect(c.summary(1)).toMatchObject({ result: null, note: 'not run (slow at this size)' });
    // The edited side is untouched.
    expect(c.summary(0).result?.stats.points).toBe(20_000);
    // A yes runs it, on the compare channel.
    host.answer = true;
    client.held.add(compareChannel);
    c.setAlgorithm(1, 'alpha');
    c.setAlgorithm(1, 'otr');
    await flush();
    expect(host.questions.map((q) => q.algorithm)).toEqual(['otr', 'otr']);
    expect(client.on(compareChannel).at(-1)!.options.algorithm).toBe('otr');
  });

  it('asks once per algorithm and size: a yes covers later edits', async () => {
    const { editor, host, client } = await setUp();
    editor.loader.importPoints(circle(20_000), 'big circle');
    await flush();
    client.held.add('main');
    editor.choice.select('otr');
    await flush();
    expect(host.questions).toHaveLength(1);
    editor.drawing.add([3, 3]);
    await flush();
    expect(host.questions).toHaveLength(1);
    expect(client.on('main').at(-1)!.xy.length / 2).toBe(20_001);
  });
});

describe('results table', () => {
  function table(editor: Editor, client: FakeClient, timers = new ManualTimers()) {
    const model = new ResultsTableModel(client, editor.tableSource(), timers);
    const stop = editor.watch(() => model.changed());
    return { model, timers, stop };
  }

  it('runs every algorithm on the drawing with its figures and score', async () => {
    const { editor, client } = await setUp();
    const { model } = table(editor, client);
    model.open();
    await flush();
    expect(model.rows.map((r) => r.id)).toEqual(editor.choice.algorithms.map((a) => a.id));
    const n = editor.drawing.points.count;
    for (const r of model.rows) {
      expect(r.state, r.id).toBe('done');
      const request = client.on(tableChannel).find((q) => q.options.algorithm === r.id)!;
      expect(request.xy.length / 2).toBe(n);
      expect(request.options.params).toEqual(enabledParams(editor.choice.paramsFor(r.id)));
      const direct = engine.reconstruct(request.xy, request.options);
      expect(r.edges, r.id).toBe(direct.stats.edges);
      expect(r.shape!.closed + r.shape!.open).toBe(direct.polylines.length);
      expect(r.ms).toBeGreaterThanOrEqual(0);
      expect(r.score, r.id).not.toBeNull();
    }
    expect(model.rows.find((r) => r.id === 'auto')!.score!.exact).toBe(true);
    expect(model.rows.find((r) => r.id === 'alpha')!.score!.exact).toBe(false);
  });

  it('marks rows stale on an edit and recomputes after the pause, superseding the old pass', async () => {
    const { editor, client } = await setUp();
    const { model, timers, stop } = table(editor, client);
    client.held.add(tableChannel);
    model.open();
    await flush();
    expect(model.rows[0].state).toBe('running');
    editor.drawing.add([4, 4]);
    await flush();
    // The old pass stops; nothing more is sent until the pause is over.
    const sent = client.on(tableChannel).length;
    client.reply(client.on(tableChannel).at(-1)!);
    await flush();
    expect(client.on(tableChannel)).toHaveLength(sent);
    timers.runAll();
    await flush();
    const fresh = client.on(tableChannel).at(-1)!;
    expect(fresh.xy.length / 2).toBe(editor.drawing.points.count);
    client.held.clear();
    client.reply(fresh);
    await flush();
    expect(model.rows.every((r) => r.state === 'done' && !r.stale)).toBe(true);
    // Without the truth (a point was added) there is no score.
    expect(model.rows.every((r) => r.score === null)).toBe(true);
    stop();
    model.close();
  });

  it('skips an algorithm expected to be slow at this size until run anyway', async () => {
    const { editor, client } = await setUp();
    editor.loader.importPoints(circle(20_000), 'big circle');
    await flush();
    const { model } = table(editor, client);
    model.open();
    await flush();
    const otr = model.rows.find((r) => r.id === 'otr')!;
    expect(otr.state).toBe('skipped');
    expect(otr.note).toMatch(/^skipped: about .* on 20,000 points$/);
    expect(client.on(tableChannel).some((r) => r.options.algorithm === 'otr')).toBe(false);
    expect(model.rows.find((r) => r.id === 'cncur')!.state).toBe('done');
    // Run anyway sends it (held here: OTR on 20,000 points is slow in Node too).
    client.held.add(tableChannel);
    model.runAnyway('otr');
    await flush();
    await flush();
    const sent = client.on(tableChannel).map((r) => r.options.algorithm);
    // The pass reaches OTR after the rows before it.
    for (let k = 0; k < 10 && !sent.includes('otr'); ++k) {
      client.reply(client.on(tableChannel).at(-1)!);
      await flush();
      sent.splice(0, sent.length, ...client.on(tableChannel).map((r) => r.options.algorithm));
    }
    expect(sent).toContain('otr');
    expect(otr.state).toBe('running');
    model.close();
  });
});

/** A request the scripted client holds until the test answers it. */
interface Held {
  xy: Float64Array;
  options: ReconstructOptions;
  truth: Uint32Array | null | undefined;
  done(result: Reconstruction, score?: Promise<Score | null>): void;
  fail(error: Error): void;
}

/** A client whose every request waits to be answered by hand, optionally without cancel. */
function scriptedClient(canCancel = true) {
  const held: Held[] = [];
  const cancelled: string[] = [];
  const client: ReconstructionClient = {
    reconstruct: (xy, options, request = {}) =>
      new Promise<Outcome>((resolve, reject) =>
        held.push({
          xy: xy.slice(),
          options,
          truth: request.truth,
          done: (result, score = Promise.resolve(null)) =>
            resolve({ status: 'done', result, delaunayEdges: null, score, elapsedMs: 0 }),
          fail: reject,
        }),
      ),
  };
  if (canCancel) client.cancel = (channel) => void cancelled.push(channel ?? 'main');
  return { client, held, cancelled };
}

/** A made-up result over `points` points with these edges. */
function made(points: number, edges: number[] = [], extra: Partial<Reconstruction> = {}) {
  return {
    edges: Uint32Array.from(edges),
    polylines: [],
    stats: { points, duplicatesMerged: 0, milliseconds: 5 },
    warnings: [],
    ...extra,
  } as unknown as Reconstruction;
}

/** A square's corners, its four sides the truth. */
const square = Float64Array.of(0, 0, 1, 0, 1, 1, 0, 1);
const squareTruth = Uint32Array.of(0, 1, 1, 2, 2, 3, 0, 3);

/** The editor's side of compare mode, in plain fields the tests set. */
function fakeEditor(algorithms: AlgorithmInfo[]) {
  const drawing = new Drawing();
  drawing.reset(square.slice());
  const costs = new CostModel(algorithms);
  const state = {
    algorithm: algorithms[0]?.id ?? 'none',
    params: {} as Record<string, Record<string, ParamValue>>,
    current: null as { result: Reconstruction; score: Score | null } | null,
    truth: null as Uint32Array | null,
    layers: { result: true, errors: true } as Partial<Layers>,
    approved: (() => true) as Runs['approved'],
    ask: (() => Promise.resolve(true)) as Runs['ask'],
    used: [] as { algorithm: string; params: Record<string, ParamValue> }[],
    draws: 0,
    states: 0,
  };
  const editor: CompareEditor = {
    algorithms,
    drawing,
    get algorithm() {
      return state.algorithm;
    },
    get applicableTruth() {
      return state.truth;
    },
    paramsFor: (id) => state.params[id] ?? {},
    useOptions: (algorithm, params) => {
      state.algorithm = algorithm;
      state.params[algorithm] = params;
      state.used.push({ algorithm, params });
    },
    runs: {
      costs,
      approved: (algorithm, points) => state.approved(algorithm, points),
      ask: (algorithm, points) => state.ask(algorithm, points),
    },
    currentResult: () => state.current,
    scene: () => ({ xy: drawing.points.view(), layers: state.layers }) as unknown as Scene,
    requestDraw: () => void ++state.draws,
    stateChanged: () => void ++state.states,
  };
  return { editor, drawing, costs, state };
}

describe('Comparison on its own', () => {
  let algorithms: AlgorithmInfo[];
  beforeAll(() => {
    algorithms = engine.algorithms();
  });

  function setUp(other: SideOptions | null = { algorithm: 'crust', params: {} }, cancel = true) {
    const parts = fakeEditor(algorithms);
    const scripted = scriptedClient(cancel);
    const c = new Comparison(parts.editor, scripted.client, 'split', other);
    let changes = 0;
    c.onChange = () => ++changes;
    return { ...parts, ...scripted, c, changes: () => changes };
  }

  it('has no note and nothing fresh before the other side’s first run', async () => {
    const { c, held } = setUp();
    expect(c.summary(1)).toMatchObject({ result: null, note: '', stale: true });
    expect(c.scene().result).toBeNull();
    await flush();
    expect(held).toHaveLength(1);
    expect(c.busy).toBe(true);
  });

  it('reports the edited side from the editor’s current result, stale without one', () => {
    const { c, state } = setUp();
    expect(c.summary(0)).toEqual({
      algorithm: algorithms[0],
      result: null,
      score: null,
      stale: true,
      note: '',
    });
    const result = made(4);
    const score = { exact: true } as Score;
    state.current = { result, score };
    expect(c.summary(0)).toMatchObject({ result, score, stale: false, note: '' });
  });

  it('drops an answer for an earlier drawing, and stays busy while the newer run goes on', async () => {
    const { c, held, drawing } = setUp();
    await flush();
    drawing.add([2, 2]);
    await flush();
    expect(held.map((h) => h.xy.length / 2)).toEqual([4, 5]);
    held[0].done(made(4));
    await flush();
    expect(c.summary(1).result).toBeNull();
    expect(c.busy).toBe(true);
    const fresh = made(5);
    held[1].done(fresh);
    await flush();
    expect(c.summary(1)).toMatchObject({ result: fresh, stale: false });
    expect(c.busy).toBe(false);
  });

  it('marks the points an edit changed for the other side’s canvas', async () => {
    const { c, drawing } = setUp();
    const changes = c.scene().pointChanges;
    expect(changes.take()).toBe('all');
    drawing.move(2, 1.5, 1.5);
    expect(changes.take()).toEqual({ from: 2, to: 3 });
    drawing.add([3, 3, 4, 4]);
    expect(changes.take()).toEqual({ from: 4, to: 6 });
    drawing.remove([0]);
    expect(changes.take()).toBe('all');
    await flush();
  });

  it('changing to the mode it has already changes nothing; another mode tells everyone', () => {
    const { c, state, changes } = setUp();
    const before = { draws: state.draws, states: state.states, changes: changes() };
    c.setMode('split');
    expect({ draws: state.draws, states: state.states, changes: changes() }).toEqual(before);
    c.setMode('overlay');
    expect(c.mode).toBe('overlay');
    expect({ draws: state.draws, states: state.states, changes: changes() }).toEqual({
      draws: before.draws + 1,
      states: before.states + 1,
      changes: before.changes + 1,
    });
  });

  it('ignores an unknown algorithm for either side', async () => {
    const { c, held, state } = setUp();
    await flush();
    c.setAlgorithm(1, 'nope');
    c.setAlgorithm(0, 'nope');
    await flush();
    expect(c.side(1).algorithm).toBe('crust');
    expect(state.used).toEqual([]);
    expect(held).toHaveLength(1);
  });

  it('selecting the side already edited swaps nothing', () => {
    const { c, state } = setUp();
    c.select(0);
    expect(c.active).toBe(0);
    expect(c.side(1).algorithm).toBe('crust');
    expect(state.used).toEqual([]);
  });

  it('selecting the other side without a current editor result runs the side left', async () => {
    const { c, held, state } = setUp();
    await flush();
    c.select(1);
    expect(state.algorithm).toBe('crust');
    await flush();
    expect(held.at(-1)!.options.algorithm).toBe(algorithms[0].id);
    expect(c.summary(0).stale).toBe(true);
  });

  it('never takes an answer for options given up since, though swapped back and forth', async () => {
    const { c, held, state } = setUp({ algorithm: 'alpha', params: {} });
    await flush();
    // alpha runs as the other side; the editor's result moves over when B is selected.
    const editorResult = made(4);
    state.current = { result: editorResult, score: null };
    c.select(1);
    expect(c.summary(0).result).toBe(editorResult);
    c.setAlgorithm(0, 'crust');
    await flush();
    expect(held.map((h) => h.options.algorithm)).toEqual(['alpha', 'crust']);
    held[0].done(made(4, [0, 1]));
    await flush();
    expect(c.summary(0)).toMatchObject({ result: editorResult, stale: true });
  });

  it('the other side is stale once its options change', async () => {
    const { c, held } = setUp();
    await flush();
    held[0].done(made(4));
    await flush();
    expect(c.summary(1).stale).toBe(false);
    c.setAlgorithm(1, 'alpha');
    expect(c.summary(1).stale).toBe(true);
  });

  it('shows a stale result while the drawing has at least its points, not after removals', async () => {
    const { c, held, drawing } = setUp();
    await flush();
    const result = made(4, [0, 1]);
    held[0].done(result);
    await flush();
    drawing.move(1, 2, 0);
    expect(c.scene().result).toBe(result);
    drawing.add([5, 5]);
    expect(c.scene().result).toBe(result);
    drawing.remove([0, 1]);
    expect(c.scene().result).toBeNull();
    expect(c.scene().graph).toBeNull();
    expect(c.scene().proxy).toBeNull();
  });

  it('draws the other side’s own graph and proxy', async () => {
    const { c, held } = setUp();
    await flush();
    const graphEdges = Uint32Array.of(0, 1, 1, 2);
    const proxyPoints = Float64Array.of(0, 0, 1, 1);
    const proxyEdges = Uint32Array.of(0, 1);
    held[0].done(made(4, [], { graphEdges, proxyPoints, proxyEdges }));
    await flush();
    const scene = c.scene();
    expect(scene.graph).toBe(graphEdges);
    expect(scene.proxy).toEqual({ points: proxyPoints, edges: proxyEdges });
    expect(scene).toMatchObject({ live: null, liveDelaunay: null });
    c.setAlgorithm(1, 'alpha');
    await flush();
    held[1].done(made(4, [], { proxyPoints }));
    await flush();
    expect(c.scene().proxy).toBeNull();
    expect(c.scene().graph).toBeNull();
  });

  it('colours its fresh result against the truth only with both the errors and result layers', async () => {
    const { c, held, state, drawing } = setUp();
    state.truth = squareTruth;
    await flush();
    expect(held[0].truth).toBe(squareTruth);
    // Three sides right and one diagonal too many.
    held[0].done(made(4, [0, 1, 0, 2, 1, 2, 2, 3]));
    await flush();
    const errors = c.scene().errors!;
    expect(Array.from(errors.extra)).toEqual([0, 2]);
    expect(Array.from(errors.missing)).toEqual([0, 3]);
    // Computed once for the result and truth.
    expect(c.scene().errors).toBe(errors);
    state.layers = { result: false, errors: true };
    expect(c.scene().errors).toBeNull();
    state.layers = { result: true, errors: false };
    expect(c.scene().errors).toBeNull();
    state.layers = { result: true, errors: true };
    state.truth = null;
    expect(c.scene().errors).toBeNull();
    state.truth = squareTruth;
    drawing.add([3, 3]);
    expect(c.scene().result).not.toBeNull();
    expect(c.scene().errors).toBeNull();
  });

  it('counts an edge to a merged duplicate as the truth’s edge', async () => {
    const { c, held, state, drawing } = setUp();
    // A fifth point on the first corner: the core merged it into point 0.
    drawing.add([0, 0]);
    state.truth = squareTruth;
    await flush();
    held[0].done(
      made(5, [1, 2, 2, 3, 3, 4, 1, 4], {
        stats: { points: 5, duplicatesMerged: 1, milliseconds: 5 } as Reconstruction['stats'],
      }),
    );
    await flush();
    const errors = c.scene().errors!;
    expect(errors.extra).toHaveLength(0);
    expect(errors.missing).toHaveLength(0);
  });

  it('lists each side’s options and result, the stale one’s as null', async () => {
    const { c, held, state, drawing } = setUp({
      algorithm: 'cncur',
      params: { delta: { value: 2, enabled: true }, tau: { value: 1, enabled: false } },
    });
    await flush();
    const other = made(4);
    held[0].done(other);
    await flush();
    expect(c.sideResults()).toEqual([
      { options: { algorithm: algorithms[0].id, params: {} }, result: null },
      { options: { algorithm: 'cncur', params: { delta: 2 } }, result: other },
    ]);
    const mine = made(4);
    state.current = { result: mine, score: null };
    expect(c.sideResults()[0].result).toBe(mine);
    // An edit leaves the other side's result behind until its next run.
    drawing.add([3, 3]);
    expect(c.sideResults()[1].result).toBeNull();
  });

  it('stop does nothing while nothing runs, or when the client cannot stop a run', async () => {
    const idle = setUp();
    await flush();
    idle.held[0].done(made(4));
    await flush();
    const changes = idle.changes();
    idle.c.stop();
    expect(idle.cancelled).toEqual([]);
    expect(idle.c.summary(1).note).toBe('');
    expect(idle.changes()).toBe(changes);

    const plain = setUp(undefined, false);
    await flush();
    plain.c.stop();
    expect(plain.c.busy).toBe(true);
    expect(plain.c.summary(1).note).toBe('');
  });

  it('stop records at least the time the run took for the next estimate', async () => {
    const now = vi.spyOn(Date, 'now').mockReturnValue(1_000);
    try {
      const { c, costs } = setUp();
      const recorded = vi.spyOn(costs, 'recordAtLeast');
      await flush();
      now.mockReturnValue(8_000);
      c.stop();
      expect(recorded).toHaveBeenCalledWith('crust', 4, 7_000);
      expect(c.summary(1)).toMatchObject({ note: 'stopped', stale: false, result: null });
    } finally {
      now.mockRestore();
    }
  });

  it('records the time of a finished run for its algorithm and size', async () => {
    const { c, held, costs } = setUp();
    const recorded = vi.spyOn(costs, 'record');
    await flush();
    held[0].done(made(4));
    await flush();
    expect(recorded).toHaveBeenCalledWith('crust', 4, 5);
    expect(c.busy).toBe(false);
  });

  it('once closed, neither edits nor a new algorithm start a run', async () => {
    const { c, held, drawing } = setUp();
    await flush();
    drawing.add([3, 3]);
    c.close();
    await flush();
    c.setAlgorithm(1, 'alpha');
    await flush();
    expect(held).toHaveLength(1);
  });

  it('takes the algorithm after the editor’s as the default other side', () => {
    const parts = fakeEditor(algorithms);
    parts.state.algorithm = algorithms[2].id;
    const c = new Comparison(parts.editor, scriptedClient().client, 'split');
    expect(c.side(1).algorithm).toBe(algorithms[3].id);
    const none = fakeEditor([]);
    none.state.algorithm = 'auto';
    expect(new Comparison(none.editor, scriptedClient().client, 'split').side(1).algorithm).toBe(
      'auto',
    );
  });

  it('asks about a slow run with the drawing’s point count, and only then', async () => {
    const { held, state } = setUp();
    const approved: [string, number][] = [];
    const asked: string[] = [];
    state.approved = (algorithm, points) => (approved.push([algorithm, points]), true);
    state.ask = (algorithm) => (asked.push(algorithm), Promise.resolve(true));
    await flush();
    expect(approved).toEqual([['crust', 4]]);
    expect(asked).toEqual([]);
    expect(held).toHaveLength(1);
  });

  it('drops the answer to a slow-run question asked for an earlier drawing', async () => {
    const { c, held, state, drawing } = setUp();
    const answers: ((yes: boolean) => void)[] = [];
    state.approved = () => false;
    state.ask = () => new Promise<boolean>((resolve) => answers.push(resolve));
    await flush();
    drawing.add([3, 3]);
    await flush();
    expect(answers).toHaveLength(2);
    answers[0](false);
    await flush();
    expect(c.summary(1).note).toBe('');
    answers[1](true);
    await flush();
    expect(held.map((h) => h.xy.length / 2)).toEqual([5]);
  });

  it('clears the slow-run note once a run goes ahead', async () => {
    const { c, held, state } = setUp();
    state.approved = () => false;
    state.ask = () => Promise.resolve(false);
    await flush();
    expect(c.summary(1).note).toBe('not run (slow at this size)');
    state.ask = () => Promise.resolve(true);
    c.setAlgorithm(1, 'alpha');
    await flush();
    held[0].done(made(4));
    await flush();
    expect(c.summary(1)).toMatchObject({ note: '', stale: false });
  });

  it('a failed run leaves the side empty and idle', async () => {
    const { c, held } = setUp();
    await flush();
    held[0].fail(new Error('worker died'));
    await flush();
    expect(c.busy).toBe(false);
    expect(c.summary(1)).toMatchObject({ result: null, score: null, stale: false });
  });

  it('a score that fails is no score; a late score of an older result is dropped', async () => {
    const { c, held, drawing } = setUp();
    await flush();
    held[0].done(made(4), Promise.reject(new Error('truth does not fit')));
    await flush();
    expect(c.summary(1).score).toBeNull();

    let lateScore: (s: Score) => void = () => {};
    drawing.add([3, 3]);
    await flush();
    held[1].done(made(5), new Promise<Score>((resolve) => (lateScore = resolve)));
    await flush();
    drawing.add([4, 4]);
    await flush();
    const newest = made(6);
    held[2].done(newest);
    await flush();
    lateScore({ exact: true } as Score);
    await flush();
    expect(c.summary(1)).toMatchObject({ result: newest, score: null });
  });
});
