// The share link and the file actions, fed from the editor: what ui/sharing.ts and
// ui/fileActions.ts ask of their hosts, answered from the editor's state.
import type { RecurveClient } from '../core/client';
import type { Editor } from '../editor/editor';
import { FileActions } from './fileActions';
import { Sharing } from './sharing';

/** What links and files read and replace in the editor. */
export type IoEditor = Pick<
  Editor,
  | 'drawing'
  | 'applicableTruth'
  | 'example'
  | 'snapshotState'
  | 'freshResult'
  | 'currentResult'
  | 'comparison'
  | 'options'
  | 'importPoints'
  | 'importCase'
>;

export type ShowMessage = (text: string, kind: 'error' | 'note') => void;

/** The share dialog and the link kept in step with the editor's state. */
export function sharingFor(
  editor: IoEditor,
  service: Pick<RecurveClient, 'reconstruct'>,
  showMessage: ShowMessage,
): Sharing {
  return new Sharing({
    snapshotState: () => editor.snapshotState(),
    points: () => editor.drawing.points.view(),
    drawingVersion: () => editor.drawing.version,
    linkedResults: () =>
      editor.comparison?.sideResults() ?? [
        { options: editor.options(), result: editor.currentResult()?.result ?? null },
      ],
    reconstruct: (xy, options, request) => service.reconstruct(xy, options, request),
    showMessage,
  });
}

/** Import (picker and drop) and the exports; `canvas` is what a PNG export captures. */
export function fileActionsFor(
  editor: IoEditor,
  canvas: HTMLCanvasElement,
  showMessage: ShowMessage,
): FileActions {
  return new FileActions({
    points: () => editor.drawing.points.view(),
    freshResult: () => editor.freshResult(),
    options: () => editor.options(),
    canvas,
    importPoints: (xy, label) => editor.importPoints(xy, label),
    truth: () => editor.applicableTruth,
    caseName: () => editor.example?.title ?? null,
    importCase: (xy, truth, title) => editor.importCase(xy, truth, title),
    showMessage,
  });
}
