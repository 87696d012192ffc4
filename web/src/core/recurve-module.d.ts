// The Emscripten ES module built by .ci/setup.sh into ./generated (not in git).
declare module '*/generated/recurve.mjs' {
  import type { ModuleFactory } from './types';
  const createRecurveModule: ModuleFactory;
  export default createRecurveModule;
}
