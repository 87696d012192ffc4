// The module graph of web/src: no import cycles (type-only imports count too, as they tie
// modules together just the same), and the layering the layout promises: each folder
// imports only from the layers below it, the page's side of the session protocol never
// imports the worker's, and the editor and the model stay free of the DOM so that these
// tests can drive them in Node. Above core, every run consumer reconstructs through the
// one run queue, and the worker client's interface is declared once.
import { readdirSync, readFileSync } from 'node:fs';
import path from 'node:path';
import { fileURLToPath } from 'node:url';
import { describe, expect, it } from 'vitest';

const src = fileURLToPath(new URL('../../web/src', import.meta.url));

function sources(dir: string): string[] {
  return readdirSync(dir, { withFileTypes: true }).flatMap((entry) => {
    const full = path.join(dir, entry.name);
    if (entry.isDirectory()) return entry.name === 'generated' ? [] : sources(full);
    return /\.(ts|js)$/.test(entry.name) && !entry.name.endsWith('.d.ts') ? [full] : [];
  });
}

const files = sources(src);
const name = (file: string) => path.relative(src, file).replace(/\.(ts|js)$/, '');

/** Each module's relative imports, as module names (paths under web/src, no extension). */
const graph = new Map<string, string[]>(
  files.map((file) => {
    const text = readFileSync(file, 'utf8');
    const targets = [...text.matchAll(/(?:from|import)\s*\(?\s*'(\.{1,2}\/[^']+)'/g)]
      .map((m) => path.relative(src, path.resolve(path.dirname(file), m[1])))
      .map((target) => target.replace(/\.(ts|js|mjs)$/, '').replace(/\?.*$/, ''))
      .filter((target) => !target.startsWith('core/generated/'));
    return [name(file), targets];
  }),
);

function cycles(): string[][] {
  const found: string[][] = [];
  const state = new Map<string, 'open' | 'done'>();
  const stack: string[] = [];
  const visit = (node: string) => {
    state.set(node, 'open');
    stack.push(node);
    for (const next of graph.get(node) ?? []) {
      if (state.get(next) === 'open') found.push([...stack.slice(stack.indexOf(next)), next]);
      else if (!state.has(next)) visit(next);
    }
    stack.pop();
    state.set(node, 'done');
  };
  for (const node of graph.keys()) if (!state.has(node)) visit(node);
  return found;
}

describe('the module graph of web/src', () => {
  it('resolves every relative import to a module there', () => {
    const known = new Set(graph.keys());
    const missing = [...graph].flatMap(([from, targets]) =>
      targets.filter((t) => !known.has(t)).map((t) => `${from} -> ${t}`),
    );
    expect(missing).toEqual([]);
  });

  it('has no import cycles', () => {
    expect(cycles().map((c) => c.join(' -> '))).toEqual([]);
  });

  it('imports only downwards: core < model < io, render < editor < input < ui < app', () => {
    // Folders on one rank do not import each other (io and render; lib, the npm package's
    // entry points, beside model). main.ts and app.ts are the app. ui sits above input:
    // the toolbar shows input's tables and the drawing view hosts its pointer tools.
    const ranks: Record<string, number> = {
      core: 0,
      model: 1,
      lib: 1,
      io: 2,
      render: 2,
      editor: 3,
      input: 4,
      ui: 5,
      app: 6,
    };
    const layer = (module: string) => (module.includes('/') ? module.split('/')[0] : 'app');
    const rank = (module: string) => {
      const r = ranks[layer(module)];
      if (r === undefined) throw new Error(`${module} is in no layer`);
      return r;
    };
    const upwards = [...graph].flatMap(([from, targets]) =>
      targets
        .filter((t) => layer(t) !== layer(from) && rank(t) >= rank(from))
        .map((t) => `${from} -> ${t}`),
    );
    expect(upwards).toEqual([]);
  });

  it('keeps the session client apart from the worker-side session host', () => {
    expect(graph.get('core/sessionClient')).not.toContain('core/sessionHost');
  });

  it('lets nothing but main.ts import the app, and keeps core free of the rest', () => {
    const importers = [...graph].filter(([, targets]) => targets.includes('app'));
    expect(importers.map(([from]) => from)).toEqual(['main']);
    const outside = [...graph]
      .filter(([from]) => from.startsWith('core/'))
      .flatMap(([from, targets]) =>
        targets.filter((t) => !t.startsWith('core/')).map((t) => `${from} -> ${t}`),
      );
    expect(outside).toEqual([]);
  });

  it('keeps the editor and the model free of the DOM', () => {
    const dom =
      /\b(document|window|localStorage|HTMLElement|HTMLCanvasElement|requestAnimationFrame)\b/;
    const offenders = files
      .filter((file) => /^(editor|model)\//.test(name(file)))
      .filter((file) =>
        readFileSync(file, 'utf8')
          .split('\n')
          .some((line) => !/^\s*(\/\/|\*|\/\*)/.test(line) && dom.test(line)),
      );
    expect(offenders.map(name)).toEqual([]);
    for (const [from, targets] of graph) {
      if (from.startsWith('editor/'))
        expect(
          targets.filter((t) => t.startsWith('ui/')),
          from,
        ).toEqual([]);
    }
  });
});

describe('the reconstruction runs above core', () => {
  const text = (file: string) => readFileSync(file, 'utf8');

  it('go through the one run queue in each of the four run consumers', () => {
    for (const consumer of [
      'editor/runs',
      'editor/compare',
      'editor/resultsTable',
      'editor/caseScores',
    ]) {
      expect(graph.get(consumer), consumer).toContain('core/runQueue');
    }
    // Besides them only the share link's check reconstructs, once, on a channel of its own.
    const direct = files
      .filter((file) => !/^(core|lib)\//.test(name(file)))
      .filter((file) => /(?<!\bthis\s*)\.reconstruct\(/.test(text(file)));
    expect(direct.map(name).sort()).toEqual(['ui/editorIo', 'ui/sharing']);
  });

  it('declare the reconstruction client interface once', () => {
    // An interface with a reconstruct(xy, ...) method answered by an Outcome: a client of
    // the worker (the wasm module's own reconstruct answers at once, in the worker).
    const client =
      /interface\s+\w+[^{]*\{[^}]*?\n\s*reconstruct\??\(\s*xy\b[^;]*\):\s*Promise<Outcome>/;
    const declaring = files
      .filter((file) => !name(file).startsWith('lib/'))
      .filter((file) => client.test(text(file)));
    expect(declaring.map(name)).toEqual(['core/client']);
  });
});
