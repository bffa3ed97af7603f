import { createReadStream, existsSync, statSync } from 'node:fs';
import { createServer, type Server } from 'node:http';
import { extname, join, normalize, resolve } from 'node:path';
import { createGzip } from 'node:zlib';

/** The policy every page of the project must run under (issue 7). */
export const STRICT_CSP =
  "default-src 'self'; script-src 'self'; style-src 'self'; img-src 'self' data:";

const TYPES: Record<string, string> = {
  '.html': 'text/html; charset=utf-8',
  '.js': 'text/javascript; charset=utf-8',
  '.mjs': 'text/javascript; charset=utf-8',
  '.css': 'text/css; charset=utf-8',
  '.svg': 'image/svg+xml',
  '.png': 'image/png',
  '.json': 'application/json',
  '.webmanifest': 'application/manifest+json',
  '.ico': 'image/x-icon',
};

/** Already-compressed formats a host sends as they are. */
const COMPRESSED = new Set(['.png', '.ico']);

export interface StaticServerOptions {
  /** Send text files gzip-encoded to a client that accepts it, as a real host does (Lighthouse runs). */
  gzip?: boolean;
  /**
   * Cache headers as a real host sets them (Lighthouse runs): Vite's hashed assets/ for a year,
   * everything else revalidated. By default nothing is stored, so every test load is a first one.
   */
  hostCaching?: boolean;
}

function cacheControl(path: string, host: boolean): string {
  if (!host) return 'no-store';
  return /^\/assets\//.test(path) ? 'public, max-age=31536000, immutable' : 'no-cache';
}

/**
 * A static server over several folders (the first that has the file wins), sending the strict
 * CSP header on every response, so every browser test runs under the policy. `/fixtures/...`
 * maps to tests/fixtures for host pages written by the tests.
 */
export function startStaticServer(
  roots: string[],
  port = 0,
  options: StaticServerOptions = {},
): Promise<{ server: Server; url: string }> {
  // Headers up to 4 MB: a test may send the longest URL Chromium accepts (2 MB), and the page, not the server, must reject it.
  const server = createServer({ maxHeaderSize: 4 << 20 }, (req, res) => {
    const path = decodeURIComponent(new URL(req.url ?? '/', 'http://x').pathname);
    const relative = normalize(path).replace(/^([/\\])+/, '');
    for (const root of roots) {
      let file = resolve(join(root, relative));
      if (!file.startsWith(resolve(root))) continue;
      if (existsSync(file) && statSync(file).isDirectory()) file = join(file, 'index.html');
      if (existsSync(file) && statSync(file).isFile()) {
        const gzip = options.gzip && !COMPRESSED.has(extname(file)) && /\bgzip\b/.test(String(req.headers['accept-encoding'] ?? ''));
        res.writeHead(200, {
          'Content-Type': TYPES[extname(file)] ?? 'application/octet-stream',
          'Content-Security-Policy': STRICT_CSP,
          'Cache-Control': cacheControl(path, Boolean(options.hostCaching)),
          ...(gzip ? { 'Content-Encoding': 'gzip', Vary: 'Accept-Encoding' } : {}),
        });
        const body = createReadStream(file);
        if (gzip) body.pipe(createGzip({ level: 9 })).pipe(res);
        else body.pipe(res);
        return;
      }
    }
    res.writeHead(404, { 'Content-Type': 'text/plain' });
    res.end('not found');
  });
  return new Promise((ok) => {
    server.listen(port, '127.0.0.1', () => {
      const address = server.address();
      const actual = typeof address === 'object' && address ? address.port : port;
      ok({ server, url: `http://127.0.0.1:${actual}` });
    });
  });
}
