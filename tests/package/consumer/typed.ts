// A TypeScript consumer: type-checked against the installed package's declarations
// (NodeNext resolution, strict), never run.
import {
  createWorker,
  init,
  polylinesAsPoints,
  reconstruct,
  RecurveError,
  type Reconstruction,
  type Score,
} from 'recurve';

export async function typed(): Promise<[number, Score['f1'] | null]> {
  await init();
  const points: [number, number][] = [
    [0, 0],
    [1, 0],
    [1, 1],
  ];
  const result: Reconstruction = reconstruct(points, { algorithm: 'cncur', delta: 1.8 });
  const edges: Uint32Array = result.edges;
  const curves: { points: [number, number][]; closed: boolean }[] = polylinesAsPoints(
    points,
    result,
  );
  const worker = createWorker();
  const later: Reconstruction = await worker.reconstruct(new Float64Array([0, 0, 1, 1]));
  worker.terminate();
  try {
    reconstruct([[0, Number.NaN]]);
  } catch (error) {
    if (error instanceof RecurveError) return [error.index ?? -1, null];
  }
  const score: Score = await worker.evaluate(points, edges, [[0, 1]]);
  return [curves.length + later.edges.length, score.f1];
}
