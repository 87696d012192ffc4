// Stepping through an algorithm's stages: the typed stages the engine returns (and how
// they cross the worker boundary), the DOM-free StageStepper, and the editor asking for
// stages only while the stage bar is on.
import { beforeAll, describe, expect, it } from 'vitest';
import type { Engine } from '../../../web/src/core/engine';
import { RecurveError } from '../../../web/src/core/errors';
import { packReconstruction, unpackReconstruction } from '../../../web/src/core/pack';
import type { ReconstructOptions, Stage } from '../../../web/src/core/types';
import { Editor } from '../../../web/src/editor/editor';
import { defaultExampleId } from '../../../web/src/editor/examples';
import { playIntervalMs, StageStepper } from '../../../web/src/editor/stages';
import { encodeHash } from '../../../web/src/io/url';
import { defaultLayers } from '../../../web/src/model/scene';
import { FakeClient, flush, ManualTimers, RecordingHost } from '../helpers/editorFixture';
import { loadEngine } from '../helpers/wasmModule';

let engine: Engine;
beforeAll(async () => {
  engine = await loadEngine();
});

/** n points on a circle of radius 3, a little uneven so no two lengths tie. */
function circle(n: number): Float64Array {
  const xy = new Float64Array(2 * n);
  for (let i = 0; i < n; ++i) {
    const t = (2 * Math.PI * i) / n + 0.01 * Math.sin(7 * i);
    xy[2 * i] = 3 * Math.cos(t);
    xy[2 * i + 1] = 3 * Math.sin(t);
  }
  return xy;
}

describe('engine stages', () => {
  it('come only when asked, as typed arrays, the last one the result', () => {
    const xy = circle(40);
    const plain = engine.reconstruct(xy, { algorithm: 'sigdt' });
    expect(plain.stages).toBeUndefined();
    const r = engine.reconstruct(xy, { algorithm: 'sigdt', stages: true });
    expect(r.edges).toEqual(plain.edges);
    expect(r.stages?.map((s) => s.id)).toEqual([
      'delaunay',
      'spheres',
      'sig',
      'leaves',
      'degrees',
      'caps',
    ]);
    const stages = r.stages!;
    for (const s of stages) {
      expect(s.edges).toBeInstanceOf(Uint32Array);
      expect(s.circles).toBeInstanceOf(Float64Array);
      expect(s.points).toBeInstanceOf(Float64Array);
      expect(s.caption.length).toBeGreaterThan(10);
    }
    expect(stages[0].edges).toEqual(engine.delaunayEdges(xy));
    expect(stages.at(-1)!.edges).toEqual(r.edges);
    // One sphere of influence per point, centred on it, in the caller's coordinates.
    const spheres = stages[1].circles;
    expect(spheres.length).toBe(3 * 40);
    const centres = new Set<string>();
    for (let i = 0; i < spheres.length; i += 3) centres.add(`${spheres[i]},${spheres[i + 1]}`);
    for (let i = 0; i < 40; ++i) expect(centres.has(`${xy[2 * i]},${xy[2 * i + 1]}`)).toBe(true);
  });

  it('leave no embind handles behind, for every algorithm', () => {
    const before = engine.liveHandles();
    expect(before).toEqual(expect.any(Number));
    for (let round = 0; round < 3; ++round) {
      for (const a of engine.algorithms()) {
        const r = engine.reconstruct(circle(30), { algorithm: a.id, stages: true });
        expect(r.stages!.at(-1)!.edges).toEqual(r.edges);
      }
    }
    expect(engine.liveHandles()).toBe(before);
  });

  it('refuses a stages flag that is not a boolean', () => {
    const bad = { algorithm: 'cncur', stages: 'yes' } as unknown as ReconstructOptions;
    expect(() => engine.reconstruct(circle(10), bad)).toThrow(RecurveError);
    expect(() => engine.reconstruct(circle(10), bad)).toThrow(/options\.stages must be a boolean/);
  });

  it('cross the worker boundary with every array transferred', () => {
    const r = engine.reconstruct(circle(30), { algorithm: 'crust', stages: true });
    const { packed, transfer } = packReconstruction(r);
    for (const s of r.stages!) {
      expect(transfer).toContain(s.edges.buffer);
      expect(transfer).toContain(s.circles.buffer);
      expect(transfer).toContain(s.points.buffer);
    }
    // Transferable means distinct buffers: postMessage refuses one listed twice.
    expect(new Set(transfer).size).toBe(transfer.length);
    const back = structuredClone(packed, { transfer });
    const unpacked = unpackReconstruction(back);
    expect(unpacked.stages?.map((s) => s.id)).toEqual(['delaunay', 'voronoi', 'crust']);
    expect(unpacked.stages![1].points.length).toBeGreaterThan(0);
    expect(
      unpackReconstruction(
        packReconstruction(engine.reconstruct(circle(30), { algorithm: 'crust' })).packed,
      ).stages,
    ).toBeUndefined();
  });
});

function stage(id: string, edges = 0): Stage {
  return {
    id,
    caption: `the ${id} stage`,
    edges: new Uint32Array(2 * edges),
    circles: new Float64Array(0),
    points: new Float64Array(0),
  };
}

describe('StageStepper', () => {
  it('is off by default and then keeps no stages', () => {
    const stepper = new StageStepper(new ManualTimers());
    stepper.setStages([stage('a'), stage('b')]);
    expect(stepper.on).toBe(false);
    expect(stepper.current).toBeNull();
    expect(stepper.view()).toMatchObject({ on: false, count: 0, stage: null });
  });

  it('steps within the list and tells when something changed', () => {
    const stepper = new StageStepper(new ManualTimers());
    let changes = 0;
    stepper.onChange = () => ++changes;
    stepper.setOn(true);
    expect(stepper.view()).toMatchObject({ on: true, stage: null, count: 0 });
    stepper.setStages([stage('a'), stage('b'), stage('c')]);
    expect(stepper.current?.id).toBe('a');
    stepper.next();
    stepper.next();
    stepper.next();
    expect(stepper.view()).toMatchObject({ index: 2, count: 3 });
    stepper.previous();
    expect(stepper.current?.id).toBe('b');
    stepper.go(-5);
    expect(stepper.current?.id).toBe('a');
    stepper.go(99);
    expect(stepper.current?.id).toBe('c');
    const before = changes;
    stepper.next(); // already at the last: nothing changes
    expect(changes).toBe(before);
  });

  it('keeps the stage on show across new stages: by id, or the last', () => {
    const stepper = new StageStepper(new ManualTimers());
    stepper.setOn(true);
    stepper.setStages([stage('delaunay'), stage('sig'), stage('leaves'), stage('result')]);
    stepper.go(1);
    stepper.setStages([stage('delaunay'), stage('spheres'), stage('sig'), stage('result')]);
    expect(stepper.current?.id).toBe('sig');
    stepper.go(3);
    stepper.setStages([stage('delaunay'), stage('two-shortest'), stage('delta')]);
    expect(stepper.current?.id).toBe('delta');
    stepper.go(1);
    stepper.setStages([stage('delaunay'), stage('voronoi'), stage('crust')]);
    expect(stepper.current?.id).toBe('voronoi');
  });

  it('plays to the last stage and stops there; off forgets everything', () => {
    const timers = new ManualTimers();
    const stepper = new StageStepper(timers);
    stepper.setOn(true);
    stepper.setStages([stage('a'), stage('b'), stage('c')]);
    stepper.go(2);
    stepper.play(); // from the last, playing starts over
    expect(stepper.view()).toMatchObject({ index: 0, playing: true });
    timers.runAll();
    expect(stepper.current?.id).toBe('b');
    timers.runAll();
    expect(stepper.view()).toMatchObject({ index: 2, playing: false });
    expect(timers.pending).toBe(0);
    expect(timers.delays.every((ms) => ms === playIntervalMs)).toBe(true);

    stepper.go(0);
    stepper.togglePlay();
    stepper.togglePlay();
    expect(stepper.view().playing).toBe(false);
    expect(timers.pending).toBe(0);
    stepper.play();
    stepper.setOn(false);
    expect(timers.pending).toBe(0);
    expect(stepper.view()).toMatchObject({ on: false, count: 0, stage: null, playing: false });
    stepper.setOn(true);
    expect(stepper.current).toBeNull();
  });
});

describe('StageStepper opened at a stage (a link names it)', () => {
  it('shows that stage once the stages arrive, and reports it meanwhile', () => {
    const stepper = new StageStepper(new ManualTimers());
    stepper.openAt(2);
    expect(stepper.view()).toMatchObject({ on: true, stage: null });
    expect(stepper.position).toBe(2);
    stepper.setStages([stage('a'), stage('b'), stage('c'), stage('d')]);
    expect(stepper.current?.id).toBe('c');
    expect(stepper.position).toBe(2);
    // Later stages keep the one on show by id, as usual.
    stepper.setStages([stage('z'), stage('c'), stage('d')]);
    expect(stepper.current?.id).toBe('c');
  });

  it('shows the last stage when there are fewer, and moves at once with stages on hand', () => {
    const stepper = new StageStepper(new ManualTimers());
    stepper.openAt(7);
    stepper.setStages([stage('a'), stage('b')]);
    expect(stepper.current?.id).toBe('b');
    stepper.openAt(0);
    expect(stepper.current?.id).toBe('a');
    stepper.setOn(false);
    expect(stepper.position).toBe(0);
  });

  it('a step taken before the stages arrive replaces the stage asked for', () => {
    const stepper = new StageStepper(new ManualTimers());
    stepper.openAt(2);
    stepper.setStages([]);
    expect(stepper.position).toBe(2);
    stepper.setStages([stage('a'), stage('b'), stage('c'), stage('d')]);
    stepper.go(0);
    stepper.setStages([stage('a'), stage('b'), stage('c'), stage('d')]);
    expect(stepper.current?.id).toBe('a');
  });
});

describe('StageStepper, edge cases', () => {
  function onWith(ids: string[], timers = new ManualTimers()) {
    const stepper = new StageStepper(timers);
    stepper.setOn(true);
    stepper.setStages(ids.map((id) => stage(id)));
    return { stepper, timers };
  }

  it('forgets the stages it was given while off once turned on', () => {
    const stepper = new StageStepper(new ManualTimers());
    stepper.setStages([stage('a'), stage('b')]);
    stepper.setOn(true);
    expect(stepper.current).toBeNull();
    expect(stepper.view()).toMatchObject({ count: 0, index: 0 });
  });

  it('turning on when on already neither stops playing nor reports a change', () => {
    const { stepper, timers } = onWith(['a', 'b', 'c']);
    stepper.play();
    let changes = 0;
    stepper.onChange = () => ++changes;
    stepper.setOn(true);
    expect(changes).toBe(0);
    expect(stepper.view().playing).toBe(true);
    expect(timers.pending).toBe(1);
  });

  it('turning off goes back to the first step', () => {
    const { stepper } = onWith(['a', 'b', 'c']);
    stepper.go(2);
    stepper.setOn(false);
    expect(stepper.view().index).toBe(0);
    stepper.setOn(true);
    stepper.setStages([stage('a'), stage('b'), stage('c')]);
    expect(stepper.current?.id).toBe('a');
  });

  it('follows the last stage when more stages arrive while it is on show', () => {
    const { stepper } = onWith(['a', 'b', 'c']);
    stepper.go(2);
    stepper.setStages([stage('a'), stage('b'), stage('c'), stage('d')]);
    expect(stepper.current?.id).toBe('d');
  });

  it('keeps the stage by id when it moves to the front', () => {
    const { stepper } = onWith(['a', 'b', 'c']);
    stepper.go(1);
    stepper.setStages([stage('b'), stage('c')]);
    expect(stepper.current?.id).toBe('b');
  });

  it('keeps the position, within the new list, when the stage on show is gone', () => {
    const { stepper } = onWith(['a', 'b', 'c', 'd']);
    stepper.go(2);
    stepper.setStages([stage('x'), stage('y')]);
    expect(stepper.current?.id).toBe('y');
    expect(stepper.view()).toMatchObject({ index: 1, count: 2 });
  });

  it('shows the first stage of a list that follows an empty one', () => {
    const { stepper } = onWith(['a', 'b', 'c']);
    stepper.go(1);
    stepper.setStages([]);
    expect(stepper.view()).toMatchObject({ index: 0, count: 0, stage: null });
    stepper.setStages([stage('a'), stage('b'), stage('c')]);
    expect(stepper.current?.id).toBe('a');
  });

  it('stops playing when new stages put the last one on show, and plays on otherwise', () => {
    const { stepper, timers } = onWith(['a', 'b', 'c']);
    stepper.play();
    stepper.setStages([stage('a'), stage('b'), stage('c'), stage('d')]);
    expect(stepper.view()).toMatchObject({ index: 0, playing: true });
    expect(timers.pending).toBe(1);
    timers.runAll();
    expect(stepper.view()).toMatchObject({ index: 1, playing: true });
    stepper.setStages([stage('a'), stage('b')]);
    expect(stepper.view()).toMatchObject({ index: 1, playing: false });
    expect(timers.pending).toBe(0);
  });

  it('does not play a single stage, and plays two', () => {
    const one = onWith(['a']);
    one.stepper.play();
    expect(one.stepper.view().playing).toBe(false);
    expect(one.timers.pending).toBe(0);
    const two = onWith(['a', 'b']);
    two.stepper.play();
    expect(two.stepper.view().playing).toBe(true);
    two.timers.runAll();
    expect(two.stepper.view()).toMatchObject({ index: 1, playing: false });
  });

  it('play while playing keeps one timer', () => {
    const { stepper, timers } = onWith(['a', 'b', 'c']);
    stepper.play();
    stepper.play();
    expect(timers.pending).toBe(1);
  });

  it('plays on from the stage on show when it is not the last', () => {
    const { stepper, timers } = onWith(['a', 'b', 'c']);
    stepper.go(1);
    stepper.play();
    expect(stepper.view()).toMatchObject({ index: 1, playing: true });
    timers.runAll();
    expect(stepper.view()).toMatchObject({ index: 2, playing: false });
  });

  it('pause when not playing reports no change', () => {
    const { stepper } = onWith(['a', 'b', 'c']);
    let changes = 0;
    stepper.onChange = () => ++changes;
    stepper.pause();
    expect(changes).toBe(0);
  });

  it('toggling starts playing, and toggling again pauses', () => {
    const { stepper, timers } = onWith(['a', 'b', 'c']);
    stepper.togglePlay();
    expect(stepper.view().playing).toBe(true);
    expect(timers.pending).toBe(1);
    stepper.togglePlay();
    expect(stepper.view().playing).toBe(false);
    expect(timers.pending).toBe(0);
  });

  it('dispose stops playing', () => {
    const { stepper, timers } = onWith(['a', 'b', 'c']);
    stepper.play();
    stepper.dispose();
    expect(timers.pending).toBe(0);
  });

  it('stays on the last stage when stepped there while playing', () => {
    const { stepper, timers } = onWith(['a', 'b', 'c']);
    stepper.play();
    stepper.go(2);
    timers.runAll();
    expect(stepper.view()).toMatchObject({ index: 2, playing: false });
    expect(stepper.current?.id).toBe('c');
    expect(timers.pending).toBe(0);
  });
});

function setUp() {
  const client = new FakeClient(engine);
  const host = new RecordingHost();
  const editor = new Editor({
    client,
    algorithms: client.algorithms,
    host,
    timers: new ManualTimers(),
    storage: null,
  });
  editor.viewport.resize(800, 600);
  return { client, editor, views: host.stageViews };
}

describe('Editor with the stage bar', () => {
  it('asks for stages only while the bar is on, and draws the stage in place of the result', async () => {
    const { client, editor, views } = setUp();
    editor.loader.loadExample(defaultExampleId, false);
    editor.choice.select('sig-connect2d');
    await flush();
    // Off: the requests are exactly what they were without the feature.
    for (const { options } of client.requests)
      expect(Object.keys(options).sort()).toEqual(['algorithm', 'params']);
    expect(editor.shown.result?.stages).toBeUndefined();
    const plain = editor.frames.scene();
    expect(plain.result).toBe(editor.shown.result);

    editor.setStagesOn(true);
    await flush();
    expect(client.requests.at(-1)!.options).toMatchObject({
      algorithm: 'sig-connect2d',
      stages: true,
    });
    const ids = editor.stages.view().count;
    expect(ids).toBeGreaterThanOrEqual(10);
    expect(views.at(-1)).toMatchObject({ on: true, index: 0 });
    expect(editor.stages.current?.id).toBe('delaunay');
    let scene = editor.frames.scene();
    expect(scene.result).toBeNull();
    expect(scene.live).toBeNull();
    expect(scene.graph).toBe(editor.stages.current!.edges);
    expect(scene.layers).toMatchObject({ graph: true, result: false });
    expect(editor.layerControl.layers.result).toBe(true); // the user's layers are left as they were

    editor.stages.next(); // spheres of influence: circles on the overlay, no edges
    expect(editor.stages.current?.id).toBe('spheres');
    expect(editor.frames.stageMarks()?.circles.length).toBe(3 * editor.drawing.points.count);
    editor.stages.go(editor.stages.view().count - 1);
    expect(editor.frames.scene().graph).toEqual(editor.shown.result!.edges);

    // The drawing changes while stepping: the stages are asked again and the last stays on show.
    const before = client.requests.length;
    editor.drawing.add([0.5, 0.5]);
    await flush();
    expect(client.requests.length).toBe(before + 1);
    expect(client.requests.at(-1)!.options.stages).toBe(true);
    scene = editor.frames.scene();
    expect(scene.graph).toEqual(editor.shown.result!.edges);
    expect(editor.stages.current?.id).toBe('sculpt');

    editor.setStagesOn(false);
    expect(views.at(-1)).toMatchObject({ on: false });
    expect(editor.frames.scene().result).toBe(editor.shown.result);
    expect(editor.frames.stageMarks()).toBeNull();
    editor.drawing.add([0.6, -0.5]);
    await flush();
    expect(Object.keys(client.requests.at(-1)!.options).sort()).toEqual(['algorithm', 'params']);
  });

  it('a link carries the stage on show and the layers on to an editor that opens it', async () => {
    const sender = setUp();
    sender.editor.loader.loadExample(defaultExampleId, false);
    sender.editor.choice.select('sig-connect2d');
    sender.editor.layerControl.set('delaunay', true);
    sender.editor.layerControl.set('points', false);
    sender.editor.setStagesOn(true);
    await flush();
    sender.editor.stages.go(2);
    const hash = await encodeHash(sender.editor.snapshotState());
    expect(hash).toMatch(/&stage=3(&|$)/);

    const receiver = setUp();
    expect(await receiver.editor.loader.openHash(hash, false)).toBe(true);
    // The stage is asked for with the first reconstruction, and on show once it is in.
    expect(receiver.editor.snapshotState().stage).toBe(3);
    await flush();
    expect(receiver.client.requests.at(-1)!.options.stages).toBe(true);
    expect(receiver.client.requests.at(-1)!.request.delaunay).toBe(true);
    expect(receiver.editor.stages.view()).toMatchObject({ on: true, index: 2 });
    expect(receiver.editor.stages.current?.id).toBe(sender.editor.stages.current?.id);
    expect(receiver.views.at(-1)).toMatchObject({ on: true, index: 2 });
    expect(receiver.editor.layerControl.layers).toEqual(sender.editor.layerControl.layers);

    // A link without them turns the bar off and brings back the default layers.
    const plain = { example: defaultExampleId, algorithm: 'sig-connect2d', params: {} };
    expect(await receiver.editor.loader.openHash(await encodeHash(plain), false)).toBe(true);
    expect(receiver.editor.stages.on).toBe(false);
    expect(receiver.editor.layerControl.layers).toEqual(defaultLayers);
  });

  it('turning the bar on again reuses the stages of the result on show', async () => {
    const { client, editor } = setUp();
    editor.loader.loadExample(defaultExampleId, false);
    await flush();
    editor.setStagesOn(true);
    await flush();
    const asked = client.requests.length;
    editor.setStagesOn(false);
    editor.setStagesOn(true);
    await flush();
    expect(client.requests.length).toBe(asked);
    expect(editor.stages.view().count).toBeGreaterThan(2);
  });
});
