// The gallery connected to the editor and the worker: a pick loads the example or case,
// the first opening fetches the benchmark cases, and each case is scored under the
// current algorithm on a channel of its own, so it never supersedes the drawing's run.
import type { ReconstructionClient, RecurveClient } from '../core/client';
import type { DatasetCase, ReconstructOptions } from '../core/types';
import { CaseScores } from '../editor/caseScores';
import type { Gallery } from './panels/gallery';

/** The benchmark cases in the gallery: the core's default seed, as in docs/benchmark.md. */
export const benchmarkSeed = 1;

/** The worker's side: the benchmark cases, and a reconstruction to score each. */
export type CaseService = ReconstructionClient & Pick<RecurveClient, 'dataset'>;

/** The editor's side: what a pick loads, and the options the cases are scored under. */
export interface GalleryEditor {
  readonly loader: {
    loadExample(id: string, undoable: boolean): void;
    loadCase(c: DatasetCase): void;
  };
  readonly choice: { options(): ReconstructOptions };
}

export function connectGallery(gallery: Gallery, service: CaseService, editor: GalleryEditor) {
  const scores = new CaseScores(service);
  gallery.useScores(scores);
  gallery.onPick = (id) => editor.loader.loadExample(id, true);
  gallery.onPickCase = (c) => editor.loader.loadCase(c);
  let requested = false;
  gallery.onShow = () => {
    scores.setOptions(editor.choice.options());
    if (requested) return;
    requested = true;
    service.dataset(benchmarkSeed).then(
      (cases) => gallery.showBenchmark(cases, benchmarkSeed),
      (error: unknown) => {
        // Asked again the next time the gallery opens.
        requested = false;
        gallery.showBenchmarkError(error instanceof Error ? error.message : String(error));
      },
    );
  };
}
