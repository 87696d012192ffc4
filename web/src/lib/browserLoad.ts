// Loads the wasm in a page or a Web Worker. The URL is written as `new URL(literal,
// import.meta.url)` so that bundlers (Vite, webpack, Rollup) emit the .wasm as an asset
// and rewrite the URL, and a plain page finds it next to the module.
import createRecurveModule from '../core/generated/recurve.mjs';
import type { RecurveModule } from '../core/types';
import type { InitOptions } from './platform';

export function loadBrowserCore(options: InitOptions = {}): Promise<RecurveModule> {
  const { wasm } = options;
  if (wasm instanceof ArrayBuffer || wasm instanceof Uint8Array) {
    return createRecurveModule({ wasmBinary: wasm });
  }
  const url = wasm ?? new URL('../core/generated/recurve.wasm', import.meta.url);
  return createRecurveModule({ locateFile: () => String(url) });
}
