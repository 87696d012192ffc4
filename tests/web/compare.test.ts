// Compare mode, the results table and slow runs, through the Editor in Node: a fake
// client answered by the real engine (or held, to see what is on show meanwhile), a host
// that records what the page would show and answers the slow-run dialog, manual timers
// (tests/web/fixtures/editorFixture.ts).
import { beforeAll, describe, expect, it } from 'vitest';
import type { Engine } from '../../web/src/core/engine';
import { compareChannel } from '../../web/src/editor/compare';
import { Editor } from '../../web/src/editor/editor';
import { enabledParams } from '../../web/src/editor/parameters';
import { ResultsTableModel, tableChannel } from '../../web/src/editor/resultsTable';
import { decodeHash, encodeHash } from '../../web/src/io/url';
import type { EdgeErrors } from '../../web/src/model/edgeErrors';
import { FakeClient, flush, ManualTimers, SlowRunAskingHost } from './fixtures/editorFixture';
import { loadEngine } from './wasmModule';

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
