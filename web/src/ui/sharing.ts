// Keeps the URL hash in step with the state (debounced, history.replaceState) and runs
// the Share dialog. For custom points the link uses the fewest bits of precision whose
// quantised points reconstruct to exactly the same edges, under every algorithm the link
// shows (both sides in compare mode).
import type { ReconstructionClient } from '../core/client';
import type { Reconstruction, ReconstructOptions } from '../core/types';
import { download, el } from './dom';
import type { SavedState } from '../io/autosave';
import { embedSnippet } from '../io/embed';
import { exportXY } from '../io/files';
import { decodeHash, encodeHash, linkLimits } from '../io/url';
import { formatCount } from '../model/format';

export type LinkResult = { kind: 'link'; hash: string } | { kind: 'too-large'; reason: string };

const precisions = [12, 16, 20, 24];
/** Beyond this many points no precision fits the share cap, so skip encoding. */
const hopelessPoints = 40_000;

function sameEdges(a: Uint32Array, b: Uint32Array): boolean {
  if (a.length !== b.length) return false;
  for (let i = 0; i < a.length; ++i) if (a[i] !== b[i]) return false;
  return true;
}

/** A reconstruction that a link's quantised points must reproduce. */
export interface LinkedResult {
  options: ReconstructOptions;
  result: Reconstruction | null;
}

/** What sharing reads: the state to link, and a reconstruction to check a link with. */
export interface SharingHost {
  snapshotState(): SavedState;
  /** The points as flat [x0, y0, x1, y1, ...]. */
  points(): Float64Array;
  /** Grows on every edit: a link computed for an older drawing is dropped. */
  drawingVersion(): number;
  /** What the link's receiver must see again: the reconstruction on show, or in compare
   * mode each side's, with the options it was made with; a null result is not known yet
   * (still running, or for other options). */
  linkedResults(): LinkedResult[];
  /** Reconstructs a link's quantised points, to check them (on a channel of its own). */
  reconstruct: ReconstructionClient['reconstruct'];
  showMessage(text: string, kind: 'error' | 'note'): void;
}

export class Sharing {
  readonly element: HTMLElement;
  private readonly host: SharingHost;
  private timer: ReturnType<typeof setTimeout> | null = null;
  private token = 0;
  private readonly linkField = el('input', {
    type: 'text',
    readonly: true,
    'data-testid': 'share-link',
    'aria-label': 'Link',
  });
  private readonly note = el('p', { 'data-testid': 'share-note' });
  private readonly copyButton = el('button', {
    type: 'button',
    text: 'Copy link',
    'data-testid': 'share-copy',
  });
  private readonly embedField = el('input', {
    type: 'text',
    readonly: true,
    'data-testid': 'share-embed',
    'aria-label': 'Embed code',
  });
  private readonly embedButton = el('button', {
    type: 'button',
    text: 'Copy embed code',
    'data-testid': 'share-embed-copy',
    title: 'An <iframe> that shows this drawing in another page',
  });
  private readonly downloadButton = el('button', {
    type: 'button',
    text: 'Download the points (.xy)',
    'data-testid': 'share-download',
  });

  constructor(host: SharingHost) {
    this.host = host;
    const close = el('button', { type: 'button', class: 'close', text: 'Close' });
    close.addEventListener('click', () => this.hide());
    this.copyButton.addEventListener('click', () => void this.copy());
    this.embedButton.addEventListener('click', () => void this.copy(this.embedField));
    this.downloadButton.addEventListener('click', () => {
      download(
        'recurve-points.xy',
        new Blob([exportXY(this.host.points())], { type: 'text/plain' }),
      );
    });
    this.element = el(
      'div',
      {
        class: 'overlay',
        'data-testid': 'share-dialog',
        hidden: true,
        role: 'dialog',
        'aria-label': 'Share',
      },
      [
        el('div', { class: 'sheet' }, [
          el('h2', { text: 'Share' }),
          this.note,
          this.linkField,
          this.embedField,
          el('div', { class: 'row' }, [
            this.copyButton,
            this.embedButton,
            this.downloadButton,
            close,
          ]),
        ]),
      ],
    );
    this.element.addEventListener('click', (e) => {
      if (e.target === this.element) this.hide();
    });
  }

  hide(): void {
    this.element.hidden = true;
  }

  /** Rewrites the hash a little after the last change. */
  schedule(): void {
    if (this.timer) clearTimeout(this.timer);
    this.timer = setTimeout(() => void this.write(), 400);
  }

  /** Brings the hash up to date now; null if a newer write took over. */
  async write(): Promise<LinkResult | null> {
    if (this.timer) clearTimeout(this.timer);
    this.timer = null;
    const token = ++this.token;
    const link = await this.link();
    if (token !== this.token || !link) return null;
    const url = new URL(location.href);
    url.hash = link.kind === 'link' ? link.hash : '';
    if (url.href !== location.href)
      history.replaceState(null, '', link.kind === 'link' ? url.href : url.pathname + url.search);
    return link;
  }

  async share(): Promise<void> {
    let link: LinkResult | null = null;
    while (!link) link = await this.write();
    this.element.hidden = false;
    if (link.kind === 'link') {
      this.linkField.hidden = false;
      this.copyButton.hidden = false;
      this.linkField.value = location.href;
      this.note.textContent = `${formatCount(location.href.length)} characters. Anyone opening it sees these points, this algorithm and these curves.`;
      this.downloadButton.hidden = true;
      const count = this.host.points().length / 2;
      this.embedField.value = embedSnippet(
        location.href,
        `Recurve: curves reconstructed from ${formatCount(count)} points`,
      );
      this.embedField.hidden = false;
      this.embedButton.hidden = false;
      await this.copy();
    } else {
      this.linkField.hidden = true;
      this.copyButton.hidden = true;
      this.embedField.hidden = true;
      this.embedButton.hidden = true;
      this.downloadButton.hidden = false;
      this.note.textContent = `${link.reason} Download the points as a file instead, and import it on the other side.`;
    }
  }

  private async copy(field = this.linkField): Promise<void> {
    field.select();
    try {
      await navigator.clipboard.writeText(field.value);
      this.host.showMessage(
        field === this.linkField ? 'Link copied.' : 'Embed code copied.',
        'note',
      );
    } catch {
      this.host.showMessage(
        `Copy the selected ${field === this.linkField ? 'link' : 'code'} (the browser did not allow copying).`,
        'note',
      );
    }
  }

  private async link(): Promise<LinkResult | null> {
    const host = this.host;
    const state = host.snapshotState();
    if (state.example !== undefined) return { kind: 'link', hash: await encodeHash(state) };
    const count = host.points().length / 2;
    const tooLarge = (detail: string): LinkResult => ({
      kind: 'too-large',
      reason: `This drawing (${formatCount(count)} points) is too large for a link (${detail}).`,
    });
    if (count > hopelessPoints)
      return tooLarge(`the limit is about ${formatCount(linkLimits.maxShareChars)} characters`);
    const version = host.drawingVersion();
    const references = host.linkedResults();
    // With every result known, the fewest bits that reproduce them all; with one still
    // unknown nothing can be checked, so the most bits that fit.
    const checked = references.every((r) => r.result !== null);
    let hash = '';
    for (const bits of precisions) {
      const candidate = await encodeHash(state, bits);
      if (
        location.origin.length + location.pathname.length + candidate.length >
        linkLimits.maxShareChars
      ) {
        if (!checked && hash) break;
        return tooLarge(
          `${formatCount(candidate.length)} characters, over ${formatCount(linkLimits.maxShareChars)}`,
        );
      }
      hash = candidate;
      if (!checked) continue;
      // The state's own view and points are valid, so this decodes; if it ever did not,
      // the link is still worth offering unchecked rather than not at all.
      const quantised = await decodeHash(hash).then(
        (back) => back?.points ?? null,
        () => null,
      );
      if (!quantised) break;
      let same = true;
      for (const { options, result } of references) {
        const outcome = await host
          .reconstruct(quantised, options, { channel: 'link' })
          .catch(() => null);
        if (host.drawingVersion() !== version) return null;
        if (outcome?.status === 'superseded') return null;
        same = outcome?.status === 'done' && sameEdges(outcome.result.edges, result!.edges);
        if (!same) break;
      }
      if (same) break;
    }
    return { kind: 'link', hash };
  }
}
