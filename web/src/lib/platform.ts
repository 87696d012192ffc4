// What differs between the package's environments: how the wasm is loaded and how a
// worker is started. Each entry point installs its own.
import type { RecurveModule } from '../core/types';
import type { WorkerPort } from '../core/connection';

/** Where the wasm comes from: its URL (in Node also a file path), or its bytes. By
 * default, recurve.wasm in the package, found relative to the module. */
export interface InitOptions {
  wasm?: string | URL | ArrayBuffer | Uint8Array;
}

export interface Platform {
  loadModule(options: InitOptions): Promise<RecurveModule>;
  startWorker(): WorkerPort;
}
