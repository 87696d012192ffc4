// Writes web/src/core/generated/algorithms.json: the wasm module's algorithm list (ids,
// names, parameters), so that the page can build its toolbar before its worker has
// loaded the module. The worker checks on start that its module lists the same.
import fs from 'node:fs';
import path from 'node:path';
import { fileURLToPath } from 'node:url';

const generated = path.resolve(
  path.dirname(fileURLToPath(import.meta.url)),
  '../web/src/core/generated',
);
const { default: createModule } = await import(path.join(generated, 'recurve.mjs'));
const module = await createModule({
  wasmBinary: fs.readFileSync(path.join(generated, 'recurve.wasm')),
});
const text = JSON.stringify(module.algorithms(), null, 2) + '\n';
const out = path.join(generated, 'algorithms.json');
if (!fs.existsSync(out) || fs.readFileSync(out, 'utf8') !== text) fs.writeFileSync(out, text);
