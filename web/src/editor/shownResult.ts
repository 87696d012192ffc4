// The main reconstruction on show: its result and Delaunay edges with the drawing and
// options versions they were computed for, and what the status says of them (the counts,
// the result's description, a failure). A failure's message goes at the next success; a
// replacement of the points drops the old result at once. No DOM.
import type { Reconstruction, Score } from '../core/types';
import { describeForReader, describeResult, formatStats, plural } from '../model/format';
import { shapeOf } from '../model/shape';
import type { Drawing } from './drawing';
import type { StatusView } from './editorHost';

/** What the result on show needs of the editor. */
export interface ShownResultHost {
  readonly drawing: Drawing;
  readonly status: StatusView;
  /** The version of the algorithm and parameters on show. */
  optionsVersion(): number;
  /** The score of the result on show, once it arrived. */
  score(): Score | null;
  /** Whether editing with the algorithm on show cannot be incremental (a global one). */
  notIncremental(): boolean;
  /** The name of the algorithm on show. */
  algorithmName(): string;
  /** A result is on show: what follows from it (stages, layers, score, the link). */
  arrived(result: Reconstruction, score: Promise<Score | null>): void;
  requestDraw(): void;
}

export class ShownResult {
  /** The last result, or null (none yet, a failure, or the points were replaced). */
  result: Reconstruction | null = null;
  /** The Delaunay edges that came with it, when asked for. */
  delaunay: Uint32Array | null = null;
  /** Drawing version that `result` was computed for. */
  version = -1;
  /** Resolves once the first result or failure has been shown. */
  readonly firstShown: Promise<void>;
  /** Options version that `result` was computed for. */
  private optionsVersion = -1;
  /** Whether the message on show is a reconstruction error. */
  private errorShown = false;
  private markShown: () => void = () => {};

  constructor(private readonly host: ShownResultHost) {
    this.firstShown = new Promise<void>((resolve) => (this.markShown = resolve));
  }

  /** Whether the last result (or failure) is the current drawing's. */
  isFresh(): boolean {
    return this.version === this.host.drawing.version;
  }

  /** The result, when it is the current drawing's. */
  fresh(): Reconstruction | null {
    return this.isFresh() ? this.result : null;
  }

  /** The result and its score while they are the current drawing's and options'. */
  current(): { result: Reconstruction; score: Score | null } | null {
    if (!this.isFresh() || this.optionsVersion !== this.host.optionsVersion()) return null;
    return this.result ? { result: this.result, score: this.host.score() } : null;
  }

  /** A run's result, for the drawing and options as they are. */
  arrived(
    result: Reconstruction,
    delaunay: Uint32Array | null,
    score: Promise<Score | null>,
  ): void {
    const { drawing, status } = this.host;
    this.result = result;
    this.delaunay = delaunay;
    this.version = drawing.version;
    this.optionsVersion = this.host.optionsVersion();
    status.setStats(formatStats(result.stats));
    const shape = shapeOf(result);
    // Say when editing cannot be incremental (a global algorithm, see liveSession.ts).
    status.setDetail(describeResult(result, this.host.notIncremental(), shape));
    status.describe?.(describeForReader(this.host.algorithmName(), result, shape));
    this.host.arrived(result, score);
    if (this.errorShown) status.clearMessage();
    this.errorShown = false;
    this.host.requestDraw();
    this.markShown();
  }

  /** The run for the drawing as it is failed. */
  failed(message: string): void {
    const { drawing, status } = this.host;
    this.result = null;
    this.delaunay = null;
    this.version = drawing.version;
    status.setStats(`${plural(drawing.points.count, 'point')} · no result`);
    status.describe?.(`${plural(drawing.points.count, 'point')}, no result: ${message}`);
    status.score.hide();
    status.showMessage(`The reconstruction failed: ${message}`, 'error');
    this.errorShown = true;
    this.host.requestDraw();
    this.markShown();
  }

  /** All points were replaced: the old result and its counts are not shown while the
   * new one is computed. */
  replaced(): void {
    this.result = null;
    this.delaunay = null;
    this.host.status.setStats(`Reconstructing ${plural(this.host.drawing.points.count, 'point')}…`);
    this.host.status.setDetail('');
  }
}
