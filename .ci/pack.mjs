// `npm run pack`: builds the npm package in package/ from the typed wrapper in web/src
// (tsc emits web/src/lib and the core files it uses as ES modules with declarations),
// adds the wasm build, checks the size budget and packs the tarball into build/package/.
// Prints the tarball's path last.
import { execFileSync } from 'node:child_process';
import {
  copyFileSync,
  existsSync,
  mkdirSync,
  readdirSync,
  readFileSync,
  rmSync,
  statSync,
  writeFileSync,
} from 'node:fs';
import path from 'node:path';
import { fileURLToPath } from 'node:url';
import { gzipSync } from 'node:zlib';

const root = fileURLToPath(new URL('..', import.meta.url));
const packageDir = path.join(root, 'package');
const dist = path.join(packageDir, 'dist');
const generated = path.join(root, 'web/src/core/generated');
const wasmBudgetBytes = 300_000;

function files(dir) {
  return readdirSync(dir, { withFileTypes: true }).flatMap((entry) => {
    const full = path.join(dir, entry.name);
    return entry.isDirectory() ? files(full) : [full];
  });
}

for (const name of ['recurve.mjs', 'recurve.wasm']) {
  if (!existsSync(path.join(generated, name))) {
    throw new Error(`pack: ${name} is missing from web/src/core/generated (run bash .ci/setup.sh)`);
  }
}

rmSync(dist, { recursive: true, force: true });
execFileSync(
  process.execPath,
  [
    path.join(root, 'node_modules/typescript/bin/tsc'),
    '-p',
    path.join(packageDir, 'tsconfig.json'),
  ],
  {
    stdio: 'inherit',
  },
);

// The sources import without extensions (resolved by Vite and TypeScript's bundler mode);
// Node and browsers need the file name, so each relative specifier gets its ".js".
const specifier = /((?:from|import)\s*\(?\s*)'(\.{1,2}\/[^']+)'/g;
for (const file of files(dist)) {
  if (!/\.(js|d\.ts)$/.test(file)) continue;
  const text = readFileSync(file, 'utf8');
  const rewritten = text.replace(specifier, (match, head, target) => {
    const withExtension = /\.m?js$/.test(target) ? target : `${target}.js`;
    const resolved = path.resolve(path.dirname(file), withExtension);
    const emitted = file.endsWith('.d.ts') ? resolved.replace(/\.js$/, '.d.ts') : resolved;
    if (!existsSync(emitted) && !withExtension.includes('/generated/')) {
      throw new Error(
        `pack: ${path.relative(dist, file)} imports ${target}, which was not emitted`,
      );
    }
    return `${head}'${withExtension}'`;
  });
  if (rewritten !== text) writeFileSync(file, rewritten);
}

mkdirSync(path.join(dist, 'core/generated'), { recursive: true });
for (const name of ['recurve.mjs', 'recurve.wasm']) {
  copyFileSync(path.join(generated, name), path.join(dist, 'core/generated', name));
}
copyFileSync(path.join(root, 'LICENSE'), path.join(packageDir, 'LICENSE'));

const gzipped = (file) => gzipSync(readFileSync(file), { level: 9 }).length;
const kb = (bytes) => `${(bytes / 1000).toFixed(1)} kB`;
const jsFiles = files(dist).filter((file) => /\.m?js$/.test(file));
const wasmFile = path.join(dist, 'core/generated/recurve.wasm');
const jsRaw = jsFiles.reduce((sum, file) => sum + statSync(file).size, 0);
const jsGzipped = jsFiles.reduce((sum, file) => sum + gzipped(file), 0);
const wasmGzipped = gzipped(wasmFile);
console.log(
  `pack: JS ${kb(jsRaw)} (${kb(jsGzipped)} gzipped, ${jsFiles.length} files, each gzipped alone), ` +
    `wasm ${kb(statSync(wasmFile).size)} (${kb(wasmGzipped)} gzipped)`,
);
if (wasmGzipped > wasmBudgetBytes) {
  throw new Error(
    `pack: the wasm is ${kb(wasmGzipped)} gzipped, over the ${kb(wasmBudgetBytes)} budget`,
  );
}

const destination = path.join(root, 'build/package');
mkdirSync(destination, { recursive: true });
const output = execFileSync(
  'npm',
  ['pack', packageDir, '--pack-destination', destination, '--json', '--loglevel=error'],
  {
    encoding: 'utf8',
  },
);
const [{ filename }] = JSON.parse(output);
console.log(path.join(destination, filename));
