// Loads the real wasm build in Node. Emscripten 3.1.6's ES build cannot locate its .wasm
// under Node, so the bytes are passed in.
import { readFileSync } from 'node:fs';
import { fileURLToPath } from 'node:url';
import { Engine } from '../../../web/src/core/engine';
import createRecurveModule from '../../../web/src/core/generated/recurve.mjs';
import type { RecurveModule } from '../../../web/src/core/types';

const wasmPath = fileURLToPath(
  new URL('../../../web/src/core/generated/recurve.wasm', import.meta.url),
);

let loaded: Promise<RecurveModule> | undefined;

/** The module, loaded once per test file. */
export function loadNodeModule(): Promise<RecurveModule> {
  const module = loaded ?? createRecurveModule({ wasmBinary: readFileSync(wasmPath) });
  loaded = module;
  return module;
}

export async function loadEngine(): Promise<Engine> {
  return new Engine(await loadNodeModule());
}
