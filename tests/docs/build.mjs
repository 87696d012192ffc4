// npm run docs: draws every picture of README.md and docs/ into docs/figures (or --out DIR):
// the figures of docs/auto.md from the native CLI, the charts of docs/benchmark.md from the
// recorded evaluation and speed run beside them (docs/figures/quality.json, written by
// `npm run eval`, and docs/figures/speed.json), and the app on its default example from the
// built dist/ in headless Chromium. The SVGs are the same bytes for the same CLI and data.
// Usage: node tests/docs/build.mjs [--out DIR] [--measure] [--no-screenshot]
//   --measure       first times reconstruct() again (speedArguments below) into
//                   docs/figures/speed.json, whatever --out says
//   --no-screenshot leaves the app's picture out (no dist/ needed)
import { execFileSync } from 'node:child_process';
import fs from 'node:fs';
import path from 'node:path';
import { fileURLToPath } from 'node:url';
import { drawAutoFigures, drawQualityCharts, drawSpeedChart } from './figures.mjs';
import { writeAppScreenshot } from './screenshot.mjs';

export const root = path.resolve(path.dirname(fileURLToPath(import.meta.url)), '../..');
export const figuresDir = path.join(root, 'docs/figures');

/** The speed run that docs/figures/speed.json records: the main table of `npm run bench`
 * at its default sizes, without its other sections. */
export const speedArguments = [
  '--no-degenerate',
  '--no-stray',
  '--no-edits',
  '--no-browser',
  '--no-frames',
  '--json',
  'docs/figures/speed.json',
];

const readJson = (file) => JSON.parse(fs.readFileSync(path.join(figuresDir, file), 'utf8'));

/**
 * Draws every SVG into `out` from the CLI at `cli` and the recorded data; returns the
 * files written.
 * @param {string} out
 * @param {string} cli
 */
export function writeSvgFigures(out, cli) {
  fs.mkdirSync(out, { recursive: true });
  const drawn = [
    ...drawAutoFigures(cli),
    ...drawQualityCharts(readJson('quality.json')),
    drawSpeedChart(readJson('speed.json')),
  ];
  return drawn.map(([name, svg]) => {
    const file = path.join(out, name);
    fs.writeFileSync(file, svg);
    return file;
  });
}

if (process.argv[1] === fileURLToPath(import.meta.url)) {
  const args = process.argv.slice(2);
  const outIndex = args.indexOf('--out');
  const out = outIndex >= 0 ? path.resolve(args[outIndex + 1]) : figuresDir;
  const cli = process.env.RECURVE_CLI ?? path.join(root, 'build/native/recurve');
  if (args.includes('--measure'))
    execFileSync('node', [path.join(root, 'tests/bench/run.mjs'), ...speedArguments], {
      cwd: root,
      stdio: ['ignore', 'ignore', 'inherit'],
    });
  const written = writeSvgFigures(out, cli);
  if (!args.includes('--no-screenshot')) {
    const file = path.join(out, 'app.png');
    await writeAppScreenshot(file);
    written.push(file);
  }
  for (const file of written) console.log(`docs: ${path.relative(root, file)}`);
}
