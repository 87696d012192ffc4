// Cases with ground truth as files: exported from the app as the .xy + .gt pair that the
// CLI scores, or as one JSON file, and opened again in the app with their score.
import assert from 'node:assert/strict';
import { execFileSync } from 'node:child_process';
import { mkdtempSync, readFileSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import path from 'node:path';
import { test } from 'node:test';
import { fileURLToPath } from 'node:url';
import {
  clearDrawing,
  clickCircle,
  dropFiles,
  messageText,
  openReadyPage,
  parseStats,
  screenshot,
  stats,
  useServerAndBrowser,
  waitForScore,
  waitForStats,
} from './harness.mjs';

const app = useServerAndBrowser();
const cli = fileURLToPath(new URL('../../build/native/recurve', import.meta.url));

/** Clicks an export action and saves every download it starts into `dir`. */
async function exportFiles(page, action, count, dir) {
  const files = [];
  const done = new Promise((resolve) => {
    const onDownload = async (download) => {
      const file = path.join(dir, download.suggestedFilename());
      await download.saveAs(file);
      files.push(file);
      if (files.length === count) {
        page.off('download', onDownload);
        resolve(undefined);
      }
    };
    page.on('download', onDownload);
  });
  await page.locator('[data-testid="export-menu"] summary').click();
  await page.getByTestId(action).click();
  await done;
  return files.sort();
}

const asDropped = (file) => ({ name: path.basename(file), text: readFileSync(file, 'utf8') });

test('an example exported as .xy + .gt is scored by recurve eval and reopens with its score', async () => {
  const dir = mkdtempSync(path.join(tmpdir(), 'recurve-e2e-case-'));
  const a = await openReadyPage(app.browser, app.server.url);
  await a.page.getByTestId('examples').click();
  await a.page.getByTestId('example-blob').click();
  await waitForStats(a.page, (s) => s.startsWith('160 points'));
  await waitForScore(a.page, (s) => s.includes('✓ exact'));
  const [gt, xy] = await exportFiles(a.page, 'export-case-xy', 2, dir);
  assert.match(gt, /\.gt$/);
  assert.match(xy, /\.xy$/);
  assert.match(await messageText(a.page), /recurve eval --truth/);
  const table = execFileSync(cli, ['eval', '--truth', gt, '--algorithm', 'auto', xy], {
    encoding: 'utf8',
  });
  assert.match(table, /\n\| auto \| yes \| yes \| 1\.000 \| 1\.000 \| 1\.000 \|/, table);
  await a.context.close();

  const b = await openReadyPage(app.browser, app.server.url);
  await dropFiles(b.page, [asDropped(xy), asDropped(gt)]);
  await waitForStats(b.page, (s) => s.startsWith('160 points'));
  const score = await waitForScore(b.page, (s) => s.includes('✓ exact'));
  assert.match(score, /F1 1\.000/);
  assert.match(await messageText(b.page), /160 points and 160 truth edges/);
  await screenshot(b.page, 'case-pair-imported');
  await b.context.close();
});

test('a drawing exported as a JSON case keeps its curves as the truth and reopens scored', async () => {
  const dir = mkdtempSync(path.join(tmpdir(), 'recurve-e2e-case-'));
  const a = await openReadyPage(app.browser, app.server.url);
  await clearDrawing(a.page);
  await clickCircle(a.page, 20, 150);
  const drawn = await waitForStats(a.page, (s) => s.startsWith('20 points'));
  const [json] = await exportFiles(a.page, 'export-case-json', 1, dir);
  assert.match(await messageText(a.page), /curves on show .* as the ground truth/);
  const data = JSON.parse(readFileSync(json, 'utf8'));
  assert.equal(data.format, 'recurve-case');
  assert.equal(data.points.length, 20);
  assert.equal(data.truth.length, parseStats(drawn).edges);
  await a.context.close();

  const b = await openReadyPage(app.browser, app.server.url);
  await dropFiles(b.page, [asDropped(json)]);
  await waitForStats(b.page, (s) => s.startsWith('20 points'));
  await waitForScore(b.page, (s) => s.includes('✓ exact'));
  // A truth file alone cannot be placed: it is refused and the drawing kept.
  const before = await stats(b.page);
  await dropFiles(b.page, [{ name: 'lonely.gt', text: '0 1\n' }]);
  assert.match(await messageText(b.page), /lonely\.gt holds truth edges only/);
  assert.equal(await stats(b.page), before);
  await b.context.close();
});

test("curves move between the app and the CLI as JSON: the export runs in the CLI, the CLI's opens with its points", async () => {
  const dir = mkdtempSync(path.join(tmpdir(), 'recurve-e2e-curves-'));
  const a = await openReadyPage(app.browser, app.server.url);
  await a.page.getByTestId('examples').click();
  await a.page.getByTestId('example-blob').click();
  const shown = parseStats(await waitForStats(a.page, (s) => s.startsWith('160 points')));
  const [curves] = await exportFiles(a.page, 'export-json', 1, dir);
  // The CLI reads the export's points and reconstructs the same curves.
  const edges = execFileSync(cli, ['reconstruct', curves], { encoding: 'utf8' });
  assert.equal(edges.trim().split('\n').length, shown.edges);
  const exported = JSON.parse(readFileSync(curves, 'utf8'));
  assert.equal(edges, exported.edges.map(([i, j]) => `${i} ${j}\n`).join(''));
  await a.context.close();

  // The export reopens alone; the CLI's JSON, which has no points, with its point file.
  const b = await openReadyPage(app.browser, app.server.url);
  await dropFiles(b.page, [asDropped(curves)]);
  await waitForStats(b.page, (s) => s.startsWith('160 points'));
  await waitForScore(b.page, (s) => s.includes('✓ exact'));
  const xy = path.join(dir, 'blob.xy');
  writeFileSync(xy, exported.points.map(([x, y]) => `${x} ${y}\n`).join(''));
  const fromCli = path.join(dir, 'blob.json');
  writeFileSync(
    fromCli,
    execFileSync(cli, ['reconstruct', '--format', 'json', xy], { encoding: 'utf8' }),
  );
  await dropFiles(b.page, [asDropped(fromCli)]);
  assert.match(
    await messageText(b.page),
    /blob\.json: holds curves over point indices but not the points/,
  );
  await clearDrawing(b.page);
  await dropFiles(b.page, [asDropped(fromCli), asDropped(xy)]);
  await waitForStats(b.page, (s) => s.startsWith('160 points'));
  await waitForScore(b.page, (s) => s.includes('✓ exact'));
  assert.match(
    await messageText(b.page),
    /160 points and 160 truth edges from blob\.json and blob\.xy/,
  );
  await b.context.close();
});
