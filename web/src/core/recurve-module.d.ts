// The Emscripten ES module built by .ci/setup.sh into ./generated (not in git). A script
// file, so the pattern below is a real ambient module; the factory type is imported at the
// top level, where a relative path resolves against this file (inside `declare module` it
// would not, and the factory would silently become an unresolved type).
type RecurveModuleFactory = import('./types').ModuleFactory;

declare module '*/generated/recurve.mjs' {
  const createRecurveModule: RecurveModuleFactory;
  export default createRecurveModule;
}
