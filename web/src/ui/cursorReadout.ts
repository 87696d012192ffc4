// The status bar's cursor readout: the world coordinates under the pointer, at the
// precision the zoom resolves.
import { formatPoint } from '../model/coordinateText';
import type { CursorListener } from './drawingView';
import { el } from './dom';

export class CursorReadout {
  // Hidden by visibility, not removed, so that the status bar keeps its layout.
  readonly element = el('span', {
    class: 'cursor-readout',
    'data-testid': 'cursor',
    title: 'The coordinates under the pointer',
  });

  readonly show: CursorListener = (at) => {
    this.element.textContent = at ? formatPoint(at.x, at.y, at.pixelSize) : '';
    this.element.classList.toggle('off', at === null);
  };

  constructor() {
    this.show(null);
  }
}
