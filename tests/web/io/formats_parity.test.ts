// One rule for point files in the app and the CLI (docs/formats.md): the shared fixtures in
// tests/data/formats, each read by the app's parser (from its bytes, as an import reads
// a file) and by the native CLI, must give the same points or be refused on the same
// line. tests/cpp/formats_test.cpp checks the CLI's parser on the same files bit for bit.
import { execFileSync } from 'node:child_process';
import { readFileSync } from 'node:fs';
import { join } from 'node:path';
import { fileURLToPath } from 'node:url';
import { beforeAll, describe, expect, it } from 'vitest';
import type { Engine } from '../../../web/src/core/engine';
import {
  decodeText,
  FileFormatError,
  parsePointFile,
  readFileText,
} from '../../../web/src/io/files';
import { loadEngine } from '../helpers/wasmModule';

const root = fileURLToPath(new URL('../../..', import.meta.url));
// RECURVE_CLI names another build of the CLI (the mutation run's sandbox has none).
const cli = process.env.RECURVE_CLI ?? join(root, 'build/native/recurve');
const dir = join(root, 'tests/data/formats');

interface Expected {
  points?: [number, number][];
  error?: number | 'file';
}
const { cases } = JSON.parse(readFileSync(join(dir, 'expected.json'), 'utf8')) as {
  cases: Record<string, Expected>;
};

let engine: Engine;
beforeAll(async () => {
  engine = await loadEngine();
});

type Outcome = { xy: Float64Array } | { line: number | null; message: string };

function appReads(file: string): Outcome {
  const bytes = new Uint8Array(readFileSync(join(dir, file)));
  try {
    return { xy: parsePointFile(file, decodeText(bytes)).xy };
  } catch (error) {
    if (!(error instanceof FileFormatError)) throw error;
    return { line: error.line, message: error.message };
  }
}

/** The CLI's edges (cncur) and point count, or the line of its `file:line:` error. */
function cliReads(file: string): { edges: string; points: number } | { line: number | null } {
  try {
    const out = execFileSync(
      cli,
      ['reconstruct', '--algorithm', 'cncur', '--format', 'json', file],
      {
        cwd: dir,
        encoding: 'utf8',
        stdio: ['ignore', 'pipe', 'pipe'],
      },
    );
    const json = JSON.parse(out) as { edges: [number, number][]; stats: { points: number } };
    return { edges: json.edges.map(([i, j]) => `${i} ${j}`).join('\n'), points: json.stats.points };
  } catch (error) {
    const stderr = String((error as { stderr?: string }).stderr ?? '');
    const match = new RegExp(`^${file.replace(/\./g, '\\.')}:(\\d+): `).exec(stderr);
    return { line: match ? Number(match[1]) : null };
  }
}

describe('the app and the CLI read point files by one rule', () => {
  for (const [file, expected] of Object.entries(cases)) {
    it(file, () => {
      const app = appReads(file);
      const native = cliReads(file);
      if (expected.points) {
        expect('xy' in app, `app: ${JSON.stringify(app)}`).toBe(true);
        const xy = (app as { xy: Float64Array }).xy;
        const flat = expected.points.flat();
        expect(xy.length).toBe(flat.length);
        // === so that -0 reads as 0.
        expect(
          Array.from(xy).every((v, k) => v === flat[k]),
          `app read ${Array.from(xy).join(' ')}`,
        ).toBe(true);
        expect('edges' in native, `CLI: ${JSON.stringify(native)}`).toBe(true);
        const cliResult = native as { edges: string; points: number };
        expect(cliResult.points).toBe(flat.length / 2);
        const { edges } = engine.reconstruct(xy, { algorithm: 'cncur', params: {} });
        const appEdges = Array.from(
          { length: edges.length / 2 },
          (_, k) => `${edges[2 * k]} ${edges[2 * k + 1]}`,
        );
        expect(cliResult.edges).toBe(appEdges.join('\n'));
      } else {
        expect('line' in app, `app read ${JSON.stringify(app)}`).toBe(true);
        expect('line' in native, 'the CLI read it').toBe(true);
        const cliLine = (native as { line: number | null }).line;
        if (expected.error === 'file') {
          expect((app as { line: number | null }).line).toBeNull();
        } else {
          expect((app as { line: number | null }).line).toBe(expected.error);
          expect(cliLine).toBe(expected.error);
        }
      }
    });
  }

  it('decodes by the byte order mark, whatever Blob.text() would do', async () => {
    const le = readFileSync(join(dir, 'utf16le-bom.xy'));
    expect(await readFileText(new Blob([le]))).toMatch(/^# café 😀\r\n0 0/);
    expect(decodeText(new Uint8Array([0xef, 0xbb, 0xbf, 0x31]))).toBe('1');
    expect(decodeText(new Uint8Array([0xfe, 0xff, 0, 0x31]))).toBe('1');
  });
});
