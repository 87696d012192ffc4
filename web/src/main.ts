// Entry point: start the worker-hosted core, then the app. If the core cannot start,
// say so on the page instead of leaving it blank.
import { RecurveClient } from './core/client';
import { SessionClient } from './core/sessionClient';
import { App } from './app';
import { el } from './ui/dom';

async function main(): Promise<void> {
  const root = document.getElementById('app')!;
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
