// What a renderer is handed with each frame: the scene's changes since the last frame,
// taken once, so that the renderer itself never changes the scene it draws.
import { describe, expect, it } from 'vitest';
import { DirtyRange } from '../../../web/src/model/dirtyRange';
import { LiveEdges } from '../../../web/src/model/liveEdges';
import type { Scene } from '../../../web/src/model/scene';
import { takeFrameChanges } from '../../../web/src/model/scene';

function scene(live: LiveEdges | null, liveDelaunay: LiveEdges | null): Scene {
  return { pointChanges: new DirtyRange(), live, liveDelaunay } as unknown as Scene;
}

describe('takeFrameChanges', () => {
  it("hands out the points', the live edges' and the live Delaunay edges' changes once", () => {
    const live = new LiveEdges();
    const delaunay = new LiveEdges();
    live.trackChanges();
    const s = scene(live, delaunay);
    expect(takeFrameChanges(s)).toEqual({
      points: 'all',
      live: 'all',
      liveDelaunay: 'all',
      liveEdits: [],
    });
    s.pointChanges.mark(4);
    live.add(0, 1, 0, 1, 2);
    delaunay.add(0, 1, 0, 1, 0);
    delaunay.add(1, 2, 1, 2, 0);
    expect(takeFrameChanges(s)).toEqual({
      points: { from: 4, to: 5 },
      live: { from: 0, to: 1 },
      liveDelaunay: { from: 0, to: 2 },
      liveEdits: [0, 1, 2, 1],
    });
    expect(takeFrameChanges(s)).toEqual({
      points: null,
      live: null,
      liveDelaunay: null,
      liveEdits: [],
    });
  });

  it('has no live changes without live layers', () => {
    const s = scene(null, null);
    s.pointChanges.take();
    expect(takeFrameChanges(s)).toEqual({
      points: null,
      live: null,
      liveDelaunay: null,
      liveEdits: null,
    });
  });
});
