// Hostile links and files: a deflate bomb, a truncated payload and a link claiming
// 10M points; a 50 MB file and a binary file. Each shows a clear message, the page keeps
// answering, the drawing stays as it was, and the core still reconstructs afterwards.
import assert from 'node:assert/strict';
import { test } from 'node:test';
import { deflateRawSync } from 'node:zlib';
import { seededRandom } from '../../web/src/core/random.js';
import {
  clearDrawing,
  clickCircle,
  messageText,
  openPage,
  openReadyPage,
  parseStats,
  screenshot,
  useServerAndBrowser,
  stats,
  waitForStats,
} from './harness.mjs';

const app = useServerAndBrowser();

// ---- payloads in the link format of web/src/ui/url.ts --------------------------------

function varint(value) {
  const out = [];
  while (value >= 0x80) {
    out.push((value % 0x80) | 0x80);
    value = Math.floor(value / 0x80);
  }
  out.push(value);
  return out;
}

/** Version 1, 16 bits, `count`, the box [0, 0, 1], then `body`. */
function payloadBytes(count, body) {
  const box = Buffer.alloc(24);
  box.writeDoubleLE(1, 16);
  return Buffer.concat([Buffer.from([1, 16, ...varint(count)]), box, Buffer.from(body)]);
}

const linkTo = (bytes) =>
  `${app.server.url}#v=1&alg=cncur&pts=${deflateRawSync(bytes).toString('base64url')}`;

/** 200 points along a circle on the 16-bit grid, as zigzag deltas. */
function circlePayload(n = 200) {
  const body = [];
  let [px, py] = [0, 0];
  for (let i = 0; i < n; ++i) {
    const t = (2 * Math.PI * i) / n;
    const qx = Math.round(32767 * (1 + Math.cos(t)));
    const qy = Math.round(32767 * (1 + Math.sin(t)));
    for (const d of [qx - px, qy - py]) body.push(...varint(d < 0 ? -2 * d - 1 : 2 * d));
    [px, py] = [qx, qy];
  }
  return payloadBytes(n, body);
}

// ---- the checks every hostile input must pass ------------------------------------------

/** A page with a drawing of the person's own: 14 clicked points. */
async function pageWithDrawing() {
  const opened = await openReadyPage(app.browser, app.server.url);
  await clearDrawing(opened.page);
  await clickCircle(opened.page, 14);
  const drawn = await waitForStats(opened.page, (s) => s.startsWith('14 points'));
  return { ...opened, before: parseStats(drawn) };
}

/** A File made inside the page (so 50 MB never crosses the wire) dropped on the canvas. */
/** A PNG signature and header, then bytes from the app's seeded generator. */
function binaryBytes(size) {
  const rand = seededRandom(12345);
  const bytes = new Uint8Array(size);
  bytes.set([0x89, 0x50, 0x4e, 0x47, 0x0d, 0x0a, 0x1a, 0x0a, 0, 0, 0, 13, 73, 72, 68, 82]);
  for (let i = 16; i < size; ++i) bytes[i] = Math.floor(rand() * 256);
  return bytes;
}

/** Drops a file made in the page: `size` copies of `byte`, or the given bytes. */
async function dropMadeFile(page, name, spec) {
  const dataTransfer = await page.evaluateHandle(
    ({ name, spec }) => {
      let bytes;
      if (spec.kind === 'filled') bytes = new Uint8Array(spec.size).fill(spec.byte);
      else bytes = Uint8Array.from(spec.bytes);
      const dt = new DataTransfer();
      dt.items.add(new File([bytes], name, { type: 'application/octet-stream' }));
      return dt;
    },
    { name, spec },
  );
  for (const type of ['dragenter', 'dragover', 'drop'])
    await page.dispatchEvent('[data-testid="canvas"]', type, { dataTransfer });
}

async function assertSurvived(page, before, errors, name) {
  // The page answers a click at once.
  await page.getByTestId('help').click();
  await page.getByTestId('help-overlay').waitFor({ state: 'visible', timeout: 2_000 });
  await page.keyboard.press('Escape');
  // The drawing is as it was: same points, same curves.
  assert.deepEqual(parseStats(await stats(page)), before, name);
  await screenshot(page, `hostile-${name}`);
  // The core still reconstructs: one more point, and the stats follow.
  await page.getByTestId('tool-add').click();
  await clickCircle(page, 1, 60);
  const after = parseStats(await waitForStats(page, (s) => s.startsWith('15 points')));
  assert.ok(after.edges > 0, `${name}: ${JSON.stringify(after)}`);
  assert.deepEqual(errors, [], name);
}

test('a link with a deflate bomb is refused', async () => {
  const { context, page, errors, before } = await pageWithDrawing();
  // 64 MB of zeros behind a valid header: about 65 kB in the link.
  const bomb = Buffer.alloc(64 * 1024 * 1024);
  payloadBytes(0, []).copy(bomb);
  const link = linkTo(bomb);
  assert.ok(link.length < 120_000, `${link.length} characters`);
  await page.goto(link);
  assert.match(await messageText(page), /holds more data than the app accepts.*left as it was/);
  await assertSurvived(page, before, errors, 'deflate-bomb');
  await context.close();
});

test('a link with a truncated payload is refused as damaged', async () => {
  const { context, page, errors, before } = await pageWithDrawing();
  // The whole link opens (200 points); cut short, it must not.
  const good = linkTo(circlePayload());
  const check = await openPage(app.browser, good);
  await waitForStats(check.page, (s) => s.startsWith('200 points'));
  await check.context.close();
  await page.goto(good.slice(0, good.length - 30));
  assert.match(await messageText(page), /This link is damaged: .*left as it was/);
  await assertSurvived(page, before, errors, 'truncated');
  await context.close();
});

test('a link claiming 10 million points is refused before allocating them', async () => {
  const { context, page, errors, before } = await pageWithDrawing();
  await page.goto(linkTo(payloadBytes(10_000_000, [0, 0])));
  assert.match(
    await messageText(page),
    /claims 10,000,000 points; links can hold at most 1,000,000/,
  );
  await assertSurvived(page, before, errors, 'ten-million-points');
  await context.close();
});

test('a 50 MB file is refused by its size', async () => {
  const { context, page, errors, before } = await pageWithDrawing();
  await dropMadeFile(page, 'huge.xy', { kind: 'filled', size: 50 * 1024 * 1024, byte: 0x31 });
  assert.match(
    await messageText(page),
    /huge\.xy: 50\.0 MB is over the 32\.0 MB import limit\. The drawing was left as it was/,
  );
  await assertSurvived(page, before, errors, 'huge-file');
  await context.close();
});

test('a binary file is refused as binary', async () => {
  const { context, page, errors, before } = await pageWithDrawing();
  await dropMadeFile(page, 'photo.xy', { kind: 'bytes', bytes: Array.from(binaryBytes(200_000)) });
  assert.match(
    await messageText(page),
    // Its bytes start as a PNG's do: the message says it is a picture without points.
    /photo\.xy: this is a PNG picture without points in it .*\. The drawing was left as it was/,
  );
  await assertSurvived(page, before, errors, 'binary-file');
  await context.close();
});
