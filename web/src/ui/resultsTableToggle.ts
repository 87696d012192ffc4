// Opens and closes the results table. Only while it is open does a table model exist and
// follow the drawing, so a closed table costs the worker nothing.
import type { AlgorithmInfo } from '../core/types';
import type { CostModel } from '../editor/costModel';
import { enabledParams, type ParamValue } from '../editor/parameters';
import { ResultsTableModel, type TableService } from '../editor/resultsTable';
import type { ResultsTablePanel } from './panels/resultsTable';

/** What the table reads from the editor, and the algorithm a row's click shows. */
export interface ResultsTableEditor {
  readonly algorithms: AlgorithmInfo[];
  readonly costs: CostModel;
  /** The algorithm on show. */
  readonly algorithm: string;
  readonly drawing: { readonly points: { view(): Float64Array } };
  readonly applicableTruth: Uint32Array | null;
  paramsFor(algorithm: string): Record<string, ParamValue>;
  /** Calls `listener` on every change of the drawing or the options; returns the stop. */
  watch(listener: () => void): () => void;
  setAlgorithm(id: string): void;
}

export class ResultsTableToggle {
  private open: { model: ResultsTableModel; stop: () => void } | null = null;

  constructor(
    private readonly panel: ResultsTablePanel,
    private readonly service: TableService,
    private readonly editor: ResultsTableEditor,
  ) {
    panel.onPick = (id) => editor.setAlgorithm(id);
    panel.onClose = () => this.toggle();
  }

  toggle(): void {
    if (this.open) {
      this.open.stop();
      this.open.model.close();
      this.open = null;
      this.panel.hide();
      return;
    }
    const editor = this.editor;
    const model = new ResultsTableModel(
      this.service,
      {
        algorithms: editor.algorithms,
        costs: editor.costs,
        points: () => editor.drawing.points.view(),
        truth: () => editor.applicableTruth,
        params: (id) => enabledParams(editor.paramsFor(id)),
      },
      window,
    );
    this.open = { model, stop: editor.watch(() => model.changed()) };
    this.panel.show(model);
    this.panel.setCurrent(editor.algorithm);
    model.open();
  }
}
