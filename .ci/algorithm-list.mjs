// Writes web/src/core/generated/algorithms.json: every algorithm's descriptor, as the native
// CLI's `recurve algorithms --format json` gives it (the wasm build leaves out the About
// texts, which the page needs), so that the page can build its toolbar before its worker
// has loaded the module. Fails unless the wasm module lists the same descriptors, About
// texts aside: the worker checks on start that its module lists what the page was built
// with. The CLI is build/native/recurve, or RECURVE_CLI.
import { execFileSync } from 'node:child_process';
import fs from 'node:fs';
import path from 'node:path';
import { isDeepStrictEqual } from 'node:util';
import { fileURLToPath } from 'node:url';

const root = path.resolve(path.dirname(fileURLToPath(import.meta.url)), '..');
const generated = path.join(root, 'web/src/core/generated');
const cli = process.env.RECURVE_CLI ?? path.join(root, 'build/native/recurve');
const listed = JSON.parse(
  execFileSync(cli, ['algorithms', '--format', 'json'], { encoding: 'utf8' }),
);

const { default: createModule } = await import(path.join(generated, 'recurve.mjs'));
const module = await createModule({
  wasmBinary: fs.readFileSync(path.join(generated, 'recurve.wasm')),
});
const withoutAbout = listed.map((entry) => {
  const info = { ...entry };
  delete info.about;
  return info;
});
// Key order too: the worker compares the two lists as JSON text.
if (
  !isDeepStrictEqual(withoutAbout, module.algorithms()) ||
  JSON.stringify(withoutAbout) !== JSON.stringify(module.algorithms())
) {
  throw new Error(
    `algorithm-list: ${cli} and web/src/core/generated/recurve.wasm list different algorithms (builds of different code?)`,
  );
}
const text = JSON.stringify(listed, null, 2) + '\n';
const out = path.join(generated, 'algorithms.json');
if (!fs.existsSync(out) || fs.readFileSync(out, 'utf8') !== text) fs.writeFileSync(out, text);
