// Entry point: start the worker-hosted core, then the app. If the core cannot start,
// say so on the page instead of leaving it blank.
import { RecurveClient } from './core/client';
import { SessionClient } from './core/sessionClient';
import { App } from './app';
import { embedModeOf, withEmbedMode } from './io/embed';
import { el } from './ui/dom';

/** Whether the page runs inside another page's frame. */
function framed(): boolean {
  try {
    return window.self !== window.top;
  } catch {
    return true;
  }
}

async function main(): Promise<void> {
  const root = document.getElementById('app')!;
  // Only the embed may run in another page's frame. The static build cannot send a
  // frame-ancestors header (a <meta> policy cannot carry one), so the full editor, whose
  // buttons replace and download drawings, refuses to start in a frame instead: nothing
  // is on the page that a framing site could trick a click onto.
  if (framed() && embedModeOf(location.search) === null) {
    root.replaceChildren(
      el('div', { class: 'fatal', role: 'alert', 'data-testid': 'framed' }, [
        el('h1', { text: 'Recurve opens in its own tab' }),
        el('p', { text: 'The editor does not run inside another page.' }),
        el('p', {}, [
          el('a', {
            href: withEmbedMode(location.href, null),
            target: '_blank',
            rel: 'noopener',
            text: 'Open Recurve',
          }),
        ]),
      ]),
    );
    return;
  }
  let client: RecurveClient;
  // The incremental session runs on a worker of its own; without it editing falls back
  // to full reconstructions, so its failure is not fatal.
  const sessions = SessionClient.start().catch((error: unknown) => {
    console.warn(`live editing is off: ${error instanceof Error ? error.message : String(error)}`);
    return null;
  });
  try {
    client = await RecurveClient.start();
  } catch (error) {
    root.replaceChildren(
      el('div', { class: 'fatal', role: 'alert', 'data-testid': 'fatal' }, [
        el('h1', { text: 'Recurve could not start' }),
        el('p', { text: error instanceof Error ? error.message : String(error) }),
        el('p', { text: 'This browser needs WebAssembly and module workers.' }),
      ]),
    );
    return;
  }
  const app = new App(root, client, await sessions);
  await app.start();
  document.body.dataset.ready = 'true';
}

void main();
