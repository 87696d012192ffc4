// The share link and the file actions, fed from the editor: what ui/sharing.ts and
// ui/fileActions.ts ask of their hosts, answered from the editor's state.
import type { ReconstructionClient, RecurveClient } from '../core/client';
import type { Editor } from '../editor/editor';
import { FileActions } from './fileActions';
import { Sharing } from './sharing';

/** What links and files read and replace in the editor. */
export interface IoEditor extends Pick<Editor, 'drawing' | 'snapshotState'> {
  readonly scoring: Pick<Editor['scoring'], 'applicableTruth' | 'example' | 'score'>;
  readonly shown: Pick<Editor['shown'], 'fresh' | 'current'>;
  readonly choice: Pick<Editor['choice'], 'options'>;
  readonly compare: Pick<Editor['compare'], 'comparison'>;
  readonly loader: Pick<Editor['loader'], 'importPoints' | 'importCase'>;
}

export type ShowMessage = (text: string, kind: 'error' | 'note') => void;

/** The share dialog and the link kept in step with the editor's state. */
export function sharingFor(
  editor: IoEditor,
  service: ReconstructionClient,
  showMessage: ShowMessage,
): Sharing {
  return new Sharing({
    snapshotState: () => editor.snapshotState(),
    points: () => editor.drawing.points.view(),
    drawingVersion: () => editor.drawing.version,
    linkedResults: () =>
      editor.compare.comparison?.sideResults() ?? [
        { options: editor.choice.options(), result: editor.shown.current()?.result ?? null },
      ],
    reconstruct: (xy, options, request) => service.reconstruct(xy, options, request),
    showMessage,
  });
}

/** Import (picker and drop) and the exports; `canvas` is what a PNG export captures,
 * `writer` writes SVG. */
export function fileActionsFor(
  editor: IoEditor,
  writer: Pick<RecurveClient, 'curvesSvg'>,
  canvas: HTMLCanvasElement,
  showMessage: ShowMessage,
): FileActions {
  return new FileActions({
    points: () => editor.drawing.points.view(),
    freshResult: () => editor.shown.fresh(),
    options: () => editor.choice.options(),
    // The score on show is the fresh result's whenever there is a fresh result.
    score: () => (editor.shown.fresh() ? editor.scoring.score : null),
    curvesSvg: (xy, polylines, legend) => writer.curvesSvg(xy, polylines, legend),
    canvas,
    importPoints: (xy, label) => editor.loader.importPoints(xy, label),
    truth: () => editor.scoring.applicableTruth,
    caseName: () => editor.scoring.example?.title ?? null,
    importCase: (xy, truth, title) => editor.loader.importCase(xy, truth, title),
    showMessage,
  });
}
