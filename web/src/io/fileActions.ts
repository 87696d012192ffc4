// File import (picker and drag-and-drop) and export (.xy, SVG, JSON, PNG). A failed
// import reports file and line and leaves the drawing as it was.
import type { Reconstruction } from '../core/types';
import { download, el } from '../ui/dom';
import {
  checkFileSize,
  exportJSON,
  exportSVG,
  exportXY,
  FileFormatError,
  importExtensions,
  parsePointFile,
} from './files';
import { plural } from '../editor/format';
import { currentPalette } from '../render/theme';

/** What the file actions read and change. */
export interface FileHost {
  /** The points as flat [x0, y0, x1, y1, ...]. */
  points(): Float64Array;
  /** The reconstruction of the points as they are, or null. */
  freshResult(): Reconstruction | null;
  options(): { algorithm: string; params: Record<string, number> };
  /** The canvas a PNG export captures. */
  readonly canvas: HTMLCanvasElement;
  /** Replaces the points with imported ones (one undo step). */
  importPoints(xy: Float64Array, label: string): void;
  showMessage(text: string, kind: 'error' | 'note'): void;
}

export class FileActions {
  /** The drop overlay shown while a file is dragged over the page. */
  readonly element = el(
    'div',
    { class: 'drop-overlay', 'data-testid': 'drop-overlay', hidden: true },
    [el('div', { class: 'sheet', text: 'Drop a point file to import it' })],
  );
  private readonly host: FileHost;
  private readonly picker = el('input', {
    type: 'file',
    accept: importExtensions.join(','),
    'data-testid': 'import-input',
    hidden: true,
  });

  constructor(host: FileHost) {
    this.host = host;
    this.element.append(this.picker);
    this.picker.addEventListener('change', () => {
      const file = this.picker.files?.[0];
      this.picker.value = '';
      if (file) void this.importFile(file);
    });
    let depth = 0;
    const hasFiles = (e: DragEvent) => e.dataTransfer?.types.includes('Files') ?? false;
    window.addEventListener('dragenter', (e) => {
      if (!hasFiles(e)) return;
      e.preventDefault();
      ++depth;
      this.element.hidden = false;
    });
    window.addEventListener('dragover', (e) => {
      if (hasFiles(e)) e.preventDefault();
    });
    window.addEventListener('dragleave', () => {
      depth = Math.max(0, depth - 1);
      if (depth === 0) this.element.hidden = true;
    });
    window.addEventListener('drop', (e) => {
      e.preventDefault();
      depth = 0;
      this.element.hidden = true;
      const files = Array.from(e.dataTransfer?.files ?? []);
      if (files.length > 0) void this.importFile(files[0], files.slice(1));
    });
  }

  act(action: string): void {
    const host = this.host;
    const xy = host.points();
    const fresh = host.freshResult();
    const palette = currentPalette();
    if (action.startsWith('export-') && xy.length === 0) {
      // A download of nothing would look like a success.
      host.showMessage(
        'Nothing to export: the drawing has no points. Draw or import some first.',
        'error',
      );
      return;
    }
    switch (action) {
      case 'import':
        this.picker.click();
        break;
      case 'export-xy':
        download('recurve-points.xy', new Blob([exportXY(xy)], { type: 'text/plain' }));
        break;
      case 'export-svg':
        download(
          'recurve-curves.svg',
          new Blob(
            [
              exportSVG(xy, fresh, {
                closed: palette.closed[0],
                open: palette.open[0],
                point: palette.point,
              }),
            ],
            {
              type: 'image/svg+xml',
            },
          ),
        );
        break;
      case 'export-json':
        download(
          'recurve-curves.json',
          new Blob([exportJSON(xy, fresh, host.options())], {
            type: 'application/json',
          }),
        );
        break;
      case 'export-png':
        host.canvas.toBlob((blob) => blob && download('recurve.png', blob), 'image/png');
        break;
    }
  }

  /** Imports `file`. A drawing is one point set, so files dropped with it (`ignored`) are
   * not merged in; the message names them so that none is dropped silently. */
  async importFile(file: File, ignored: readonly File[] = []): Promise<void> {
    const host = this.host;
    const names = ignored.map((f) => f.name).join(', ');
    const dropped = ignored.length > 0 ? `${ignored.length + 1} files dropped: ` : '';
    const skipped = ignored.length > 0 ? `; ignored ${names} (one file at a time)` : '';
    try {
      checkFileSize(file.name, file.size);
      const parsed = parsePointFile(file.name, await file.text());
      host.importPoints(parsed.xy, `import ${file.name}`);
      const imported = dropped ? `${dropped}imported` : 'Imported';
      host.showMessage(
        `${imported} ${plural(parsed.xy.length / 2, 'point')} from ${file.name}${skipped}.`,
        'note',
      );
    } catch (error) {
      const message =
        error instanceof FileFormatError ? error.message : `${file.name}: ${String(error)}`;
      host.showMessage(`${dropped}${message}. The drawing was left as it was${skipped}.`, 'error');
    }
  }
}
