// Compare mode turned on and off: the one Comparison while it is on, made with what it
// reads of the editor (its side is the editor's algorithm and result), and told when
// the editor's result or score changes. No DOM.
import type { ReconstructionClient } from '../core/client';
import type { AlgorithmChoice } from './algorithmChoice';
import { Comparison, type CompareEditor, type CompareMode, type SideOptions } from './compare';
import type { Drawing } from './drawing';
import type { SceneBuilder } from './sceneBuilder';
import type { Scoring } from './scoring';
import type { ShownResult } from './shownResult';

/** The parts of the editor compare mode reads and sets. */
export interface ComparedEditor {
  readonly drawing: Drawing;
  readonly choice: Pick<AlgorithmChoice, 'algorithms' | 'algorithm' | 'paramsFor' | 'use'>;
  readonly runs: CompareEditor['runs'];
  readonly shown: Pick<ShownResult, 'current'>;
  readonly scoring: Pick<Scoring, 'applicableTruth'>;
  readonly frames: Pick<SceneBuilder, 'scene'>;
}

/** Where compare mode reports to (the page shows its bar and canvases). */
export interface CompareHost {
  /** Compare mode was turned on (with its state) or off (null). */
  showCompare?(comparison: Comparison | null): void;
  requestDraw(): void;
  /** The state a link records changed. */
  stateChanged(): void;
}

export class CompareControl {
  /** Compare mode, or null when it is off. */
  comparison: Comparison | null = null;

  private readonly editor: CompareEditor;

  constructor(
    parts: ComparedEditor,
    private readonly client: ReconstructionClient,
    private readonly host: CompareHost,
  ) {
    const { drawing, choice, runs, shown, scoring, frames } = parts;
    // The active side is the editor's own algorithm, parameters and result.
    this.editor = {
      algorithms: choice.algorithms,
      drawing,
      runs,
      get algorithm() {
        return choice.algorithm;
      },
      get applicableTruth() {
        return scoring.applicableTruth;
      },
      paramsFor: (algorithm) => choice.paramsFor(algorithm),
      useOptions: (algorithm, params) => choice.use(algorithm, params),
      currentResult: () => shown.current(),
      scene: () => frames.scene(),
      requestDraw: () => host.requestDraw(),
      stateChanged: () => host.stateChanged(),
    };
  }

  /** Turns compare mode on (or changes its mode); `other` is the side not edited. */
  open(mode: CompareMode, other: SideOptions | null = null): Comparison {
    if (this.comparison && !other) this.comparison.setMode(mode);
    else {
      this.comparison?.close();
      this.comparison = new Comparison(this.editor, this.client, mode, other);
      this.host.showCompare?.(this.comparison);
    }
    this.host.requestDraw();
    this.host.stateChanged();
    return this.comparison;
  }

  close(): void {
    if (!this.comparison) return;
    this.comparison.close();
    this.comparison = null;
    this.host.showCompare?.(null);
    this.host.requestDraw();
    this.host.stateChanged();
  }

  /** The editor's result or its score changed: the captions follow. */
  refresh(): void {
    this.comparison?.refresh();
  }

  /** Stops following the drawing, without telling the page (the editor goes away). */
  dispose(): void {
    this.comparison?.close();
  }
}
