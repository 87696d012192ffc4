// Loads the wasm module in a browser context (page or worker). Vite resolves the .wasm
// to a hashed asset URL; Emscripten's own lookup would not find it after bundling.
import createRecurveModule from './generated/recurve.mjs';
import wasmUrl from './generated/recurve.wasm?url';
import type { RecurveModule } from './types';

export function loadBrowserModule(): Promise<RecurveModule> {
  return createRecurveModule({ locateFile: () => wasmUrl });
}
