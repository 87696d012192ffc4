// The input every consumer reconstructs: 40 points on a circle, in a shuffled order, so
// the right edges join each point to its two neighbours by angle, not by index.
export const count = 40;

/** Position in the array of the point at angle step k. */
export const slotOfStep = Array.from({ length: count }, (_, k) => (k * 17 + 5) % count);

export const points = (() => {
  const out = new Array(count);
  slotOfStep.forEach((slot, k) => {
    const angle = (2 * Math.PI * k) / count;
    out[slot] = [3 + 2 * Math.cos(angle), -1 + 2 * Math.sin(angle)];
  });
  return out;
})();

/** What a consumer reports: the edges of the synchronous and of the worker call, the
 * polylines as points, and the error a bad point gave. */
export async function consume(recurve) {
  await recurve.init();
  const sync = recurve.reconstruct(points);
  const flat = recurve.reconstruct(recurve.toFlatPoints(points), {
    algorithm: 'cncur',
    delta: 1.8,
  });
  const curves = recurve.polylinesAsPoints(points, sync);
  let error = null;
  try {
    recurve.reconstruct([...points.slice(0, 3), [0, Number.NaN]]);
  } catch (caught) {
    error = {
      name: caught.name,
      isRecurveError: caught instanceof recurve.RecurveError,
      index: caught.index,
    };
  }
  const worker = recurve.createWorker();
  const async = await worker.reconstruct(points, { algorithm: 'auto' });
  worker.terminate();
  return {
    algorithms: recurve.algorithms().map((info) => info.id),
    syncEdges: Array.from(sync.edges),
    flatEdges: Array.from(flat.edges),
    workerEdges: Array.from(async.edges),
    curves: curves.map((curve) => ({ closed: curve.closed, points: curve.points.length })),
    firstCurvePointsOnCircle: curves[0].points.every(
      ([x, y]) => Math.abs(Math.hypot(x - 3, y + 1) - 2) < 1e-12,
    ),
    error,
  };
}
