// The README's picture of the app: the built dist/ on its default example, as it opens,
// in headless Chromium (the E2E harness's server and browser). Needs a built dist/.
import fs from 'node:fs';
import { launchBrowser, openReadyPage, startServer } from '../e2e/harness.mjs';

/** The app's size in the picture: a laptop window, small enough for a README. */
export const appViewport = { width: 1100, height: 640 };

/** Writes a PNG of the app on its default example to `file`. */
export async function writeAppScreenshot(file) {
  const server = await startServer();
  const browser = await launchBrowser();
  try {
    const { context, page, errors } = await openReadyPage(browser, server.url, {
      viewport: appViewport,
    });
    // Fonts and the first frame of the curves are drawn before the picture is taken.
    await page.evaluate(() => document.fonts.ready);
    await page.evaluate(
      () => new Promise((resolve) => requestAnimationFrame(() => requestAnimationFrame(resolve))),
    );
    if (errors.length) throw new Error(`docs: the app reported errors: ${errors.join('; ')}`);
    fs.writeFileSync(file, await page.screenshot({ type: 'png' }));
    await context.close();
  } finally {
    await browser.close();
    await server.close();
  }
}
