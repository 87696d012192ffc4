// The results table's sorting and CSV export, and the parameter sweep: the order of rows
// by each kind of column (rows without a value last), CSV that reads back field by field,
// and a sweep of CNCUR's δ over the gallery's noisy circle with the real engine, its
// values from the registry's descriptor, each run on the sweep's channel.
import { beforeAll, describe, expect, it } from 'vitest';
import type { Engine } from '../../../web/src/core/engine';
import type { AlgorithmInfo, Score } from '../../../web/src/core/types';
import { findExample } from '../../../web/src/editor/examples';
import {
  defaultRange,
  ParameterSweep,
  rangeProblem,
  sweepable,
  sweepChannel,
  sweepMeasures,
  sweepValues,
  type SweepRange,
} from '../../../web/src/editor/parameterSweep';
import {
  nextSort,
  resultsCsv,
  sortRows,
  type ResultRow,
} from '../../../web/src/editor/resultsTable';
import { FakeClient, flush } from '../helpers/editorFixture';
import { loadEngine } from '../helpers/wasmModule';

let engine: Engine;
let algorithms: AlgorithmInfo[];
beforeAll(async () => {
  engine = await loadEngine();
  algorithms = engine.algorithms();
});

function row(id: string, values: Partial<ResultRow> = {}): ResultRow {
  return {
    id,
    name: id,
    state: 'done',
    stale: false,
    edges: null,
    shape: null,
    ms: null,
    score: null,
    note: '',
    ...values,
  };
}

const scored = (f1: number, exact = false) => ({ f1, exact, hausdorff: 1 - f1 }) as Score;

describe('results table: sorting', () => {
  const rows = [
    row('b', { edges: 10, score: scored(0.5), ms: 3 }),
    row('a', { edges: 7, score: scored(1, true), ms: 30 }),
    row('skipped', { state: 'skipped' }),
    row('c', { edges: 10, score: scored(0.75), ms: 0.5 }),
  ];
  const ids = (list: ResultRow[]) => list.map((r) => r.id);

  it('keeps the registry order without a sort', () => {
    expect(ids(sortRows(rows, null))).toEqual(['b', 'a', 'skipped', 'c']);
  });

  it('sorts numbers each way, rows without a value last both ways, ties in registry order', () => {
    expect(ids(sortRows(rows, { key: 'f1', direction: 'ascending' }))).toEqual([
      'b',
      'c',
      'a',
      'skipped',
    ]);
    expect(ids(sortRows(rows, { key: 'f1', direction: 'descending' }))).toEqual([
      'a',
      'c',
      'b',
      'skipped',
    ]);
    expect(ids(sortRows(rows, { key: 'edges', direction: 'descending' }))).toEqual([
      'b',
      'c',
      'a',
      'skipped',
    ]);
    expect(ids(sortRows(rows, { key: 'ms', direction: 'ascending' }))).toEqual([
      'c',
      'b',
      'a',
      'skipped',
    ]);
    expect(ids(sortRows(rows, { key: 'exact', direction: 'descending' }))[0]).toBe('a');
  });

  it('sorts names alphabetically, whatever their case', () => {
    const named = [
      row('x', { name: 'crust' }),
      row('y', { name: 'Auto' }),
      row('z', { name: 'OTR' }),
    ];
    expect(ids(sortRows(named, { key: 'name', direction: 'ascending' }))).toEqual(['y', 'x', 'z']);
  });

  it('sorts ascending on the first press of a heading, then each way in turn', () => {
    const first = nextSort(null, 'f1');
    expect(first).toEqual({ key: 'f1', direction: 'ascending' });
    const second = nextSort(first, 'f1');
    expect(second.direction).toBe('descending');
    expect(nextSort(second, 'f1').direction).toBe('ascending');
    expect(nextSort(second, 'edges')).toEqual({ key: 'edges', direction: 'ascending' });
  });
});

/** Parses CSV as RFC 4180 writes it (quoted fields with doubled quotes). */
function parseCsv(text: string): string[][] {
  const out: string[][] = [];
  let fields: string[] = [];
  let field = '';
  let quoted = false;
  for (let i = 0; i < text.length; ++i) {
    const c = text[i];
    if (quoted) {
      if (c === '"' && text[i + 1] === '"') {
        field += '"';
        ++i;
      } else if (c === '"') quoted = false;
      else field += c;
    } else if (c === '"') quoted = true;
    else if (c === ',') {
      fields.push(field);
      field = '';
    } else if (c === '\r' && text[i + 1] === '\n') {
      fields.push(field);
      out.push(fields);
      fields = [];
      field = '';
      ++i;
    } else field += c;
  }
  return out;
}

describe('results table: CSV', () => {
  it('writes a header and a row per algorithm in the order given, numbers in full', () => {
    const shape = { closed: 1, open: 2, pieces: 3, loops: 1 } as ResultRow['shape'];
    const rows = [
      row('cncur', {
        name: 'CNCUR',
        edges: 116,
        shape,
        ms: 0.123456,
        score: { ...scored(0.9151515), topologyCorrect: false },
        note: 'said "so", twice, here',
      }),
      row('otr', { name: 'OTR', state: 'skipped', note: 'skipped: about 3 s on 2,000 points' }),
    ];
    const table = parseCsv(resultsCsv(rows));
    expect(table[0]).toEqual([
      'algorithm',
      'id',
      'state',
      'edges',
      'closed_curves',
      'open_curves',
      'pieces',
      'loops',
      'time_ms',
      'exact',
      'f1',
      'hausdorff',
      'topology_correct',
      'note',
    ]);
    expect(table).toHaveLength(3);
    expect(table[1]).toEqual([
      'CNCUR',
      'cncur',
      'done',
      '116',
      '1',
      '2',
      '3',
      '1',
      '0.123456',
      'false',
      '0.9151515',
      String(1 - 0.9151515),
      'false',
      'said "so", twice, here',
    ]);
    // A row without figures has empty fields, and its note whole.
    expect(table[2].slice(3, 13).every((f) => f === '')).toBe(true);
    expect(table[2][13]).toBe('skipped: about 3 s on 2,000 points');
  });
});

describe('parameter sweep: the range', () => {
  const range = (values: Partial<SweepRange> = {}): SweepRange => ({
    algorithm: 'cncur',
    param: 'delta',
    from: 1,
    to: 3,
    count: 5,
    ...values,
  });

  it('spaces the values evenly, both ends included', () => {
    expect(sweepValues(range())).toEqual([1, 1.5, 2, 2.5, 3]);
    expect(sweepValues(range({ from: 0, to: 1, count: 11 }))[3]).toBe(0.3);
  });

  it('starts on the whole of the parameter’s range from its descriptor', () => {
    for (const info of sweepable(algorithms)) {
      for (const p of info.params) {
        const r = defaultRange(info, p);
        expect([r.from, r.to]).toEqual([p.min, p.max]);
        expect(rangeProblem(algorithms, r)).toBeNull();
      }
    }
    // Only algorithms with a parameter can be swept.
    expect(sweepable(algorithms).every((a) => a.params.length > 0)).toBe(true);
    expect(sweepable(algorithms).map((a) => a.id)).toContain('cncur');
  });

  it('refuses a range the descriptor does not allow, naming the field', () => {
    const delta = algorithms.find((a) => a.id === 'cncur')!.params[0];
    expect(rangeProblem(algorithms, range({ from: delta.min - 1 }))).toMatch(
      new RegExp(`^From \\(${delta.min - 1}\\) lies outside δ`),
    );
    expect(rangeProblem(algorithms, range({ to: delta.max + 1 }))).toMatch(/^To \(/);
    expect(rangeProblem(algorithms, range({ from: NaN }))).toBe('From is not a number.');
    expect(rangeProblem(algorithms, range({ from: 3, to: 2 }))).toBe('From must be less than To.');
    expect(rangeProblem(algorithms, range({ count: 1 }))).toMatch(/^Values must be/);
    expect(rangeProblem(algorithms, range({ count: 2.5 }))).toMatch(/^Values must be/);
    expect(rangeProblem(algorithms, range({ param: 'rho' }))).toBe('CNCUR has no parameter “rho”.');
    expect(rangeProblem(algorithms, range({ algorithm: 'nope' }))).toMatch(/“nope”/);
  });
});

describe('parameter sweep: the runs', () => {
  function setUp() {
    const example = findExample('noise')!.build();
    const client = new FakeClient(engine);
    let version = 1;
    const params: Record<string, Record<string, number>> = { cncur: {}, otr: { tolerance: 0.1 } };
    const source = {
      algorithms,
      points: () => example.xy,
      truth: () => example.truth,
      params: (id: string) => params[id] ?? {},
      drawingVersion: () => version,
    };
    const sweep = new ParameterSweep(client, source);
    const edit = () => ++version;
    return { client, sweep, example, params, edit };
  }

  it('runs each value on its own channel and scores it against the truth', async () => {
    const { client, sweep, example } = setUp();
    await sweep.run({ algorithm: 'cncur', param: 'delta', from: 1, to: 3, count: 5 });
    const sent = client.on(sweepChannel);
    expect(sent.map((r) => r.options)).toEqual(
      [1, 1.5, 2, 2.5, 3].map((delta) => ({ algorithm: 'cncur', params: { delta } })),
    );
    expect(sent.every((r) => r.request.truth === example.truth)).toBe(true);
    expect(sweep.points.map((p) => p.state)).toEqual(Array(5).fill('done'));
    expect(sweep.running).toBe(false);
    // Each point's figures are the engine's for its δ.
    for (const p of sweep.points) {
      const r = engine.reconstruct(example.xy, { algorithm: 'cncur', params: { delta: p.value } });
      expect(p.edges).toBe(r.stats.edges);
      expect(p.score?.f1).toBe(engine.evaluate(example.xy, r.edges, example.truth).f1);
      expect(sweepMeasures.f1.of(p)).toBe(p.score?.f1);
    }
    // δ changes the result over this range.
    expect(new Set(sweep.points.map((p) => p.edges)).size).toBeGreaterThan(1);
  });

  it('keeps the algorithm’s other parameters, and refuses a bad range changing nothing', async () => {
    const { client, sweep } = setUp();
    await sweep.run({ algorithm: 'otr', param: 'relevance', from: 1, to: 2, count: 2 });
    expect(client.on(sweepChannel).map((r) => r.options.params)).toEqual([
      { tolerance: 0.1, relevance: 1 },
      { tolerance: 0.1, relevance: 2 },
    ]);
    const before = sweep.points;
    await expect(
      sweep.run({ algorithm: 'otr', param: 'relevance', from: 2, to: 1, count: 2 }),
    ).rejects.toThrow('From must be less than To.');
    expect(sweep.points).toBe(before);
    expect(sweep.range?.from).toBe(1);
  });

  it('a new sweep supersedes the one in progress; an edit of the drawing makes it stale', async () => {
    const { client, sweep, edit } = setUp();
    client.held.add(sweepChannel);
    const first = sweep.run({ algorithm: 'cncur', param: 'delta', from: 1, to: 3, count: 3 });
    await flush();
    const second = sweep.run({ algorithm: 'cncur', param: 'delta', from: 2, to: 4, count: 2 });
    client.held.delete(sweepChannel);
    for (const r of client.on(sweepChannel)) client.reply(r);
    await flush();
    await first;
    for (const r of client.on(sweepChannel).slice(2)) client.reply(r);
    await second;
    expect(sweep.points.map((p) => [p.value, p.state])).toEqual([
      [2, 'done'],
      [4, 'done'],
    ]);
    // Another algorithm picked: nothing the sweep ran on changed.
    sweep.changed();
    expect(sweep.stale).toBe(false);
    edit();
    sweep.changed();
    expect(sweep.stale).toBe(true);
    // Run again, it is fresh.
    await sweep.run({ algorithm: 'cncur', param: 'delta', from: 2, to: 4, count: 2 });
    expect(sweep.stale).toBe(false);
  });

  it('stops at an edit in progress, saying so for the values not run', async () => {
    const { client, sweep, edit } = setUp();
    client.held.add(sweepChannel);
    const running = sweep.run({ algorithm: 'cncur', param: 'delta', from: 1, to: 3, count: 3 });
    await flush();
    edit();
    sweep.changed();
    client.held.delete(sweepChannel);
    for (const r of client.on(sweepChannel)) client.reply(r);
    await running;
    expect(sweep.stale).toBe(true);
    expect(sweep.running).toBe(false);
    expect(client.on(sweepChannel)).toHaveLength(1);
    expect(sweep.points.map((p) => p.note)).toEqual(Array(3).fill('stopped: the drawing changed'));
  });
});
