// The real engine, loaded once per test file, and sessions made on it that are disposed
// after each test (a session holds wasm memory until then).
import { afterEach, beforeAll } from 'vitest';
import type { Engine } from '../../../web/src/core/engine';
import type { Session } from '../../../web/src/core/session';
import type { ReconstructOptions } from '../../../web/src/core/types';
import { loadEngine } from './wasmModule';

export function useEngineSessions(): {
  engine: () => Engine;
  createSession: (options: ReconstructOptions) => Session;
} {
  let engine: Engine | null = null;
  beforeAll(async () => {
    engine = await loadEngine();
  });
  const open: Session[] = [];
  afterEach(() => {
    for (const session of open.splice(0)) session.dispose();
  });
  const loaded = () => {
    if (!engine) throw new Error('the engine is not loaded yet');
    return engine;
  };
  return {
    engine: loaded,
    createSession(options) {
      const session = loaded().createSession(options);
      open.push(session);
      return session;
    },
  };
}
