// Opens and closes the results table. Only while it is open does a table model exist and
// follow the drawing, so a closed table costs the worker nothing.
import type { ReconstructionClient } from '../core/client';
import { ParameterSweep } from '../editor/parameterSweep';
import { ResultsTableModel, type TableSource } from '../editor/resultsTable';
import type { ResultsTablePanel } from './panels/resultsTable';

/** What the table reads from the editor, and the algorithm a row's click shows. */
export interface ResultsTableEditor {
  /** The algorithm on show, and picking another. */
  readonly choice: { readonly algorithm: string; select(id: string): void };
  tableSource(): TableSource;
  /** Calls `listener` on every change of the drawing or the options; returns the stop. */
  watch(listener: () => void): () => void;
}

export class ResultsTableToggle {
  private open: { model: ResultsTableModel; sweep: ParameterSweep; stop: () => void } | null = null;

  /** `onToggle` hears the table open (true) and close (false), e.g. to refit the drawing
   * to the area the table leaves free. */
  constructor(
    private readonly panel: ResultsTablePanel,
    private readonly service: ReconstructionClient,
    private readonly editor: ResultsTableEditor,
    private readonly onToggle: (open: boolean) => void = () => {},
  ) {
    panel.onPick = (id) => editor.choice.select(id);
    panel.onClose = () => this.toggle();
  }

  toggle(): void {
    if (this.open) {
      this.open.stop();
      this.open.model.close();
      this.open.sweep.stop();
      this.open = null;
      this.panel.hide();
      this.onToggle(false);
      return;
    }
    const editor = this.editor;
    const source = editor.tableSource();
    const model = new ResultsTableModel(this.service, source, window);
    const sweep = new ParameterSweep(this.service, source, window);
    const stop = editor.watch(() => {
      model.changed();
      sweep.changed();
      this.panel.sweep.setTruth(source.truth() !== null);
    });
    this.open = { model, sweep, stop };
    this.panel.show(model, sweep, source.truth() !== null);
    this.onToggle(true);
    this.panel.setCurrent(editor.choice.algorithm);
    model.open();
  }
}
