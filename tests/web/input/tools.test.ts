// The pointer tools over a real drawing and viewport, with pointer events on a stand-in
// canvas: hovering rings the point under the pointer at any drawing size, and a press with
// Move drags that point, with Erase deletes it.
import { describe, expect, it } from 'vitest';
import { Drawing } from '../../../web/src/editor/drawing';
import { ToolController, type ToolHost } from '../../../web/src/input/tools';
import { Viewport } from '../../../web/src/model/viewport';

type Handler = (e: Partial<PointerEvent>) => void;

function setUp(count: number) {
  const drawing = new Drawing();
  // A grid of points one CSS pixel apart at scale 1, world (x, -y) = screen (x, y).
  const xy = new Float64Array(2 * count);
  const side = Math.ceil(Math.sqrt(count));
  for (let i = 0; i < count; ++i) {
    xy[2 * i] = 100 + (i % side);
    xy[2 * i + 1] = -(100 + Math.floor(i / side));
  }
  drawing.reset(xy);
  const viewport = new Viewport();
  viewport.resize(2000, 2000);
  viewport.scale = 1;
  viewport.offsetX = 0;
  viewport.offsetY = 0;
  const handlers = new Map<string, Handler>();
  const canvas = {
    addEventListener: (type: string, handler: Handler) => handlers.set(type, handler),
    getBoundingClientRect: () => ({ left: 0, top: 0 }),
    setPointerCapture: () => undefined,
  } as unknown as HTMLCanvasElement;
  const state = { hover: -1 };
  const host: ToolHost = {
    viewport,
    drawing,
    strokeSpacing: () => 12,
    setLasso: () => undefined,
    setHover: (index) => (state.hover = index),
    viewChanged: () => undefined,
    requestDraw: () => undefined,
    gesture: () => undefined,
    selectPoints: () => undefined,
    clearSelection: () => undefined,
    isSelected: () => false,
    dragSelection: () => undefined,
    inspectAt: () => undefined,
  };
  const tools = new ToolController(canvas, host);
  const send = (type: string, x: number, y: number) =>
    handlers.get(type)!({
      clientX: x,
      clientY: y,
      pointerId: 1,
      button: 0,
      altKey: false,
      shiftKey: false,
      preventDefault: () => undefined,
    });
  return { drawing, side, tools, state, send };
}

describe('the pointer tools', () => {
  it('ring the point under the pointer in a drawing of 250,000 points', () => {
    const { tools, state, send, side } = setUp(250_000);
    tools.tool = 'move';
    send('pointermove', 100.2 + 7, 100.1 + 3);
    expect(state.hover).toBe(3 * side + 7);
    send('pointermove', 80, 100);
    expect(state.hover).toBe(-1);
  });

  it('drag with Move the point pressed and delete with Erase the point clicked', () => {
    const { drawing, tools, send, side } = setUp(10_000);
    tools.tool = 'move';
    send('pointerdown', 105.3, 102.4);
    send('pointermove', 50, 40);
    send('pointerup', 50, 40);
    const moved = 2 * side + 5;
    expect([drawing.points.x(moved), drawing.points.y(moved)]).toEqual([50, -40]);
    // The moved point is found where it went, and the one left behind by its index.
    tools.tool = 'erase';
    send('pointerdown', 50.5, 40);
    send('pointerup', 50.5, 40);
    expect(drawing.points.count).toBe(10_000 - 1);
    expect([drawing.points.x(moved), drawing.points.y(moved)]).toEqual([106, -102]);
  });
});
