import { cpSync, mkdtempSync, readFileSync, rmSync, writeFileSync } from 'node:fs';
import type { Server } from 'node:http';
import { tmpdir } from 'node:os';
import { join, resolve } from 'node:path';
import type { Page } from 'playwright-core';
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { closeBrowser, hookValue, openPage, ready, screenshotPath, tick, type Session } from '../support/page';
import { startStaticServer } from '../support/server';

/*
 * Offline in a lecture hall (issue 12). Each test serves its own copy of dist/ (built by the
 * browser project's global setup) on its own port, so it can take the network away (the context
 * goes offline and the server stops) or publish a new version, and its service worker registration
 * (one per origin and context) starts from nothing.
 */
const DIST = resolve(import.meta.dirname, '../../dist');
const ALL_VIEWS = 'derivative,second-derivative,continuity,slope,casteljau,arm';

afterAll(closeBrowser);

interface Site {
  root: string;
  base: string;
  server: Server;
  stop(): Promise<void>;
}

const sites: Site[] = [];
async function serveCopy(): Promise<Site> {
  const root = mkdtempSync(join(tmpdir(), 'spline-offline-'));
  cpSync(DIST, root, { recursive: true });
  const { server, url } = await startStaticServer([root]);
  const site: Site = {
    root,
    base: url,
    server,
    stop: () =>
      new Promise<void>((ok) => {
        server.closeAllConnections();
        server.close(() => ok());
      }),
  };
  sites.push(site);
  return site;
}
afterAll(async () => {
  for (const site of sites) {
    if (site.server.listening) await site.stop();
    rmSync(site.root, { recursive: true, force: true });
  }
});

/** The page is controlled by an activated service worker: what the demo's first visit leaves behind. */
async function controlled(page: Page): Promise<void> {
  await page.waitForFunction(() => navigator.serviceWorker.controller?.state === 'activated');
}

/** Key 2 of the worked example, dragged with the mouse from ⟨5, −4⟩ to p = −2. */
async function dragKey2ToMinus2(page: Page): Promise<void> {
  const box = (await page.locator('circle.sl-key-handle').nth(2).boundingBox())!;
  const cx = box.x + box.width / 2;
  const cy = box.y + box.height / 2;
  const target = await tick(page, 'y', '−2');
  await page.mouse.move(cx, cy);
  await page.mouse.down();
  await page.mouse.move(cx, (cy + target) / 2, { steps: 4 });
  await page.mouse.move(cx, target, { steps: 4 });
  await page.mouse.up();
}

describe('the demo after one visit works with the network gone', () => {
  let site: Site;
  let s: Session;
  beforeAll(async () => {
    site = await serveCopy();
    s = await openPage('', { serviceWorkers: true });
  });
  afterAll(async () => {
    // Closing a page on Chromium's offline error page waits out a minute: back online first.
    await s.context.setOffline(false);
    await s.close();
  });

  it('the first visit is controlled once its worker is active; the worker’s scope is index.html alone', async () => {
    await s.page.goto(`${site.base}/index.html`);
    await ready(s.page);
    await controlled(s.page);
    const scope = await s.page.evaluate(async () => (await navigator.serviceWorker.ready).scope);
    expect(scope).toBe(`${site.base}/index.html`);
  });

  it('offline, a reload shows the worked example: segment 1 on [2, 5], u = 1/3, p = 0; a dragged key gives p(3) = 2/3', async () => {
    const { page, context } = s;
    await context.setOffline(true);
    await site.stop();
    await page.reload();
    await ready(page);
    expect(await hookValue(page, 'segment')).toBe('1');
    expect(await hookValue(page, 't0')).toBe('2');
    expect(await hookValue(page, 't1')).toBe('5');
    expect(await hookValue(page, 'u')).toBe(String(1 / 3));
    expect(await hookValue(page, 'p')).toBe('0');
    expect(await page.locator('[data-step="2"]').innerText()).toContain('1/3');
    // u = (3 − 2)/(5 − 2) = 1/3 still; p = 2·(2/3) + (−2)·(1/3) = 2/3.
    await dragKey2ToMinus2(page);
    expect(await hookValue(page, 'controls')).toBe('2,-2');
    expect(await hookValue(page, 'p')).toBe(String(2 / 3));
    expect(s.problems).toEqual([]);
  });

  it('offline, a state never loaded before opens from its address, with every view drawn', async () => {
    const { page } = s;
    await page.goto(`${site.base}/index.html?keys=0:0,1:3,2.5:-1,4:2&interpolation=catmull-rom&t=2&views=${ALL_VIEWS}`);
    await ready(page);
    // t = 2 lies in [1, 2.5], segment 1: u = (2 − 1)/(2.5 − 1) = 2/3.
    expect(await hookValue(page, 'segment')).toBe('1');
    expect(await hookValue(page, 'u')).toBe(String(2 / 3));
    for (const plot of ['derivative', 'second-derivative', 'continuity-catmull-rom', 'slope', 'casteljau', 'arm']) {
      const svg = page.locator(`svg[data-plot="${plot}"]`);
      expect(await svg.isVisible(), plot).toBe(true);
      expect(await svg.locator('path, line, circle').count(), plot).toBeGreaterThan(0);
    }
    expect(s.problems).toEqual([]);
  });

  it('the worker does not capture the folder’s other pages: offline, the course page and embed.html do not load', async () => {
    for (const path of ['example-course-page.html', 'embed.html?keys=0:0,2:2,5:-4&t=3']) {
      await expect(s.page.goto(`${site.base}/${path}`), path).rejects.toThrow(/ERR_INTERNET_DISCONNECTED/);
    }
  });
});

describe('the folder address', () => {
  it('a first visit at …/ names index.html in the address, so a reload offline comes back to the demo', async () => {
    const site = await serveCopy();
    const s = await openPage('', { serviceWorkers: true });
    try {
      await s.page.goto(`${site.base}/?t=4`);
      await ready(s.page);
      expect(await s.page.evaluate(() => location.pathname + location.search)).toBe('/index.html?t=4');
      // The page began outside the scope, so the worker does not claim it; it is active for the next load.
      const state = () => s.page.evaluate(async () => (await navigator.serviceWorker.getRegistration('./index.html'))?.active?.state);
      await expect.poll(state, { timeout: 30_000 }).toBe('activated');
      await s.context.setOffline(true);
      await site.stop();
      await s.page.reload();
      await ready(s.page);
      // t = 4 in [2, 5]: u = (4 − 2)/(5 − 2) = 2/3, p = 2·(1/3) + (−4)·(2/3) = −2.
      expect(await hookValue(s.page, 'u')).toBe(String(2 / 3));
      expect(await hookValue(s.page, 'p')).toBe('-2');
      expect(s.problems).toEqual([]);
    } finally {
      await s.close();
    }
  });
});

describe('pages that did not ask for a service worker get none', () => {
  it('embed.html and the course page, opened after the demo installed its worker, are not controlled by it', async () => {
    const site = await serveCopy();
    const s = await openPage('', { serviceWorkers: true });
    try {
      await s.page.goto(`${site.base}/index.html`);
      await controlled(s.page);
      for (const path of ['embed.html?keys=0:0,2:2,5:-4&t=3', 'example-course-page.html']) {
        await s.page.goto(`${site.base}/${path}`);
        await ready(s.page, 'spline-lookup');
        const seen = await s.page.evaluate(async () => ({
          controller: navigator.serviceWorker.controller,
          registration: (await navigator.serviceWorker.getRegistration(location.href)) ?? null,
        }));
        expect(seen, path).toEqual({ controller: null, registration: null });
      }
      expect(s.problems).toEqual([]);
    } finally {
      await s.close();
    }
  });

  it('a first visit to the course page or embed.html registers none, and neither script can', async () => {
    const site = await serveCopy();
    const s = await openPage('', { serviceWorkers: true });
    try {
      for (const path of ['example-course-page.html', 'embed.html?keys=0:0,2:2,5:-4&t=3']) {
        await s.page.goto(`${site.base}/${path}`);
        await ready(s.page, 'spline-lookup');
        expect(await s.page.evaluate(async () => (await navigator.serviceWorker.getRegistrations()).length), path).toBe(0);
      }
      // What these pages run: spline-lookup.js, and embed.html's module and the chunks it imports.
      const embedHtml = readFileSync(join(site.root, 'embed.html'), 'utf8');
      const scripts = ['spline-lookup.js', ...[...embedHtml.matchAll(/(?:src|href)="\.\/(assets\/[^"]+\.js)"/g)].map((m) => m[1]!)];
      expect(scripts.length).toBeGreaterThan(1);
      for (const file of scripts) expect(readFileSync(join(site.root, file), 'utf8'), file).not.toContain('serviceWorker');
      expect(embedHtml).not.toContain('manifest');
      expect(s.problems).toEqual([]);
    } finally {
      await s.close();
    }
  });
});

describe('a new version replaces the old one whole, when the reader says so', () => {
  it('the new version waits behind a notice (a reload still shows the old page); Reload brings the new page and drops the old files', async () => {
    const site = await serveCopy();
    const s = await openPage('', { serviceWorkers: true });
    const { page } = s;
    try {
      await page.goto(`${site.base}/index.html`);
      await ready(page);
      await controlled(page);
      const version = () => page.locator('meta[name="version"]').count();
      expect(await version()).toBe(0);

      // Publish version 2: a changed index.html, and the worker that lists its new revision.
      const index = join(site.root, 'index.html');
      writeFileSync(index, readFileSync(index, 'utf8').replace('<head>', '<head><meta name="version" content="2" />'));
      const sw = join(site.root, 'sw.js');
      const code = readFileSync(sw, 'utf8');
      const old = /url:"index\.html",revision:"([0-9a-f]+)"/.exec(code)?.[1];
      expect(old).toBeTruthy();
      writeFileSync(sw, code.replace(`url:"index.html",revision:"${old}"`, 'url:"index.html",revision:"version-2"'));
      await page.evaluate(async () => (await navigator.serviceWorker.getRegistration())!.update());

      const notice = page.getByRole('status').filter({ hasText: 'A new version of this page is ready.' });
      await notice.waitFor();
      await page.screenshot({ path: screenshotPath('offline-update-notice') });
      expect(await version()).toBe(0);
      // A reload while the old worker is in charge is still the old version, whole, and offers the new one again.
      await page.reload();
      await ready(page);
      expect(await version()).toBe(0);
      await notice.waitFor();

      const loaded = page.waitForEvent('load');
      await page.getByRole('button', { name: /^Reload/ }).click();
      await loaded;
      await ready(page);
      expect(await version()).toBe(1);
      // The precache now holds version 2's index.html and not version 1's.
      const cached = await page.evaluate(async () => {
        const urls: string[] = [];
        for (const name of await caches.keys()) for (const r of await (await caches.open(name)).keys()) urls.push(r.url);
        return urls.filter((u) => u.includes('index.html')).map((u) => new URL(u).search);
      });
      expect(cached).toEqual(['?__WB_REVISION__=version-2']);
      expect(await notice.count()).toBe(0);
      expect(s.problems).toEqual([]);
    } finally {
      await s.close();
    }
  });
});
