// Entry point: start the worker-hosted core and, while it loads, the app. If the core
// cannot start, say so on the page instead of leaving it blank.
import { builtAlgorithms } from './core/builtAlgorithms';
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
  const fatal = (error: unknown): void =>
    root.replaceChildren(
      el('div', { class: 'fatal', role: 'alert', 'data-testid': 'fatal' }, [
        el('h1', { text: 'Recurve could not start' }),
        el('p', { text: error instanceof Error ? error.message : String(error) }),
        el('p', { text: 'This browser needs WebAssembly and module workers.' }),
      ]),
    );
  let client: RecurveClient;
  try {
    client = RecurveClient.open(builtAlgorithms);
  } catch (error) {
    fatal(error);
    return;
  }
  // Starting a worker takes a few turns of this thread: let it start, then build the
  // page (and a linked drawing) while it loads the core.
  await client.booted;
  let failed = false;
  client.started.catch((error: unknown) => {
    failed = true;
    fatal(error);
  });
  const app = new App(root, client);
  await app.start();
  if (failed) return;
  // Once the first curves are drawn (or after a few seconds, e.g. while a slow-run
  // question waits), the worker warms its module up for the next large run, and the
  // incremental session starts on a worker of its own. Either one beside the first
  // reconstruction would slow it down on a small machine. Edits before then, or without
  // sessions, reconstruct in full, so a session failure is not fatal.
  await Promise.race([app.firstShown(), new Promise((resolve) => setTimeout(resolve, 3000))]);
  if (failed) return;
  client.warmUp();
  try {
    app.useSessions(await SessionClient.start());
  } catch (error) {
    console.warn(`live editing is off: ${error instanceof Error ? error.message : String(error)}`);
  }
  document.body.dataset.ready = 'true';
}

void main();
