// npm run icons — the web app's PNG icons, drawn from public/icons/icon.svg by Debian's Chromium.
//
// Writes public/icons/icon-192.png and icon-512.png (the SVG as it is, rounded corners transparent),
// icon-maskable-512.png (full-bleed background, the drawing inside the central 80 % that every
// mask shape keeps) and apple-touch-icon-180.png (full-bleed: iOS rounds the corners itself).
// The PNGs are committed; run this again after changing the SVG.

import { readFileSync } from 'node:fs';
import { resolve } from 'node:path';
import { chromium } from 'playwright-core';

const ICONS = resolve(import.meta.dirname, '../public/icons');
const svg = readFileSync(resolve(ICONS, 'icon.svg'), 'utf8');

/** The same drawing on a square background, scaled into the maskable safe zone (a circle of 40 % radius). */
function fullBleed(source, scale) {
  const inner = source.replace(/^[\s\S]*?<rect[^>]*\/>/, '').replace(/<\/svg>\s*$/, '');
  const fill = /<rect[^>]*fill="([^"]+)"/.exec(source)?.[1] ?? '#0072b2';
  const offset = (512 * (1 - scale)) / 2;
  return `<svg xmlns="http://www.w3.org/2000/svg" viewBox="0 0 512 512"><rect width="512" height="512" fill="${fill}"/><g transform="translate(${offset} ${offset}) scale(${scale})">${inner}</g></svg>`;
}

const OUTPUTS = [
  { file: 'icon-192.png', size: 192, source: svg },
  { file: 'icon-512.png', size: 512, source: svg },
  { file: 'icon-maskable-512.png', size: 512, source: fullBleed(svg, 0.8) },
  { file: 'apple-touch-icon-180.png', size: 180, source: fullBleed(svg, 0.9) },
];

const browser = await chromium.launch({
  executablePath: process.env.CHROMIUM_PATH ?? '/usr/bin/chromium',
  args: ['--no-sandbox', '--disable-gpu', '--disable-background-networking', '--disable-component-update', '--no-first-run'],
});
try {
  for (const { file, size, source } of OUTPUTS) {
    const page = await browser.newPage({ viewport: { width: size, height: size }, deviceScaleFactor: 1 });
    await page.setContent(`<!doctype html><style>html,body{margin:0;background:transparent}svg{display:block;width:${size}px;height:${size}px}</style>${source}`);
    await page.screenshot({ path: resolve(ICONS, file), omitBackground: true });
    await page.close();
    console.log(`public/icons/${file}: ${size}×${size}`);
  }
} finally {
  await browser.close();
}
