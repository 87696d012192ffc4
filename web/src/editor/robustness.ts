// The robustness actions on the person's own drawing: add gaussian noise, add outliers,
// resample the curves on show. Each is one undo step and is autosaved; noise and outliers
// are drawn from a seed that the message names, so the same seed on the same points gives
// the same points again. Noise moves every point (so an example's truth, tied to which
// point is at which index, still scores the result); outliers are appended; resampling
// replaces the points. No DOM.
import type { Reconstruction } from '../core/types';
import { formatCount, formatNoise, plural } from '../model/format';
import { diagonalOf, outliersFor, resampleCurves, withNoise } from '../model/perturb';
import type { Drawing } from './drawing';

/** One robustness action with its settings; shares are fractions (0.01 is 1 %). */
export type Perturbation =
  /** σ as a share of the bounding-box diagonal. */
  | { kind: 'noise'; sigma: number; seed: number }
  /** How many outliers, as a share of the points there are (at least one). */
  | { kind: 'outliers'; share: number; seed: number }
  /** The spacing along each curve, as a share of the bounding-box diagonal. */
  | { kind: 'resample'; spacing: number };

export interface RobustnessHost {
  readonly drawing: Drawing;
  /** The result on show while it is the current drawing's, else null. */
  fresh(): Reconstruction | null;
  /** Appends points, or throws if there would be more than the core takes. */
  addPoints(xy: Float64Array): void;
  /** Saves a pending change of the points on show, before they are replaced. */
  flush(): void;
  /** The points on show are the person's now (autosave them). */
  markChanged(): void;
  showMessage(text: string, kind: 'error' | 'note'): void;
}

/** The most noise the action takes: beyond a tenth of the diagonal nothing is left of a
 * curve to reconstruct. */
export const maxNoise = 0.1;

export class Robustness {
  constructor(private readonly host: RobustnessHost) {}

  /** Applies one action; a bad setting or a drawing it cannot apply to gets a message
   * that says why, and changes nothing. Returns whether the points changed. */
  apply(action: Perturbation): boolean {
    try {
      return this.run(action);
    } catch (error) {
      this.host.showMessage(error instanceof Error ? error.message : String(error), 'error');
      return false;
    }
  }

  private run(action: Perturbation): boolean {
    const { drawing } = this.host;
    const xy = drawing.points.view();
    const count = drawing.points.count;
    if (count < 2 || diagonalOf(xy) === 0) {
      throw new Error(`${labelOf(action)} needs at least two points apart`);
    }
    switch (action.kind) {
      case 'noise': {
        checkSeed(action.seed);
        if (!(action.sigma > 0 && action.sigma <= maxNoise)) {
          throw new RangeError(
            `Add noise: σ must be above 0 and at most ${maxNoise * 100} % of the diagonal`,
          );
        }
        const moved = withNoise(xy, action.sigma, action.seed);
        const all = new Uint32Array(count);
        for (let i = 0; i < count; ++i) all[i] = i;
        drawing.moveMany(all, moved);
        this.host.showMessage(
          `Added gaussian noise, ${formatNoise(action.sigma)} of the diagonal, seed ${action.seed} (Undo takes it back)`,
          'note',
        );
        return true;
      }
      case 'outliers': {
        checkSeed(action.seed);
        if (!(action.share > 0 && action.share <= 1)) {
          throw new RangeError(
            'Add outliers: the share must be above 0 and at most 100 % of the points',
          );
        }
        const n = Math.max(1, Math.round(action.share * count));
        this.host.addPoints(outliersFor(xy, n, action.seed));
        this.host.showMessage(
          `Added ${plural(n, 'outlier')} in the padded bounding box, seed ${action.seed} (Undo takes them back)`,
          'note',
        );
        return true;
      }
      case 'resample': {
        if (!(action.spacing > 0 && action.spacing <= 1)) {
          throw new RangeError(
            'Resample: the spacing must be above 0 and at most 100 % of the diagonal',
          );
        }
        const result = this.host.fresh();
        if (!result) throw new Error('Resample needs the curves of these points: wait for them');
        if (result.polylines.length === 0)
          throw new Error('Resample: there is no curve to resample');
        const next = resampleCurves(xy, result.polylines, action.spacing * diagonalOf(xy));
        this.host.flush();
        drawing.replace(next, 'resample');
        this.host.markChanged();
        this.host.showMessage(
          `Resampled ${plural(result.polylines.length, 'curve')} at ${Number((action.spacing * 100).toPrecision(2))} % of the diagonal: ${formatCount(count)} points became ${formatCount(next.length / 2)} (Undo takes it back)`,
          'note',
        );
        return true;
      }
    }
  }
}

function labelOf(action: Perturbation): string {
  return action.kind === 'noise'
    ? 'Add noise'
    : action.kind === 'outliers'
      ? 'Add outliers'
      : 'Resample';
}

/** Seeds are whole numbers the generator takes as they are (0 to 2³² − 1). */
function checkSeed(seed: number): void {
  if (!Number.isInteger(seed) || seed < 0 || seed > 0xffffffff) {
    throw new RangeError(`the seed must be a whole number from 0 to 4294967295, not ${seed}`);
  }
}
