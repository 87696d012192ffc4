// The algorithm on show and the parameter values kept for each algorithm of the registry
// (each starts at its defaults and keeps what was set while another is on show). Every
// change moves its version on, so a run asked for before it is known to be stale. No DOM.
import type { AlgorithmInfo } from '../core/types';
import { copyParams } from './compare';
import { defaultParams, enabledParams, linkParams, type ParamValue } from './parameters';

/** What the choice tells the editor. */
export interface ChoiceHost {
  /** Shows the algorithm and its parameter values (the toolbar). */
  show(info: AlgorithmInfo, params: Record<string, ParamValue>): void;
  /** The algorithm or its parameters changed: reconstruct. */
  changed(): void;
  /** The person changed them (the autosave keeps it). */
  edited(): void;
}

export class AlgorithmChoice {
  /** The algorithm on show; the registry's first (its default) to start with. */
  algorithm: string;
  /** Grows on every change of the algorithm or its parameters. */
  version = 0;
  private readonly values = new Map<string, Record<string, ParamValue>>();

  constructor(
    readonly algorithms: AlgorithmInfo[],
    private readonly host: ChoiceHost,
  ) {
    if (algorithms.length === 0) throw new Error('the registry lists no algorithm');
    this.algorithm = algorithms[0].id;
    for (const a of algorithms) this.values.set(a.id, defaultParams(a));
  }

  info(id = this.algorithm): AlgorithmInfo | undefined {
    return this.algorithms.find((a) => a.id === id);
  }

  /** The values kept for an algorithm (the object itself: setting a value keeps it). */
  paramsFor(algorithm: string): Record<string, ParamValue> {
    let p = this.values.get(algorithm);
    if (!p) this.values.set(algorithm, (p = {}));
    return p;
  }

  /** An algorithm's parameters as the core gets them (enabled ones only). */
  enabled(algorithm: string): Record<string, number> {
    return enabledParams(this.paramsFor(algorithm));
  }

  /** The algorithm on show and the parameters sent to the core. */
  options(): { algorithm: string; params: Record<string, number> } {
    return { algorithm: this.algorithm, params: this.enabled(this.algorithm) };
  }

  /** The algorithm on show and its parameters as a link writes them: those off are named,
   * as the link's receiver would otherwise take the app's presets for them. */
  linkOptions(): { algorithm: string; params: Record<string, number>; off?: string[] } {
    return { algorithm: this.algorithm, ...linkParams(this.paramsFor(this.algorithm)) };
  }

  /** Makes `algorithm` the one on show (with `params` as its values, if given) without
   * telling anyone: `changed` does, once a load has set everything. */
  set(algorithm: string, params?: Record<string, ParamValue>): void {
    this.algorithm = algorithm;
    if (params) this.values.set(algorithm, params);
  }

  /** The person picks an algorithm (the selector, a shortcut, a row of the table). */
  select(id: string): void {
    if (!this.info(id)) return;
    this.algorithm = id;
    this.changed();
    this.host.edited();
  }

  /** Makes these the algorithm and a copy of them its values (compare mode swapping
   * sides); not an edit of the person's. */
  use(algorithm: string, params: Record<string, ParamValue>): void {
    if (!this.info(algorithm)) return;
    this.set(algorithm, copyParams(params));
    this.changed();
  }

  /** The person sets one parameter of the algorithm on show (its control shows it
   * already, so it is not shown again). */
  setParam(name: string, value: ParamValue): void {
    this.paramsFor(this.algorithm)[name] = value;
    this.bump();
    this.host.edited();
  }

  /** The algorithm or its values changed (set, or a load): show them and reconstruct. */
  changed(): void {
    this.show();
    this.bump();
  }

  /** Shows the algorithm on show with its values. */
  show(): void {
    const info = this.info();
    if (info) this.host.show(info, this.paramsFor(info.id));
  }

  private bump(): void {
    ++this.version;
    this.host.changed();
  }
}
