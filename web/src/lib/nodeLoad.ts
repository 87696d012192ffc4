// Loads the wasm in Node: the bytes are read from the package (or the given path or URL)
// and handed to the module, since Emscripten's browser build cannot fetch a file: URL.
import { readFile } from 'node:fs/promises';
import createRecurveModule from '../core/generated/recurve.mjs';
import type { RecurveModule } from '../core/types';
import type { InitOptions } from './platform';

export async function loadNodeCore(options: InitOptions = {}): Promise<RecurveModule> {
  const { wasm = new URL('../core/generated/recurve.wasm', import.meta.url) } = options;
  const bytes =
    wasm instanceof ArrayBuffer || wasm instanceof Uint8Array
      ? wasm
      : await readFile(typeof wasm === 'string' && wasm.startsWith('file:') ? new URL(wasm) : wasm);
  return createRecurveModule({ wasmBinary: bytes });
}
