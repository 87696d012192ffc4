// File import (picker and drag-and-drop) and export (.xy, SVG, JSON, PNG). A failed
// import reports file and line and leaves the drawing as it was.
import type { Polyline, Reconstruction, Score, SvgLegend } from '../core/types';
import { download, el } from './dom';
import {
  checkFileSize,
  exportXY,
  FileFormatError,
  importExtensions,
  parsePointBytes,
  readFileText,
} from '../io/files';
import { pngPointLimit, withPoints } from '../io/pngPoints';
import {
  exportCaseJSON,
  exportTruthEdges,
  isCaseFile,
  isTruthFile,
  parseCasePair,
  truthExtensions,
  type CaseFile,
} from '../io/caseFiles';
import { exportCurvesJSON, parseCurvesPair, parseJSONDrawing } from '../io/curveFiles';
import { plural } from '../model/format';

/** What the file actions read and change. */
export interface FileHost {
  /** The points as flat [x0, y0, x1, y1, ...]. */
  points(): Float64Array;
  /** The reconstruction of the points as they are, or null. */
  freshResult(): Reconstruction | null;
  options(): { algorithm: string; params: Record<string, number> };
  /** The score of the fresh result against the truth on show, or null. */
  score(): Score | null;
  /** The curves over the points as SVG, written by the core (the CLI's writer). */
  curvesSvg(xy: Float64Array, polylines: readonly Polyline[], legend: SvgLegend): Promise<string>;
  /** The canvas a PNG export captures. */
  readonly canvas: HTMLCanvasElement;
  /** Replaces the points with imported ones (one undo step). */
  importPoints(xy: Float64Array, label: string): void;
  /** The ground truth while it applies to the points, and the name of its case. */
  truth(): Uint32Array | null;
  caseName(): string | null;
  /** Replaces the points with a case and shows its truth and score (one undo step). */
  importCase(xy: Float64Array, truth: Uint32Array, title: string): void;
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
    accept: [...importExtensions, '.json', ...truthExtensions].join(','),
    multiple: true,
    'data-testid': 'import-input',
    hidden: true,
  });

  constructor(host: FileHost) {
    this.host = host;
    this.element.append(this.picker);
    this.picker.addEventListener('change', () => {
      const files = Array.from(this.picker.files ?? []);
      this.picker.value = '';
      if (files.length > 0) void this.importFiles(files);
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
      if (files.length > 0) void this.importFiles(files);
    });
  }

  act(action: string): void {
    const host = this.host;
    const xy = host.points();
    const fresh = host.freshResult();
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
      case 'export-svg-legend':
        void this.exportSvg(action === 'export-svg-legend');
        break;
      case 'export-json':
        download(
          'recurve-curves.json',
          new Blob([exportCurvesJSON(xy, fresh, host.options())], {
            type: 'application/json',
          }),
        );
        break;
      case 'export-png': {
        const points = xy.slice();
        host.canvas.toBlob((blob) => blob && void this.exportPng(blob, points), 'image/png');
        break;
      }
      case 'export-case-json':
      case 'export-case-xy':
        this.exportCase(action === 'export-case-json' ? 'json' : 'pair');
        break;
    }
  }

  /** The curves in the points' own coordinates, with the algorithm, its parameters and
   * any score in the file's description, and drawn below the curves when `legend`. */
  private async exportSvg(legend: boolean): Promise<void> {
    const host = this.host;
    const fresh = host.freshResult();
    if (!fresh) {
      host.showMessage('The curves are not ready yet: export again once they are drawn.', 'error');
      return;
    }
    const { algorithm, params } = host.options();
    const name = legend ? 'recurve-curves-legend.svg' : 'recurve-curves.svg';
    try {
      const svg = await host.curvesSvg(host.points().slice(), fresh.polylines, {
        algorithm,
        params,
        score: host.score(),
        visible: legend,
      });
      download(name, new Blob([svg], { type: 'image/svg+xml' }));
    } catch (error) {
      host.showMessage(`${name} was not written: ${(error as Error).message}`, 'error');
    }
  }

  /** The canvas as PNG, carrying the points (up to pngPointLimit) so that it reads back. */
  private async exportPng(picture: Blob, xy: Float64Array): Promise<void> {
    const count = xy.length / 2;
    if (count > pngPointLimit) {
      download('recurve.png', picture);
      this.host.showMessage(
        `Downloaded recurve.png, the picture only: a PNG carries up to ${pngPointLimit.toLocaleString('en-US')} points, and ${count.toLocaleString('en-US')} are drawn. Export Points (.xy) to keep them.`,
        'note',
      );
      return;
    }
    const png = withPoints(new Uint8Array(await picture.arrayBuffer()), exportXY(xy));
    download('recurve.png', new Blob([png], { type: 'image/png' }));
  }

  /** The drawing with its ground truth, or, for a drawing without one, the curves on
   * show as the truth (so that a case drawn in the app can be scored by the CLI). */
  private exportCase(format: 'json' | 'pair'): void {
    const host = this.host;
    const xy = host.points();
    const truth = host.truth();
    const fresh = host.freshResult();
    if (!truth && !fresh) {
      host.showMessage('Nothing to export as truth yet: wait for the curves.', 'error');
      return;
    }
    const name = (host.caseName() ?? 'recurve-case').replace(/[^\w.-]+/g, '-');
    const c: CaseFile = { name, xy, truth: truth ?? fresh!.edges };
    const source = truth
      ? 'its ground truth'
      : `the curves on show (${host.options().algorithm}) as the ground truth`;
    if (format === 'json') {
      download(`${name}.json`, new Blob([exportCaseJSON(c)], { type: 'application/json' }));
      host.showMessage(`Downloaded ${name}.json: the points with ${source}.`, 'note');
    } else {
      download(`${name}.xy`, new Blob([exportXY(xy)], { type: 'text/plain' }));
      download(`${name}.gt`, new Blob([exportTruthEdges(c.truth)], { type: 'text/plain' }));
      host.showMessage(
        `Downloaded ${name}.xy and ${name}.gt, the points with ${source}: recurve eval --truth ${name}.gt ${name}.xy`,
        'note',
      );
    }
  }

  /** Imports dropped or picked files: a case file or curves with their points (.json), a
   * point file with its truth file (.gt) or with curves over it (the CLI's .json), or one
   * point file. */
  async importFiles(files: readonly File[]): Promise<void> {
    const truthFiles = files.filter((f) => isTruthFile(f.name));
    const pointFiles = files.filter((f) => !isTruthFile(f.name));
    const jsonFiles = files.filter((f) => isCaseFile(f.name));
    if (files.length === 2 && truthFiles.length === 1 && !isCaseFile(pointFiles[0].name)) {
      await this.importCase(files, () =>
        Promise.all([readFileText(pointFiles[0]), readFileText(truthFiles[0])]).then(
          ([points, truth]) =>
            parseCasePair(
              { name: pointFiles[0].name, text: points },
              { name: truthFiles[0].name, text: truth },
            ),
        ),
      );
    } else if (files.length === 2 && jsonFiles.length === 1 && truthFiles.length === 0) {
      // Curves (the CLI's --format json) with the point file they were made from.
      const points = files.find((f) => !isCaseFile(f.name))!;
      await this.importCase(files, () =>
        Promise.all([readFileText(points), readFileText(jsonFiles[0])]).then(([xy, curves]) =>
          parseCurvesPair(
            { name: points.name, text: xy },
            { name: jsonFiles[0].name, text: curves },
          ),
        ),
      );
    } else if (files.length === 1 && isCaseFile(files[0].name)) {
      await this.importCase(files, async () =>
        parseJSONDrawing(files[0].name, await readFileText(files[0])),
      );
    } else if (files.length === 1 && truthFiles.length === 1) {
      this.host.showMessage(
        `${files[0].name} holds truth edges only: import it together with its points file (.xy). The drawing was left as it was.`,
        'error',
      );
    } else {
      await this.importFile(files[0], files.slice(1));
    }
  }

  private async importCase(files: readonly File[], read: () => Promise<CaseFile>): Promise<void> {
    const host = this.host;
    const names = files.map((f) => f.name).join(' and ');
    try {
      for (const f of files) checkFileSize(f.name, f.size);
      const c = await read();
      host.importCase(c.xy, c.truth, c.name);
      host.showMessage(
        `Imported ${plural(c.xy.length / 2, 'point')} and ${plural(c.truth.length / 2, 'truth edge')} from ${names}.`,
        'note',
      );
    } catch (error) {
      const message =
        error instanceof FileFormatError ? error.message : `${names}: ${String(error)}`;
      host.showMessage(`${message}. The drawing was left as it was.`, 'error');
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
      const parsed = parsePointBytes(file.name, new Uint8Array(await file.arrayBuffer()));
      host.importPoints(parsed.xy, `import ${file.name}`);
      const imported = dropped ? `${dropped}imported` : 'Imported';
      const note = parsed.note ? ` (${parsed.note})` : '';
      host.showMessage(
        `${imported} ${plural(parsed.xy.length / 2, 'point')} from ${file.name}${note}${skipped}.`,
        'note',
      );
    } catch (error) {
      const message =
        error instanceof FileFormatError ? error.message : `${file.name}: ${String(error)}`;
      host.showMessage(`${dropped}${message}. The drawing was left as it was${skipped}.`, 'error');
    }
  }
}
