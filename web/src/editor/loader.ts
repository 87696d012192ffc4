// What replaces the points on show: a gallery example, a benchmark case, an import, a
// link or an autosaved drawing. Each first saves what the person changed, then takes the
// new points with their truth, options and view; a link or saved state is checked whole
// first, so that a bad one changes nothing. Starting restores the link, else this tab's
// or the newest autosave, else the default example. No DOM.
import type { DatasetCase } from '../core/types';
import { firstOutOfRange, pointLimit } from '../core/limits';
import type { SavedDrawing, SavedState } from '../io/autosave';
import { decodeHash, LinkError, viewProblem, type CompareLink, type ShareState } from '../io/url';
import { boundsOf } from '../model/viewport';
import { defaultLayers, layersOn, type Layers } from '../model/scene';
import type { AlgorithmChoice } from './algorithmChoice';
import { copyParams, type SideOptions } from './compare';
import type { CompareControl } from './compareControl';
import type { Drawing } from './drawing';
import { defaultExampleId, findExample } from './examples';
import { paramsFromState } from './parameters';
import type { Provenance } from './provenance';
import type { Scoring } from './scoring';

/** What loading needs of the editor. */
export interface LoaderHost {
  readonly drawing: Drawing;
  readonly provenance: Provenance<unknown>;
  readonly scoring: Scoring;
  /** The algorithm and parameters: a load sets them quietly, then calls `changed` once. */
  readonly choice: Pick<
    AlgorithmChoice,
    'algorithms' | 'algorithm' | 'set' | 'paramsFor' | 'changed'
  >;
  readonly compare: Pick<CompareControl, 'open' | 'close'>;
  refreshLayers(): void;
  /** Turns on exactly these layers (a link's). */
  showLayers(on: readonly (keyof Layers)[]): void;
  /** Shows this stage (1 for the first) with the stage bar, or turns the bar off (null). */
  showStage(stage: number | null): void;
  /** Makes this the view, or fits the drawing without one. */
  showView(view: ShareState['view'] | null): void;
  showMessage(text: string, kind: 'error' | 'note'): void;
}

export class Loader {
  constructor(private readonly host: LoaderHost) {}

  /** Restores the state from the link (a location hash), else the autosave, else the
   * default example. */
  async start(hash: string): Promise<void> {
    const provenance = this.host.provenance;
    const candidates = provenance.candidates();
    if (hash.length > 1) {
      const state = await this.decodeLink(hash);
      // The page keeps its hash in step with the drawing, so a reload brings back the
      // user's own drawing as a link: restore it exactly from the autosave, as their own.
      const count = (state?.points?.length ?? 0) / 2;
      for (const c of state ? candidates : []) {
        if (c.example !== state!.example || c.points !== count) continue;
        const saved = await provenance.store!.load(c.id);
        if (!saved || !sameDrawing(state!, saved.state)) continue;
        // What the autosave does not keep comes from the link: compare mode, the truth,
        // the layers and the stage.
        const { compare, truth, layers, stage } = state!;
        const s = {
          ...saved.state,
          ...(compare ? { compare } : {}),
          ...(truth ? { truth } : {}),
          layers: layers ?? layersOn(defaultLayers),
          ...(stage !== undefined ? { stage } : {}),
        };
        if (this.applySaved(s, saved.drawing)) return;
      }
      if (state && this.applyLink(state, false)) return;
    }
    for (const c of candidates) {
      const saved = await provenance.store!.load(c.id);
      if (saved && this.applySaved(saved.state, saved.drawing)) return;
    }
    this.loadExample(defaultExampleId, false);
  }

  /** Loads a gallery example; `withParams` applies the parameters that suit it. */
  loadExample(id: string, undoable: boolean, withParams = true): boolean {
    const host = this.host;
    const drawing = host.drawing;
    const ex = findExample(id);
    if (!ex) return false;
    void host.provenance.flush();
    const data = ex.build();
    if (undoable) drawing.replace(data.xy, `example ${ex.id}`);
    // A fresh build, which nothing else holds.
    else drawing.reset(data.xy, true);
    host.scoring.example = host.scoring.source(ex.id, ex.title, true, data.truth);
    const { choice } = host;
    const info = choice.algorithms.find((a) => a.id === choice.algorithm);
    for (const [name, value] of Object.entries(withParams ? ex.params : {})) {
      if (info?.params.some((p) => p.name === name)) {
        choice.paramsFor(info.id)[name] = { value, enabled: true };
      }
    }
    choice.changed();
    host.refreshLayers();
    host.showView(null);
    return true;
  }

  /** Loads one of the core's benchmark cases with its ground truth (one undo step). */
  loadCase(c: DatasetCase): void {
    void this.host.provenance.flush();
    this.host.drawing.replace(c.xy, `benchmark ${c.name}`);
    this.host.scoring.example = this.host.scoring.source(c.name, c.name, false, c.truth);
    this.host.refreshLayers();
    this.host.showView(null);
  }

  /** Replaces the points with an imported case and its ground truth (one undo step). */
  importCase(xy: Float64Array, truth: Uint32Array, title: string): void {
    const { provenance, scoring } = this.host;
    void provenance.flush();
    scoring.example = null;
    this.host.drawing.replace(xy, `import ${title}`);
    scoring.example = scoring.source(title, title, false, truth);
    this.host.refreshLayers();
    this.host.showView(null);
    provenance.markChanged();
  }

  /** Adds points to the drawing (a paste) as one undo step; the drawing keeps its truth
   * rule, as any added point does. Throws, changing nothing, when the points would take
   * the drawing past the core's limit. */
  addPoints(xy: Float64Array): void {
    const total = this.host.drawing.points.count + xy.length / 2;
    if (total > pointLimit) {
      throw new Error(
        `${total.toLocaleString('en-US')} points would be more than the ${pointLimit.toLocaleString('en-US')} the core takes`,
      );
    }
    this.host.drawing.add(xy);
  }

  /** Replaces the points with imported ones (one undo step). */
  importPoints(xy: Float64Array, label: string): void {
    void this.host.provenance.flush();
    this.host.drawing.replace(xy, label);
    this.host.showView(null);
    this.host.provenance.markChanged();
  }

  /** Opens a link's state; a bad link leaves everything as it was. Returns success. */
  async openHash(hash: string, undoable: boolean): Promise<boolean> {
    const state = await this.decodeLink(hash);
    if (!state) return false;
    // Keep the latest of what is on show before the link replaces it.
    await this.host.provenance.flush();
    return this.applyLink(state, undoable);
  }

  /** Brings back the newest autosaved drawing (one undo step). */
  async restoreOwnDrawing(): Promise<boolean> {
    for (const c of this.host.provenance.candidates()) {
      if (await this.openSaved(c.id, 'Your drawing is back (undo returns to the link).')) {
        return true;
      }
    }
    this.host.showMessage('There is no drawing of your own to restore.', 'note');
    return false;
  }

  /** Opens an autosaved drawing in place of what is on show (one undo step). */
  async openSaved(
    id: string,
    note = 'Opened the saved drawing (undo returns to the one before).',
  ): Promise<boolean> {
    const saved = await this.host.provenance.store?.load(id);
    if (!saved) {
      this.host.showMessage('That saved drawing is gone or damaged; nothing was changed.', 'error');
      return false;
    }
    await this.host.provenance.flush();
    if (!this.applySaved(saved.state, saved.drawing, true)) return false;
    this.host.showMessage(note, 'note');
    return true;
  }

  /** Applies a link or autosave state after checking all of it. Returns success. */
  applyState(state: ShareState, undoable: boolean, source: string, link = false): boolean {
    const host = this.host;
    const refuse = (message: string) => {
      host.showMessage(message, 'error');
      return false;
    };
    // A link that names no algorithm gets the default, the first in the registry.
    const { choice } = host;
    const id = state.algorithm || choice.algorithms[0]?.id;
    const info = choice.algorithms.find((a) => a.id === id);
    if (!info) {
      return refuse(
        `${source} uses an unknown algorithm (“${state.algorithm}”); nothing was changed.`,
      );
    }
    // A link that names an algorithm but not its parameters gets the app's presets; an
    // autosave lists every parameter that was on.
    const params = paramsFromState(info, state.params, source, { off: state.off, presets: link });
    if (typeof params === 'string') return refuse(params);
    const bad = state.points ? firstOutOfRange(state.points) : -1;
    if (bad >= 0) {
      return refuse(
        `${source} has point ${bad} beyond the coordinates the core accepts; nothing was changed.`,
      );
    }
    if (state.example !== undefined && !findExample(state.example)) {
      return refuse(`${source} names an example that does not exist; nothing was changed.`);
    }
    const count = (state.points?.length ?? 0) / 2;
    if (state.truth && state.truth.edges.some((p) => p >= count)) {
      return refuse(
        `${source} has a ground truth joining points it does not have; nothing was changed.`,
      );
    }
    const compared = state.compare ? this.comparedSide(state.compare, source, link) : null;
    if (typeof compared === 'string') return refuse(compared);
    choice.set(info.id, params);
    let other: SideOptions | null = null;
    if (compared && state.compare?.active === 1) {
      // The right side is the one being edited: it is the editor's; the left one waits.
      other = { algorithm: info.id, params: copyParams(params) };
      choice.set(compared.algorithm, copyParams(compared.params));
    } else if (compared) other = compared;
    if (state.example !== undefined) this.loadExample(state.example, undoable, false);
    else {
      const xy = state.points ?? new Float64Array(0);
      if (undoable) host.drawing.replace(xy, 'link');
      else host.drawing.reset(xy);
      const truth = state.truth;
      if (truth)
        host.scoring.example = host.scoring.source(truth.name, truth.name, false, truth.edges);
    }
    choice.changed();
    host.refreshLayers();
    host.showView(state.view && !viewProblem(state.view) ? state.view : null);
    if (state.compare && other) {
      host.compare.open(state.compare.mode, other).active = state.compare.active;
    } else host.compare.close();
    // A link shows what its sender saw: its layers and stage, else the defaults (an
    // autosave keeps neither, and leaves them as they are).
    if (link || state.layers) host.showLayers(state.layers ?? layersOn(defaultLayers));
    if (link || state.stage !== undefined) host.showStage(state.stage ?? null);
    return true;
  }

  /** Opens a saved drawing as the points on show (replacing the history). */
  private applySaved(state: ShareState, drawing: SavedDrawing, undoable = false): boolean {
    if (!this.applyState(state, undoable, 'the autosaved drawing')) return false;
    this.host.provenance.bind(drawing);
    return true;
  }

  private applyLink(state: ShareState, undoable: boolean): boolean {
    if (!this.applyState(state, undoable, 'this link', true)) return false;
    this.host.provenance.markLink();
    return true;
  }

  /** The state a link holds, or null (with a message when it is malformed). */
  private async decodeLink(hash: string): Promise<ShareState | null> {
    try {
      return await decodeHash(hash);
    } catch (error) {
      const message = error instanceof LinkError ? error.message : `This link could not be read.`;
      this.host.showMessage(`${message} The drawing was left as it was.`, 'error');
      return null;
    }
  }

  /** A link's compared side, checked: its options, or a sentence saying what is wrong. */
  private comparedSide(link: CompareLink, source: string, presets: boolean): SideOptions | string {
    const info = this.host.choice.algorithms.find((a) => a.id === link.algorithm);
    if (!info) {
      return `${source} compares with an unknown algorithm (“${link.algorithm}”); nothing was changed.`;
    }
    const params = paramsFromState(info, link.params, source, { off: link.off, presets });
    return typeof params === 'string' ? params : { algorithm: info.id, params };
  }
}

/** Whether a link holds the same drawing as a saved state: the same example, or the same
 * points up to the link's quantisation (at least 12 bits over the bounding box), with
 * the same algorithm and parameters. */
export function sameDrawing(link: ShareState, saved: SavedState): boolean {
  if (link.algorithm !== saved.algorithm || link.example !== saved.example) return false;
  const names = Object.keys(link.params);
  if (names.length !== Object.keys(saved.params).length) return false;
  const close = (a: number, b: number, tolerance: number) => Math.abs(a - b) <= tolerance;
  for (const name of names) {
    const b = saved.params[name];
    if (b === undefined || !close(link.params[name], b, 1e-11 * Math.max(1, Math.abs(b)))) {
      return false;
    }
  }
  if (link.example !== undefined) return true;
  const a = link.points ?? new Float64Array(0);
  const b = saved.points ?? new Float64Array(0);
  if (a.length !== b.length) return false;
  const box = boundsOf(b);
  if (!box) return a.length === 0;
  const step = Math.max(box.maxX - box.minX, box.maxY - box.minY) / (2 ** 12 - 1);
  for (let i = 0; i < a.length; ++i) if (!close(a[i], b[i], step)) return false;
  return true;
}
