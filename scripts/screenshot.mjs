// Screenshot a playground page with headless Chromium:
//   node scripts/screenshot.mjs /demos/eta3/ out.png [width height [css-selector]]
// With a selector only that element is captured (the gallery cards use the demo's canvas).
import { launch, openPage } from '../tests/e2e/harness.mjs';

const [path = '/', out = 'screenshot.png', w = '1400', h = '1000', selector] = process.argv.slice(2);
const { base, context, close } = await launch({ width: Number(w), height: Number(h) });
try {
  const { page, problems } = await openPage(context, base + path);
  await page.waitForFunction(() => document.body.dataset.ready === 'true' || !document.querySelector('script[type=module]'), null, { timeout: 15000 });
  await page.waitForTimeout(400);
  if (selector) await page.locator(selector).first().screenshot({ path: out });
  else await page.screenshot({ path: out, fullPage: true });
  if (problems.length) console.error(problems.join('\n'));
  console.log(`wrote ${out}`);
} finally {
  await close();
}
