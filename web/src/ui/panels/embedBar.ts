// The embed's small bar: the algorithm's name before the stats, and a link that opens the
// full editor on the same state (the page's current hash, so pans, zooms and edits made
// in the embed come along) in a tab of its own.
import { withEmbedMode } from '../../io/embed';
import { el } from '../dom';

export class EmbedBar {
  readonly algorithm = el('span', { class: 'embed-algorithm', 'data-testid': 'embed-algorithm' });
  readonly openLink = el('a', {
    class: 'embed-open',
    'data-testid': 'embed-open',
    target: '_blank',
    rel: 'noopener',
    text: 'Open in Recurve',
    title: 'Open this drawing in the full Recurve editor',
  });

  constructor() {
    // The hash follows the state without events (history.replaceState), so the link is
    // brought up to date whenever it may be followed.
    for (const event of ['pointerenter', 'focus', 'pointerdown', 'click']) {
      this.openLink.addEventListener(event, () => this.refresh());
    }
    this.refresh();
  }

  /** Puts the bar's parts into the status bar: the name first, the link last. */
  attach(statusBar: HTMLElement): void {
    statusBar.prepend(this.algorithm);
    statusBar.append(this.openLink);
  }

  setAlgorithm(name: string): void {
    this.algorithm.textContent = name;
  }

  refresh(): void {
    this.openLink.href = withEmbedMode(location.href, null);
  }
}
