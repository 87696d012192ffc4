// The ground truth on show and what is measured against it: whether it still applies to
// the points, the result's score on the score panel, and the result's edge errors (the
// errors layer). Edges of a truth join points by index, so moving points keeps it, and
// adding or removing points (until undone) drops it. No DOM.
import type { Reconstruction, Score } from '../core/types';
import type { LinkTruth, ShareState } from '../io/url';
import { classifyEdges, type EdgeErrors } from '../model/edgeErrors';
import type { Drawing } from './drawing';

/** Points with ground truth on show: a gallery example or a benchmark case. */
export interface TruthSource {
  id: string;
  title: string;
  /** A gallery example (links and the autosave can name it). */
  gallery: boolean;
  /** The drawing's ids right after it loaded. */
  content: number;
  indexing: number;
  origin: number;
  /** Ground-truth edges as flat pairs of point indices. */
  truth: Uint32Array;
}

/** The score panel (ScorePanel has it). */
export interface ScoreView {
  hide(): void;
  show(score: Score, moved: boolean): void;
  unavailable(reason: string, detail: string): void;
}

/** What scoring needs of the editor. */
export interface ScoringHost {
  readonly score: ScoreView;
  showMessage(text: string, kind: 'error' | 'note'): void;
  /** The result on show (a score is shown only while its result is). */
  result(): Reconstruction | null;
  /** The result when it is the current drawing's. */
  freshResult(): Reconstruction | null;
  /** A result's score arrived and is on show. */
  scored(): void;
}

export class Scoring {
  /** The truth that goes with the points on show, or null. */
  example: TruthSource | null = null;
  /** The score of the result on show, once it arrived. */
  score: Score | null = null;
  /** The errors of the fresh result against the truth, and what they were computed from. */
  private errorsCache: {
    result: Reconstruction;
    truth: Uint32Array;
    content: number;
    errors: EdgeErrors;
  } | null = null;

  constructor(
    private readonly drawing: Drawing,
    private readonly host: ScoringHost,
  ) {}

  /** A truth for the points the drawing holds now. */
  source(id: string, title: string, gallery: boolean, truth: Uint32Array): TruthSource {
    const d = this.drawing;
    return {
      id,
      title,
      gallery,
      content: d.content,
      indexing: d.indexing,
      origin: d.origin,
      truth,
    };
  }

  /** The gallery example's id while the points are it, unedited. */
  get unmodifiedExample(): string | null {
    const ex = this.example;
    return ex && ex.gallery && ex.content === this.drawing.content ? ex.id : null;
  }

  /** The truth a link carries with the points: any that applies, unless the points are
   * an unchanged gallery example (which the link names instead). */
  get linkTruth(): LinkTruth | null {
    const truth = this.applicableTruth;
    if (!truth || !this.example || this.unmodifiedExample) return null;
    return { name: this.example.title, edges: truth };
  }

  /** The drawing's points for a link, with the truth that applies to them (a case's). */
  linkPoints(): Pick<ShareState, 'points' | 'truth'> {
    const truth = this.linkTruth;
    return { points: this.drawing.points.snapshot(), ...(truth ? { truth } : {}) };
  }

  /** The ground truth, while it still fits the points. */
  get applicableTruth(): Uint32Array | null {
    const ex = this.example;
    return ex && ex.indexing === this.drawing.indexing ? ex.truth : null;
  }

  /** The fresh result's edges against the applicable truth, or null; computed once per
   * result. */
  edgeErrors(): EdgeErrors | null {
    const truth = this.applicableTruth;
    const result = this.host.freshResult();
    if (!truth || !result) return null;
    const cached = this.errorsCache;
    const content = this.drawing.content;
    if (cached?.result === result && cached.truth === truth && cached.content === content) {
      return cached.errors;
    }
    const errors = classifyEdges(
      this.drawing.points.view(),
      result.edges,
      truth,
      result.stats.duplicatesMerged > 0,
    );
    this.errorsCache = { result, truth, content, errors };
    return errors;
  }

  /** A new result is on show: its score is shown once it follows, if still on show. */
  async resultShown(result: Reconstruction, pending: Promise<Score | null>): Promise<void> {
    this.score = null;
    this.show(null);
    let score: Score | null;
    try {
      score = await pending;
    } catch (error) {
      if (this.host.result() !== result) return;
      const message = error instanceof Error ? error.message : String(error);
      this.host.showMessage(`Not scored against the ground truth: ${message}`, 'note');
      return;
    }
    if (this.host.result() !== result || !score) return;
    this.score = score;
    this.show(score);
    this.host.scored();
  }

  /** Updates the score panel; `score` is a fresh result's, or null to keep what is shown
   * while the truth applies. */
  show(score: Score | null): void {
    const ex = this.example;
    const panel = this.host.score;
    // Once all points are replaced (clear, import) the example is out of the picture,
    // though undo can bring it back.
    if (!ex || (!this.applicableTruth && ex.origin !== this.drawing.origin)) panel.hide();
    else if (!this.applicableTruth) {
      panel.unavailable(
        'not scored: points were added or removed',
        `The ground truth of “${ex.title}” joins its points by index, so it no longer applies once points are added or removed (moving points keeps it). Undo back to its points to score again.`,
      );
    } else if (score) panel.show(score, this.drawing.content !== ex.content);
  }
}
